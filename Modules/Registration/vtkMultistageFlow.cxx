#include "vtkMultistageFlow.h"

#include "RegistrationQuality.h"

#include "ArticulateArrayNames.h"
#include "FlowMapArrays.h"
#include "MultistageFlowEstimation.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMultistageFlow);

// The induction's state: f_k, G_k, and per direction the last frame reached.
struct vtkMultistageFlow::State
{
  std::vector<double> Times;
  vtkMTimeType Built = 0;
  bool HaveLocal = false;
  articulate::FlowMap Local;
  articulate::FlowField ToLocal; // G_k (empty: no reference)
  std::vector<articulate::EyeVertex> LocalEyes; // f_k's eyes
  vtkSmartPointer<vtkImageData> LocalGeometry;
  struct Direction
  {
    int Last = -1; // frame index reached, -1: none beyond k
    articulate::InductionState Induction;
  } Forward, Backward;
  // The frames the current request still needs, and the one it wants.
  std::vector<int> Pending;
  std::size_t Position = 0;
  int Target = 0;
};

vtkMultistageFlow::vtkMultistageFlow()
  : Internal(new State)
{
  this->SetNumberOfInputPorts(2);
}

vtkMultistageFlow::~vtkMultistageFlow() = default;

int vtkMultistageFlow::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkMultistageFlow::RequestInformation(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  State& s = *this->Internal;
  s.Times.clear();
  if (in->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* t = in->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    s.Times.assign(t, t + in->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
    out->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), t, static_cast<int>(s.Times.size()));
    const double range[2] = { s.Times.front(), s.Times.back() };
    out->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkMultistageFlow::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  State& s = *this->Internal;
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (vtkInformation* reference = inputVector[1]->GetInformationObject(0))
  {
    reference->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      reference->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  if (s.Times.empty())
  {
    return 1; // one map: it is its own local reference
  }
  if (s.Pending.empty())
  {
    // A new request: the frame asked for, and the frames leading to it.
    double t = s.Times.front();
    if (out->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      t = out->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
    int target = 0;
    for (std::size_t k = 1; k < s.Times.size(); ++k)
    {
      if (std::abs(s.Times[k] - t) < std::abs(s.Times[static_cast<std::size_t>(target)] - t))
      {
        target = static_cast<int>(k);
      }
    }
    const int k = std::min(this->LocalReferenceFrame, static_cast<int>(s.Times.size()) - 1);
    if (s.Built != this->GetMTime())
    {
      s.HaveLocal = false;
      s.Forward.Last = s.Backward.Last = -1;
      s.Built = this->GetMTime();
      this->NumberOfSteps = 0;
    }
    s.Target = target;
    if (!s.HaveLocal)
    {
      s.Pending.push_back(k);
    }
    const int step = target >= k ? 1 : -1;
    State::Direction& d = step > 0 ? s.Forward : s.Backward;
    if (!s.HaveLocal || d.Last < 0 || (step > 0 ? d.Last > target : d.Last < target))
    {
      d.Last = -1; // start again from k
    }
    for (int i = (d.Last < 0 ? k : d.Last) + step; target != k && (step > 0 ? i <= target : i >= target); i += step)
    {
      s.Pending.push_back(i);
    }
    if (s.Pending.empty())
    {
      s.Pending.push_back(target); // already there: fetch it for the geometry
    }
    s.Position = 0;
  }
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), s.Times[static_cast<std::size_t>(s.Pending[s.Position])]);
  return 1;
}

