#include "vtkCorpusManifest.h"

#include "ArticulateArrayNames.h"
#include "ArticulateJSON.h"
#include "vtkObjectFactory.h"

#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkCorpusManifest);

namespace
{
constexpr const char* FormatName = "articulate-corpus";
constexpr int FormatVersion = 1;

struct SequenceEntry
{
  std::string Id;
  int Frames = 0;
  double FrameRate = 0.0;
  std::string Kind = "sentence";
  std::string Text;
  articulate::json::Value Others = articulate::json::Value::object();
};

bool IsPlainName(const std::string& id)
{
  return !id.empty() && id != "." && id != ".." && id.find('/') == std::string::npos &&
    id.find('\\') == std::string::npos;
}
} // namespace

struct vtkCorpusManifest::vtkInternals
{
  std::vector<SequenceEntry> Sequences;
  articulate::json::Value Others = articulate::json::Value::object();
};

vtkCorpusManifest::vtkCorpusManifest()
  : Internals(new vtkInternals)
{
}

vtkCorpusManifest::~vtkCorpusManifest() = default;

void vtkCorpusManifest::Initialize()
{
  this->Internals->Sequences.clear();
  this->Internals->Others = articulate::json::Value::object();
  this->Name = "corpus";
  this->Units = "mm";
  this->Simulated = false;
  this->ScanFrameRate = articulate::rates::ScanFrameRate;
  this->CameraFrameRate = articulate::rates::CameraFrameRate;
  this->ImageSize[0] = 640;
  this->ImageSize[1] = 480;
  this->ReferenceSequence.clear();
  this->ReferenceFrame = 0;
  this->ErrorMessage.clear();
  this->Modified();
}

bool vtkCorpusManifest::Read(const std::string& fileName)
{
  using articulate::json::Object;
  try
  {
    const auto value = articulate::json::ReadFile(fileName);
    Object root(value, fileName, "");
    root.FormatVersion(FormatName, FormatVersion);
    auto internals = std::make_unique<vtkInternals>();
    const std::string name = root.String("name", "corpus");
    const std::string units = root.String("units", "mm");
    const bool simulated = root.Boolean("simulated", false);
    const double scanRate = root.Number("scan_frame_rate", articulate::rates::ScanFrameRate);
    const double cameraRate = root.Number("camera_frame_rate", articulate::rates::CameraFrameRate);
    if (scanRate <= 0 || cameraRate <= 0)
    {
      root.Fail("scan_frame_rate", "and camera_frame_rate must be positive");
    }
    const auto size = root.Numbers("image_size", 2);
    // Compared as doubles first: a cast of 1e41 to int is undefined (the fuzzer found it).
    if (!(size[0] >= 1 && size[1] >= 1 && size[0] <= articulate::json::MaximumImageSide && size[1] <= articulate::json::MaximumImageSide) ||
      size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]))
    {
      root.Fail("image_size", "must be two positive integers of at most " + std::to_string(articulate::json::MaximumImageSide));
    }
    std::string referenceSequence;
    int referenceFrame = 0;
    if (root.Has("reference"))
    {
      const Object reference = root.Child("reference");
      referenceSequence = reference.String("sequence");
      referenceFrame = reference.Bounded("frame", 0, std::numeric_limits<int>::max());
    }
    const auto sequences = root.Children("sequences");
    for (std::size_t i = 0; i < sequences.size(); ++i)
    {
      const Object& s = sequences[i];
      SequenceEntry e;
      e.Id = s.String("id");
      if (!IsPlainName(e.Id))
      {
        s.Fail("id", "'" + e.Id + "' must be a plain folder name");
      }
      for (const auto& other : internals->Sequences)
      {
        if (other.Id == e.Id)
        {
          s.Fail("id", "'" + e.Id + "' is used twice");
        }
      }
      e.Frames = s.Bounded("frames", 0, std::numeric_limits<int>::max());
      e.FrameRate = s.Number("frame_rate", 0.0);
      if (e.FrameRate < 0)
      {
        s.Fail("frame_rate", "must be positive (or 0 for the corpus rate)");
      }
      e.Kind = s.String("kind", "sentence");
      e.Text = s.String("text", "");
      e.Others = s.Others({ "id", "frames", "frame_rate", "kind", "text" });
      internals->Sequences.push_back(e);
    }
    if (!referenceSequence.empty())
    {
      bool found = false;
      for (const auto& e : internals->Sequences)
      {
        if (e.Id == referenceSequence)
        {
          found = true;
          if (referenceFrame >= e.Frames)
          {
            root.Fail("reference.frame", "is past the end of sequence '" + e.Id + "'");
          }
        }
      }
      if (!found)
      {
        root.Fail("reference.sequence", "'" + referenceSequence + "' is not in sequences");
      }
    }
    internals->Others = root.Others({ "format", "version", "name", "units", "simulated",
      "scan_frame_rate", "camera_frame_rate", "image_size", "reference", "sequences" });

    this->Internals = std::move(internals);
    this->Name = name;
    this->Units = units;
    this->Simulated = simulated;
    this->ScanFrameRate = scanRate;
    this->CameraFrameRate = cameraRate;
    this->ImageSize[0] = static_cast<int>(size[0]);
    this->ImageSize[1] = static_cast<int>(size[1]);
    this->ReferenceSequence = referenceSequence;
    this->ReferenceFrame = referenceFrame;
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  this->ErrorMessage.clear();
  this->Modified();
  return true;
}

