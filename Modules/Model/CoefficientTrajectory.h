/**
 * @file CoefficientTrajectory.h
 * @brief The rows of a coefficient table that make one trajectory: times and coefficients a1...aN.
 *
 * Shared by every stage that turns a coefficient table (vtkModelProjection's
 * rows, a synthesized `trajectory.tsv`) into faces over time:
 * vtkModelReconstruction, Export's writers. Not wrapped: a plain C++ helper
 * of Model.
 */
#ifndef CoefficientTrajectory_h
#define CoefficientTrajectory_h

#include "ArticulateModelModule.h" // For export macro

#include "vtkType.h" // For vtkIdType

#include <Eigen/Core> // For Eigen::MatrixXd

#include <string> // For std::string
#include <vector> // For std::vector

class vtkTable;

namespace articulate
{
struct ARTICULATEMODEL_EXPORT CoefficientTrajectory
{
  std::vector<vtkIdType> Rows; ///< the table's rows, in order
  std::vector<double> Times;   ///< their `Time`, strictly increasing
  Eigen::MatrixXd Coefficients; ///< one row per sample: a1...aK
};

/**
 * The rows of `sequence` (empty: every row) with their times and the first
 * `maxComponents` coefficient columns (a1, a2, ... as many as exist when
 * fewer). std::runtime_error when there is no `Time` column, no row, no
 * coefficient column, or the times do not increase.
 */
ARTICULATEMODEL_EXPORT CoefficientTrajectory TrajectoryOf(
  vtkTable* table, const std::string& sequence, Eigen::Index maxComponents);
} // namespace articulate

#endif
