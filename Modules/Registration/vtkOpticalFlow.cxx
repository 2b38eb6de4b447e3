#include "vtkOpticalFlow.h"

#include "ArticulateArrayNames.h"
#include "FlowMapArrays.h"
#include "OpticalFlowEstimation.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkOpticalFlow);

vtkOpticalFlow::vtkOpticalFlow()
{
  this->SetNumberOfInputPorts(2);
  const articulate::FlowOptions defaults;
  this->PyramidLevels = defaults.Levels;
  this->PyramidType = defaults.Laplacian ? LAPLACIAN : GAUSSIAN;
  this->WindowSize = defaults.Window;
  this->Iterations = defaults.Iterations;
  this->MinimumContrast = defaults.MinimumContrast;
  this->RelaxationSweeps = defaults.RelaxationSweeps;
  this->Smoothness = defaults.Smoothness;
  this->SmoothingSweeps = defaults.SmoothingSweeps;
  this->MaximumStep = defaults.MaximumStep;
  this->CandidateDistance = defaults.CandidateDistance;
  this->CandidateSteps = defaults.CandidateSteps;
  this->CandidateMargin = defaults.CandidateMargin;
  this->DataScale = defaults.DataScale;
  this->SmoothnessScale = defaults.SmoothnessScale;
  this->EdgeScale = defaults.EdgeScale;
  this->GradientConstancy = defaults.GradientConstancy;
  this->MedianSize = defaults.MedianSize;
}

void vtkOpticalFlow::SetToThesisForm()
{
  const articulate::FlowOptions thesis = articulate::ThesisFlowOptions();
  this->Iterations = thesis.Iterations;
  this->Smoothness = thesis.Smoothness;
  this->CandidateSteps = thesis.CandidateSteps;
  this->Modified();
}

void vtkOpticalFlow::SetToPhotographForm()
{
  const articulate::FlowOptions photograph = articulate::PhotographFlowOptions();
  this->Smoothness = photograph.Smoothness;
  this->GradientConstancy = photograph.GradientConstancy;
  this->MinimumContrast = photograph.MinimumContrast;
  this->CandidateMargin = photograph.CandidateMargin;
  this->Modified();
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
      // A map's I = (r, g) (Eq. 8.2); else an image's scalars, all their components.
      if (a->GetPointData()->GetArray(articulate::names::Radius) && a->GetPointData()->GetArray(articulate::names::Texture))
      {
        channels = { articulate::names::Radius, articulate::names::Texture };
        weights = articulate::MapFlowOptions().Weights;
      }
      else
      {
        vtkDataArray* scalars = a->GetPointData()->GetScalars() ? a->GetPointData()->GetScalars() : a->GetPointData()->GetArray(0);
        if (!scalars || !scalars->GetName())
        {
          throw std::runtime_error("map A has neither Radius and Texture nor named scalars to match (AddChannel)");
        }
        channels = { scalars->GetName() };
        weights = { 1.0 };
      }
    }
    const articulate::FlowMap mapA = articulate::ReadFlowMap(a, channels, "map A");
    const articulate::FlowMap mapB = articulate::ReadFlowMap(b, channels, "map B");
    const int* da = a->GetDimensions();
    const int* db = b->GetDimensions();
    if (da[0] != db[0] || da[1] != db[1])
    {
      throw std::runtime_error("map A is " + std::to_string(da[0]) + "x" + std::to_string(da[1]) + ", map B " +
        std::to_string(db[0]) + "x" + std::to_string(db[1]) + ": the two must be the same size");
    }
    articulate::FlowOptions options;
    options.Levels = this->PyramidLevels;
    options.Window = this->WindowSize;
    options.Iterations = this->Iterations;
    options.MinimumContrast = this->MinimumContrast;
    options.RelaxationSweeps = this->RelaxationSweeps;
    options.Smoothness = this->Smoothness;
    options.SmoothingSweeps = this->SmoothingSweeps;
    options.MaximumStep = this->MaximumStep;
    options.CandidateDistance = this->CandidateDistance;
    options.CandidateSteps = this->CandidateSteps;
    options.CandidateMargin = this->CandidateMargin;
    options.DataScale = this->DataScale;
    options.SmoothnessScale = this->SmoothnessScale;
    options.EdgeScale = this->EdgeScale;
    options.GradientConstancy = this->GradientConstancy;
    options.MedianSize = this->MedianSize;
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
    double sum = 0.0;
    std::size_t reliable = 0;
    for (std::size_t c = 0; c < flow.U.size(); ++c)
    {
      sum += std::hypot(flow.U[c], flow.V[c]);
      reliable += flow.Reliable.empty() ? 0 : flow.Reliable[c];
    }
    const double cells = static_cast<double>(std::max<std::size_t>(1, flow.U.size()));
    this->MeanDisplacement = sum / cells;
    this->ReliableFraction = static_cast<double>(reliable) / cells;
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
