#include "vtkScannerCalibration.h"

#include "ArticulateJSON.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkScannerCalibration);

namespace
{
constexpr const char* FormatName = "articulate-calibration";
constexpr int FormatVersion = 1;
} // namespace

bool vtkScannerCalibration::Read(const std::string& fileName)
{
  using articulate::json::Object;
  vtkNew<vtkScannerCalibration> c; // parse into a copy: unchanged on failure
  try
  {
    const auto value = articulate::json::ReadFile(fileName);
    Object root(value, fileName, "");
    root.FormatVersion(FormatName, FormatVersion);
    c->Units = root.String("units", "mm");
    const Object camera = root.Child("camera");
    c->CameraSize[0] = camera.Bounded("width", 1, articulate::json::MaximumImageSide);
    c->CameraSize[1] = camera.Bounded("height", 1, articulate::json::MaximumImageSide);
    c->CameraFocalLength[0] = camera.Number("fx");
    c->CameraFocalLength[1] = camera.Number("fy");
    c->CameraPrincipalPoint[0] = camera.Number("cx");
    c->CameraPrincipalPoint[1] = camera.Number("cy");
    if (camera.Has("distortion"))
    {
      const auto d = camera.Numbers("distortion", 5);
      std::copy(d.begin(), d.end(), c->CameraDistortion);
    }
    const Object projector = root.Child("projector");
    c->ProjectorSize[0] = projector.Bounded("width", 1, articulate::json::MaximumImageSide);
    c->ProjectorSize[1] = projector.Bounded("height", 1, articulate::json::MaximumImageSide);
    c->ProjectorFocalLength[0] = projector.Number("fx");
    c->ProjectorFocalLength[1] = projector.Number("fy");
    c->ProjectorPrincipalPoint[0] = projector.Number("cx");
    c->ProjectorPrincipalPoint[1] = projector.Number("cy");
    const std::string axis = projector.String("coded_axis", "x");
    if (axis != "x" && axis != "y")
    {
      projector.Fail("coded_axis", "must be \"x\" or \"y\", not \"" + axis + "\"");
    }
    c->CodedAxis = axis == "x" ? CODED_X : CODED_Y;
    const Object pose = root.Child("projector_pose");
    const auto r = pose.Numbers("rotation", 9);
    const auto t = pose.Numbers("translation", 3);
    std::copy(r.begin(), r.end(), c->ProjectorRotation);
    std::copy(t.begin(), t.end(), c->ProjectorTranslation);
    if (!c->Validate())
    {
      throw std::runtime_error(fileName + ": " + c->ErrorMessage);
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  std::copy_n(c->CameraSize, 2, this->CameraSize);
  std::copy_n(c->CameraFocalLength, 2, this->CameraFocalLength);
  std::copy_n(c->CameraPrincipalPoint, 2, this->CameraPrincipalPoint);
  std::copy_n(c->CameraDistortion, 5, this->CameraDistortion);
  std::copy_n(c->ProjectorSize, 2, this->ProjectorSize);
  std::copy_n(c->ProjectorFocalLength, 2, this->ProjectorFocalLength);
  std::copy_n(c->ProjectorPrincipalPoint, 2, this->ProjectorPrincipalPoint);
  std::copy_n(c->ProjectorRotation, 9, this->ProjectorRotation);
  std::copy_n(c->ProjectorTranslation, 3, this->ProjectorTranslation);
  this->CodedAxis = c->CodedAxis;
  this->Units = c->Units;
  this->ErrorMessage.clear();
  this->Modified();
  return true;
}

bool vtkScannerCalibration::Write(const std::string& fileName)
{
  using Value = articulate::json::Value;
  if (!this->Validate())
  {
    this->ErrorMessage = fileName + ": " + this->ErrorMessage;
    return false;
  }
  Value root;
  root["format"] = FormatName;
  root["version"] = FormatVersion;
  root["units"] = this->Units;
  root["camera"] = { { "width", this->CameraSize[0] }, { "height", this->CameraSize[1] },
    { "fx", this->CameraFocalLength[0] }, { "fy", this->CameraFocalLength[1] },
    { "cx", this->CameraPrincipalPoint[0] }, { "cy", this->CameraPrincipalPoint[1] },
    { "distortion", std::vector<double>(this->CameraDistortion, this->CameraDistortion + 5) } };
  root["projector"] = { { "width", this->ProjectorSize[0] }, { "height", this->ProjectorSize[1] },
    { "fx", this->ProjectorFocalLength[0] }, { "fy", this->ProjectorFocalLength[1] },
    { "cx", this->ProjectorPrincipalPoint[0] }, { "cy", this->ProjectorPrincipalPoint[1] },
    { "coded_axis", this->CodedAxis == CODED_X ? "x" : "y" } };
  root["projector_pose"] = {
    { "rotation", std::vector<double>(this->ProjectorRotation, this->ProjectorRotation + 9) },
    { "translation", std::vector<double>(this->ProjectorTranslation, this->ProjectorTranslation + 3) }
  };
  try
  {
    articulate::json::WriteFile(fileName, root);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  this->ErrorMessage.clear();
  return true;
}

bool vtkScannerCalibration::Validate()
{
  auto fail = [this](const std::string& reason) {
    this->ErrorMessage = reason;
    return false;
  };
  if (this->CameraSize[0] < 1 || this->CameraSize[1] < 1 || this->ProjectorSize[0] < 1 ||
    this->ProjectorSize[1] < 1)
  {
    return fail("camera and projector sizes must be positive");
  }
  if (!(this->CameraFocalLength[0] > 0 && this->CameraFocalLength[1] > 0 &&
        this->ProjectorFocalLength[0] > 0 && this->ProjectorFocalLength[1] > 0))
  {
    return fail("focal lengths must be positive");
  }
  const double* r = this->ProjectorRotation;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        dot += r[3 * i + k] * r[3 * j + k];
      }
      if (std::abs(dot - (i == j ? 1.0 : 0.0)) > 1e-6)
      {
        return fail("projector_pose.rotation is not orthonormal");
      }
    }
  }
  const double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
    r[2] * (r[3] * r[7] - r[4] * r[6]);
  if (std::abs(det - 1.0) > 1e-6)
  {
    return fail("projector_pose.rotation is a reflection (determinant -1)");
  }
  this->ErrorMessage.clear();
  return true;
}

void vtkScannerCalibration::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraSize: " << this->CameraSize[0] << " " << this->CameraSize[1] << "\n";
  os << indent << "CameraFocalLength: " << this->CameraFocalLength[0] << " "
     << this->CameraFocalLength[1] << "\n";
  os << indent << "CameraPrincipalPoint: " << this->CameraPrincipalPoint[0] << " "
     << this->CameraPrincipalPoint[1] << "\n";
  os << indent << "ProjectorSize: " << this->ProjectorSize[0] << " " << this->ProjectorSize[1] << "\n";
  os << indent << "ProjectorFocalLength: " << this->ProjectorFocalLength[0] << " "
     << this->ProjectorFocalLength[1] << "\n";
  os << indent << "CodedAxis: " << (this->CodedAxis == CODED_X ? "x" : "y") << "\n";
  os << indent << "ProjectorTranslation: " << this->ProjectorTranslation[0] << " "
     << this->ProjectorTranslation[1] << " " << this->ProjectorTranslation[2] << "\n";
  os << indent << "Units: " << this->Units << "\n";
}
