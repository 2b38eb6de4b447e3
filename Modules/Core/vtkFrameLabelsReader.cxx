#include "vtkFrameLabelsReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateFrameLabels.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkFrameLabelsReader);

vtkFrameLabelsReader::vtkFrameLabelsReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkFrameLabelsReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  return articulate::RunReportingErrors(
    this, this->ErrorMessage, [&] { articulate::ReadFrameLabels(this->FileName, output); });
}

void vtkFrameLabelsReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
