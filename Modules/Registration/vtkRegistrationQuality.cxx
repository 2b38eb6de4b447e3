#include "vtkRegistrationQuality.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTimeSteps.h"
#include "FlowMapArrays.h"
#include "RegistrationQuality.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkRegistrationQuality);

vtkRegistrationQuality::vtkRegistrationQuality()
{
  this->SetNumberOfInputPorts(4);
}

int vtkRegistrationQuality::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkImageData");
  if (port >= 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
std::vector<std::uint8_t> Flags(vtkDataArray* a)
{
  std::vector<std::uint8_t> v(static_cast<std::size_t>(a ? a->GetNumberOfTuples() : 0));
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    v[k] = a->GetTuple1(static_cast<vtkIdType>(k)) != 0 ? 1 : 0;
  }
  return v;
}

std::vector<double> Values(vtkDataArray* a)
{
  std::vector<double> v(static_cast<std::size_t>(a ? a->GetNumberOfTuples() : 0));
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    v[k] = a->GetTuple1(static_cast<vtkIdType>(k));
  }
  return v;
}
} // namespace

int vtkRegistrationQuality::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0], 0);
    vtkImageData* reference = vtkImageData::GetData(inputVector[1], 0);
    vtkImageData* frameMap = vtkImageData::GetData(inputVector[2], 0);
    vtkImageData* flowImage = vtkImageData::GetData(inputVector[3], 0);
    if (!mesh || !reference)
    {
      throw std::runtime_error("vtkRegistrationQuality needs a registered mesh (port 0) and the reference map (port 1)");
    }
    vtkDataArray* fraction = mesh->GetFieldData()->GetArray(names::ValidFraction);
    vtkDataArray* valid = mesh->GetPointData()->GetArray(names::Valid);
    vtkDataArray* texture = mesh->GetPointData()->GetArray(names::Texture);
    if (!fraction || !valid || !texture)
    {
      throw std::runtime_error("the input is not a registered mesh (ValidFraction, Valid, Texture)");
    }
    if (this->SummaryTime != this->GetMTime())
    {
      this->ResetSummary();
    }
    // Which frame: the requested time among the input's time steps.
    int frame = 0;
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    const std::vector<double> times = TimeStepsOf(inputVector[0]->GetInformationObject(0));
    if (!times.empty() && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      frame = NearestTimeStep(times, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
    }
    RegistrationQualityOptions options;
    options.MinimumValidFraction = this->MinimumValidFraction;
    options.EyeShare = this->EyeShare;
    options.ClosedEyeContrastLoss = this->ClosedEyeContrastLoss;
    options.ClosedEyeShare = this->ClosedEyeShare;
    options.EyeFlowTolerance = this->EyeFlowTolerance;
    options.EyeSurroundRadius = this->EyeSurroundRadius;
    options.NumberOfEyes = this->NumberOfEyes;
    const vtkMTimeType eyesTime = std::max(reference->GetMTime(), this->GetMTime());
    if (this->EyesTime != eyesTime)
    {
      this->ReferenceCells = ReadFlowMap(reference, { names::Texture }, "the reference map");
      this->Eyes = FindEyeVertices(this->ReferenceCells, 0, options);
      this->EyesTime = eyesTime;
      this->SequenceEyes.clear();
    }
    FrameRecord record;
    record.ValidFraction = fraction->GetTuple1(0);
    const std::vector<std::uint8_t> vertexValid = Flags(valid);
    if (auto* problem = frameMap ? vtkStringArray::SafeDownCast(frameMap->GetFieldData()->GetAbstractArray(names::RegistrationProblem)) : nullptr)
    {
      record.Problem = problem->GetValue(0);
    }
    else if (vtkDataArray* residual = frameMap ? frameMap->GetFieldData()->GetArray(names::AlignmentResidual) : nullptr)
    {
      record.Residual = residual->GetTuple1(0);
      record.Aligned = true;
    }
    if (flowImage && frameMap)
    {
      const FlowMap frameTexture = ReadFlowMap(frameMap, { names::Texture }, "the frame's map");
      const FlowField flow = ReadFlowField(flowImage, "the flow");
      if (frame == this->LocalReferenceFrame && this->SequenceEyes.empty())
      {
        this->SequenceEyes = EyesSeenOpen(this->ReferenceCells, this->Eyes, frameTexture, flow, 0, options);
      }
      record.EyeCoverage = EyeCoverageThroughSurround(this->ReferenceCells,
        this->SequenceEyes.empty() ? this->Eyes : this->SequenceEyes, frameTexture, flow, 0, options);
      record.TextureCoverage = record.EyeCoverage;
      // A texture taken after the geometry sees the lid later: closing, more
      // closed; opening, more open (the decoded 160x120 corpora's blinks;
      // BENCHMARKS.md 2026-12-18, fifth session). At the frame's time the lid
      // lies between this texture's and the previous frame's.
      vtkDataArray* delay = frameMap->GetFieldData()->GetArray(names::TextureDelay);
      const auto previous = this->Frames.find(frame - 1);
      if (delay && record.EyeCoverage >= 0.0 && previous != this->Frames.end() && previous->second.TextureCoverage >= 0.0)
      {
        const double late = std::max(0.0, std::min(1.0, delay->GetTuple1(0)));
        record.EyeCoverage = (1.0 - late) * record.EyeCoverage + late * previous->second.TextureCoverage;
      }
    }
    else
    {
      record.EyeCoverage = EyeCoverage(vertexValid, Values(texture), this->Eyes, options);
    }
    if (record.Problem.empty())
    {
      record.Problem = RegistrationProblemOf(record.ValidFraction, record.EyeCoverage, options);
    }
    if (this->Common.empty())
    {
      this->Common.assign(vertexValid.size(), 1);
    }
    for (std::size_t v = 0; v < this->Common.size() && v < vertexValid.size(); ++v)
    {
      this->Common[v] &= vertexValid[v];
    }
    output->ShallowCopy(mesh);
    vtkNew<vtkIntArray> flagged;
    flagged->SetName(names::Flagged);
    flagged->InsertNextValue(record.Problem.empty() ? 0 : 1);
    output->GetFieldData()->AddArray(flagged);
    this->Frames[frame] = record;
  });
}

