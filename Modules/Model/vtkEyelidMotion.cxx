#include "vtkEyelidMotion.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "EyelidMotion.h"
#include "MeshNormals.h"
#include "MorphableModel.h"
#include "PipelineShapeSource.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

vtkStandardNewMacro(vtkEyelidMotion);

namespace
{
// A registered frame's shape and texture, NaN where the registration did not find the vertex.
void ReadFrame(vtkPolyData* mesh, Eigen::VectorXd& shape, Eigen::VectorXd& texture)
{
  shape = articulate::ShapeVectorOf(mesh);
  const vtkIdType n = mesh->GetNumberOfPoints();
  texture = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  vtkDataArray* values = mesh->GetPointData()->GetArray(articulate::names::Texture);
  vtkDataArray* valid = mesh->GetPointData()->GetArray(articulate::names::Valid);
  if (!values)
  {
    throw std::runtime_error("a registered frame has no Texture");
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (valid && valid->GetTuple1(v) == 0)
    {
      shape.segment<3>(3 * v).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    texture(v) = values->GetTuple1(v);
  }
}

// The model's unit vertex normals (its polygons fanned into triangles).
Eigen::VectorXd NormalsOf(vtkPolyData* model)
{
  const vtkIdType n = model->GetNumberOfPoints();
  std::vector<float> positions(static_cast<std::size_t>(3 * n));
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    model->GetPoint(v, p);
    for (int c = 0; c < 3; ++c)
    {
      positions[static_cast<std::size_t>(3 * v + c)] = static_cast<float>(p[c]);
    }
  }
  std::vector<std::uint32_t> triangles;
  auto cells = vtk::TakeSmartPointer(model->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    cells->GetCurrentCell(size, ids);
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      triangles.insert(triangles.end(), { static_cast<std::uint32_t>(ids[0]), static_cast<std::uint32_t>(ids[k]),
                                          static_cast<std::uint32_t>(ids[k + 1]) });
    }
  }
  const std::vector<float> normals = articulate::VertexNormals(positions, triangles);
  Eigen::VectorXd out(3 * n);
  for (vtkIdType i = 0; i < 3 * n; ++i)
  {
    out(i) = normals[static_cast<std::size_t>(i)];
  }
  return out;
}

// The runs of consecutive closed-eye frames: [first, last].
std::vector<std::pair<int, int>> RunsOf(const std::set<int>& closed)
{
  std::vector<std::pair<int, int>> runs;
  for (int f : closed)
  {
    if (!runs.empty() && runs.back().second == f - 1)
    {
      runs.back().second = f;
    }
    else
    {
      runs.emplace_back(f, f);
    }
  }
  return runs;
}

// Mean of the frames whose vertex was seen (NaN where none saw it).
void AddSeen(const Eigen::VectorXd& value, Eigen::VectorXd& sum, Eigen::VectorXd& count)
{
  for (Eigen::Index i = 0; i < value.size(); ++i)
  {
    if (std::isfinite(value(i)))
    {
      sum(i) += value(i);
      count(i) += 1.0;
    }
  }
}
} // namespace

vtkEyelidMotion::vtkEyelidMotion()
{
  const articulate::EyelidMotionOptions defaults;
  this->MinimumTextureChange = defaults.MinimumTextureChange;
  this->OpenNeighbours = defaults.OpenNeighbours;
  this->StraightLid = defaults.StraightLid;
  this->SetNumberOfInputPorts(2);
}

void vtkEyelidMotion::AddSequence(vtkAlgorithmOutput* sequence, vtkIntArray* closedEyeFrames)
{
  this->AddInputConnection(1, sequence);
  std::vector<int> frames;
  for (vtkIdType i = 0; closedEyeFrames && i < closedEyeFrames->GetNumberOfTuples(); ++i)
  {
    frames.push_back(closedEyeFrames->GetValue(i));
  }
  this->ClosedEyeFrames.push_back(frames);
  this->Modified();
}

void vtkEyelidMotion::RemoveAllSequences()
{
  this->SetInputConnection(1, nullptr);
  this->ClosedEyeFrames.clear();
  this->Modified();
}

