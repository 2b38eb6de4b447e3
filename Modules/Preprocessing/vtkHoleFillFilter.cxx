#include "vtkHoleFillFilter.h"

#include "ArticulateNameIndex.h"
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
  this->Method = defaults.Method == articulate::HoleFillMethod::Biharmonic ? BIHARMONIC : DERIVATIVE_SMOOTHING;
  this->Tension = defaults.Biharmonic.Tension;
  this->SoftBorderWidth = defaults.Biharmonic.SoftBorderWidth;
  this->BorderNoise = defaults.Biharmonic.BorderNoise;
  this->RobustIterations = defaults.Biharmonic.RobustIterations;
  this->CoarseHoleSize = defaults.Biharmonic.CoarseHoleSize;
  this->KernelSize = defaults.KernelSize;
  this->Iterations = defaults.Iterations;
  this->BorderWidth = defaults.BorderWidth;
}

namespace
{
const char* const MethodNames[] = { "derivative-smoothing", "biharmonic" };
}

const char* vtkHoleFillFilter::GetMethodName(int method)
{
  return method == BIHARMONIC ? MethodNames[1] : MethodNames[0];
}

int vtkHoleFillFilter::GetMethodFromName(const std::string& name)
{
  return articulate::NameIndex(name, MethodNames);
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
    options.Method = this->Method == BIHARMONIC ? articulate::HoleFillMethod::Biharmonic
                                                : articulate::HoleFillMethod::DerivativeSmoothing;
    options.Biharmonic.Tension = this->Tension;
    options.Biharmonic.SoftBorderWidth = this->SoftBorderWidth;
    options.Biharmonic.BorderNoise = this->BorderNoise;
    options.Biharmonic.RobustIterations = this->RobustIterations;
    options.Biharmonic.CoarseHoleSize = this->CoarseHoleSize;
    options.RayDepthChannel = this->AlongRays ? 2 : -1; // a.Channels(): x, y, z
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
  os << indent << "Method: " << GetMethodName(this->Method) << "\n";
  os << indent << "Tension: " << this->Tension << "\n";
  os << indent << "SoftBorderWidth: " << this->SoftBorderWidth << "\n";
  os << indent << "BorderNoise: " << this->BorderNoise << "\n";
  os << indent << "RobustIterations: " << this->RobustIterations << "\n";
  os << indent << "CoarseHoleSize: " << this->CoarseHoleSize << "\n";
  os << indent << "AlongRays: " << this->AlongRays << "\n";
  os << indent << "KernelSize: " << this->KernelSize << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "MaximumHoleSize: " << this->MaximumHoleSize << "\n";
  os << indent << "BorderWidth: " << this->BorderWidth << "\n";
}
