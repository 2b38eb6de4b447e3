#include "vtkPhaseShiftReader.h"

#include "vtkArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkScannerCalibration.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredLightDecoding.h"
#include "vtkUnsignedCharArray.h"

#include <fstream>

vtkStandardNewMacro(vtkPhaseShiftReader);

vtkPhaseShiftReader::vtkPhaseShiftReader()
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
std::string Folder(const std::string& file)
{
  const std::size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
}

// One grey image; its size and bit depth.
std::vector<float> ReadGrey(const std::string& file, int& width, int& height, int& bits)
{
  if (!std::ifstream(file))
  {
    throw std::runtime_error(file + ": cannot open the image (missing from the stack?)");
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(file.c_str()))
  {
    throw std::runtime_error(file + ": not a PNG image");
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    throw std::runtime_error(file + ": no pixels");
  }
  width = image->GetDimensions()[0];
  height = image->GetDimensions()[1];
  bits = scalars->GetDataTypeSize() * 8;
  const int components = std::min(3, scalars->GetNumberOfComponents());
  std::vector<float> grey(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
  for (vtkIdType k = 0; k < scalars->GetNumberOfTuples(); ++k)
  {
    double sum = 0.0;
    for (int c = 0; c < components; ++c)
    {
      sum += scalars->GetComponent(k, c);
    }
    grey[static_cast<std::size_t>(k)] = static_cast<float>(sum / components);
  }
  return grey;
}
} // namespace

int vtkPhaseShiftReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  try
  {
    const auto description = articulate::ReadPatternDescription(this->DescriptionFileName);
    const std::string folder = this->Directory.empty() ? Folder(this->DescriptionFileName) : this->Directory;
    std::vector<std::vector<float>> images;
    int width = 0, height = 0, bits = 0;
    for (std::size_t i = 0; i < description.Images.size(); ++i)
    {
      const std::string file = folder + "/" + description.Images[i].File;
      int w, h, b;
      images.push_back(ReadGrey(file, w, h, b));
      if (i == 0)
      {
        width = w;
        height = h;
        bits = b;
      }
      else if (w != width || h != height)
      {
        throw std::runtime_error(file + ": " + std::to_string(w) + "x" + std::to_string(h) +
          ", the stack's images are " + std::to_string(width) + "x" + std::to_string(height));
      }
      else if (b != bits)
      {
        throw std::runtime_error(file + ": " + std::to_string(b) + "-bit, the stack's images are " + std::to_string(bits) + "-bit");
      }
      this->UpdateProgress(0.8 * (i + 1.0) / description.Images.size());
    }
    articulate::DecodeOptions options;
    options.MinimumModulation = this->MinimumModulation;
    options.MinimumGrayContrast = this->MinimumGrayContrast;
    const auto decoded = articulate::DecodeStack(description, images, width, height, options);
    output->Initialize();
    output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
    auto add = [output](const char* name, const auto& values, auto array) {
      array->SetName(name);
      array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
      std::copy(values.begin(), values.end(), array->GetPointer(0));
      output->GetPointData()->AddArray(array);
    };
    add(articulate::names::Texture, decoded.Texture, vtkSmartPointer<vtkFloatArray>::New());
    std::vector<std::uint8_t> valid(decoded.Texture.size(), 1);
    const char* coordinateNames[2] = { "ProjectorX", "ProjectorY" };
    const char* validNames[2] = { "ValidX", "ValidY" };
    bool phaseDone = false;
    std::vector<float> modulation(decoded.Texture.size(), 1e30f);
    for (int axis = 0; axis < 2; ++axis)
    {
      if (!decoded.HasAxis[axis])
      {
        continue;
      }
      add(coordinateNames[axis], decoded.Coordinate[axis], vtkSmartPointer<vtkFloatArray>::New());
      add(validNames[axis], decoded.Valid[axis], vtkSmartPointer<vtkUnsignedCharArray>::New());
      for (std::size_t k = 0; k < valid.size(); ++k)
      {
        valid[k] = valid[k] && decoded.Valid[axis][k];
        modulation[k] = std::min(modulation[k], decoded.Modulation[axis][k]);
      }
      if (!phaseDone)
      {
        add(articulate::names::Phase, decoded.Phase[axis], vtkSmartPointer<vtkFloatArray>::New());
        phaseDone = true;
      }
    }
    if (!this->CalibrationFileName.empty())
    {
      vtkNew<vtkScannerCalibration> calibration;
      if (!calibration->Read(this->CalibrationFileName))
      {
        throw std::runtime_error(calibration->GetErrorMessage());
      }
      articulate::TriangulationGeometry g;
      for (int k = 0; k < 2; ++k)
      {
        g.CameraF[k] = calibration->GetCameraFocalLength()[k];
        g.CameraC[k] = calibration->GetCameraPrincipalPoint()[k];
        g.ProjectorF[k] = calibration->GetProjectorFocalLength()[k];
        g.ProjectorC[k] = calibration->GetProjectorPrincipalPoint()[k];
      }
      std::copy_n(calibration->GetCameraDistortion(), 5, g.CameraDistortion);
      g.CodedAxis = calibration->GetCodedAxis();
      std::copy_n(calibration->GetProjectorRotation(), 9, g.R);
      std::copy_n(calibration->GetProjectorTranslation(), 3, g.T);
      try
      {
        articulate::CheckTriangulationGeometry(g);
      }
      catch (const std::exception& e)
      {
        throw std::runtime_error(this->CalibrationFileName + ": " + e.what());
      }
      if (!decoded.HasAxis[g.CodedAxis])
      {
        throw std::runtime_error(this->CalibrationFileName + ": the calibration's coded axis (" +
          std::string(g.CodedAxis == 0 ? "x" : "y") + ") is not coded by the patterns");
      }
      if (calibration->GetCameraSize()[0] != width || calibration->GetCameraSize()[1] != height)
      {
        throw std::runtime_error(this->CalibrationFileName + ": a camera of " +
          std::to_string(calibration->GetCameraSize()[0]) + "x" + std::to_string(calibration->GetCameraSize()[1]) +
          ", the images are " + std::to_string(width) + "x" + std::to_string(height));
      }
      std::vector<float> coordinates(3 * valid.size(), 0.0f);
      for (int j = 0; j < height; ++j)
      {
        for (int i = 0; i < width; ++i)
        {
          // Upright storage: VTK row j is camera image row height - 1 - j.
          const std::size_t k = static_cast<std::size_t>(j) * width + i;
          double p[3];
          if (valid[k] &&
            articulate::TriangulatePixel(g, i, height - 1 - j, decoded.Coordinate[g.CodedAxis][k], p))
          {
            std::copy(p, p + 3, coordinates.begin() + static_cast<long>(3 * k));
          }
          else
          {
            valid[k] = 0;
          }
        }
      }
      auto array = vtkSmartPointer<vtkFloatArray>::New();
      array->SetNumberOfComponents(3);
      array->SetName(articulate::names::Coordinates);
      array->SetNumberOfTuples(static_cast<vtkIdType>(valid.size()));
      std::copy(coordinates.begin(), coordinates.end(), array->GetPointer(0));
      output->GetPointData()->AddArray(array);
    }
    add(articulate::names::Valid, valid, vtkSmartPointer<vtkUnsignedCharArray>::New());
    add(articulate::names::Modulation, modulation, vtkSmartPointer<vtkFloatArray>::New());
    output->GetPointData()->SetActiveScalars(articulate::names::Texture);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    output->Initialize();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPhaseShiftReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DescriptionFileName: " << this->DescriptionFileName << "\n";
  os << indent << "Directory: " << this->Directory << "\n";
  os << indent << "CalibrationFileName: " << this->CalibrationFileName << "\n";
  os << indent << "MinimumModulation: " << this->MinimumModulation << "\n";
  os << indent << "MinimumGrayContrast: " << this->MinimumGrayContrast << "\n";
}
