#include "vtkRigidHeadAlignment.h"

#include "AbsoluteOrientation.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTSV.h"
#include "MarkerTable.h"
#include "PhonemeSegmentFormats.h"
#include "RigidHeadAlignmentICP.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkRigidHeadAlignment);

vtkRigidHeadAlignment::vtkRigidHeadAlignment()
{
  this->SetNumberOfInputPorts(4);
}

int vtkRigidHeadAlignment::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  if (port >= 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  }
  if (port >= 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
// Every other valid point of a scan within `radius` of one of the markers,
// with its normal from the scan grid's neighbours, moved by the 3 x 4 matrix
// M (nullptr: as they are).
std::vector<std::array<float, 6>> PointsNear(vtkImageData* scan, const std::map<int, std::vector<double>>& markers,
  double radius, const double* M)
{
  vtkDataArray* xyz = scan->GetPointData()->GetArray(articulate::names::Coordinates);
  vtkDataArray* valid = scan->GetPointData()->GetArray(articulate::names::Valid);
  std::vector<std::array<float, 6>> points;
  if (!xyz)
  {
    return points;
  }
  const int w = scan->GetDimensions()[0], h = scan->GetDimensions()[1];
  auto ok = [&](int i, int j) { return i >= 0 && j >= 0 && i < w && j < h && (!valid || valid->GetTuple1(static_cast<vtkIdType>(j) * w + i)); };
  const double r2 = radius * radius;
  for (int j = 1; j + 1 < h; j += 2)
  {
    for (int i = 1; i + 1 < w; i += 2)
    {
      if (!(ok(i, j) && ok(i - 1, j) && ok(i + 1, j) && ok(i, j - 1) && ok(i, j + 1)))
      {
        continue;
      }
      const vtkIdType k = static_cast<vtkIdType>(j) * w + i;
      double p[3];
      xyz->GetTuple(k, p);
      bool near = false;
      for (const auto& m : markers)
      {
        const double dx = p[0] - m.second[0], dy = p[1] - m.second[1], dz = p[2] - m.second[2];
        if (dx * dx + dy * dy + dz * dz < r2)
        {
          near = true;
          break;
        }
      }
      if (!near)
      {
        continue;
      }
      double l[3], r[3], d[3], u[3];
      xyz->GetTuple(k - 1, l);
      xyz->GetTuple(k + 1, r);
      xyz->GetTuple(k - w, d);
      xyz->GetTuple(k + w, u);
      const Eigen::Vector3d n = (Eigen::Vector3d(r[0] - l[0], r[1] - l[1], r[2] - l[2]))
                                  .cross(Eigen::Vector3d(u[0] - d[0], u[1] - d[1], u[2] - d[2]));
      if (n.norm() < 1e-12)
      {
        continue;
      }
      Eigen::Vector3d q(p[0], p[1], p[2]), normal = n.normalized();
      if (M)
      {
        Eigen::Matrix3d A;
        A << M[0], M[1], M[2], M[4], M[5], M[6], M[8], M[9], M[10];
        q = A * q + Eigen::Vector3d(M[3], M[7], M[11]);
        normal = (A * normal).normalized();
      }
      points.push_back({ static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
        static_cast<float>(normal.x()), static_cast<float>(normal.y()), static_cast<float>(normal.z()) });
    }
  }
  return points;
}

} // namespace