int vtkMultistageFlow::RequestData(vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  State& s = *this->Internal;
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* reference = vtkImageData::GetData(inputVector[1], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  try
  {
    this->ErrorMessage.clear();
    articulate::MultistageOptions o;
    o.Mode = this->Mode;
    o.Flow.Levels = this->PyramidLevels;
    o.HoldAcrossClosedEyes = this->HoldAcrossClosedEyes;
    o.Eyes.ClosedEyeShare = this->ClosedEyeShare;
    o.Eyes.ClosedEyeContrastLoss = this->ClosedEyeContrastLoss;
    const std::vector<std::string> channels = { articulate::names::Radius, articulate::names::Texture };
    const int index = s.Times.empty() ? 0 : s.Pending[s.Position];
    const int k = std::min(this->LocalReferenceFrame, std::max(0, static_cast<int>(s.Times.size()) - 1));
    articulate::FlowMap map = articulate::ReadFlowMap(input, channels, "frame " + std::to_string(index));
    articulate::FlowField flow;
    bool produced = false;
    if (index == k && (!s.HaveLocal || s.Times.empty()))
    {
      s.Local = map;
      s.HaveLocal = true;
      s.LocalEyes = o.HoldAcrossClosedEyes ? articulate::FindEyeVertices(s.Local, o.TextureChannel, o.Eyes)
                                           : std::vector<articulate::EyeVertex>();
      s.LocalGeometry = vtkSmartPointer<vtkImageData>::New();
      s.LocalGeometry->CopyStructure(input);
      s.ToLocal = articulate::FlowField();
      if (reference)
      {
        const articulate::FlowMap ref = articulate::ReadFlowMap(reference, channels, "the reference map");
        articulate::FlowField pre;
        if (this->UsePreAlignment)
        {
          pre = articulate::ConstantFlow(ref.Width, ref.Height, this->PreAlignment[0], this->PreAlignment[1]);
        }
        s.ToLocal = articulate::AlignToReference(ref, s.Local, this->UsePreAlignment ? &pre : nullptr, o);
      }
      s.Forward.Last = s.Backward.Last = -1;
      flow = articulate::ConstantFlow(map.Width, map.Height, 0, 0);
      produced = true;
    }
    else if (index != k)
    {
      if (map.Width != s.Local.Width || map.Height != s.Local.Height)
      {
        throw std::runtime_error("frame " + std::to_string(index) + " is a " + std::to_string(map.Width) + "x" +
          std::to_string(map.Height) + " map, the local reference " + std::to_string(s.Local.Width) + "x" +
          std::to_string(s.Local.Height));
      }
      State::Direction& d = index > k ? s.Forward : s.Backward;
      if (d.Last < 0)
      {
        d.Induction = articulate::StartInduction(s.Local); // Eq. 8.8: from f_k with F_k = 0
      }
      if (articulate::HasValidCell(map))
      {
        // The next frame steps from this one, unless a lid covers its eyes
        // (thesis Fig. 8.5): the induction then holds the last open frame.
        flow = articulate::InductionStep(s.Local, s.LocalEyes, d.Induction, std::move(map), o);
      }
      else
      {
        flow = d.Induction.GroundFlow(); // a frame that could not be mapped: gone over
      }
      d.Last = index;
      ++this->NumberOfSteps;
      produced = true;
    }
    ++s.Position;
    if (!s.Times.empty() && s.Position < s.Pending.size())
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      return 1;
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    s.Pending.clear();
    if (!produced || (s.Target != index))
    {
      // The target was reached before (k itself, or the last frame of a direction).
      const State::Direction& d = s.Target > k ? s.Forward : s.Backward;
      flow = s.Target == k ? articulate::ConstantFlow(s.Local.Width, s.Local.Height, 0, 0) : d.Induction.LastFlow;
    }
    if (!s.ToLocal.U.empty())
    {
      flow = articulate::ComposeFlows(s.ToLocal, flow);
    }
    output->Initialize();
    output->CopyStructure(reference ? reference : s.LocalGeometry.Get());
    articulate::WriteFlowField(output, flow);
  }
  catch (const std::exception& e)
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    s.Pending.clear();
    s.HaveLocal = false;
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkMultistageFlow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HoldAcrossClosedEyes: " << this->HoldAcrossClosedEyes << " (ClosedEyeShare " << this->ClosedEyeShare
     << ", ClosedEyeContrastLoss " << this->ClosedEyeContrastLoss << ")\n";
  os << indent << "LocalReferenceFrame: " << this->LocalReferenceFrame << "\n";
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "PyramidLevels: " << this->PyramidLevels << "\n";
  os << indent << "UsePreAlignment: " << this->UsePreAlignment << " (" << this->PreAlignment[0] << ", "
     << this->PreAlignment[1] << ")\n";
}
