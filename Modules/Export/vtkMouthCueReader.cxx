#include "vtkMouthCueReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "MouthCues.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkMouthCueReader);

vtkMouthCueReader::vtkMouthCueReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkMouthCueReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    const std::vector<cues::MouthCue> cues = cues::Parse(ReadFileBytes(this->FileName), this->FileName);
    vtkNew<vtkDoubleArray> start;
    start->SetName(names::Start);
    vtkNew<vtkDoubleArray> end;
    end->SetName(names::End);
    vtkNew<vtkStringArray> shape;
    shape->SetName(names::MouthShape);
    for (const cues::MouthCue& cue : cues)
    {
      start->InsertNextValue(cue.Start);
      end->InsertNextValue(cue.End);
      shape->InsertNextValue(std::string(1, cue.Shape));
    }
    vtkTable* table = vtkTable::GetData(outputVector, 0);
    table->AddColumn(start);
    table->AddColumn(end);
    table->AddColumn(shape);
  });
}

void vtkMouthCueReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
