#include "PipelineShapeSource.h"

#include "ArticulateArrayNames.h"
#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <stdexcept>

namespace articulate
{
void PipelineShapeSource::AddConnection(vtkAlgorithmOutput* connection, int every)
{
  vtkAlgorithm* producer = connection->GetProducer();
  producer->UpdateInformation();
  vtkInformation* info = producer->GetOutputInformation(connection->GetIndex());
  const int count = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  if (count == 0)
  {
    this->Steps.push_back({ connection, 0.0, false, this->Connections });
  }
  const double* times = count ? info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) : nullptr;
  for (int i = 0; i < count; i += std::max(1, every))
  {
    this->Steps.push_back({ connection, times[i], true, this->Connections });
  }
  ++this->Connections;
  this->Seen.resize(this->Steps.size(), false);
  this->Frames.resize(this->Steps.size());
  if (this->Vertices == 0)
  {
    this->Vertices = this->Update(0)->GetNumberOfPoints();
  }
}

vtkPolyData* PipelineShapeSource::Update(Eigen::Index j)
{
  const Step& step = this->Steps[static_cast<std::size_t>(j)];
  vtkAlgorithm* producer = step.Connection->GetProducer();
  const int port = step.Connection->GetIndex();
  vtkNew<vtkInformationVector> requests;
  if (step.Timed)
  {
    vtkNew<vtkInformation> request;
    request->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), step.Time);
    requests->SetNumberOfInformationObjects(port + 1);
    for (int p = 0; p <= port; ++p)
    {
      requests->SetInformationObject(p, request);
    }
  }
  const int ok = producer->Update(port, step.Timed ? requests.GetPointer() : nullptr);
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(producer->GetOutputDataObject(port));
  if (!ok || !mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("training frame " + std::to_string(j) + " (time " + std::to_string(step.Time) +
      ") could not be read from " + producer->GetClassName());
  }
  return mesh;
}

void PipelineShapeSource::Read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> shape)
{
  vtkPolyData* mesh = this->Update(j);
  auto* sequence = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray(names::Sequence));
  vtkDataArray* frame = mesh->GetFieldData()->GetArray(names::Frame);
  TrainingFrame& where = this->Frames[static_cast<std::size_t>(j)];
  where.Sequence = sequence && sequence->GetNumberOfValues() ? sequence->GetValue(0) : std::string("input");
  where.Frame = frame ? static_cast<int>(frame->GetTuple1(0)) : static_cast<int>(j);
  if (mesh->GetNumberOfPoints() != this->Vertices)
  {
    throw std::runtime_error("sequence " + where.Sequence + " frame " + std::to_string(where.Frame) + " has " +
      std::to_string(mesh->GetNumberOfPoints()) + " vertices, the first training frame " + std::to_string(this->Vertices) +
      ": registered on another reference grid?");
  }
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    mesh->GetPoint(v, shape.data() + 3 * v);
  }
  vtkDataArray* texture = mesh->GetPointData()->GetArray(names::Texture);
  if (!this->Seen[static_cast<std::size_t>(j)] && texture)
  {
    this->Seen[static_cast<std::size_t>(j)] = true;
    this->TextureSum.resize(static_cast<std::size_t>(this->Vertices), 0.0);
    for (vtkIdType v = 0; v < this->Vertices; ++v)
    {
      this->TextureSum[static_cast<std::size_t>(v)] += texture->GetTuple1(v);
    }
    ++this->TextureCount;
  }
}

std::vector<double> PipelineShapeSource::GetMeanTexture() const
{
  std::vector<double> mean = this->TextureSum;
  for (double& t : mean)
  {
    t /= std::max(1L, this->TextureCount);
  }
  return mean;
}
} // namespace articulate