void vtkRegistrationQuality::ResetSummary()
{
  this->Frames.clear();
  this->Common.clear();
  this->SequenceEyes.clear(); // a new sequence: its f_k again
  this->SummaryTime = this->GetMTime();
}

int vtkRegistrationQuality::GetNumberOfFlaggedFrames() const
{
  int n = 0;
  for (const auto& f : this->Frames)
  {
    n += !f.second.Problem.empty();
  }
  return n;
}

int vtkRegistrationQuality::GetFlaggedFrame(int i) const
{
  for (const auto& f : this->Frames)
  {
    if (!f.second.Problem.empty() && i-- == 0)
    {
      return f.first;
    }
  }
  return -1;
}

std::string vtkRegistrationQuality::GetFlagReason(int i) const
{
  const int frame = this->GetFlaggedFrame(i);
  return frame < 0 ? std::string() : this->Frames.at(frame).Problem;
}

double vtkRegistrationQuality::GetMeanValidFraction() const
{
  double sum = 0;
  for (const auto& f : this->Frames)
  {
    sum += f.second.ValidFraction;
  }
  return this->Frames.empty() ? 0.0 : sum / static_cast<double>(this->Frames.size());
}

double vtkRegistrationQuality::GetMeanAlignmentResidual() const
{
  double sum = 0;
  int aligned = 0;
  for (const auto& f : this->Frames)
  {
    sum += f.second.Aligned ? f.second.Residual : 0.0;
    aligned += f.second.Aligned;
  }
  return sum / std::max(1, aligned);
}

articulate::RegisteredSequenceSummary vtkRegistrationQuality::GetSummary(const std::string& id, int frames) const
{
  articulate::RegisteredSequenceSummary s;
  s.Id = id;
  s.Frames = frames;
  s.MeanValidFraction = this->GetMeanValidFraction();
  s.MeanAlignmentResidual = this->GetMeanAlignmentResidual();
  s.ClosedEyeShare = this->ClosedEyeShare;
  for (const auto& f : this->Frames)
  {
    if (!f.second.Problem.empty())
    {
      s.Flagged[f.first] = f.second.Problem;
    }
    s.EyeCoverage[f.first] = f.second.EyeCoverage;
  }
  return s;
}

void vtkRegistrationQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumValidFraction: " << this->MinimumValidFraction << "\n";
  os << indent << "EyeShare: " << this->EyeShare << "\n";
  os << indent << "ClosedEyeContrastLoss: " << this->ClosedEyeContrastLoss << "\n";
  os << indent << "ClosedEyeShare: " << this->ClosedEyeShare << "\n";
  os << indent << "EyeFlowTolerance: " << this->EyeFlowTolerance << "\n";
  os << indent << "EyeSurroundRadius: " << this->EyeSurroundRadius << "\n";
  os << indent << "NumberOfEyes: " << this->NumberOfEyes << "\n";
  os << indent << "LocalReferenceFrame: " << this->LocalReferenceFrame << "\n";
  os << indent << "Frames seen: " << this->Frames.size() << "\n";
}
