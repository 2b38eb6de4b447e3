#include "vtkPhaseShiftReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateImageFiles.h"
#include "ArticulateNameIndex.h"
#include "ImageFile.h"
#include "StructuredLightDecoding.h"
#include "vtkDataArray.h"
#include "vtkDirectory.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkScannerCalibration.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>

vtkStandardNewMacro(vtkPhaseShiftReader);

namespace
{
// Fringe sets disagreeing at more of the pixels than this are worth a warning
// (consistent sets disagree only in the coarse set's noise: 1.2 % on the
// kamino410 capture's finest pair).
constexpr double DisagreementWarning = 0.05;
// The thresholds where neither the reader nor the description gives one, in
// 8-bit grey levels: above the camera noise of the fringe amplitude and of a
// Gray bit's difference to its inverse.
constexpr double DefaultMinimumModulation = 3.0;
constexpr double DefaultMinimumGrayContrast = 5.0;
}

vtkPhaseShiftReader::vtkPhaseShiftReader()
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
// A share as a percentage with one decimal, for the warnings.
std::string Percent(double share)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", 100.0 * share);
  return text;
}

std::string Folder(const std::string& file)
{
  const std::size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
}

// One image as the decoder's grey values (channel: vtkPhaseShiftReader's
// Channel); its size and bit depth. Grey, grey + alpha, RGB and RGBA: the
// alpha channel (the last of 2 or 4) is never counted.
std::vector<float> ReadGrey(const std::string& file, int channel, int& width, int& height, int& bits)
{
  if (!std::ifstream(file))
  {
    throw std::runtime_error(file + ": cannot open the image (missing from the stack?)");
  }
  vtkSmartPointer<vtkImageData> image = articulate::ReadImageFile(file);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    throw std::runtime_error(file + ": no pixels");
  }
  width = image->GetDimensions()[0];
  height = image->GetDimensions()[1];
  bits = scalars->GetDataTypeSize() * 8;
  const bool colour = scalars->GetNumberOfComponents() >= 3;
  // ITU-R BT.601 luma weights.
  constexpr double Luma[3] = { 0.299, 0.587, 0.114 };
  std::vector<float> grey(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
  for (vtkIdType k = 0; k < scalars->GetNumberOfTuples(); ++k)
  {
    double value = scalars->GetComponent(k, 0);
    if (colour && channel == vtkPhaseShiftReader::LUMINANCE)
    {
      value = Luma[0] * scalars->GetComponent(k, 0) + Luma[1] * scalars->GetComponent(k, 1) +
        Luma[2] * scalars->GetComponent(k, 2);
    }
    else if (colour)
    {
      value = scalars->GetComponent(k, channel - vtkPhaseShiftReader::RED);
    }
    grey[static_cast<std::size_t>(k)] = static_cast<float>(value);
  }
  return grey;
}
// Images in the folder named like the description's own (the same text
// around the same number of digits) that it does not list: a stack of which
// the description takes a subset (a code-free decode of a coded capture's
// fringes), or a description that does not match its stack; said, not
// refused (the listed images are decoded). Other files (a colour photo,
// notes) are not the stack's.
std::string FindUnlistedImages(const articulate::PatternDescription& d, const std::string& folder)
{
  auto shape = [](const std::string& name) {
    const std::size_t first = name.find_first_of("0123456789");
    if (first == std::string::npos)
    {
      return std::string();
    }
    const std::size_t last = name.find_first_not_of("0123456789", first);
    return name.substr(0, first) + "#" + std::to_string((last == std::string::npos ? name.size() : last) - first) +
      "#" + (last == std::string::npos ? std::string() : name.substr(last));
  };
  std::set<std::string> listed, shapes;
  std::string first;
  long unlisted = 0;
  for (const auto& image : d.Images)
  {
    listed.insert(image.File);
    if (image.File.find('/') == std::string::npos)
    {
      shapes.insert(shape(image.File));
    }
  }
  shapes.erase(std::string());
  vtkNew<vtkDirectory> directory;
  if (shapes.empty() || !directory->Open(folder.c_str()))
  {
    return std::string();
  }
  for (vtkIdType i = 0; i < directory->GetNumberOfFiles(); ++i)
  {
    const std::string name = directory->GetFile(i);
    if (!listed.count(name) && shapes.count(shape(name)))
    {
      first = first.empty() ? name : std::min(first, name);
      ++unlisted;
    }
  }
  return unlisted == 0 ? std::string()
                       : folder + ": " + std::to_string(unlisted) + " image" + (unlisted == 1 ? "" : "s") +
      " named like the stack's but not in its description (" + first + (unlisted > 1 ? ", ..." : "") +
      "); decoding the " + std::to_string(d.Images.size()) + " it lists";
}
} // namespace

