#include "vtkHoleFillFilter.h"

#include "HoleFilling.h"
#include "RegionLabelling.h"
#include "ScanFrameArrays.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkHoleFillFilter);

vtkHoleFillFilter::vtkHoleFillFilter()
{
  const articulate::HoleFillOptions defaults;
  this->KernelSize = defaults.KernelSize;
  this->Iterations = defaults.Iterations;
  this->BorderWidth = defaults.BorderWidth;
}

int vtkHoleFillFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  this->NumberOfFilledPixels = 0;
  try
  {
    if (this->KernelSize % 2 == 0)
    {
      throw std::runtime_error("KernelSize " + std::to_string(this->KernelSize) + " is not odd");
    }
    articulate::ScanFrameArrays a;
    a.Read(input);
    output->ShallowCopy(input);
    const auto holes = articulate::FindHoles(a.Valid, a.Width, a.Height, this->MaximumHoleSize);
    articulate::HoleFillOptions options;
    options.KernelSize = this->KernelSize;
    options.Iterations = this->Iterations;
    options.BorderWidth = this->BorderWidth;
    std::vector<std::uint8_t> filled;
    this->NumberOfFilledPixels =
      articulate::FillHoles(a.Channels(), a.Valid, holes, a.Width, a.Height, options, &filled);
    for (std::size_t k = 0; k < filled.size(); ++k)
    {
      a.Valid[k] = a.Valid[k] || filled[k];
    }
    a.Write(output);
    articulate::SetMaskArray(output, "Filled", filled);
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

void vtkHoleFillFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KernelSize: " << this->KernelSize << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "MaximumHoleSize: " << this->MaximumHoleSize << "\n";
  os << indent << "BorderWidth: " << this->BorderWidth << "\n";
}
