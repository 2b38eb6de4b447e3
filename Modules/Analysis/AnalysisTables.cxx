#include "AnalysisTables.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <stdexcept>

namespace articulate
{
namespace tables
{
std::string NumberedName(const std::string& prefix, int k, int digits)
{
  std::string number = std::to_string(k);
  if (static_cast<int>(number.size()) < digits)
  {
    number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  }
  return prefix + number;
}

Eigen::MatrixXd NumberedColumns(vtkTable* table, const std::string& prefix, std::vector<std::string>* names)
{
  std::vector<vtkDataArray*> columns;
  std::vector<std::string> found;
  if (prefix.empty())
  {
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      auto* column = vtkDataArray::SafeDownCast(table->GetColumn(c));
      if (column && column->GetNumberOfComponents() == 1)
      {
        columns.push_back(column);
        found.emplace_back(table->GetColumnName(c) ? table->GetColumnName(c) : "");
      }
    }
  }
  else
  {
    // PREFIX1 or PREFIX01 (LLE01 as the model's PC01), whichever is there.
    const int digits = table->GetColumnByName(NumberedName(prefix, 1, 0).c_str()) ? 0 : 2;
    for (int k = 1;; ++k)
    {
      const std::string name = NumberedName(prefix, k, digits);
      auto* column = vtkDataArray::SafeDownCast(table->GetColumnByName(name.c_str()));
      if (!column)
      {
        break;
      }
      columns.push_back(column);
      found.push_back(name);
    }
  }
  if (columns.empty())
  {
    throw std::runtime_error(prefix.empty() ? std::string("the table has no numeric column")
                                            : "the table has no column " + prefix + "1 (or " + prefix + "01)");
  }
  Eigen::MatrixXd values(table->GetNumberOfRows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c)
  {
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      values(r, static_cast<Eigen::Index>(c)) = columns[c]->GetComponent(r, 0);
    }
  }
  if (names)
  {
    *names = found;
  }
  return values;
}

void SetNumberedColumns(vtkTable* table, const std::string& prefix, const Eigen::MatrixXd& values, int digits)
{
  for (Eigen::Index c = 0; c < values.cols(); ++c)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(NumberedName(prefix, static_cast<int>(c + 1), digits).c_str());
    column->SetNumberOfValues(values.rows());
    for (Eigen::Index r = 0; r < values.rows(); ++r)
    {
      column->SetValue(r, values(r, c));
    }
    table->RemoveColumnByName(column->GetName());
    table->AddColumn(column);
  }
}

std::vector<std::string> TextColumn(vtkTable* table, const std::string& name)
{
  vtkAbstractArray* column = table->GetColumnByName(name.c_str());
  if (!column)
  {
    throw std::runtime_error("the table has no column " + name);
  }
  std::vector<std::string> values(static_cast<std::size_t>(column->GetNumberOfValues()));
  for (vtkIdType r = 0; r < column->GetNumberOfValues(); ++r)
  {
    values[static_cast<std::size_t>(r)] = column->GetVariantValue(r).ToString();
  }
  return values;
}

std::vector<long long> IntegerColumn(vtkTable* table, const std::string& name)
{
  vtkAbstractArray* column = table->GetColumnByName(name.c_str());
  if (!column)
  {
    throw std::runtime_error("the table has no column " + name);
  }
  std::vector<long long> values(static_cast<std::size_t>(column->GetNumberOfValues()));
  for (vtkIdType r = 0; r < column->GetNumberOfValues(); ++r)
  {
    values[static_cast<std::size_t>(r)] = column->GetVariantValue(r).ToLongLong();
  }
  return values;
}
} // namespace tables
} // namespace articulate
