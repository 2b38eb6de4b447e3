/**
 * @file ArticulateSubdivision.h
 * @brief Uniform subdivision surfaces (OpenSubdiv) as a linear map: refined vertices = W x original vertices.
 *
 * Loop subdivision for triangle meshes, Catmull-Clark otherwise; the mesh's
 * boundaries (a face's outline, its mouth and eyes) stay smooth curves
 * (edges only, corners not pinned). Subdivision is linear in the vertex
 * positions, so one sparse matrix refines any per-vertex quantity: a face,
 * a morphable model's mean and each of its components (so that a refined
 * model reconstructs exactly the refined faces), a texture. Shared by the
 * simulator (user face meshes) and Model/Export (smooth faces). Not
 * wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateSubdivision_h
#define ArticulateSubdivision_h

#include "ArticulateCoreModule.h" // For export macro

#include <Eigen/Sparse> // For Eigen::SparseMatrix

#include <array>  // For std::array
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATECORE_EXPORT Subdivision
{
  /// Refined vertices x original vertices; rows sum to 1. The first rows are
  /// the original vertices' refined positions, in order.
  Eigen::SparseMatrix<double, Eigen::RowMajor> Weights;
  /// The refined mesh's polygons (triangles or quads), in refined vertex ids.
  std::vector<std::vector<long long>> Polygons;
};

/**
 * `levels` levels of uniform subdivision of a mesh of `vertices` vertices
 * and these polygons (levels 0: the identity and the polygons as given).
 * std::runtime_error when OpenSubdiv refuses the topology (a vertex id out
 * of range, non-manifold edges).
 */
ARTICULATECORE_EXPORT Subdivision SubdivideUniformly(
  long long vertices, const std::vector<std::vector<long long>>& polygons, int levels);

/// Refines points (the first `Weights.cols()` of them) with a subdivision's weights.
ARTICULATECORE_EXPORT std::vector<std::array<double, 3>> Refine(
  const Subdivision& subdivision, const std::vector<std::array<double, 3>>& points);
} // namespace articulate

#endif
