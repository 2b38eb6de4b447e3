#include "vtkCorrespondenceResampler.h"

#include "ArticulateArrayNames.h"
#include "FlowMapArrays.h"
#include "OpticalFlowEstimation.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkCorrespondenceResampler);

vtkCorrespondenceResampler::vtkCorrespondenceResampler()
{
  this->SetNumberOfInputPorts(3);
}

int vtkCorrespondenceResampler::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkCorrespondenceResampler::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  articulate::RequestWholeExtents(inputVector, 3);
  return 1;
}

namespace
{
std::vector<double> Field(vtkImageData* map, const char* name, int size)
{
  vtkDataArray* a = map->GetFieldData()->GetArray(name);
  if (!a || a->GetNumberOfTuples() * a->GetNumberOfComponents() < size)
  {
    throw std::runtime_error(std::string("the frame's map has no field data '") + name +
      "' (make it with vtkCylindricalProjection)");
  }
  std::vector<double> v(static_cast<std::size_t>(size));
  for (int k = 0; k < size; ++k)
  {
    v[static_cast<std::size_t>(k)] = a->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents());
  }
  return v;
}
} // namespace

int vtkCorrespondenceResampler::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* frame = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* flowImage = vtkImageData::GetData(inputVector[1], 0);
  vtkImageData* reference = vtkImageData::GetData(inputVector[2], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  try
  {
    if (!frame || !flowImage || !reference)
    {
      throw std::runtime_error("the frame's map (port 0), the flow (port 1) and the reference map (port 2) are needed");
    }
    const articulate::FlowMap m = articulate::ReadFlowMap(frame, { articulate::names::Radius, articulate::names::Texture }, "the frame's map");
    const articulate::FlowMap ref = articulate::ReadFlowMap(reference, { articulate::names::Radius }, "the reference map");
    const articulate::FlowField flow = articulate::ReadFlowField(flowImage, "the flow");
    if (flow.Width != ref.Width || flow.Height != ref.Height || m.Width != ref.Width || m.Height != ref.Height)
    {
      throw std::runtime_error("the frame's map (" + std::to_string(m.Width) + "x" + std::to_string(m.Height) + "), the flow (" +
        std::to_string(flow.Width) + "x" + std::to_string(flow.Height) + ") and the reference map (" +
        std::to_string(ref.Width) + "x" + std::to_string(ref.Height) + ") must be the same size");
    }
    const std::vector<double> origin = Field(frame, articulate::names::AxisOrigin, 3), direction = Field(frame, articulate::names::AxisDirection, 3);
    const std::vector<double> phiRange = Field(frame, "PhiRange", 2), heightRange = Field(frame, "HeightRange", 2);
    // The projection's frame (vtkCylindricalProjection): e2 towards the camera, e1 = axis x e2.
    const Eigen::Vector3d axis = Eigen::Vector3d(direction[0], direction[1], direction[2]).normalized();
    const Eigen::Vector3d e2 = (Eigen::Vector3d(0, 0, -1) - axis * (-axis.z())).normalized();
    const Eigen::Vector3d e1 = axis.cross(e2);
    const Eigen::Vector3d o(origin[0], origin[1], origin[2]);
    const double phiStep = (phiRange[1] - phiRange[0]) / (m.Width - 1), heightStep = (heightRange[1] - heightRange[0]) / (m.Height - 1);
    // The frame's r and g at the flowed positions, and the reference's r there
    // for the cells the frame does not cover.
    const articulate::FlowMap sampled = articulate::WarpBack(m, flow);
    const articulate::FlowMap fallback = articulate::WarpBack(ref, flow);
    const int w = ref.Width, h = ref.Height;
    std::vector<vtkIdType> vertex(static_cast<std::size_t>(w) * h, -1);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    vtkNew<vtkFloatArray> texture;
    texture->SetName(articulate::names::Texture);
    vtkNew<vtkUnsignedCharArray> valid;
    valid->SetName(articulate::names::Valid);
    vtkNew<vtkIntArray> cell;
    cell->SetName("ReferenceCell");
    long covered = 0;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const std::size_t c = static_cast<std::size_t>(j) * w + i;
        if (!(ref.Valid.empty() || ref.Valid[c]))
        {
          continue;
        }
        const bool ok = sampled.Valid[c] != 0;
        const double r = ok ? sampled.Channels[0][c] : (fallback.Valid[c] ? fallback.Channels[0][c] : ref.Channels[0][c]);
        const double phi = phiRange[0] + (i + flow.U[c]) * phiStep, height = heightRange[0] + (j + flow.V[c]) * heightStep;
        const Eigen::Vector3d p = o + height * axis + r * (std::cos(phi) * e2 + std::sin(phi) * e1);
        vertex[c] = points->InsertNextPoint(p.x(), p.y(), p.z());
        texture->InsertNextValue(ok ? sampled.Channels[1][c] : 0.0f);
        valid->InsertNextValue(ok ? 1 : 0);
        cell->InsertNextValue(static_cast<int>(c));
        covered += ok;
      }
    }
    vtkNew<vtkCellArray> triangles;
    for (int j = 0; j + 1 < h; ++j)
    {
      for (int i = 0; i + 1 < w; ++i)
      {
        const std::size_t c = static_cast<std::size_t>(j) * w + i;
        const vtkIdType a = vertex[c], b = vertex[c + 1], d = vertex[c + w], e = vertex[c + w + 1];
        if (a >= 0 && b >= 0 && d >= 0 && e >= 0)
        {
          const vtkIdType t1[3] = { a, b, e }, t2[3] = { a, e, d };
          triangles->InsertNextCell(3, t1);
          triangles->InsertNextCell(3, t2);
        }
      }
    }
    output->Initialize();
    output->SetPoints(points);
    output->SetPolys(triangles);
    output->GetPointData()->AddArray(texture);
    output->GetPointData()->AddArray(valid);
    output->GetPointData()->AddArray(cell);
    output->GetPointData()->SetActiveScalars(articulate::names::Texture);
    vtkNew<vtkDoubleArray> fraction;
    fraction->SetName("ValidFraction");
    fraction->InsertNextValue(points->GetNumberOfPoints() ? static_cast<double>(covered) / points->GetNumberOfPoints() : 0.0);
    output->GetFieldData()->AddArray(fraction);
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

void vtkCorrespondenceResampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
