/**
 * @file MorphableModel.h
 * @brief The morphable model as a vtkPolyData (DESIGN.md section 3) and back.
 *
 * The model polydata is the mean mesh: points = the mean shape, the reference
 * grid's triangles, point data `MeanTexture`, `Region` (the vertex weights of
 * the weighted PCA) and one 3-component array per component (`PC01`, ...:
 * u_k of Eq. 8.13 at each vertex), so that ParaView shows every component as
 * a vector field on the face; field data `Variances`, `SingularValues`,
 * `TotalVariance` and `NumberOfSamples`, and the training frames
 * (`TrainingSequence`, `TrainingFrame`). Every array is double: a model read
 * back reconstructs exactly what was computed. Not wrapped: a plain C++
 * helper of Model.
 */
#ifndef MorphableModel_h
#define MorphableModel_h

#include "ArticulateModelModule.h" // For export macro
#include "WeightedPCA.h"

#include <string> // For std::string
#include <vector> // For std::vector

class vtkPolyData;

namespace articulate
{
/// One training frame: its sequence and its index there.
struct ARTICULATEMODEL_EXPORT TrainingFrame
{
  std::string Sequence;
  int Frame = 0;
};

/// The name of component k's array (0-based k): PC01, PC02, ..., PC100.
ARTICULATEMODEL_EXPORT std::string ComponentArrayName(int k);

/**
 * Fills `model` from the basis: the topology (polygons) of `mesh`, the mean
 * as points, the mean texture (`meanTexture`, one value per vertex, may be
 * empty), the region, the components and the statistics.
 */
ARTICULATEMODEL_EXPORT void BasisToPolyData(const WeightedPCABasis& basis, const std::vector<double>& meanTexture,
  const std::vector<TrainingFrame>& training, vtkPolyData* mesh, vtkPolyData* model);

/// The basis stored in a model polydata; std::runtime_error naming what is
/// missing when it is not one.
ARTICULATEMODEL_EXPORT WeightedPCABasis PolyDataToBasis(vtkPolyData* model);

/// The training frames a model polydata lists.
ARTICULATEMODEL_EXPORT std::vector<TrainingFrame> TrainingFramesOf(vtkPolyData* model);

/// A mesh's points as a shape vector (x, y, z of every vertex in turn).
ARTICULATEMODEL_EXPORT Eigen::VectorXd ShapeVectorOf(vtkPolyData* mesh);

/// A copy of `model`'s geometry (points = `shape`, its polygons, no arrays
/// but `MeanTexture` as `Texture`): a face of the model.
ARTICULATEMODEL_EXPORT void ShapeToPolyData(vtkPolyData* model, const Eigen::VectorXd& shape, vtkPolyData* face);
} // namespace articulate

#endif