vtkPhaseShiftReader::~vtkPhaseShiftReader() = default;

int vtkPhaseShiftReader::GetNumberOfFrames() const
{
  return this->Description ? this->Description->GetNumberOfFrames() : 0;
}

int vtkPhaseShiftReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Description.reset();
  this->Geometry.reset();
  this->Last.reset();
  this->LastFrame = this->LastRequested = -1;
  this->DroppedFrames.clear();
  try
  {
    auto description =
      std::make_unique<articulate::PatternDescription>(articulate::ReadPatternDescription(this->DescriptionFileName));
    // The image size: the first image there is (a sequence may miss some).
    const std::string folder = this->Directory.empty() ? Folder(this->DescriptionFileName) : this->Directory;
    int size[2] = { 0, 0 };
    std::string firstFailure; // why the first image there is could not be read
    for (const auto& image : description->Images)
    {
      const std::string file = folder + "/" + image.File;
      if (std::ifstream(file))
      {
        try
        {
          const vtkSmartPointer<vtkImageData> first = articulate::ReadImageFile(file);
          size[0] = first->GetDimensions()[0];
          size[1] = first->GetDimensions()[1];
          break;
        }
        catch (const std::exception& e)
        {
          // The next image may be readable (a frame's images are checked when decoded).
          firstFailure = firstFailure.empty() ? e.what() : firstFailure;
        }
      }
    }
    if (size[0] < 1)
    {
      throw std::runtime_error(!firstFailure.empty()
          ? firstFailure + " (no image of the description can be read)"
          : folder + "/" + description->Images[0].File + ": cannot open the image (no image of the description can be read)");
    }
    this->UnlistedImages = FindUnlistedImages(*description, folder);
    if (!this->UnlistedImages.empty())
    {
      vtkWarningMacro(<< this->UnlistedImages);
    }
    if (!this->CalibrationFileName.empty())
    {
      vtkNew<vtkScannerCalibration> calibration;
      if (!calibration->Read(this->CalibrationFileName))
      {
        throw std::runtime_error(calibration->GetErrorMessage());
      }
      auto g = std::make_unique<articulate::TriangulationGeometry>();
      for (int k = 0; k < 2; ++k)
      {
        g->CameraF[k] = calibration->GetCameraFocalLength()[k];
        g->CameraC[k] = calibration->GetCameraPrincipalPoint()[k];
        g->ProjectorF[k] = calibration->GetProjectorFocalLength()[k];
        g->ProjectorC[k] = calibration->GetProjectorPrincipalPoint()[k];
      }
      std::copy_n(calibration->GetCameraDistortion(), 5, g->CameraDistortion);
      g->CodedAxis = calibration->GetCodedAxis();
      std::copy_n(calibration->GetProjectorRotation(), 9, g->R);
      std::copy_n(calibration->GetProjectorTranslation(), 3, g->T);
      try
      {
        articulate::CheckTriangulationGeometry(*g);
      }
      catch (const std::exception& e)
      {
        throw std::runtime_error(this->CalibrationFileName + ": " + e.what());
      }
      if (!description->Codes(g->CodedAxis))
      {
        throw std::runtime_error(this->CalibrationFileName + ": the calibration's coded axis (" +
          std::string(g->CodedAxis == 0 ? "x" : "y") + ") is not coded by the patterns");
      }
      if (calibration->GetCameraSize()[0] != size[0] || calibration->GetCameraSize()[1] != size[1])
      {
        throw std::runtime_error(this->CalibrationFileName + ": a camera of " +
          std::to_string(calibration->GetCameraSize()[0]) + "x" + std::to_string(calibration->GetCameraSize()[1]) +
          ", the images are " + std::to_string(size[0]) + "x" + std::to_string(size[1]));
      }
      this->Geometry = std::move(g);
    }
    this->Description = std::move(description);
    this->Width = size[0];
    this->Height = size[1];
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Width - 1, 0, this->Height - 1, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const int frames = this->Description->GetNumberOfFrames();
  info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (frames > 1)
  {
    std::vector<double> times(static_cast<std::size_t>(frames));
    for (int f = 0; f < frames; ++f)
    {
      times[static_cast<std::size_t>(f)] = f / this->FrameRate;
    }
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), frames);
    const double range[2] = { times.front(), times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

void vtkPhaseShiftReader::DecodeFrame(int f)
{
  const auto& description = *this->Description;
  auto decodeOne = [this, &description](int frame) {
    this->LastRequested = frame;
    this->LastDropReason.clear();
    std::vector<std::size_t> indices;
    const auto d = description.SelectFrame(frame, &indices);
    try
    {
      if (d.Images.empty())
      {
        throw std::runtime_error(this->DescriptionFileName + ": frame " + std::to_string(frame) + " has no image");
      }
      const std::string folder = this->Directory.empty() ? Folder(this->DescriptionFileName) : this->Directory;
      std::vector<std::vector<float>> images;
      int bits = 0;
      for (std::size_t i = 0; i < d.Images.size(); ++i)
      {
        const std::string file = folder + "/" + d.Images[i].File;
        int w, h, b;
        images.push_back(ReadGrey(file, this->Channel, w, h, b));
        if (w != this->Width || h != this->Height)
        {
          throw std::runtime_error(file + ": " + std::to_string(w) + "x" + std::to_string(h) +
            ", the stack's images are " + std::to_string(this->Width) + "x" + std::to_string(this->Height));
        }
        if (i > 0 && b != bits)
        {
          throw std::runtime_error(
            file + ": " + std::to_string(b) + "-bit, the stack's images are " + std::to_string(bits) + "-bit");
        }
        bits = b;
      }
      articulate::DecodeOptions options;
      // Thresholds in 8-bit grey levels, scaled to the images' full scale.
      const double fullScale = bits > 8 ? 65535.0 : 255.0;
      const double depthScale = fullScale / 255.0;
      // Each the reader's where set, else the description's, else the default.
      auto choose = [](double set, double described, double fallback) {
        return set >= 0 ? set : described >= 0 ? described : fallback;
      };
      this->UsedThresholds[0] = choose(this->MinimumModulation, d.MinimumModulation, DefaultMinimumModulation);
      this->UsedThresholds[1] = choose(this->MinimumGrayContrast, d.MinimumGrayContrast, DefaultMinimumGrayContrast);
      this->UsedThresholds[2] = choose(this->SaturationLevel, d.SaturationLevel, -1.0);
      options.MinimumModulation = this->UsedThresholds[0] * depthScale;
      options.MinimumGrayContrast = this->UsedThresholds[1] * depthScale;
      options.SaturationLevel = this->UsedThresholds[2] < 0 ? fullScale : this->UsedThresholds[2] * depthScale;
      options.MaximumTrackingStep = this->MaximumTrackingStep;
      options.TemporalBlend = this->TemporalBlend;
      options.AutomaticModulation = this->AutomaticModulation;
      options.GreyLevel = depthScale;
      bool absolute = true;
      for (int axis = 0; axis < 2; ++axis)
      {
        absolute = absolute && (!d.Codes(axis) || d.IsAbsolute(axis));
      }
      // Fringes without code and nothing to track from: unwrapped spatially.
      auto decoded = std::make_unique<articulate::DecodedStack>(absolute || !this->Last
          ? articulate::DecodeStack(d, images, this->Width, this->Height, options)
          : articulate::TrackStack(d, images, this->Width, this->Height, *this->Last, options));
      this->ResolveRelative(*decoded, frame);
      if (this->AutomaticModulation)
      {
        this->UsedThresholds[0] =
          std::max(decoded->ModulationThreshold[0], decoded->ModulationThreshold[1]) / depthScale;
      }
      for (int axis = 0; axis < 2; ++axis)
      {
        if (decoded->Disagreeing[axis] > DisagreementWarning)
        {
          this->Warn(frame, std::string("the ") + (axis == 0 ? "x" : "y") + " fringe sets disagree at " +
              Percent(decoded->Disagreeing[axis]) +
              " % of the pixels (is a set's sign or shift wrong in the description?); those pixels are invalid");
        }
      }
      // Nothing decodes: black (no light), saturated or unpatterned images.
      bool any = false;
      for (int axis = 0; axis < 2 && !any; ++axis)
      {
        any = decoded->HasAxis[axis] &&
          std::find(decoded->Valid[axis].begin(), decoded->Valid[axis].end(), 1) != decoded->Valid[axis].end();
      }
      if (!any)
      {
        throw std::runtime_error(folder + "/" + d.Images[0].File +
          ": no pixel of the stack decodes (black, saturated or unpatterned images?)");
      }
      this->Last = std::move(decoded);
      this->LastFrame = frame;
    }
    catch (const std::exception& e)
    {
      this->LastDropReason = e.what();
      if (std::none_of(this->DroppedFrames.begin(), this->DroppedFrames.end(),
            [frame](const std::pair<int, std::string>& x) { return x.first == frame; }))
      {
        this->DroppedFrames.emplace_back(frame, e.what());
        vtkWarningMacro(<< "frame " << frame << " dropped: " << e.what());
      }
    }
  };
  if (f == this->LastRequested)
  {
    return; // its Warnings stand
  }
  this->Warnings.clear();
  auto isAbsolute = [&description](int frame) {
    const auto d = description.SelectFrame(frame);
    bool absolute = !d.Images.empty();
    for (int axis = 0; axis < 2; ++axis)
    {
      absolute = absolute && (!d.Codes(axis) || d.IsAbsolute(axis));
    }
    return absolute;
  };
  if (f == this->LastRequested + 1 || isAbsolute(f))
  {
    decodeOne(f);
    return;
  }
  // Out of order: track again from the last frame with code at or before f.
  int start = f;
  while (start > 0 && !isAbsolute(start))
  {
    --start;
  }
  this->Last.reset();
  this->LastFrame = -1;
  for (int frame = start; frame <= f; ++frame)
  {
    decodeOne(frame);
    this->UpdateProgress(0.9 * (frame - start + 1.0) / (f - start + 1.0));
  }
}

int vtkPhaseShiftReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  if (!this->Description)
  {
    return 0;
  }
  int f = 0;
  const int frames = this->Description->GetNumberOfFrames();
  if (frames > 1 && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    f = std::min(frames - 1, std::max(0, static_cast<int>(std::lround(t * this->FrameRate))));
  }
  this->DecodeFrame(f);
  const bool dropped = this->LastFrame != f;
  if (dropped && frames == 1)
  {
    // A single stack that cannot be decoded is a failure, not a dropped frame.
    this->ErrorMessage = this->LastDropReason;
    vtkErrorMacro(<< this->ErrorMessage);
    this->LastRequested = -1;
    return 0;
  }
  const int width = this->Width, height = this->Height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), f / this->FrameRate);
  auto add = [output](const char* name, const auto& values, auto array) {
    array->SetName(name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    output->GetPointData()->AddArray(array);
  };
  articulate::DecodedStack none;
  if (dropped)
  {
    none.Texture.assign(n, 0.0f);
    vtkNew<vtkStringArray> reason;
    reason->SetName(articulate::names::DropReason);
    reason->InsertNextValue(this->LastDropReason);
    output->GetFieldData()->AddArray(reason);
  }
  const articulate::DecodedStack& decoded = dropped ? none : *this->Last;
  add(articulate::names::Texture, decoded.Texture, vtkSmartPointer<vtkFloatArray>::New());
  std::vector<std::uint8_t> valid(n, dropped ? 0 : 1);
  const char* coordinateNames[2] = { articulate::names::ProjectorX, articulate::names::ProjectorY };
  const char* validNames[2] = { "ValidX", "ValidY" };
  bool phaseDone = false;
  std::string relativeAxes;
  std::vector<float> modulation(n, dropped ? 0.0f : 1e30f);
  std::vector<float> residual; // FringeResidual: the largest of the axes', where any has one
  for (int axis = 0; axis < 2 && !dropped; ++axis)
  {
    if (!decoded.HasAxis[axis])
    {
      continue;
    }
    add(coordinateNames[axis], decoded.Coordinate[axis], vtkSmartPointer<vtkFloatArray>::New());
    add(validNames[axis], decoded.Valid[axis], vtkSmartPointer<vtkUnsignedCharArray>::New());
    if (decoded.Relative[axis])
    {
      relativeAxes += (relativeAxes.empty() ? "" : " ") + std::string(axis == 0 ? "x" : "y");
      if (!decoded.Region[axis].empty())
      {
        add(axis == 0 ? "RegionX" : "RegionY", decoded.Region[axis], vtkSmartPointer<vtkIntArray>::New());
      }
    }
    for (std::size_t k = 0; k < n; ++k)
    {
      valid[k] = valid[k] && decoded.Valid[axis][k];
      modulation[k] = std::min(modulation[k], decoded.Modulation[axis][k]);
    }
    if (!decoded.FringeResidual[axis].empty())
    {
      residual.resize(n, 0.0f);
      for (std::size_t k = 0; k < n; ++k)
      {
        residual[k] = std::max(residual[k], decoded.FringeResidual[axis][k]);
      }
    }
    if (!phaseDone)
    {
      add(articulate::names::Phase, decoded.Phase[axis], vtkSmartPointer<vtkFloatArray>::New());
      phaseDone = true;
    }
  }
  if (const double delay = dropped ? 0.0 : this->Description->TextureDelay(f))
  {
    vtkNew<vtkDoubleArray> textureDelay;
    textureDelay->SetName(articulate::names::TextureDelay);
    textureDelay->InsertNextValue(delay);
    output->GetFieldData()->AddArray(textureDelay);
  }
  if (!relativeAxes.empty())
  {
    vtkNew<vtkStringArray> axes;
    axes->SetName("RelativeAxes");
    axes->InsertNextValue(relativeAxes);
    output->GetFieldData()->AddArray(axes);
  }
  if (this->Geometry)
  {
    const auto& g = *this->Geometry;
    // A relative coordinate would triangulate to a surface a whole number of
    // periods off: none.
    const bool relativeCoded = decoded.HasAxis[g.CodedAxis] && decoded.Relative[g.CodedAxis];
    std::vector<float> coordinates(3 * n, 0.0f);
    for (int j = 0; j < height && !dropped; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        // Upright storage: VTK row j is camera image row height - 1 - j.
        const std::size_t k = static_cast<std::size_t>(j) * width + i;
        double p[3];
        if (valid[k] && decoded.HasAxis[g.CodedAxis] && !relativeCoded &&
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
    array->SetNumberOfTuples(static_cast<vtkIdType>(n));
    std::copy(coordinates.begin(), coordinates.end(), array->GetPointer(0));
    output->GetPointData()->AddArray(array);
  }
  add(articulate::names::Valid, valid, vtkSmartPointer<vtkUnsignedCharArray>::New());
  add(articulate::names::Modulation, modulation, vtkSmartPointer<vtkFloatArray>::New());
  if (!residual.empty())
  {
    add(articulate::names::FringeResidual, residual, vtkSmartPointer<vtkFloatArray>::New());
  }
  output->GetPointData()->SetActiveScalars(articulate::names::Texture);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPhaseShiftReader::ResolveRelative(articulate::DecodedStack& decoded, int frame)
{
  const bool known = this->KnownPointPixel[0] >= 0 && this->KnownPointPixel[1] >= 0;
  std::string relative;
  for (int axis = 0; axis < 2; ++axis)
  {
    if (!decoded.HasAxis[axis] || !decoded.Relative[axis] || decoded.Region[axis].empty())
    {
      continue; // absolute, or tracked from a relative frame (said then)
    }
    const char* name = axis == 0 ? "x" : "y";
    if (known)
    {
      const long column = std::lround(this->KnownPointPixel[0]), row = std::lround(this->KnownPointPixel[1]);
      if (column >= this->Width || row >= this->Height)
      {
        throw std::runtime_error("the known point's pixel " + std::to_string(column) + ", " + std::to_string(row) +
          " lies outside the " + std::to_string(this->Width) + "x" + std::to_string(this->Height) + " images");
      }
      // Upright storage: VTK row j is image row height - 1 - j.
      const std::size_t pixel = static_cast<std::size_t>(this->Height - 1 - row) * this->Width + static_cast<std::size_t>(column);
      try
      {
        const double kept = articulate::ResolveRelativeAxis(decoded, axis, pixel, this->KnownPointProjector[axis]);
        if (kept < 0.99)
        {
          this->Warn(frame, "the known point makes " + Percent(kept) + " % of the " + name +
              " coordinates absolute; the other regions, whose offsets nothing tells, are invalid");
        }
      }
      catch (const std::invalid_argument& e)
      {
        throw std::runtime_error(std::string(e.what()) + " (pixel " + std::to_string(column) + ", " +
          std::to_string(row) + " of frame " + std::to_string(frame) + ")");
      }
      continue;
    }
    relative += (relative.empty() ? "" : " ") + std::string(name);
  }
  if (!relative.empty())
  {
    this->Warn(frame, "fringes without code, unwrapped spatially: the " + relative +
        " coordinates are relative (each region up to a whole number of periods, the largest holding " +
        Percent(articulate::LargestRegionShare(decoded, relative[0] == 'x' ? 0 : 1)) +
        " % of the valid pixels; RegionX/RegionY label them)" +
        (this->CalibrationFileName.empty() ? "" : " and not triangulated") +
        "; a known point (KnownPointPixel, KnownPointProjector) makes the region of that pixel absolute");
  }
}

void vtkPhaseShiftReader::Warn(int frame, const std::string& message)
{
  this->Warnings.push_back(message);
  vtkWarningMacro(<< "frame " << frame << ": " << message);
}

int vtkPhaseShiftReader::GetChannelFromName(const std::string& name)
{
  static const char* const names[] = { "luminance", "red", "green", "blue" }; // LUMINANCE ... BLUE
  return articulate::NameIndex(name, names);
}

double vtkPhaseShiftReader::GetDefaultMinimumModulation()
{
  return DefaultMinimumModulation;
}

double vtkPhaseShiftReader::GetDefaultMinimumGrayContrast()
{
  return DefaultMinimumGrayContrast;
}

double vtkPhaseShiftReader::GetDisagreementWarningShare()
{
  return DisagreementWarning;
}

double vtkPhaseShiftReader::GetDisagreeingShare(int axis) const
{
  return this->Last && axis >= 0 && axis < 2 ? this->Last->Disagreeing[axis] : 0.0;
}

bool vtkPhaseShiftReader::GetRelative(int axis) const
{
  return this->Last && axis >= 0 && axis < 2 && this->Last->HasAxis[axis] && this->Last->Relative[axis];
}

double vtkPhaseShiftReader::GetLargestRegionShare(int axis) const
{
  return this->Last ? articulate::LargestRegionShare(*this->Last, axis) : 0.0;
}

void vtkPhaseShiftReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DescriptionFileName: " << this->DescriptionFileName << "\n";
  os << indent << "Directory: " << this->Directory << "\n";
  os << indent << "CalibrationFileName: " << this->CalibrationFileName << "\n";
  os << indent << "MinimumModulation: " << this->MinimumModulation << "\n";
  os << indent << "MinimumGrayContrast: " << this->MinimumGrayContrast << "\n";
  os << indent << "SaturationLevel: " << this->SaturationLevel << "\n";
  os << indent << "AutomaticModulation: " << this->AutomaticModulation << "\n";
  os << indent << "Channel: " << this->Channel << "\n";
  os << indent << "MaximumTrackingStep: " << this->MaximumTrackingStep << "\n";
  os << indent << "TemporalBlend: " << this->TemporalBlend << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "KnownPointPixel: " << this->KnownPointPixel[0] << ", " << this->KnownPointPixel[1] << "\n";
  os << indent << "KnownPointProjector: " << this->KnownPointProjector[0] << ", " << this->KnownPointProjector[1] << "\n";
}
