#include "vtkDelimitedTableWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "PhonemeSegmentFormats.h"
#include "vtkAbstractArray.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkDelimitedTableWriter);

vtkDelimitedTableWriter::vtkDelimitedTableWriter()
{
  this->SetNumberOfOutputPorts(0);
}

namespace
{
char DelimiterOf(const std::string& fileName)
{
  const std::size_t dot = fileName.rfind('.');
  std::string extension = dot == std::string::npos ? "" : fileName.substr(dot + 1);
  for (char& c : extension)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return extension == "csv" ? ',' : '\t';
}
} // namespace

bool vtkDelimitedTableWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection || this->FileName.empty())
    {
      throw std::runtime_error("vtkDelimitedTableWriter: no input or no FileName");
    }
    connection->GetProducer()->Update(connection->GetIndex());
    vtkTable* table = vtkTable::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
    if (!table)
    {
      throw std::runtime_error(this->FileName + ": the input is not a table");
    }
    const char delimiter = DelimiterOf(this->FileName);
    auto checkText = [&](const std::string& text, vtkIdType row) {
      if (text.find(delimiter) != std::string::npos || text.find_first_of("\t\n\r") != std::string::npos)
      {
        std::ostringstream message;
        message << this->FileName << ": the cell '" << text.substr(0, 40) << "'"
                << (row < 0 ? " (a column name)" : " of row " + std::to_string(row + 1))
                << " holds the delimiter or a line break";
        throw std::runtime_error(message.str());
      }
    };
    std::ostringstream out;
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      const std::string name = table->GetColumnName(c) ? table->GetColumnName(c) : "";
      checkText(name, -1);
      out << (c ? std::string(1, delimiter) : "") << name;
    }
    out << "\n";
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
      {
        vtkAbstractArray* column = table->GetColumn(c);
        auto* numbers = vtkDataArray::SafeDownCast(column);
        out << (c ? std::string(1, delimiter) : "");
        if (numbers && numbers->GetNumberOfComponents() == 1)
        {
          const int type = numbers->GetDataType();
          if (type == VTK_FLOAT || type == VTK_DOUBLE)
          {
            out << articulate::FormatDouble(numbers->GetComponent(r, 0));
          }
          else
          {
            out << column->GetVariantValue(r).ToLongLong();
          }
        }
        else
        {
          const std::string text = column->GetVariantValue(r).ToString();
          checkText(text, r);
          out << text;
        }
      }
      out << "\n";
    }
    articulate::WriteFileAtomically(this->FileName, out.str());
  }) != 0;
}

void vtkDelimitedTableWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
