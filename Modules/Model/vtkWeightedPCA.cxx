#include "vtkWeightedPCA.h"

#include "ArticulateAlgorithmErrors.h"
#include "MorphableModel.h"
#include "MouthRegion.h"
#include "PipelineShapeSource.h"
#include "vtkArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPhonemeInventory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <stdexcept>

vtkStandardNewMacro(vtkWeightedPCA);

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
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    const int inputs = this->GetNumberOfInputConnections(0);
    if (inputs == 0)
    {
      throw std::runtime_error("no registered sequence to train on");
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
    options.Method = this->Method == GRAM ? articulate::WeightedPCAOptions::SVDMethod::Gram
                                          : articulate::WeightedPCAOptions::SVDMethod::Randomized;
    options.Oversampling = this->Oversampling;
    options.PowerIterations = this->PowerIterations;
    options.Seed = this->Seed;
    options.Progress = [this](double f) { this->UpdateProgress(f); };
    const articulate::WeightedPCABasis basis = articulate::ComputeWeightedPCA(source, weights, options);
    articulate::BasisToPolyData(basis, source.GetMeanTexture(), source.GetFrames(), reference, output);
    this->TrainingFrames = source.GetNumberOfVectors();
  });
}

void vtkWeightedPCA::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "TrainEvery: " << this->TrainEvery << "\n";
  os << indent << "Method: " << (this->Method == GRAM ? "Gram" : "Randomized") << "\n";
  os << indent << "Oversampling: " << this->Oversampling << "\n";
  os << indent << "PowerIterations: " << this->PowerIterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Region: " << (this->Region == MOUTH ? "mouth" : this->Region == FACE ? "face" : "weights") << "\n";
  os << indent << "RegionMargin: " << this->RegionMargin << "\n";
  os << indent << "ActivityFraction: " << this->ActivityFraction << "\n";
}
