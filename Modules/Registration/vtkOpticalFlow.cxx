#include "vtkOpticalFlow.h"

#include "vtkArticulateArrayNames.h"
#include "vtkFlowMapArrays.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkOpticalFlowEstimation.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <stdexcept>

vtkStandardNewMacro(vtkOpticalFlow);

vtkOpticalFlow::vtkOpticalFlow()
{
  this->SetNumberOfInputPorts(2);
}

void vtkOpticalFlow::AddChannel(const char* arrayName, double weight)
{
  this->ChannelNames.emplace_back(arrayName ? arrayName : "");
  this->ChannelWeights.push_back(weight);
  this->Modified();
}

void vtkOpticalFlow::RemoveAllChannels()
{
  this->ChannelNames.clear();
  this->ChannelWeights.clear();
  this->Modified();
}

int vtkOpticalFlow::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  articulate::RequestWholeExtents(inputVector, 2);
  return 1;
}

int vtkOpticalFlow::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* a = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* b = vtkImageData::GetData(inputVector[1], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  try
  {
    if (!a || !b)
    {
      throw std::runtime_error("two maps are needed: A on port 0, B on port 1");
    }
    std::vector<std::string> channels = this->ChannelNames;
    std::vector<double> weights = this->ChannelWeights;
    if (channels.empty())
    {
      channels = { articulate::names::Radius, articulate::names::Texture };
      weights = { 1.0, 1.0 };
    }
    const articulate::FlowMap mapA = articulate::ReadFlowMap(a, channels, "map A");
    const articulate::FlowMap mapB = articulate::ReadFlowMap(b, channels, "map B");
    articulate::FlowOptions options;
    options.Levels = this->PyramidLevels;
    options.Window = this->WindowSize;
    options.Iterations = this->Iterations;
    options.MinimumContrast = this->MinimumContrast;
    options.RelaxationSweeps = this->RelaxationSweeps;
    options.Laplacian = this->PyramidType == LAPLACIAN;
    // A weight per channel: an array's weight for each of its components.
    std::vector<double> perChannel;
    for (std::size_t k = 0; k < channels.size(); ++k)
    {
      vtkDataArray* array = a->GetPointData()->GetArray(channels[k].c_str());
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        perChannel.push_back(weights[k]);
      }
    }
    options.Weights = perChannel;
    const articulate::FlowField flow = articulate::EstimateFlow(mapA, mapB, options);
    output->CopyStructure(a);
    output->GetPointData()->Initialize();
    articulate::WriteFlowField(output, flow);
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

void vtkOpticalFlow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (std::size_t k = 0; k < this->ChannelNames.size(); ++k)
  {
    os << indent << "Channel: " << this->ChannelNames[k] << " weight " << this->ChannelWeights[k] << "\n";
  }
  os << indent << "PyramidLevels: " << this->PyramidLevels << "\n";
  os << indent << "PyramidType: " << (this->PyramidType == LAPLACIAN ? "Laplacian" : "Gaussian") << "\n";
  os << indent << "WindowSize: " << this->WindowSize << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "MinimumContrast: " << this->MinimumContrast << "\n";
  os << indent << "RelaxationSweeps: " << this->RelaxationSweeps << "\n";
}
