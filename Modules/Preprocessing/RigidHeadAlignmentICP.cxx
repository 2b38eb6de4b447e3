#include "RigidHeadAlignmentICP.h"

#include <stdexcept>
#include <string>

#if ARTICULATE_HAVE_PCL
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#endif

namespace articulate
{
std::array<double, 16> RefineByICP(const std::vector<std::array<float, 6>>& source,
  const std::vector<std::array<float, 6>>& target, int iterations, double maximumDistance, double& fitness)
{
#if ARTICULATE_HAVE_PCL
  if (source.size() < 10 || target.size() < 10)
  {
    throw std::runtime_error("ICP refinement: " + std::to_string(source.size()) + " and " + std::to_string(target.size()) +
      " points on the rigid regions, too few");
  }
  pcl::PointCloud<pcl::PointNormal>::Ptr a(new pcl::PointCloud<pcl::PointNormal>), b(new pcl::PointCloud<pcl::PointNormal>);
  for (auto* cloud : { a.get(), b.get() })
  {
    for (const auto& p : cloud == a.get() ? source : target)
    {
      pcl::PointNormal q;
      q.x = p[0];
      q.y = p[1];
      q.z = p[2];
      q.normal_x = p[3];
      q.normal_y = p[4];
      q.normal_z = p[5];
      cloud->push_back(q);
    }
  }
  pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
  icp.setInputSource(a);
  icp.setInputTarget(b);
  icp.setMaximumIterations(iterations);
  icp.setMaxCorrespondenceDistance(maximumDistance);
  icp.setTransformationEpsilon(1e-10);
  pcl::PointCloud<pcl::PointNormal> aligned;
  icp.align(aligned);
  if (!icp.hasConverged())
  {
    throw std::runtime_error("ICP refinement did not converge");
  }
  fitness = icp.getFitnessScore(maximumDistance);
  const Eigen::Matrix4f m = icp.getFinalTransformation();
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[static_cast<std::size_t>(4 * r + c)] = m(r, c);
    }
  }
  return out;
#else
  (void)source;
  (void)target;
  (void)iterations;
  (void)maximumDistance;
  fitness = 0;
  throw std::runtime_error("ICP refinement needs PCL, which was not found when Articulate was built");
#endif
}
} // namespace articulate
