#include "vtkCoefficientTableReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateTSV.h"
#include "CoefficientTableFormat.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

vtkStandardNewMacro(vtkCoefficientTableReader);

vtkCoefficientTableReader::vtkCoefficientTableReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkCoefficientTableReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  this->Coefficients = 0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    const TSVTable tsv = ParseTSV(ReadFileBytes(this->FileName), this->FileName);
    auto number = [&](std::size_t r, const std::string& column) {
      const std::string& text = tsv.Get(r, column);
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(value))
      {
        throw std::runtime_error(this->FileName + ":" + std::to_string(tsv.Lines[r]) + ": " + column + " '" +
          text.substr(0, 40) + "' is not a finite number");
      }
      return value;
    };
    output->Initialize();
    for (const auto& c : coefficients::FixedColumns)
    {
      if (tsv.Column(c.File) < 0)
      {
        throw std::runtime_error(this->FileName + ": no column '" + c.File + "' (a coefficient table has " +
          "sequence frame time phoneme is_viseme kept residual_mm a1 ...)");
      }
      vtkSmartPointer<vtkAbstractArray> column;
      if (c.Type == coefficients::Kind::Text)
      {
        auto text = vtkSmartPointer<vtkStringArray>::New();
        for (std::size_t r = 0; r < tsv.Rows.size(); ++r)
        {
          text->InsertNextValue(tsv.Get(r, c.File));
        }
        column = text;
      }
      else if (c.Type == coefficients::Kind::Integer)
      {
        auto integers = vtkSmartPointer<vtkIntArray>::New();
        for (std::size_t r = 0; r < tsv.Rows.size(); ++r)
        {
          const double value = number(r, c.File);
          if (!(std::abs(value) <= std::numeric_limits<int>::max()) || value != std::floor(value))
          {
            throw std::runtime_error(this->FileName + ":" + std::to_string(tsv.Lines[r]) + ": " + c.File + " '" +
              tsv.Get(r, c.File).substr(0, 40) + "' is not a whole number in range");
          }
          integers->InsertNextValue(static_cast<int>(value));
        }
        column = integers;
      }
      else
      {
        auto reals = vtkSmartPointer<vtkDoubleArray>::New();
        for (std::size_t r = 0; r < tsv.Rows.size(); ++r)
        {
          reals->InsertNextValue(number(r, c.File));
        }
        column = reals;
      }
      column->SetName(c.Table);
      output->AddColumn(column);
    }
    int k = 1;
    for (; tsv.Column(names::CoefficientPrefix + std::to_string(k)) >= 0; ++k)
    {
      const std::string name = names::CoefficientPrefix + std::to_string(k);
      vtkNew<vtkDoubleArray> column;
      column->SetName(name.c_str());
      for (std::size_t r = 0; r < tsv.Rows.size(); ++r)
      {
        column->InsertNextValue(number(r, name));
      }
      output->AddColumn(column);
    }
    this->Coefficients = k - 1;
    if (this->Coefficients == 0)
    {
      throw std::runtime_error(this->FileName + ": no coefficient columns (a1, a2, ...)");
    }
  });
}

void vtkCoefficientTableReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
