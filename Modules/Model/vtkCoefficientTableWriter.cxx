#include "vtkCoefficientTableWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "CoefficientTableFormat.h"
#include "PhonemeSegmentFormats.h"
#include "vtkAbstractArray.h"
#include "vtkAlgorithmOutput.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkCoefficientTableWriter);

vtkCoefficientTableWriter::vtkCoefficientTableWriter()
{
  this->SetNumberOfOutputPorts(0);
}

bool vtkCoefficientTableWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection || this->FileName.empty())
    {
      throw std::runtime_error("vtkCoefficientTableWriter: no input or no FileName");
    }
    connection->GetProducer()->Update(connection->GetIndex());
    vtkTable* table = vtkTable::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
    if (!table)
    {
      throw std::runtime_error(this->FileName + ": the input is not a table");
    }
    std::vector<vtkAbstractArray*> columns;
    std::ostringstream out;
    for (const auto& c : coefficients::FixedColumns)
    {
      vtkAbstractArray* column = table->GetColumnByName(c.Table);
      if (!column)
      {
        throw std::runtime_error(this->FileName + ": the table has no column " + c.Table + " (a coefficient table?)");
      }
      columns.push_back(column);
      out << (columns.size() > 1 ? "\t" : "") << c.File;
    }
    for (int k = 1; table->GetColumnByName((names::CoefficientPrefix + std::to_string(k)).c_str()); ++k)
    {
      columns.push_back(table->GetColumnByName((names::CoefficientPrefix + std::to_string(k)).c_str()));
      out << "\t" << names::CoefficientPrefix << k;
    }
    out << "\n";
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      for (std::size_t c = 0; c < columns.size(); ++c)
      {
        const vtkVariant value = columns[c]->GetVariantValue(r);
        out << (c ? "\t" : "");
        if (c < std::size(coefficients::FixedColumns) && coefficients::FixedColumns[c].Type == coefficients::Kind::Text)
        {
          out << value.ToString();
        }
        else if (c < std::size(coefficients::FixedColumns) && coefficients::FixedColumns[c].Type == coefficients::Kind::Integer)
        {
          out << value.ToLongLong();
        }
        else
        {
          out << FormatDouble(value.ToDouble());
        }
      }
      out << "\n";
    }
    WriteFileAtomically(this->FileName, out.str());
  }) != 0;
}

void vtkCoefficientTableWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
