#include "vtkWeightedPCA.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "MorphableModel.h"
#include "MouthRegion.h"
#include "PipelineShapeSource.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeInventory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <memory>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkWeightedPCA);

namespace
{
// The kernel's sums and gathers over a vtkMultiProcessController's ranks.
class ControllerCommunicator : public articulate::RankCommunicator
{
public:
  explicit ControllerCommunicator(vtkMultiProcessController* controller)
    : Controller(controller)
  {
  }
  int GetRank() override { return this->Controller->GetLocalProcessId(); }
  int GetSize() override { return this->Controller->GetNumberOfProcesses(); }
  void SumAll(double* data, std::size_t count) override
  {
    std::vector<double> in(data, data + count);
    this->Controller->AllReduce(in.data(), data, static_cast<vtkIdType>(count), vtkCommunicator::SUM_OP);
  }
  std::vector<double> GatherAll(const std::vector<double>& local) override
  {
    const int size = this->GetSize();
    vtkIdType length = static_cast<vtkIdType>(local.size());
    std::vector<vtkIdType> lengths(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size), 0);
    this->Controller->AllGather(&length, lengths.data(), 1);
    vtkIdType total = 0;
    for (int r = 0; r < size; ++r)
    {
      offsets[static_cast<std::size_t>(r)] = total;
      total += lengths[static_cast<std::size_t>(r)];
    }
    std::vector<double> all(static_cast<std::size_t>(total));
    this->Controller->AllGatherV(local.data(), all.data(), length, lengths.data(), offsets.data());
    return all;
  }

private:
  vtkMultiProcessController* Controller;
};
} // namespace

vtkWeightedPCA::vtkWeightedPCA()
{
  this->SetNumberOfInputPorts(2);
}
vtkWeightedPCA::~vtkWeightedPCA() = default;

void vtkWeightedPCA::SetRegionWeights(vtkDataArray* weights)
{
  if (this->RegionWeights != weights)
  {
    this->RegionWeights = weights;
    this->Modified();
  }
}

vtkDataArray* vtkWeightedPCA::GetRegionWeights()
{
  return this->RegionWeights;
}

void vtkWeightedPCA::SetController(vtkMultiProcessController* controller)
{
  if (this->Controller != controller)
  {
    this->Controller = controller;
    this->Modified();
  }
}

vtkMultiProcessController* vtkWeightedPCA::GetController()
{
  return this->Controller;
}

int vtkWeightedPCA::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkWeightedPCA::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The model is one dataset, not a time series.
  vtkInformation* info = outputVector->GetInformationObject(0);
  info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

int vtkWeightedPCA::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The executive brings each input up to date once; RequestData pulls
  // every training frame itself.
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    inputVector[0]->GetInformationObject(i)->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

