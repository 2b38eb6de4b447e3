#include "vtkGLTFAnimationReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "GLTFMorphAnimation.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkGLTFAnimationReader);

vtkGLTFAnimationReader::vtkGLTFAnimationReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkGLTFAnimationReader::~vtkGLTFAnimationReader() = default;

int vtkGLTFAnimationReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkGLTFAnimationReader::GetNumberOfTargets() const
{
  return this->Animation ? static_cast<int>(this->Animation->Targets.size()) : 0;
}

int vtkGLTFAnimationReader::GetNumberOfKeyframes() const
{
  return this->Animation ? static_cast<int>(this->Animation->Times.size()) : 0;
}

void vtkGLTFAnimationReader::GetNodeMatrix(double matrix[16]) const
{
  for (int i = 0; i < 16; ++i)
  {
    matrix[i] = i % 5 == 0 ? 1.0 : 0.0;
  }
  if (this->Animation && this->Animation->Matrix.size() == 16)
  {
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        matrix[4 * r + c] = this->Animation->Matrix[4 * c + r]; // glTF stores columns
      }
    }
  }
}

int vtkGLTFAnimationReader::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    std::ifstream in(this->FileName, std::ios::binary);
    if (!in)
    {
      throw std::runtime_error(this->FileName + ": cannot open the file");
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    try
    {
      this->Animation = std::make_unique<articulate::gltf::MorphAnimation>(articulate::gltf::Decode(bytes.str()));
    }
    catch (const std::runtime_error& e)
    {
      throw std::runtime_error(this->FileName + ": " + e.what());
    }
    this->Generator = this->Animation->Generator;
    this->Scale.assign(this->Animation->Targets.size(), 1.0);
    this->Components = this->Scale.size();
    if (!this->Animation->ExtrasJSON.empty())
    {
      const auto extras = nlohmann::json::parse(this->Animation->ExtrasJSON);
      if (extras.contains("articulate") && extras["articulate"].contains("coefficientScale"))
      {
        // The components' scales; targets after them (keyed expressions)
        // keep their weights.
        const auto scale = extras["articulate"]["coefficientScale"].get<std::vector<double>>();
        if (scale.size() <= this->Scale.size())
        {
          std::copy(scale.begin(), scale.end(), this->Scale.begin());
          this->Components = scale.size();
        }
      }
    }
    vtkInformation* info = outputVector->GetInformationObject(0);
    const std::vector<double> times(this->Animation->Times.begin(), this->Animation->Times.end());
    if (!times.empty())
    {
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
      const double range[2] = { times.front(), times.back() };
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
  });
}

int vtkGLTFAnimationReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    if (!this->Animation)
    {
      throw std::runtime_error(this->FileName + ": not read");
    }
    const gltf::MorphAnimation& animation = *this->Animation;
    const std::size_t targets = animation.Targets.size();
    vtkInformation* info = outputVector->GetInformationObject(0);

    // The weights at the requested time, linear between keyframes.
    std::vector<double> weights(targets, 0.0);
    if (!animation.Times.empty())
    {
      double t = animation.Times.front();
      if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
      {
        t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      }
      const auto after = std::upper_bound(animation.Times.begin(), animation.Times.end(), t);
      const std::size_t i1 = std::min<std::size_t>(after - animation.Times.begin(), animation.Times.size() - 1);
      const std::size_t i0 = after == animation.Times.begin() ? 0 : static_cast<std::size_t>(after - animation.Times.begin() - 1);
      const double span = animation.Times[i1] - animation.Times[i0];
      const double u = span > 0.0 ? std::clamp((t - animation.Times[i0]) / span, 0.0, 1.0) : 0.0;
      for (std::size_t k = 0; k < targets; ++k)
      {
        weights[k] = (1.0 - u) * animation.Weights[i0 * targets + k] + u * animation.Weights[i1 * targets + k];
      }
      vtkPolyData::GetData(info)->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    }
    const std::size_t n = animation.GetNumberOfVertices();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(n));
    for (std::size_t v = 0; v < n; ++v)
    {
      double p[3];
      for (int c = 0; c < 3; ++c)
      {
        p[c] = animation.Positions[3 * v + c];
        for (std::size_t k = 0; k < targets; ++k)
        {
          p[c] += weights[k] * animation.Targets[k].Positions[3 * v + c];
        }
      }
      points->SetPoint(static_cast<vtkIdType>(v), p);
    }
    vtkNew<vtkCellArray> triangles;
    for (std::size_t t = 0; t + 2 < animation.Triangles.size(); t += 3)
    {
      const vtkIdType ids[3] = { animation.Triangles[t], animation.Triangles[t + 1], animation.Triangles[t + 2] };
      triangles->InsertNextCell(3, ids);
    }
    vtkPolyData* mesh = vtkPolyData::GetData(info);
    mesh->SetPoints(points);
    mesh->SetPolys(triangles);
    if (!animation.Colors.empty())
    {
      vtkNew<vtkFloatArray> colors;
      colors->SetName("COLOR_0");
      colors->SetNumberOfComponents(3);
      colors->SetNumberOfTuples(static_cast<vtkIdType>(n));
      std::copy(animation.Colors.begin(), animation.Colors.end(), colors->GetPointer(0));
      // Targets that change the colours (the eyelids) change them with their weights.
      for (std::size_t k = 0; k < targets; ++k)
      {
        const std::vector<float>& change = animation.Targets[k].Colors;
        for (std::size_t i = 0; i < change.size() && weights[k] != 0.0; ++i)
        {
          colors->GetPointer(0)[i] += static_cast<float>(weights[k] * change[i]);
        }
      }
      mesh->GetPointData()->AddArray(colors);
    }

    vtkTable* table = vtkTable::GetData(outputVector, 1);
    vtkNew<vtkDoubleArray> time;
    time->SetName(names::Time);
    for (float t : animation.Times)
    {
      time->InsertNextValue(t);
    }
    table->AddColumn(time);
    for (std::size_t k = 0; k < targets; ++k)
    {
      vtkNew<vtkDoubleArray> column;
      // a1...aK of the components, the target's own name after them.
      column->SetName(k < this->Components || animation.Targets[k].Name.empty()
          ? (names::CoefficientPrefix + std::to_string(k + 1)).c_str()
          : animation.Targets[k].Name.c_str());
      for (std::size_t i = 0; i < animation.Times.size(); ++i)
      {
        column->InsertNextValue(animation.Weights[i * targets + k] * this->Scale[k]);
      }
      table->AddColumn(column);
    }
  });
}

void vtkGLTFAnimationReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
