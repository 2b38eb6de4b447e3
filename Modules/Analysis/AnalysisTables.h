/**
 * @file AnalysisTables.h
 * @brief Numeric columns of a vtkTable as an Eigen matrix and back, for the Analysis filters.
 *
 * The filters pass frames as vtkTable rows: identifying columns (Sequence,
 * Frame, Phoneme, ...) and runs of numbered numeric columns (Lip1..Lip8,
 * LLE1..LLE6, a1..a50). Not wrapped: a plain C++ helper of Analysis.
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
/**
 * The columns PREFIX1, PREFIX2, ... (as many as there are in a row) as an
 * m x n matrix; with an empty prefix, every numeric column of one component.
 * Throws std::runtime_error when there is none, naming the prefix.
 */
ARTICULATEANALYSIS_EXPORT Eigen::MatrixXd NumberedColumns(
  vtkTable* table, const std::string& prefix, std::vector<std::string>* names = nullptr);

/// Adds (or replaces) the columns PREFIX1..PREFIXn holding `values`'s columns.
ARTICULATEANALYSIS_EXPORT void SetNumberedColumns(vtkTable* table, const std::string& prefix, const Eigen::MatrixXd& values);

/// A column as text (any array type) or as integers; std::runtime_error
/// naming the column when it is absent.
ARTICULATEANALYSIS_EXPORT std::vector<std::string> TextColumn(vtkTable* table, const std::string& name);
ARTICULATEANALYSIS_EXPORT std::vector<long long> IntegerColumn(vtkTable* table, const std::string& name);
} // namespace tables
} // namespace articulate

#endif
