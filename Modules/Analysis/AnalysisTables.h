/**
 * @file AnalysisTables.h
 * @brief Numeric columns of a vtkTable as an Eigen matrix and back, for the Analysis filters.
 *
 * The filters pass frames as vtkTable rows: identifying columns (Sequence,
 * Frame, Phoneme, ...) and runs of numbered numeric columns (Lip1..Lip8,
 * LLE01..LLE06, a1..a50). Not wrapped: a plain C++ helper of Analysis.
 */
#ifndef AnalysisTables_h
#define AnalysisTables_h

#include "ArticulateAnalysisModule.h" // For export macro

#include <Eigen/Dense> // For the matrices

#include <string> // For std::string
#include <vector> // For std::vector

class vtkTable;

namespace articulate
{
namespace tables
{
/// PREFIX and k, zero-padded to `digits` (0: not padded): LLE01, Lip1.
ARTICULATEANALYSIS_EXPORT std::string NumberedName(const std::string& prefix, int k, int digits = 0);

/**
 * The columns PREFIX1, PREFIX2, ... or PREFIX01, PREFIX02, ... (whichever the
 * table has; as many as there are in a row) as an m x n matrix; with an
 * empty prefix, every numeric column of one component. Throws
 * std::runtime_error when there is none, naming the prefix.
 */
ARTICULATEANALYSIS_EXPORT Eigen::MatrixXd NumberedColumns(
  vtkTable* table, const std::string& prefix, std::vector<std::string>* names = nullptr);

/// Adds (or replaces) the columns PREFIX1..PREFIXn (numbers padded to
/// `digits`) holding `values`'s columns.
ARTICULATEANALYSIS_EXPORT void SetNumberedColumns(
  vtkTable* table, const std::string& prefix, const Eigen::MatrixXd& values, int digits = 0);

/// A column as text (any array type) or as integers; std::runtime_error
/// naming the column when it is absent.
ARTICULATEANALYSIS_EXPORT std::vector<std::string> TextColumn(vtkTable* table, const std::string& name);
ARTICULATEANALYSIS_EXPORT std::vector<long long> IntegerColumn(vtkTable* table, const std::string& name);
} // namespace tables
} // namespace articulate

#endif
