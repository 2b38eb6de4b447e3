/**
 * @file ExpressionVector.h
 * @brief Expression vectors (thesis 8.5): a registered expression's displacement field at its peak.
 *
 * An expression sequence is recorded from a neutral face to the held
 * expression and registered to the speech's reference grid like any other.
 * Its first frame is the neutral face. The held expression is the frames at
 * least 90 % of the way to the farthest along the sequence's main direction
 * of change (the displacements' first singular vector: one misregistered
 * frame does not make the peak); the expression vector is their mean
 * displacement from the neutral frame (the peak frame their middle one), a
 * displacement per vertex that is added on top of any face of the model with
 * a weight (the thesis's second way: the expression as a
 * relative deformation, so that articulation is kept). Not wrapped: a plain
 * C++ helper of Model.
 */
#ifndef ExpressionVector_h
#define ExpressionVector_h

#include "ArticulateModelModule.h" // For export macro
#include "WeightedPCA.h"

#include <map>    // For std::map
#include <string> // For std::string
#include <utility> // For std::pair
#include <vector> // For std::vector

class vtkDataArray;
class vtkPolyData;

namespace articulate
{
struct ARTICULATEMODEL_EXPORT ExpressionVector
{
  Eigen::VectorXd Displacement; ///< 3n: the held frames' mean - neutral
  Eigen::Index PeakVector = 0;  ///< which of the source's vectors is the peak (the held frames' middle one)
  double RMS = 0.0;             ///< mm, over all vertices
};

/// The expression vector of a registered expression sequence (its vectors in
/// time order, the first neutral). Throws std::runtime_error when the source
/// has fewer than 2 vectors or NaN coordinates.
ARTICULATEMODEL_EXPORT ExpressionVector FindExpressionVector(ShapeVectorSource& source);

/// A weight curve of keyframes (time, weight), linear between them and held
/// before the first and after the last; 0 without keyframes.
ARTICULATEMODEL_EXPORT double KeyframeWeight(const std::vector<std::pair<double, double>>& keyframes, double time);

/// The model's point array of an expression: `Expression_<name>`.
ARTICULATEMODEL_EXPORT std::string ExpressionArrayName(const std::string& name);

/// Expression keyframes by name, (time, weight) each: what
/// vtkModelReconstruction, vtkGLTFAnimationWriter and `synthesize
/// --expression` key.
using ExpressionCurves = std::map<std::string, std::vector<std::pair<double, double>>>;

/**
 * The model's vector of expression `name` (its 3-component
 * `Expression_<name>` array). Throws std::runtime_error "the model has no
 * expression 'NAME' (it has A, B; articulate simulate --expressions records
 * them)" where it has none.
 */
ARTICULATEMODEL_EXPORT vtkDataArray* ExpressionField(vtkPolyData* model, const std::string& name);
} // namespace articulate

#endif