int vtkWeightedPCA::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->TrainingFrames = 0;
  this->Streamed = false;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    const int inputs = this->GetNumberOfInputConnections(0);
    if (inputs == 0)
    {
      throw std::runtime_error("no registered sequence to train on");
    }
    std::unique_ptr<ControllerCommunicator> ranks;
    if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
    {
      ranks = std::make_unique<ControllerCommunicator>(this->Controller);
    }
    articulate::PipelineShapeSource source;
    for (int i = 0; i < inputs; ++i)
    {
      source.AddConnection(this->GetInputConnection(0, i), this->TrainEvery);
    }
    const Eigen::Index vertices = source.GetDimension() / 3;
    // The reference mesh: the first input's first frame (its topology).
    vtkNew<vtkPolyData> reference;
    reference->DeepCopy(source.Update(0));
    Eigen::VectorXd weights = Eigen::VectorXd::Ones(vertices);
    if (this->Region == MOUTH)
    {
      const int labelled = this->GetNumberOfInputConnections(1);
      if (labelled != inputs)
      {
        throw std::runtime_error("the mouth region is found by comparing speaking and silent frames: give the labels of "
                                 "each sequence (" + std::to_string(labelled) + " for " + std::to_string(inputs) +
          " sequences; articulate label), or the face or a region file as the region");
      }
      std::vector<vtkStringArray*> phonemes;
      for (int i = 0; i < inputs; ++i)
      {
        vtkTable* labels = vtkTable::GetData(inputVector[1], i);
        phonemes.push_back(labels ? vtkStringArray::SafeDownCast(labels->GetColumnByName(articulate::names::Phoneme)) : nullptr);
        if (!phonemes.back())
        {
          throw std::runtime_error("the labels of input " + std::to_string(i) + " have no Phoneme column");
        }
      }
      // After a read, the vector's frame is known: its label says whether
      // the actor speaks (anything but silence).
      auto speaking = [&](Eigen::Index j) {
        vtkStringArray* labels = phonemes[static_cast<std::size_t>(source.GetConnection(j))];
        const int frame = source.GetFrames()[static_cast<std::size_t>(j)].Frame;
        if (frame < 0 || frame >= labels->GetNumberOfValues())
        {
          return -1;
        }
        return vtkPhonemeInventory::IsSilence(labels->GetValue(frame)) ? 0 : 1;
      };
      articulate::MouthRegionOptions region;
      region.Margin = this->RegionMargin;
      region.ActivityFraction = this->ActivityFraction;
      region.Communicator = ranks.get();
      weights = articulate::FindMouthRegion(source, speaking, reference, region);
    }
    else if (this->Region == WEIGHTS)
    {
      if (!this->RegionWeights || this->RegionWeights->GetNumberOfTuples() != vertices)
      {
        throw std::runtime_error("the region's weights must be one per vertex (" + std::to_string(vertices) + "), not " +
          std::to_string(this->RegionWeights ? this->RegionWeights->GetNumberOfTuples() : 0));
      }
      for (Eigen::Index v = 0; v < vertices; ++v)
      {
        weights(v) = this->RegionWeights->GetTuple1(v);
      }
    }
    articulate::WeightedPCAOptions options;
    options.Components = this->NumberOfComponents;
    using SVDMethod = articulate::WeightedPCAOptions::SVDMethod;
    options.Method = this->Method == GRAM ? SVDMethod::Gram
      : this->Method == RANDOMIZED        ? SVDMethod::Randomized
                                          : SVDMethod::Streamed;
    options.HeldMemoryLimit = this->MemoryLimit * 1024.0 * 1024.0;
    options.Oversampling = this->Oversampling;
    options.PowerIterations = this->PowerIterations;
    options.Seed = this->Seed;
    options.Progress = [this](double f) { this->UpdateProgress(f); };
    options.Communicator = ranks.get();
    const articulate::WeightedPCABasis basis = articulate::ComputeWeightedPCA(source, weights, options);
    this->Streamed = basis.Streamed;
    std::vector<double> meanTexture = source.GetMeanTexture();
    std::vector<articulate::TrainingFrame> frames = source.GetFrames();
    if (ranks)
    {
      // The mean texture and the list of training frames of every rank.
      std::vector<double> texture(meanTexture.size() + 1);
      for (std::size_t v = 0; v < meanTexture.size(); ++v)
      {
        texture[v] = meanTexture[v] * source.GetNumberOfVectors();
      }
      texture.back() = static_cast<double>(source.GetNumberOfVectors());
      ranks->SumAll(texture.data(), texture.size());
      for (std::size_t v = 0; v < meanTexture.size(); ++v)
      {
        meanTexture[v] = texture[v] / texture.back();
      }
      std::vector<double> encoded;
      for (const auto& f : frames)
      {
        encoded.push_back(f.Frame);
        encoded.push_back(static_cast<double>(f.Sequence.size()));
        encoded.insert(encoded.end(), f.Sequence.begin(), f.Sequence.end());
      }
      const std::vector<double> all = ranks->GatherAll(encoded);
      frames.clear();
      for (std::size_t i = 0; i + 1 < all.size();)
      {
        articulate::TrainingFrame f;
        f.Frame = static_cast<int>(all[i]);
        const std::size_t length = static_cast<std::size_t>(all[i + 1]);
        for (std::size_t c = 0; c < length; ++c)
        {
          f.Sequence.push_back(static_cast<char>(all[i + 2 + c]));
        }
        frames.push_back(f);
        i += 2 + length;
      }
    }
    articulate::BasisToPolyData(basis, meanTexture, frames, reference, output);
    this->TrainingFrames = static_cast<vtkIdType>(frames.size());
  });
}

void vtkWeightedPCA::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "TrainEvery: " << this->TrainEvery << "\n";
  os << indent << "Method: " << (this->Method == GRAM ? "Gram" : this->Method == RANDOMIZED ? "Randomized" : "Streamed")
     << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << " MB\n";
  os << indent << "Oversampling: " << this->Oversampling << "\n";
  os << indent << "PowerIterations: " << this->PowerIterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Region: " << (this->Region == MOUTH ? "mouth" : this->Region == FACE ? "face" : "weights") << "\n";
  os << indent << "RegionMargin: " << this->RegionMargin << "\n";
  os << indent << "ActivityFraction: " << this->ActivityFraction << "\n";
}
