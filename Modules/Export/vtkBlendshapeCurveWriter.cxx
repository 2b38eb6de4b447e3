#include "vtkBlendshapeCurveWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "BlendshapeCurves.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <stdexcept>

vtkStandardNewMacro(vtkBlendshapeCurveWriter);

vtkBlendshapeCurveWriter::vtkBlendshapeCurveWriter()
{
  this->SetNumberOfOutputPorts(0);
}

bool vtkBlendshapeCurveWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection || this->FileName.empty())
    {
      throw std::runtime_error("vtkBlendshapeCurveWriter: no input or no FileName");
    }
    connection->GetProducer()->Update(connection->GetIndex());
    auto* table = vtkTable::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
    auto* time = table ? vtkArrayDownCast<vtkDataArray>(table->GetColumnByName(names::Time)) : nullptr;
    if (!time)
    {
      throw std::runtime_error(this->FileName + ": the input is not a curve table (no Time column)");
    }
    const auto& curveNames = blendshapes::CurveNames();
    Eigen::MatrixXd curves = Eigen::MatrixXd::Zero(table->GetNumberOfRows(), static_cast<Eigen::Index>(curveNames.size()));
    std::vector<double> times;
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      times.push_back(time->GetTuple1(r));
    }
    for (std::size_t c = 0; c < curveNames.size(); ++c)
    {
      auto* column = vtkArrayDownCast<vtkDataArray>(table->GetColumnByName(blendshapes::ARKitName(curveNames[c]).c_str()));
      for (vtkIdType r = 0; column && r < table->GetNumberOfRows(); ++r)
      {
        curves(r, static_cast<Eigen::Index>(c)) = column->GetTuple1(r);
      }
    }
    const bool csv = articulate::HasExtension(this->FileName, ".csv");
    WriteFileAtomically(this->FileName, csv ? blendshapes::ToLiveLinkCSV(times, curves, this->FramesPerSecond)
                                            : blendshapes::ToJSON(times, curves, this->FramesPerSecond));
  }) != 0;
}

void vtkBlendshapeCurveWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
}