int vtkEyelidMotion::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkEyelidMotion::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int i = 0; i < inputVector[1]->GetNumberOfInformationObjects(); ++i)
  {
    inputVector[1]->GetInformationObject(i)->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

int vtkEyelidMotion::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfBlinks = this->NumberOfOpeningVertices = 0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    vtkPolyData* model = vtkPolyData::GetData(inputVector[0], 0);
    output->ShallowCopy(model);
    const int count = this->GetNumberOfInputConnections(1);
    if (static_cast<int>(this->ClosedEyeFrames.size()) != count)
    {
      throw std::runtime_error("each sequence needs its closed-eye frames (AddSequence)");
    }
    const vtkIdType n = model->GetNumberOfPoints();
    std::vector<bool> mouth(static_cast<std::size_t>(n), false);
    if (vtkDataArray* region = model->GetPointData()->GetArray(names::Region))
    {
      for (vtkIdType v = 0; v < n; ++v)
      {
        mouth[static_cast<std::size_t>(v)] = region->GetTuple1(v) > 0;
      }
    }
    std::vector<RecordedBlink> blinks;
    for (int i = 0; i < count; ++i)
    {
      const std::set<int> closed(this->ClosedEyeFrames[static_cast<std::size_t>(i)].begin(),
        this->ClosedEyeFrames[static_cast<std::size_t>(i)].end());
      if (closed.empty())
      {
        continue;
      }
      PipelineShapeSource source;
      source.AddConnection(this->GetInputConnection(1, i), 1);
      if (source.GetDimension() != 3 * n)
      {
        throw std::runtime_error("a sequence has " + std::to_string(source.GetDimension() / 3) + " vertices, the model " +
          std::to_string(n) + ": registered on another reference grid?");
      }
      const int frames = static_cast<int>(source.GetNumberOfVectors());
      for (const auto& run : RunsOf(closed))
      {
        if (run.first < 0 || run.second >= frames)
        {
          throw std::runtime_error("closed-eye frame " + std::to_string(run.first < 0 ? run.first : run.second) +
            " of a sequence of " + std::to_string(frames) + " frames");
        }
        RecordedBlink blink;
        Eigen::VectorXd shapeSum = Eigen::VectorXd::Zero(3 * n), shapeCount = shapeSum;
        Eigen::VectorXd textureSum = Eigen::VectorXd::Zero(n), textureCount = textureSum;
        Eigen::VectorXd shape, texture;
        for (int side : { -1, 1 })
        {
          // The open frames nearest the run on this side, not closed themselves.
          int taken = 0;
          for (int f = side < 0 ? run.first - 1 : run.second + 1;
               f >= 0 && f < frames && taken < this->OpenNeighbours && !closed.count(f); f += side, ++taken)
          {
            ReadFrame(source.Update(f), shape, texture);
            AddSeen(shape, shapeSum, shapeCount);
            AddSeen(texture, textureSum, textureCount);
          }
        }
        if (textureCount.maxCoeff() == 0)
        {
          continue; // the whole sequence is closed: no open face to compare with
        }
        blink.OpenShape = shapeSum.cwiseQuotient(shapeCount);
        blink.OpenTexture = textureSum.cwiseQuotient(textureCount);
        for (int f = run.first; f <= run.second; ++f)
        {
          ReadFrame(source.Update(f), shape, texture);
          blink.ClosedShapes.push_back(shape);
          blink.ClosedTextures.push_back(texture);
        }
        blinks.push_back(std::move(blink));
      }
      this->UpdateProgress((i + 1.0) / count);
    }
    EyelidMotionOptions options;
    options.MinimumTextureChange = this->MinimumTextureChange;
    options.OpenNeighbours = this->OpenNeighbours;
    options.StraightLid = this->StraightLid;
    const EyelidMotion motion = LearnEyelidMotion(blinks, mouth, this->AlongNormals ? NormalsOf(model) : Eigen::VectorXd(), options);
    if (motion.IsEmpty())
    {
      return;
    }
    EyelidMotionToPolyData(motion, output);
    this->NumberOfBlinks = motion.Blinks;
    this->NumberOfOpeningVertices = static_cast<int>((motion.Order.array() >= 0).count());
  });
}

void vtkEyelidMotion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MinimumTextureChange: " << this->MinimumTextureChange << "\n";
  os << indent << "OpenNeighbours: " << this->OpenNeighbours << "\n";
  os << indent << "StraightLid: " << this->StraightLid << "\n";
  os << indent << "AlongNormals: " << this->AlongNormals << "\n";
  os << indent << "Sequences: " << this->ClosedEyeFrames.size() << "\n";
}
