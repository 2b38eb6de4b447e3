#include "vtkBlendshapeCurveReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "BlendshapeCurves.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkBlendshapeCurveReader);

vtkBlendshapeCurveReader::vtkBlendshapeCurveReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkBlendshapeCurveReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    const blendshapes::CurveTrack track =
      blendshapes::Parse(ReadFileBytes(this->FileName), this->FileName, this->FramesPerSecond);
    vtkTable* output = vtkTable::GetData(outputVector, 0);
    vtkNew<vtkDoubleArray> time;
    time->SetName(names::Time);
    for (double t : track.Times)
    {
      time->InsertNextValue(t - track.Times.front());
    }
    output->AddColumn(time);
    const auto& curveNames = blendshapes::CurveNames();
    for (std::size_t c = 0; c < curveNames.size(); ++c)
    {
      vtkNew<vtkDoubleArray> column;
      column->SetName(blendshapes::ARKitName(curveNames[c]).c_str());
      for (Eigen::Index r = 0; r < track.Curves.rows(); ++r)
      {
        column->InsertNextValue(track.Curves(r, static_cast<Eigen::Index>(c)));
      }
      output->AddColumn(column);
    }
  });
}

void vtkBlendshapeCurveReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
}
