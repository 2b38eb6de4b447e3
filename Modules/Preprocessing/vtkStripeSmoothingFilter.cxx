#include "vtkStripeSmoothingFilter.h"

#include "ScanFrameArrays.h"
#include "StripeSmoothing.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkStripeSmoothingFilter);

int vtkStripeSmoothingFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  try
  {
    if (this->KernelSize % 2 == 0)
    {
      throw std::runtime_error("KernelSize " + std::to_string(this->KernelSize) + " is not odd");
    }
    articulate::ScanFrameArrays a;
    a.Read(input);
    output->ShallowCopy(input);
    articulate::SmoothRows(a.Channels(), a.Valid, a.Width, a.Height, this->KernelSize, this->Passes);
    // The columns' filter stops at depth steps: the guide is z (channel 2).
    articulate::SmoothColumns(a.Channels(), 2, a.Valid, a.Width, a.Height, this->KernelSize, this->ColumnPasses,
      this->EdgeStop);
    a.Write(output);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkStripeSmoothingFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KernelSize: " << this->KernelSize << "\n";
  os << indent << "Passes: " << this->Passes << "\n";
  os << indent << "ColumnPasses: " << this->ColumnPasses << "\n";
  os << indent << "EdgeStop: " << this->EdgeStop << "\n";
}
