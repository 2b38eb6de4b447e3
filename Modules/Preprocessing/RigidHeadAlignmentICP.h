/**
 * @file RigidHeadAlignmentICP.h
 * @brief The optional ICP refinement of vtkRigidHeadAlignment, by PCL.
 */
#ifndef RigidHeadAlignmentICP_h
#define RigidHeadAlignmentICP_h

#include <array>  // For std::array
#include <vector> // For std::vector

namespace articulate
{
/**
 * The rigid transform (4 x 4, row major) that brings `source` onto
 * `target` (points with their normals: x, y, z, nx, ny, nz) by PCL's
 * IterativeClosestPointWithNormals (point to plane: the two scans sample the
 * skin at different places, which point-to-point matching mistakes for a
 * shift), correspondences no
 * further than `maximumDistance` mm; `fitness` is PCL's fitness score (mean
 * squared distance of the correspondences). std::runtime_error when PCL was
 * not found at build time, or when ICP does not converge.
 */
std::array<double, 16> RefineByICP(const std::vector<std::array<float, 6>>& source,
  const std::vector<std::array<float, 6>>& target, int iterations, double maximumDistance, double& fitness);
} // namespace articulate

#endif
