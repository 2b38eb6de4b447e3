#include "vtkRawScanReader.h"

#include "ArticulateArrayNames.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDirectory.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkRawScanReader);

vtkRawScanReader::vtkRawScanReader()
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
// Byte sizes of texture, mask, x, y, z.
constexpr int ArraySize[5] = { 1, 1, 4, 4, 4 };
const char* const ArrayNames[5] = { "texture", "mask", "x", "y", "z" };

// The file of frame f (the pattern is checked to hold one integer conversion).
std::string FrameFileName(const std::string& pattern, int f)
{
  char file[4096];
  std::snprintf(file, sizeof(file), pattern.c_str(), f);
  return file;
}

// The lowest frame number above `missing` whose file is in the pattern's
// folder (names as the pattern makes them, read back by their digits), -1
// when there is none. `percent` and `type` locate the conversion.
int LaterFrameOnDisk(const std::string& pattern, std::size_t percent, std::size_t type, int missing)
{
  const std::size_t slash = pattern.find_last_of('/');
  if (slash != std::string::npos && slash > percent)
  {
    return -1; // the number names a folder: not searched
  }
  const std::string folder = slash == std::string::npos ? "." : pattern.substr(0, slash);
  const std::string prefix = pattern.substr(slash == std::string::npos ? 0 : slash + 1,
    percent - (slash == std::string::npos ? 0 : slash + 1));
  const std::string suffix = pattern.substr(type + 1);
  int later = -1;
  vtkNew<vtkDirectory> directory;
  if (!directory->Open(folder.c_str()))
  {
    return -1;
  }
  for (vtkIdType i = 0; i < directory->GetNumberOfFiles(); ++i)
  {
    const std::string name = directory->GetFile(i);
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    {
      continue;
    }
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    {
      continue;
    }
    const int number = std::stoi(digits);
    // The name must be the one the pattern gives that number (its padding).
    const std::string expected = FrameFileName(pattern, number);
    if (number > missing && (later < 0 || number < later) &&
      expected.compare(expected.find_last_of('/') + 1, std::string::npos, name) == 0)
    {
      later = number;
    }
  }
  return later;
}
} // namespace

int vtkRawScanReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Files.clear();
  this->ArrayOrder.clear();
  try
  {
    if (this->FrameSize[0] < 1 || this->FrameSize[1] < 1)
    {
      throw std::runtime_error("the raw frames' size must be given (FrameSize, WIDTHxHEIGHT)");
    }
    // One integer conversion (%d, %05d, %i, %u) and nothing else for printf:
    // any other conversion would read an argument that is not there.
    const std::size_t percent = this->FilePattern.find('%');
    std::size_t type = percent == std::string::npos ? percent : percent + 1;
    while (type != std::string::npos && type < this->FilePattern.size() &&
      (std::isdigit(static_cast<unsigned char>(this->FilePattern[type])) || this->FilePattern[type] == '-' ||
        this->FilePattern[type] == '+' || this->FilePattern[type] == ' '))
    {
      ++type;
    }
    const bool integer = type != std::string::npos && type < this->FilePattern.size() &&
      std::string("diu").find(this->FilePattern[type]) != std::string::npos && type - percent <= 4;
    if (!integer || this->FilePattern.find('%', percent + 1) != std::string::npos)
    {
      throw std::runtime_error("'" + this->FilePattern + "': the file pattern needs one printf number, e.g. scan_%05d.raw");
    }
    // The order: each of the five names once.
    std::vector<int> order;
    std::istringstream names(this->Order);
    std::string name;
    while (std::getline(names, name, ','))
    {
      const auto* at = std::find_if(std::begin(ArrayNames), std::end(ArrayNames),
        [&name](const char* n) { return name == n; });
      if (at == std::end(ArrayNames) || std::find(order.begin(), order.end(), at - std::begin(ArrayNames)) != order.end())
      {
        throw std::runtime_error("order '" + this->Order + "' must name texture, mask, x, y and z once each");
      }
      order.push_back(static_cast<int>(at - std::begin(ArrayNames)));
    }
    if (order.size() != 5)
    {
      throw std::runtime_error("order '" + this->Order + "' must name texture, mask, x, y and z once each");
    }
    this->ArrayOrder = order;
    int f = this->FirstFrame;
    for (; f < VTK_INT_MAX; ++f)
    {
      const std::string file = FrameFileName(this->FilePattern, f);
      if (!std::ifstream(file))
      {
        break;
      }
      this->Files.push_back(file);
    }
    if (this->Files.empty())
    {
      throw std::runtime_error(FrameFileName(this->FilePattern, this->FirstFrame) + ": cannot open the first raw frame");
    }
    // A missing frame ends the sequence; a later one beside it means a gap,
    // which would shift every frame after it against the audio.
    const int later = LaterFrameOnDisk(this->FilePattern, percent, type, f);
    if (later >= 0)
    {
      throw std::runtime_error(FrameFileName(this->FilePattern, f) + ": frame " + std::to_string(f) +
        " is missing, but frame " + std::to_string(later) + " (" + FrameFileName(this->FilePattern, later) +
        ") is there: a gap in the sequence (frames " + std::to_string(this->FirstFrame) + "-" +
        std::to_string(f - 1) + " found)");
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->FrameSize[0] - 1, 0, this->FrameSize[1] - 1, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  std::vector<double> times(this->Files.size());
  for (std::size_t i = 0; i < times.size(); ++i)
  {
    times[i] = static_cast<double>(i) / this->FrameRate;
  }
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkRawScanReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  if (this->Files.empty())
  {
    return 0;
  }
  std::size_t index = 0;
  if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    index = static_cast<std::size_t>(
      std::min<long>(static_cast<long>(this->Files.size()) - 1, std::max(0L, std::lround(t * this->FrameRate))));
  }
  const std::string& file = this->Files[index];
  const int w = this->FrameSize[0], h = this->FrameSize[1];
  const std::size_t n = static_cast<std::size_t>(w) * h;
  try
  {
    const std::string bytes = articulate::ReadFileBytes(file);
    const std::size_t expected = static_cast<std::size_t>(this->HeaderSize) + 14 * n;
    if (bytes.size() != expected)
    {
      throw std::runtime_error(file + ": " + std::to_string(bytes.size()) + " bytes, a " + std::to_string(w) + "x" +
        std::to_string(h) + " frame of 5 arrays (1 + 1 + 4 + 4 + 4 bytes a pixel) after a header of " +
        std::to_string(this->HeaderSize) + " has " + std::to_string(expected));
    }
    // Where value `a` of pixel k starts, and the stride between pixels.
    std::size_t start[5], stride[5];
    std::size_t offset = 0;
    for (int a : this->ArrayOrder)
    {
      start[a] = this->HeaderSize + (this->Layout == PLANAR ? offset * n : offset);
      stride[a] = this->Layout == PLANAR ? ArraySize[a] : 14;
      offset += ArraySize[a];
    }
    const bool swap = this->BigEndian;
    auto readFloat = [&bytes, swap](std::size_t at) {
      unsigned char b[4];
      std::memcpy(b, bytes.data() + at, 4);
      if (swap)
      {
        std::swap(b[0], b[3]);
        std::swap(b[1], b[2]);
      }
      float x;
      std::memcpy(&x, b, 4);
      return x;
    };
    vtkNew<vtkUnsignedCharArray> texture, valid;
    vtkNew<vtkFloatArray> coordinates;
    std::size_t notFinite = 0;
    std::pair<int, int> firstNotFinite;
    texture->SetName(articulate::names::Texture);
    valid->SetName(articulate::names::Valid);
    coordinates->SetName(articulate::names::Coordinates);
    coordinates->SetNumberOfComponents(3);
    texture->SetNumberOfTuples(static_cast<vtkIdType>(n));
    valid->SetNumberOfTuples(static_cast<vtkIdType>(n));
    coordinates->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (int v = 0; v < h; ++v)
    {
      for (int u = 0; u < w; ++u)
      {
        const std::size_t k = static_cast<std::size_t>(v) * w + u;                 // raw order, row 0 on top
        const vtkIdType out = static_cast<vtkIdType>(h - 1 - v) * w + u;           // upright VTK order
        texture->SetValue(out, static_cast<unsigned char>(bytes[start[0] + k * stride[0]]));
        const bool ok = bytes[start[1] + k * stride[1]] == 0;
        valid->SetValue(out, ok ? 1 : 0);
        for (int c = 0; c < 3; ++c)
        {
          const float x = ok ? readFloat(start[2 + c] + k * stride[2 + c]) : 0.0f;
          if (!std::isfinite(x) && notFinite++ == 0)
          {
            firstNotFinite = { u, v };
          }
          coordinates->SetTypedComponent(out, c, x);
        }
      }
    }
    // A valid pixel at NaN or infinity would spread through every filter
    // after this one: the frame is broken, not a scan with holes.
    if (notFinite > 0)
    {
      throw std::runtime_error(file + ": " + std::to_string(notFinite) +
        (notFinite == 1 ? " coordinate of a pixel the mask calls valid is not a finite number"
                        : " coordinates of pixels the mask calls valid are not finite numbers") +
        " (the first at column " +
        std::to_string(firstNotFinite.first) + ", row " + std::to_string(firstNotFinite.second) + ")");
    }
    output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
    output->GetPointData()->AddArray(texture);
    output->GetPointData()->AddArray(valid);
    output->GetPointData()->AddArray(coordinates);
    output->GetPointData()->SetActiveScalars(articulate::names::Texture);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), index / this->FrameRate);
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

void vtkRawScanReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FilePattern: " << this->FilePattern << "\n";
  os << indent << "FirstFrame: " << this->FirstFrame << "\n";
  os << indent << "FrameSize: " << this->FrameSize[0] << " " << this->FrameSize[1] << "\n";
  os << indent << "Layout: " << (this->Layout == PLANAR ? "PLANAR" : "INTERLEAVED") << "\n";
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "HeaderSize: " << this->HeaderSize << "\n";
  os << indent << "BigEndian: " << this->BigEndian << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
}
