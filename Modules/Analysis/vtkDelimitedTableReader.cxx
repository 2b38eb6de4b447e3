#include "vtkDelimitedTableReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkDelimitedTableReader);

vtkDelimitedTableReader::vtkDelimitedTableReader()
{
  this->SetNumberOfInputPorts(0);
}

void vtkDelimitedTableReader::AddTextColumn(const char* name)
{
  this->TextColumns.emplace_back(name ? name : "");
  this->Modified();
}

void vtkDelimitedTableReader::RemoveAllTextColumns()
{
  this->TextColumns.clear();
  this->Modified();
}

namespace
{
bool ParseNumber(const std::string& text, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return *end == '\0';
}

std::vector<std::string> Split(const std::string& line, char delimiter)
{
  std::vector<std::string> cells;
  std::string cell;
  for (const char c : line)
  {
    if (c == delimiter)
    {
      cells.push_back(cell);
      cell.clear();
    }
    else
    {
      cell += c;
    }
  }
  cells.push_back(cell);
  if (delimiter == ',')
  {
    for (std::string& text : cells)
    {
      const std::size_t first = text.find_first_not_of(' ');
      const std::size_t last = text.find_last_not_of(' ');
      text = first == std::string::npos ? "" : text.substr(first, last - first + 1);
    }
  }
  return cells;
}
} // namespace

int vtkDelimitedTableReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    const std::string bytes = articulate::ReadFileBytes(this->FileName);
    std::string extension = this->FileName.substr(std::min(this->FileName.size(), this->FileName.rfind('.') + 1));
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    const char delimiter = extension == "csv" ? ',' : '\t';
    std::vector<std::vector<std::string>> rows;
    std::vector<int> lines;
    std::istringstream in(bytes);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
    {
      if (!line.empty() && line.back() == '\r')
      {
        line.pop_back();
      }
      if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#')
      {
        continue;
      }
      rows.push_back(Split(line, delimiter));
      lines.push_back(number);
    }
    if (rows.empty())
    {
      throw std::runtime_error(this->FileName + ": no rows");
    }
    bool header = this->HasHeader == PRESENT;
    if (this->HasHeader == AUTOMATIC)
    {
      double value = 0.0;
      header = std::any_of(rows[0].begin(), rows[0].end(), [&](const std::string& cell) { return !ParseNumber(cell, value); });
    }
    std::vector<std::string> names;
    if (header)
    {
      names = rows[0];
    }
    else
    {
      for (std::size_t c = 0; c < rows[0].size(); ++c)
      {
        names.push_back("x" + std::to_string(c + 1));
      }
    }
    const std::size_t first = header ? 1 : 0;
    for (std::size_t r = first; r < rows.size(); ++r)
    {
      if (rows[r].size() != names.size())
      {
        throw std::runtime_error(this->FileName + ":" + std::to_string(lines[r]) + ": " + std::to_string(rows[r].size()) +
          " cells, " + (header ? "the header has " : "the first row has ") + std::to_string(names.size()));
      }
    }
    output->Initialize();
    for (std::size_t c = 0; c < names.size(); ++c)
    {
      const bool forcedText =
        std::find(this->TextColumns.begin(), this->TextColumns.end(), names[c]) != this->TextColumns.end();
      bool numeric = !forcedText;
      std::vector<double> values;
      for (std::size_t r = first; r < rows.size() && numeric; ++r)
      {
        double value = 0.0;
        const bool isNumber = ParseNumber(rows[r][c], value);
        if (this->NumericOnly && (!isNumber || !std::isfinite(value)))
        {
          throw std::runtime_error(this->FileName + ":" + std::to_string(lines[r]) + ": " + names[c] + " '" +
            rows[r][c].substr(0, 40) + "' is not a finite number");
        }
        numeric = isNumber;
        values.push_back(value);
      }
      if (numeric)
      {
        vtkNew<vtkDoubleArray> column;
        column->SetName(names[c].c_str());
        column->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
        for (std::size_t r = 0; r < values.size(); ++r)
        {
          column->SetValue(static_cast<vtkIdType>(r), values[r]);
        }
        output->AddColumn(column);
      }
      else
      {
        vtkNew<vtkStringArray> column;
        column->SetName(names[c].c_str());
        for (std::size_t r = first; r < rows.size(); ++r)
        {
          column->InsertNextValue(rows[r][c]);
        }
        output->AddColumn(column);
      }
    }
  });
}

void vtkDelimitedTableReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "HasHeader: " << this->HasHeader << "\n";
  os << indent << "NumericOnly: " << this->NumericOnly << "\n";
}
