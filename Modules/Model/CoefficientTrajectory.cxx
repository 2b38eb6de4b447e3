#include "CoefficientTrajectory.h"

#include "ArticulateArrayNames.h"
#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <stdexcept>

namespace articulate
{
CoefficientTrajectory TrajectoryOf(vtkTable* table, const std::string& sequence, Eigen::Index maxComponents)
{
  CoefficientTrajectory trajectory;
  vtkDataArray* time = table ? vtkArrayDownCast<vtkDataArray>(table->GetColumnByName(names::Time)) : nullptr;
  if (!time)
  {
    throw std::runtime_error("the coefficient table has no Time column");
  }
  auto* sequences = vtkStringArray::SafeDownCast(table->GetColumnByName(names::Sequence));
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    if (!sequence.empty() && !(sequences && sequences->GetValue(r) == sequence))
    {
      continue;
    }
    if (!trajectory.Times.empty() && time->GetTuple1(r) <= trajectory.Times.back())
    {
      throw std::runtime_error("the coefficient table's times do not increase at row " + std::to_string(r) +
        (sequence.empty() ? " (choose one sequence with SequenceId)" : ""));
    }
    trajectory.Rows.push_back(r);
    trajectory.Times.push_back(time->GetTuple1(r));
  }
  if (trajectory.Rows.empty())
  {
    throw std::runtime_error(
      "the coefficient table has no row" + (sequence.empty() ? std::string() : " of sequence " + sequence));
  }
  std::vector<vtkAbstractArray*> columns;
  for (Eigen::Index k = 0; k < maxComponents; ++k)
  {
    vtkAbstractArray* column = table->GetColumnByName((names::CoefficientPrefix + std::to_string(k + 1)).c_str());
    if (!column)
    {
      break;
    }
    columns.push_back(column);
  }
  if (columns.empty())
  {
    throw std::runtime_error("the coefficient table has no coefficient columns (a1, a2, ...)");
  }
  trajectory.Coefficients.resize(static_cast<Eigen::Index>(trajectory.Rows.size()), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t i = 0; i < trajectory.Rows.size(); ++i)
  {
    for (std::size_t k = 0; k < columns.size(); ++k)
    {
      trajectory.Coefficients(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
        columns[k]->GetVariantValue(trajectory.Rows[i]).ToDouble();
    }
  }
  return trajectory;
}
} // namespace articulate
