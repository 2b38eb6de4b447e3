#include "vtkCylindricalProjection.h"

#include "ArticulateArrayNames.h"
#include "ScanFrameArrays.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

vtkStandardNewMacro(vtkCylindricalProjection);

int vtkCylindricalProjection::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int extent[6] = { 0, this->MapSize[0] - 1, 0, this->MapSize[1] - 1, 0, 0 };
  outputVector->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkCylindricalProjection::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole scan frame, whatever part of the map is asked for.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

int vtkCylindricalProjection::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  try
  {
    if (this->MapSize[0] < 2 || this->MapSize[1] < 2 || !(this->PhiRange[1] > this->PhiRange[0]))
    {
      throw std::runtime_error("the map needs at least 2 x 2 cells and a phi range of positive width");
    }
    articulate::ScanFrameArrays a;
    a.Read(input);
    const int w = a.Width, h = a.Height;
    const std::size_t n = a.Valid.size();
    Eigen::Vector3d axis(this->AxisDirection[0], this->AxisDirection[1], this->AxisDirection[2]);
    if (axis.norm() < 1e-12)
    {
      throw std::runtime_error("AxisDirection is zero");
    }
    axis.normalize();
    // e2 points from the axis towards the camera (-z, made perpendicular to
    // the axis); e1 = e2 x axis completes the frame: phi = atan2(d.e1, d.e2).
    Eigen::Vector3d e2 = Eigen::Vector3d(0, 0, -1) - axis * (-axis.z());
    if (e2.norm() < 1e-6)
    {
      throw std::runtime_error("AxisDirection points at the camera: no side to look from");
    }
    e2.normalize();
    const Eigen::Vector3d e1 = axis.cross(e2); // to the camera's right where the axis is up
    Eigen::Vector3d origin(this->AxisOrigin[0], this->AxisOrigin[1], this->AxisOrigin[2]);
    std::vector<std::size_t> seen;
    for (std::size_t k = 0; k < n; ++k)
    {
      if (a.Valid[k])
      {
        seen.push_back(k);
      }
    }
    if (seen.size() < 10)
    {
      throw std::runtime_error("the scan frame has " + std::to_string(seen.size()) + " valid pixels: nothing to project");
    }
    if (this->AutomaticAxis)
    {
      // Kasa's circle fit in the plane across the axis: u^2 + v^2 + A u + B v + C = 0.
      Eigen::MatrixXd m(static_cast<Eigen::Index>(seen.size()), 3);
      Eigen::VectorXd rhs(static_cast<Eigen::Index>(seen.size()));
      for (std::size_t q = 0; q < seen.size(); ++q)
      {
        const std::size_t k = seen[q];
        const Eigen::Vector3d p(a.X[k], a.Y[k], a.Z[k]);
        const double u = p.dot(e1), v = p.dot(e2);
        m.row(static_cast<Eigen::Index>(q)) << u, v, 1.0;
        rhs(static_cast<Eigen::Index>(q)) = -(u * u + v * v);
      }
      const Eigen::Vector3d abc = m.colPivHouseholderQr().solve(rhs);
      origin = (-abc(0) / 2) * e1 + (-abc(1) / 2) * e2;
    }
    // Heights: given, or 240 mm around the median.
    double h0 = this->HeightRange[0], h1 = this->HeightRange[1];
    if (!(h1 > h0))
    {
      std::vector<double> heights;
      for (std::size_t k : seen)
      {
        heights.push_back((Eigen::Vector3d(a.X[k], a.Y[k], a.Z[k]) - origin).dot(axis));
      }
      std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
      h0 = heights[heights.size() / 2] - 120.0;
      h1 = h0 + 240.0;
    }
    const int mw = this->MapSize[0], mh = this->MapSize[1];
    const double phiScale = (mw - 1) / (this->PhiRange[1] - this->PhiRange[0]);
    const double hScale = (mh - 1) / (h1 - h0);
    // Every valid pixel in map coordinates (column, row) with its radius.
    std::vector<double> mu(n), mv(n), radius(n);
    for (std::size_t k : seen)
    {
      const Eigen::Vector3d d = Eigen::Vector3d(a.X[k], a.Y[k], a.Z[k]) - origin;
      const double height = d.dot(axis);
      const Eigen::Vector3d across = d - height * axis;
      mu[k] = (std::atan2(across.dot(e1), across.dot(e2)) - this->PhiRange[0]) * phiScale;
      mv[k] = (height - h0) * hScale;
      radius[k] = across.norm();
    }
    const std::size_t cells = static_cast<std::size_t>(mw) * mh;
    std::vector<float> r(cells, 0.0f), g(cells, 0.0f), su(cells, -1.0f), sv(cells, -1.0f);
    std::vector<std::uint8_t> valid(cells, 0);
    auto triangle = [&](std::size_t k0, std::size_t k1, std::size_t k2) {
      const double u[3] = { mu[k0], mu[k1], mu[k2] }, v[3] = { mv[k0], mv[k1], mv[k2] };
      const double area = (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]);
      // Wider than a tenth of the map: a triangle across the seam of phi.
      if (std::abs(area) < 1e-12 || std::max({ u[0], u[1], u[2] }) - std::min({ u[0], u[1], u[2] }) > mw / 10.0)
      {
        return;
      }
      const int c0 = std::max(0, static_cast<int>(std::ceil(std::min({ u[0], u[1], u[2] }))));
      const int c1 = std::min(mw - 1, static_cast<int>(std::floor(std::max({ u[0], u[1], u[2] }))));
      const int r0 = std::max(0, static_cast<int>(std::ceil(std::min({ v[0], v[1], v[2] }))));
      const int r1 = std::min(mh - 1, static_cast<int>(std::floor(std::max({ v[0], v[1], v[2] }))));
      for (int row = r0; row <= r1; ++row)
      {
        for (int col = c0; col <= c1; ++col)
        {
          const double b1 = ((col - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (row - v[0])) / area;
          const double b2 = ((u[1] - u[0]) * (row - v[0]) - (col - u[0]) * (v[1] - v[0])) / area;
          const double b0 = 1 - b1 - b2;
          if (b0 < -1e-9 || b1 < -1e-9 || b2 < -1e-9)
          {
            continue;
          }
          const std::size_t c = static_cast<std::size_t>(row) * mw + col;
          const double rr = b0 * radius[k0] + b1 * radius[k1] + b2 * radius[k2];
          if (valid[c] && rr <= r[c])
          {
            continue; // the outermost surface wins
          }
          valid[c] = 1;
          r[c] = static_cast<float>(rr);
          g[c] = static_cast<float>(b0 * a.Texture[k0] + b1 * a.Texture[k1] + b2 * a.Texture[k2]);
          su[c] = static_cast<float>(b0 * (k0 % w) + b1 * (k1 % w) + b2 * (k2 % w));
          sv[c] = static_cast<float>(b0 * (k0 / w) + b1 * (k1 / w) + b2 * (k2 / w));
        }
      }
    };
    for (int j = 0; j + 1 < h; ++j)
    {
      for (int i = 0; i + 1 < w; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        if (a.Valid[k] && a.Valid[k + 1] && a.Valid[k + w] && a.Valid[k + w + 1])
        {
          triangle(k, k + 1, k + w + 1);
          triangle(k, k + w + 1, k + w);
        }
      }
    }
    output->Initialize();
    output->SetExtent(0, mw - 1, 0, mh - 1, 0, 0);
    auto addFloat = [output](const char* name, const std::vector<float>& values, int components) {
      vtkNew<vtkFloatArray> array;
      array->SetName(name);
      array->SetNumberOfComponents(components);
      array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
      std::copy(values.begin(), values.end(), array->GetPointer(0));
      output->GetPointData()->AddArray(array);
    };
    addFloat("Radius", r, 1);
    addFloat(articulate::names::Texture, g, 1);
    std::vector<float> pixel(2 * cells);
    for (std::size_t c = 0; c < cells; ++c)
    {
      pixel[2 * c] = su[c];
      pixel[2 * c + 1] = sv[c];
    }
    addFloat("ScanPixel", pixel, 2);
    vtkNew<vtkUnsignedCharArray> ok;
    ok->SetName(articulate::names::Valid);
    ok->SetNumberOfTuples(static_cast<vtkIdType>(cells));
    std::copy(valid.begin(), valid.end(), ok->GetPointer(0));
    output->GetPointData()->AddArray(ok);
    output->GetPointData()->SetActiveScalars("Radius");
    auto addField = [output](const char* name, std::initializer_list<double> values) {
      vtkNew<vtkDoubleArray> array;
      array->SetName(name);
      for (double x : values)
      {
        array->InsertNextValue(x);
      }
      output->GetFieldData()->AddArray(array);
    };
    addField(articulate::names::AxisOrigin, { origin.x(), origin.y(), origin.z() });
    addField(articulate::names::AxisDirection, { axis.x(), axis.y(), axis.z() });
    addField("PhiRange", { this->PhiRange[0], this->PhiRange[1] });
    addField("HeightRange", { h0, h1 });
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

void vtkCylindricalProjection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MapSize: " << this->MapSize[0] << " " << this->MapSize[1] << "\n";
  os << indent << "PhiRange: " << this->PhiRange[0] << " " << this->PhiRange[1] << "\n";
  os << indent << "HeightRange: " << this->HeightRange[0] << " " << this->HeightRange[1] << "\n";
  os << indent << "AxisOrigin: " << this->AxisOrigin[0] << " " << this->AxisOrigin[1] << " " << this->AxisOrigin[2] << "\n";
  os << indent << "AxisDirection: " << this->AxisDirection[0] << " " << this->AxisDirection[1] << " "
     << this->AxisDirection[2] << "\n";
  os << indent << "AutomaticAxis: " << this->AutomaticAxis << "\n";
}
