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
  this->ApplyOptions(articulate::FlowOptions());
}

// The kernel's options and the filter's settings, each way, in one place
// (the defaults, the presets and RequestData go through these).
void vtkOpticalFlow::ApplyOptions(const articulate::FlowOptions& o)
{
  this->PyramidLevels = o.Levels;
  this->PyramidType = o.Laplacian ? LAPLACIAN : GAUSSIAN;
  this->WindowSize = o.Window;
  this->Iterations = o.Iterations;
  this->FinestIterations = o.FinestIterations;
  this->MinimumContrast = o.MinimumContrast;
  this->RelaxationSweeps = o.RelaxationSweeps;
  this->Smoothness = o.Smoothness;
  this->SmoothingSweeps = o.SmoothingSweeps;
  this->MaximumStep = o.MaximumStep;
  this->CandidateDistance = o.CandidateDistance;
  this->CandidateSteps = o.CandidateSteps;
  this->CandidateMargin = o.CandidateMargin;
  this->DataScale = o.DataScale;
  this->SmoothnessScale = o.SmoothnessScale;
  this->EdgeScale = o.EdgeScale;
  this->GradientConstancy = o.GradientConstancy;
  this->MedianSize = o.MedianSize;
}

articulate::FlowOptions vtkOpticalFlow::CollectOptions() const
{
  articulate::FlowOptions o;
  o.Levels = this->PyramidLevels;
  o.Laplacian = this->PyramidType == LAPLACIAN;
  o.Window = this->WindowSize;
  o.Iterations = this->Iterations;
  o.FinestIterations = this->FinestIterations;
  o.MinimumContrast = this->MinimumContrast;
  o.RelaxationSweeps = this->RelaxationSweeps;
  o.Smoothness = this->Smoothness;
  o.SmoothingSweeps = this->SmoothingSweeps;
  o.MaximumStep = this->MaximumStep;
  o.CandidateDistance = this->CandidateDistance;
  o.CandidateSteps = this->CandidateSteps;
  o.CandidateMargin = this->CandidateMargin;
  o.DataScale = this->DataScale;
  o.SmoothnessScale = this->SmoothnessScale;
  o.EdgeScale = this->EdgeScale;
  o.GradientConstancy = this->GradientConstancy;
  o.MedianSize = this->MedianSize;
  return o;
}

void vtkOpticalFlow::ApplyPreset(const articulate::FlowOptions& options)
{
  this->ApplyOptions(options);
  this->Form = AS_SET;
  this->Modified();
}

void vtkOpticalFlow::SetToMapForm()
{
  this->ApplyPreset(articulate::FlowOptions());
}

void vtkOpticalFlow::SetToThesisForm()
{
  this->ApplyPreset(articulate::ThesisFlowOptions());
}

void vtkOpticalFlow::SetToPhotographForm()
{
  this->ApplyPreset(articulate::PhotographFlowOptions());
}

// The four settings a photograph takes from the photographs' form under
// AUTOMATIC: set here, they are the user's.
namespace
{
template <typename T>
bool SetMarked(T& member, T value, bool& marked)
{
  marked = true;
  if (member == value)
  {
    return false;
  }
  member = value;
  return true;
}
} // namespace

void vtkOpticalFlow::SetSmoothness(double value)
{
  if (SetMarked(this->Smoothness, std::min(1e6, std::max(0.0, value)), this->Set.Smoothness))
  {
    this->Modified();
  }
}

void vtkOpticalFlow::SetGradientConstancy(double value)
{
  if (SetMarked(this->GradientConstancy, std::min(1e6, std::max(0.0, value)), this->Set.GradientConstancy))
  {
    this->Modified();
  }
}

void vtkOpticalFlow::SetMinimumContrast(double value)
{
  if (SetMarked(this->MinimumContrast, value, this->Set.MinimumContrast))
  {
    this->Modified();
  }
}

void vtkOpticalFlow::SetCandidateMargin(double value)
{
  if (SetMarked(this->CandidateMargin, std::min(1.0, std::max(0.0, value)), this->Set.CandidateMargin))
  {
    this->Modified();
  }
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
    const bool isMap =
      a->GetPointData()->GetArray(articulate::names::Radius) && a->GetPointData()->GetArray(articulate::names::Texture);
    if (channels.empty())
    {
      // A map's I = (r, g) (Eq. 8.2); else an image's scalars, all their components.
      if (isMap)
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
    articulate::FlowOptions options = this->CollectOptions();
    if (this->Form == AUTOMATIC && !isMap)
    {
      const articulate::FlowOptions photograph = articulate::PhotographFlowOptions();
      options.Smoothness = this->Set.Smoothness ? options.Smoothness : photograph.Smoothness;
      options.GradientConstancy = this->Set.GradientConstancy ? options.GradientConstancy : photograph.GradientConstancy;
      options.MinimumContrast = this->Set.MinimumContrast ? options.MinimumContrast : photograph.MinimumContrast;
      options.CandidateMargin = this->Set.CandidateMargin ? options.CandidateMargin : photograph.CandidateMargin;
    }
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
  os << indent << "Form: " << (this->Form == AUTOMATIC ? "automatic (photographs: PhotographFlowOptions)" : "as set") << "\n";
  os << indent << "PyramidLevels: " << this->PyramidLevels << "\n";
  os << indent << "PyramidType: " << (this->PyramidType == LAPLACIAN ? "Laplacian" : "Gaussian") << "\n";
  os << indent << "WindowSize: " << this->WindowSize << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "FinestIterations: " << this->FinestIterations << "\n";
  os << indent << "MinimumContrast: " << this->MinimumContrast << "\n";
  os << indent << "RelaxationSweeps: " << this->RelaxationSweeps << "\n";
}