bool vtkCorpusManifest::Write(const std::string& fileName)
{
  using Value = articulate::json::Value;
  Value root = this->Internals->Others;
  root["format"] = FormatName;
  root["version"] = FormatVersion;
  root["name"] = this->Name;
  root["units"] = this->Units;
  root["simulated"] = this->Simulated;
  root["scan_frame_rate"] = this->ScanFrameRate;
  root["camera_frame_rate"] = this->CameraFrameRate;
  root["image_size"] = { this->ImageSize[0], this->ImageSize[1] };
  if (!this->ReferenceSequence.empty())
  {
    root["reference"] = { { "sequence", this->ReferenceSequence }, { "frame", this->ReferenceFrame } };
  }
  Value sequences = Value::array();
  for (const auto& e : this->Internals->Sequences)
  {
    Value s = e.Others;
    s["id"] = e.Id;
    s["frames"] = e.Frames;
    if (e.FrameRate > 0)
    {
      s["frame_rate"] = e.FrameRate;
    }
    s["kind"] = e.Kind;
    if (!e.Text.empty())
    {
      s["text"] = e.Text;
    }
    sequences.push_back(s);
  }
  root["sequences"] = sequences;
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

int vtkCorpusManifest::AddSequence(const std::string& id, int numberOfFrames, double frameRate)
{
  if (!IsPlainName(id) || this->FindSequence(id) >= 0 || numberOfFrames < 0 || frameRate < 0)
  {
    return -1;
  }
  SequenceEntry e;
  e.Id = id;
  e.Frames = numberOfFrames;
  e.FrameRate = frameRate;
  this->Internals->Sequences.push_back(e);
  this->Modified();
  return static_cast<int>(this->Internals->Sequences.size()) - 1;
}

int vtkCorpusManifest::GetNumberOfSequences() const
{
  return static_cast<int>(this->Internals->Sequences.size());
}

int vtkCorpusManifest::FindSequence(const std::string& id) const
{
  const auto& s = this->Internals->Sequences;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    if (s[i].Id == id)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

namespace
{
template <typename Sequences>
auto* Entry(Sequences& s, int i)
{
  return (i >= 0 && i < static_cast<int>(s.size())) ? &s[static_cast<std::size_t>(i)] : nullptr;
}
} // namespace

std::string vtkCorpusManifest::GetSequenceId(int i) const
{
  const auto* e = Entry(this->Internals->Sequences, i);
  return e ? e->Id : std::string();
}

int vtkCorpusManifest::GetSequenceNumberOfFrames(int i) const
{
  const auto* e = Entry(this->Internals->Sequences, i);
  return e ? e->Frames : 0;
}

void vtkCorpusManifest::SetSequenceNumberOfFrames(int i, int numberOfFrames)
{
  if (auto* e = Entry(this->Internals->Sequences, i))
  {
    e->Frames = numberOfFrames < 0 ? 0 : numberOfFrames;
    this->Modified();
  }
}

double vtkCorpusManifest::GetSequenceFrameRate(int i) const
{
  const auto* e = Entry(this->Internals->Sequences, i);
  return (e && e->FrameRate > 0) ? e->FrameRate : this->ScanFrameRate;
}

std::string vtkCorpusManifest::GetSequenceKind(int i) const
{
  const auto* e = Entry(this->Internals->Sequences, i);
  return e ? e->Kind : std::string();
}

void vtkCorpusManifest::SetSequenceKind(int i, const std::string& kind)
{
  if (auto* e = Entry(this->Internals->Sequences, i))
  {
    e->Kind = kind;
    this->Modified();
  }
}

std::string vtkCorpusManifest::GetSequenceText(int i) const
{
  const auto* e = Entry(this->Internals->Sequences, i);
  return e ? e->Text : std::string();
}

void vtkCorpusManifest::SetSequenceText(int i, const std::string& text)
{
  if (auto* e = Entry(this->Internals->Sequences, i))
  {
    e->Text = text;
    this->Modified();
  }
}

std::string vtkCorpusManifest::GetSequenceDirectory(int i) const
{
  const auto* e = Entry(this->Internals->Sequences, i);
  return e ? "sequences/" + e->Id : std::string();
}

void vtkCorpusManifest::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Name: " << this->Name << "\n";
  os << indent << "Units: " << this->Units << "\n";
  os << indent << "Simulated: " << this->Simulated << "\n";
  os << indent << "ScanFrameRate: " << this->ScanFrameRate << "\n";
  os << indent << "CameraFrameRate: " << this->CameraFrameRate << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " " << this->ImageSize[1] << "\n";
  os << indent << "ReferenceSequence: " << this->ReferenceSequence << "\n";
  os << indent << "ReferenceFrame: " << this->ReferenceFrame << "\n";
  os << indent << "NumberOfSequences: " << this->GetNumberOfSequences() << "\n";
}