int vtkRigidHeadAlignment::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->ErrorMessage.clear();
  try
  {
    vtkDataArray* coordinates = input ? input->GetPointData()->GetArray(articulate::names::Coordinates) : nullptr;
    if (!coordinates || coordinates->GetNumberOfComponents() != 3)
    {
      throw std::runtime_error("the input is not a scan frame (no Coordinates)");
    }
    // The markers: the tables on ports 2 and 3, else the files (read once).
    if (this->TablesTime != this->GetMTime())
    {
      this->Tables.clear(); // a file name changed: read again
      this->TablesTime = this->GetMTime();
    }
    articulate::RigidMarkerPositions fromPorts[2];
    const articulate::RigidMarkerPositions* tables[2] = { nullptr, nullptr };
    const std::string* files[2] = { &this->MarkersFileName, &this->ReferenceMarkersFileName };
    std::string sources[2];
    for (int t = 0; t < 2; ++t)
    {
      if (vtkTable* table = vtkTable::GetData(inputVector[2 + t], 0))
      {
        try
        {
          fromPorts[t] = articulate::RigidMarkersOf(table);
        }
        catch (const std::exception& e)
        {
          throw std::runtime_error(std::string(t ? "the reference markers (port 3): " : "the markers (port 2): ") + e.what());
        }
        tables[t] = &fromPorts[t];
        sources[t] = t ? "the reference markers" : "the markers";
        continue;
      }
      if (files[t]->empty())
      {
        throw std::runtime_error("the markers and the reference's markers are both needed (ports 2 and 3, or "
                                 "MarkersFileName and ReferenceMarkersFileName)");
      }
      if (!this->Tables.count(*files[t]))
      {
        this->Tables[*files[t]] = articulate::ReadRigidMarkers(*files[t]);
      }
      tables[t] = &this->Tables[*files[t]];
      sources[t] = *files[t];
    }
    int frame = 0;
    if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      frame = static_cast<int>(std::lround(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) * this->FrameRate));
    }
    const auto& mine = *tables[0];
    const auto& reference = *tables[1];
    const auto here = mine.find(frame);
    const auto there = reference.find(this->ReferenceFrame);
    if (here == mine.end() || there == reference.end())
    {
      throw std::runtime_error(here == mine.end() ? sources[0] + ": no rigid markers for frame " + std::to_string(frame)
                                                  : sources[1] + ": no rigid markers for frame " + std::to_string(this->ReferenceFrame));
    }
    std::vector<std::array<double, 3>> from, to;
    for (const auto& m : here->second)
    {
      const auto other = there->second.find(m.first);
      if (other != there->second.end())
      {
        from.push_back({ m.second[0], m.second[1], m.second[2] });
        to.push_back({ other->second[0], other->second[1], other->second[2] });
      }
    }
    if (from.size() < 3)
    {
      throw std::runtime_error("frame " + std::to_string(frame) + ": " + std::to_string(from.size()) +
        " rigid markers in common with the reference, absolute orientation needs 3");
    }
    auto similarity = articulate::AbsoluteOrientation(from, to, this->EstimateScale);
    double fitness = -1.0;
    if (this->RefineWithICP)
    {
      vtkImageData* referenceScan = vtkImageData::GetData(inputVector[1], 0);
      if (!referenceScan)
      {
        throw std::runtime_error("RefineWithICP needs the reference frame's scan on port 1 (SetReferenceScanConnection)");
      }
      const auto source = PointsNear(input, here->second, this->RigidRegionRadius, similarity.Matrix);
      const auto target = PointsNear(referenceScan, there->second, this->RigidRegionRadius, nullptr);
      const std::array<double, 16> delta =
        articulate::RefineByICP(source, target, this->ICPIterations, this->ICPMaximumDistance, fitness);
      // The refinement after the markers' similarity: delta [sR | t].
      double refined[12];
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 4; ++c)
        {
          double v = c == 3 ? delta[static_cast<std::size_t>(4 * r + 3)] : 0.0;
          for (int k = 0; k < 3; ++k)
          {
            v += delta[static_cast<std::size_t>(4 * r + k)] * similarity.Matrix[4 * k + c];
          }
          refined[4 * r + c] = v;
        }
      }
      std::copy(refined, refined + 12, similarity.Matrix);
    }
    output->ShallowCopy(input);
    vtkNew<vtkDoubleArray> aligned;
    aligned->SetName(articulate::names::Coordinates);
    aligned->SetNumberOfComponents(3);
    aligned->SetNumberOfTuples(coordinates->GetNumberOfTuples());
    const double* M = similarity.Matrix;
    for (vtkIdType k = 0; k < coordinates->GetNumberOfTuples(); ++k)
    {
      double p[3], q[3];
      coordinates->GetTuple(k, p);
      for (int r = 0; r < 3; ++r)
      {
        q[r] = M[4 * r] * p[0] + M[4 * r + 1] * p[1] + M[4 * r + 2] * p[2] + M[4 * r + 3];
      }
      aligned->SetTuple(k, q);
    }
    output->GetPointData()->AddArray(aligned);
    vtkNew<vtkDoubleArray> matrix;
    matrix->SetName("RigidAlignment");
    for (int i = 0; i < 12; ++i)
    {
      matrix->InsertNextValue(M[i]);
    }
    output->GetFieldData()->AddArray(matrix);
    if (fitness >= 0)
    {
      vtkNew<vtkDoubleArray> value;
      value->SetName("AlignmentICPFitness");
      value->InsertNextValue(fitness);
      output->GetFieldData()->AddArray(value);
    }
    for (const auto& entry : { std::make_pair("AlignmentScale", similarity.Scale), std::make_pair("AlignmentResidual", similarity.Residual) })
    {
      vtkNew<vtkDoubleArray> value;
      value->SetName(entry.first);
      value->InsertNextValue(entry.second);
      output->GetFieldData()->AddArray(value);
    }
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

void vtkRigidHeadAlignment::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MarkersFileName: " << this->MarkersFileName << "\n";
  os << indent << "ReferenceMarkersFileName: " << this->ReferenceMarkersFileName << "\n";
  os << indent << "ReferenceFrame: " << this->ReferenceFrame << "\n";
  os << indent << "EstimateScale: " << this->EstimateScale << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "RefineWithICP: " << this->RefineWithICP << " (radius " << this->RigidRegionRadius << " mm, "
     << this->ICPIterations << " iterations, " << this->ICPMaximumDistance << " mm)\n";
}
