#include "IdentityTransfer.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace articulate
{
namespace
{
// The neighbourhood's points as a located point set.
struct LocatedPoints
{
  vtkNew<vtkPolyData> Set;
  vtkNew<vtkStaticPointLocator> Locator;
  explicit LocatedPoints(const Eigen::Matrix3Xd& points)
  {
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    p->SetNumberOfPoints(points.cols());
    for (Eigen::Index j = 0; j < points.cols(); ++j)
    {
      p->SetPoint(j, points(0, j), points(1, j), points(2, j));
    }
    this->Set->SetPoints(p);
    this->Locator->SetDataSet(this->Set);
    this->Locator->BuildLocator();
  }
};

// A map needs a neighbourhood that spans the surface.
constexpr vtkIdType MinimumNeighbours = 6;
// The morph's smoothing reaches this many of its standard deviations.
constexpr double SmoothingReach = 3.0;
} // namespace

Eigen::Matrix3Xd MorphOnFace(const IdentityFitResult& fit, const Eigen::Matrix3Xd& face,
  const Eigen::Ref<const Eigen::VectorXd>& visemeHead, const Eigen::Ref<const Eigen::VectorXd>& novelHead,
  double fillRadius)
{
  if (static_cast<Eigen::Index>(fit.Mapping.size()) != face.cols())
  {
    throw std::runtime_error("the fit maps " + std::to_string(fit.Mapping.size()) + " vertices, the face has " +
      std::to_string(face.cols()));
  }
  // Morphs are differences: only the linear part of the similarity turns them back.
  const Eigen::Matrix3d back = fit.FaceToModel.topLeftCorner<3, 3>().inverse();
  Eigen::Matrix3Xd morph = Eigen::Matrix3Xd::Zero(3, face.cols());
  std::vector<Eigen::Index> mapped;
  std::vector<Eigen::Index> unmapped;
  for (Eigen::Index j = 0; j < face.cols(); ++j)
  {
    const SurfacePoint& s = fit.Mapping[static_cast<std::size_t>(j)];
    if (s.IsValid())
    {
      morph.col(j) = back * (s.On(novelHead) - s.On(visemeHead));
      mapped.push_back(j);
    }
    else
    {
      unmapped.push_back(j);
    }
  }
  if (mapped.empty())
  {
    throw std::runtime_error("no vertex of the face is mapped onto the identity model");
  }
  if (unmapped.empty())
  {
    return morph;
  }
  Eigen::Matrix3Xd mappedPoints(3, static_cast<Eigen::Index>(mapped.size()));
  for (std::size_t k = 0; k < mapped.size(); ++k)
  {
    mappedPoints.col(static_cast<Eigen::Index>(k)) = face.col(mapped[k]);
  }
  LocatedPoints located(mappedPoints);
  vtkNew<vtkIdList> near;
  const double sigma = 0.5 * fillRadius;
  for (Eigen::Index j : unmapped)
  {
    const double x[3] = { face(0, j), face(1, j), face(2, j) };
    located.Locator->FindPointsWithinRadius(fillRadius, x, near);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight = 0.0;
    for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
    {
      const Eigen::Index m = mapped[static_cast<std::size_t>(near->GetId(k))];
      const double w = std::exp(-(face.col(m) - face.col(j)).squaredNorm() / (2 * sigma * sigma));
      sum += w * morph.col(m);
      weight += w;
    }
    morph.col(j) = weight > 0 ? Eigen::Vector3d(sum / weight)
                              : Eigen::Vector3d(morph.col(mapped[static_cast<std::size_t>(located.Locator->FindClosestPoint(x))]));
  }
  return morph;
}

std::vector<Eigen::Matrix3d> LocalLinearMaps(
  const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to, double radius, double smoothing)
{
  if (from.cols() != to.cols())
  {
    throw std::runtime_error("the two faces have different vertices");
  }
  LocatedPoints located(from);
  vtkNew<vtkIdList> near;
  // The morph low-passed: the relief's change (fuller lips, a bigger nose) is
  // a bump a few mm wide whose slopes are shape, not the stretch of the face
  // that carries the motion, which varies over centimetres.
  Eigen::Matrix3Xd target = to;
  if (smoothing > 0)
  {
    // The relief's change is the morph along the surface's normal, varying
    // over millimetres: that part is low-passed; the part along the surface
    // (the stretch) is kept as it is.
    const Eigen::Matrix3Xd morph = to - from;
    Eigen::Matrix3Xd normals(3, from.cols());
    Eigen::VectorXd height(from.cols());
    for (Eigen::Index i = 0; i < from.cols(); ++i)
    {
      const double x[3] = { from(0, i), from(1, i), from(2, i) };
      located.Locator->FindPointsWithinRadius(radius, x, near);
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
      {
        const Eigen::Vector3d a = from.col(near->GetId(k)) - from.col(i);
        covariance += a * a.transpose();
      }
      normals.col(i) = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
      height[i] = normals.col(i).dot(morph.col(i));
    }
    for (Eigen::Index i = 0; i < from.cols(); ++i)
    {
      const double x[3] = { from(0, i), from(1, i), from(2, i) };
      located.Locator->FindPointsWithinRadius(SmoothingReach * smoothing, x, near);
      double sum = 0.0, weight = 0.0;
      for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
      {
        const Eigen::Index j = near->GetId(k);
        const double w = std::exp(-(from.col(j) - from.col(i)).squaredNorm() / (2 * smoothing * smoothing));
        // Neighbours' normals may point the other way (the eigenvector's sign).
        sum += w * normals.col(j).dot(morph.col(j)) * (normals.col(j).dot(normals.col(i)) < 0 ? -1.0 : 1.0);
        weight += w;
      }
      const double smooth = weight > 0 ? sum / weight : height[i];
      target.col(i) = to.col(i) + (smooth - height[i]) * normals.col(i);
    }
  }
  std::vector<Eigen::Matrix3d> maps(static_cast<std::size_t>(from.cols()), Eigen::Matrix3d::Identity());
  const double sigma = 0.5 * radius;
  std::vector<double> weights;
  for (Eigen::Index i = 0; i < from.cols(); ++i)
  {
    const double x[3] = { from(0, i), from(1, i), from(2, i) };
    located.Locator->FindPointsWithinRadius(radius, x, near);
    if (near->GetNumberOfIds() < MinimumNeighbours)
    {
      continue; // too few neighbours: the identity
    }
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    weights.resize(static_cast<std::size_t>(near->GetNumberOfIds()));
    for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
    {
      const Eigen::Vector3d a = from.col(near->GetId(k)) - from.col(i);
      weights[static_cast<std::size_t>(k)] = std::exp(-a.squaredNorm() / (2 * sigma * sigma));
      covariance += weights[static_cast<std::size_t>(k)] * a * a.transpose();
    }
    // The tangent plane of `from` at i: the two directions its neighbourhood
    // spreads along most; the normal the third.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    const Eigen::Vector3d normal = eigen.eigenvectors().col(0);
    Eigen::Matrix<double, 3, 2> tangent;
    tangent << eigen.eigenvectors().col(2), eigen.eigenvectors().col(1);
    // M (3 x 2): where the tangent plane's directions go on the new face.
    Eigen::Matrix2d aa = Eigen::Matrix2d::Zero();
    Eigen::Matrix<double, 3, 2> ba = Eigen::Matrix<double, 3, 2>::Zero();
    for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
    {
      const Eigen::Index j = near->GetId(k);
      const Eigen::Vector2d a = tangent.transpose() * (from.col(j) - from.col(i));
      const Eigen::Vector3d b = target.col(j) - target.col(i);
      const double w = weights[static_cast<std::size_t>(k)];
      aa += w * a * a.transpose();
      ba += w * b * a.transpose();
    }
    if (std::abs(aa.determinant()) <= 0)
    {
      continue;
    }
    const Eigen::Matrix<double, 3, 2> M = ba * aa.inverse();
    // The normal goes to the new tangent plane's normal, its length kept: a
    // stretch along the face does not lengthen a protrusion (measured: scaling
    // it by the area's change cost 10-20 % at the lips).
    Eigen::Vector3d mappedNormal = M.col(0).cross(M.col(1));
    const double area = mappedNormal.norm();
    if (area <= 0)
    {
      continue;
    }
    mappedNormal /= area;
    if (mappedNormal.dot(normal) < 0)
    {
      mappedNormal = -mappedNormal;
    }
    maps[static_cast<std::size_t>(i)] = M * tangent.transpose() + mappedNormal * normal.transpose();
  }
  return maps;
}
} // namespace articulate
