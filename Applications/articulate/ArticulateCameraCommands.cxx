#include "ArticulateCameraCommands.h"

#include "ArticulateProgress.h"

#include "AravisCamera.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "BeepSynchronization.h"
#include "FrameWriter.h"
#include "PhonemeSegmentFormats.h"
#include "SpeechAudio.h"
#include "StructuredLightDecoding.h"
#include "vtkCorpusManifest.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkScannerCalibration.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdlib>
#include <spawn.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cstdio>
#include <memory>
#include <sstream>

extern char** environ;

namespace articulate
{
namespace cli
{
namespace
{
struct CaptureOptions
{
  std::string Camera = "Fake_1";
  std::string Out;
  std::string Sequence = "capture";
  int Frames = 0;
  std::string PixelFormat = "Mono8";
  std::string Size;
  double Rate = 200.0;
  double Exposure = 0.0;
  std::string Trigger;
  std::string Schedule = "thesis";
  std::string Calibration;
  double Timeout = 2.0;
  bool View = false;
  bool LiveDecode = false;
  bool Force = false;
};

// The live view: the latest frame in a render window, every few frames.
class LiveView
{
public:
  LiveView(int width, int height)
  {
    this->Image->SetDimensions(width, height, 1);
    this->Image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    this->Actor->GetMapper()->SetInputData(this->Image);
    this->Renderer->AddActor(this->Actor);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetSize(std::min(width, 960), std::min(height, 720));
    this->Window->SetWindowName("articulate capture");
    this->Renderer->ResetCamera();
  }
  void Show(const CameraFrame& f)
  {
    auto* out = static_cast<unsigned char*>(this->Image->GetScalarPointer());
    const int bytes = f.Bits > 8 ? 2 : 1;
    for (int j = 0; j < f.Height; ++j)
    {
      for (int i = 0; i < f.Width; ++i)
      {
        // Upright; 16-bit frames by their high byte.
        const std::size_t k = (static_cast<std::size_t>(f.Height - 1 - j) * f.Width + i) * bytes;
        out[static_cast<std::size_t>(j) * f.Width + i] = f.Pixels[k + bytes - 1];
      }
    }
    this->Image->Modified();
    this->Window->Render();
    ++this->Shown;
  }
  /// A decoded frame: its projector columns mod 256 as grey, black where invalid.
  void ShowDecoded(const DecodedStack& d)
  {
    auto* out = static_cast<unsigned char*>(this->Image->GetScalarPointer());
    for (int j = 0; j < d.Height && d.HasAxis[0]; ++j)
    {
      for (int i = 0; i < d.Width; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(d.Height - 1 - j) * d.Width + i;
        out[static_cast<std::size_t>(j) * d.Width + i] =
          d.Valid[0][k] ? static_cast<unsigned char>(static_cast<long>(d.Coordinate[0][k]) % 256) : 0;
      }
    }
    this->Image->Modified();
    this->Window->Render();
    ++this->Decoded;
  }
  int Shown = 0;
  int Decoded = 0;

private:
  vtkNew<vtkImageData> Image;
  vtkNew<vtkImageActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
};

// The start and end beeps (thesis 7.1) on the sound output, when there is
// one: the toolkit's beep played by ALSA's aplay in the background. Returns
// whether it could be started; the beep's time is recorded either way.
bool PlayBeep(const std::string& folder)
{
  const char* path = std::getenv("PATH");
  std::string aplay;
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
  {
    if (!d.empty() && access((d + "/aplay").c_str(), X_OK) == 0)
    {
      aplay = d + "/aplay";
      break;
    }
  }
  if (aplay.empty() || access("/dev/snd", F_OK) != 0)
  {
    return false;
  }
  const std::string wav = folder + "/beep.wav";
  if (!Exists(wav))
  {
    BeepOptions beep;
    beep.Frequency = rates::BeepFrequency;
    beep.Duration = rates::BeepDuration;
    beep.Ramp = rates::BeepRamp;
    WriteAudio(wav, MakeBeep(44100.0, beep, 0.5));
  }
  pid_t pid = 0;
  const char* argv[] = { aplay.c_str(), "-q", wav.c_str(), nullptr };
  return posix_spawn(&pid, aplay.c_str(), nullptr, nullptr, const_cast<char* const*>(argv), environ) == 0;
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void RunCapture(const CaptureOptions& o)
{
  if (o.Frames < 1)
  {
    throw CommandError("--frames must be at least 1");
  }
  if (o.Schedule != "thesis" && o.Schedule != "none")
  {
    throw CommandError("--schedule '" + o.Schedule + "' is not thesis or none");
  }
  if (o.LiveDecode && (!o.View || o.Schedule != "thesis"))
  {
    throw CommandError("--live-decode needs --view and --schedule thesis (the images' patterns)");
  }
  CameraSettings s;
  s.Id = o.Camera;
  s.PixelFormat = o.PixelFormat;
  s.FrameRate = o.Rate;
  s.ExposureTime = o.Exposure;
  s.Trigger = o.Trigger;
  s.Timeout = o.Timeout;
  if (!o.Size.empty())
  {
    std::istringstream in(o.Size);
    char x = 0;
    if (!(in >> s.Region[2] >> x >> s.Region[3]) || x != 'x' || s.Region[2] < 1 || s.Region[3] < 1)
    {
      throw CommandError("--size '" + o.Size + "' is not WIDTHxHEIGHT");
    }
  }
  std::unique_ptr<AravisCamera> camera;
  try
  {
    camera = std::make_unique<AravisCamera>(s);
  }
  catch (const std::exception& e)
  {
    throw CommandError(e.what());
  }
  // The projector's schedule the images follow (thesis 3.2), for decode.
  PatternDescription schedule;
  if (o.Schedule == "thesis")
  {
    schedule = MakeThesisSchedule(1024, 768, 0, 128.0, std::max(0, (o.Frames - 7 + 4) / 5));
    schedule.Images.resize(std::min(schedule.Images.size(), static_cast<std::size_t>(o.Frames)));
  }
  // A recording cannot be redone: an existing sequence is kept unless
  // --force, and even then replaced only once the new one is on disk. The new
  // images go to a hidden folder beside it, which an error leaves in place
  // (the frames recorded so far are not thrown away).
  const std::string target = o.Out + "/sequences/" + o.Sequence;
  struct stat existing;
  if (!o.Force && ::stat(target.c_str(), &existing) == 0)
  {
    throw CommandError(target + ": the sequence exists (a recording); --force replaces it once the new one is complete");
  }
  CheckReplaceableFolder(target, o.Force);
  const std::string folder = TemporaryFolderFor(target);
  MakeOutputFolder(folder, "articulate capture");
  MakeDirectories(folder + "/patterns");
  FrameWriter writer;
  std::unique_ptr<LiveView> view;
  if (o.View)
  {
    view = std::make_unique<LiveView>(camera->GetWidth(), camera->GetHeight());
  }
  // Live decoding: the images of the current 3D frame, the frame before.
  std::vector<std::vector<float>> pending;
  std::unique_ptr<DecodedStack> previous;
  std::ostringstream frames;
  int recorded = 0;
  std::string stopped;
  camera->Start();
  const double startBeep = Now();
  bool played = PlayBeep(folder);
  ProgressReporter progress("capturing " + std::to_string(o.Frames) + " frames from " + o.Camera);
  for (int i = 0; i < o.Frames; ++i)
  {
    CameraFrame frame;
    try
    {
      if (!camera->Next(frame, o.Timeout))
      {
        throw std::runtime_error(o.Camera + ": no frame within " + FormatDouble(o.Timeout) +
          " s (not triggered, or not answering)");
      }
    }
    catch (const std::exception& e)
    {
      stopped = e.what();
      break;
    }
    char name[32];
    std::snprintf(name, sizeof(name), "image_%05d.png", i);
    frames << (i ? ",\n" : "") << "    {\"index\": " << i << ", \"file\": \"patterns/" << name << "\", \"pattern\": "
           << (i < static_cast<int>(schedule.Images.size()) ? std::to_string(i) : "null") << ", \"frame_id\": "
           << frame.FrameId << ", \"timestamp_ns\": " << frame.Timestamp << ", \"system_ns\": "
           << frame.SystemTimestamp << "}";
    // The view every 8th frame (25 Hz at 200 Hz): the ring absorbs the render.
    if (view && !o.LiveDecode && i % 8 == 0)
    {
      view->Show(frame);
    }
    if (view && o.LiveDecode && i < static_cast<int>(schedule.Images.size()))
    {
      // Each complete 3D frame decoded (its images as the schedule says),
      // tracked from the one before, and every other one shown.
      const int bytes = frame.Bits > 8 ? 2 : 1;
      std::vector<float> grey(static_cast<std::size_t>(frame.Width) * frame.Height);
      for (std::size_t k = 0; k < grey.size(); ++k)
      {
        grey[k] = bytes == 1 ? frame.Pixels[k] : static_cast<float>(frame.Pixels[2 * k] | (frame.Pixels[2 * k + 1] << 8));
      }
      pending.push_back(std::move(grey));
      const int f = schedule.Images[static_cast<std::size_t>(i)].Frame;
      const bool last = i + 1 == static_cast<int>(schedule.Images.size()) ||
        schedule.Images[static_cast<std::size_t>(i + 1)].Frame != f;
      if (last)
      {
        try
        {
          const auto d = schedule.SelectFrame(f);
          auto decoded = std::make_unique<DecodedStack>(previous && !d.IsAbsolute(0)
              ? TrackStack(d, pending, frame.Width, frame.Height, *previous)
              : DecodeStack(d, pending, frame.Width, frame.Height));
          previous = std::move(decoded);
          if (f % 2 == 0)
          {
            view->ShowDecoded(*previous);
          }
        }
        catch (const std::exception& e)
        {
          Verbose("[capture] frame " + std::to_string(f) + " not decoded live: " + e.what());
        }
        pending.clear();
      }
    }
    writer.Write(folder + "/patterns/" + name, std::move(frame));
    ++recorded;
    if (i % 20 == 0)
    {
      progress.Report((i + 1.0) / o.Frames);
    }
  }
  const double endBeep = Now();
  played = PlayBeep(folder) && played;
  camera->Stop();
  writer.Finish();
  progress.Finish();
  const auto stats = camera->GetStatistics();
  // The session file: every frame with its pattern, id and times; where it
  // stopped; the beeps' times, and whether they were played.
  std::ostringstream session;
  session << "{\n  \"format\": \"articulate-capture\", \"version\": 1,\n  \"camera\": \"" << camera->Describe()
          << "\",\n  \"frame_rate\": " << FormatDouble(o.Rate) << ",\n  \"status\": \""
          << (stopped.empty() ? "complete" : "stopped") << "\",\n  \"frames_requested\": " << o.Frames
          << ",\n  \"frames_recorded\": " << recorded << ",\n";
  if (!stopped.empty())
  {
    session << "  \"stopped_at\": " << recorded << ",\n  \"reason\": \"" << stopped << "\",\n";
  }
  session << "  \"beeps\": {\"start\": " << FormatDouble(startBeep) << ", \"end\": " << FormatDouble(endBeep)
          << ", \"played\": " << (played ? "true" : "false") << "},\n  \"statistics\": {\"completed\": " << stats.Completed << ", \"failed\": "
          << stats.Failed << ", \"missing_packets\": " << stats.MissingPackets << ", \"dropped\": " << stats.Dropped
          << "},\n  \"frames\": [\n" << frames.str() << "\n  ]\n}\n";
  WriteFileAtomically(folder + "/capture.json", session.str());
  if (!schedule.Images.empty())
  {
    schedule.Images.resize(std::min(schedule.Images.size(), static_cast<std::size_t>(recorded)));
    if (!schedule.Images.empty())
    {
      WritePatternDescription(schedule, folder + "/patterns/patterns.json");
    }
  }
  CheckReplaceableFolder(target, o.Force); // again: the name may have been taken meanwhile
  ReplaceFolder(folder, target);
  vtkNew<vtkCorpusManifest> manifest;
  if (Exists(o.Out + "/corpus.json") && !manifest->Read(o.Out + "/corpus.json"))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  manifest->SetName(manifest->GetName()[0] ? manifest->GetName() : "capture");
  manifest->SetImageSize(camera->GetWidth(), camera->GetHeight());
  manifest->SetCameraFrameRate(o.Rate);
  if (manifest->FindSequence(o.Sequence) < 0)
  {
    const int frames3D = schedule.Images.empty() ? recorded : schedule.GetNumberOfFrames();
    manifest->AddSequence(o.Sequence, std::max(1, frames3D));
  }
  if (!manifest->Write(o.Out + "/corpus.json"))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  if (!o.Calibration.empty())
  {
    vtkNew<vtkScannerCalibration> calibration;
    if (!calibration->Read(o.Calibration) || !calibration->Write(o.Out + "/calibration.json"))
    {
      throw CommandError(calibration->GetErrorMessage());
    }
  }
  if (!stopped.empty())
  {
    throw CommandError(stopped + "; " + std::to_string(recorded) + " frames recorded in " + target +
      " (capture.json says where it stopped)");
  }
  Say("[capture] " + std::to_string(recorded) + " frames from " + camera->Describe() + " to " + target + " (" +
    std::to_string(stats.Dropped) + " dropped, " + std::to_string(stats.Failed) + " failed buffers" +
    (view ? ", " + std::to_string(view->Shown) + " shown" : std::string()) +
    (view && o.LiveDecode ? ", " + std::to_string(view->Decoded) + " decoded live" : std::string()) + ")");
}
} // namespace

void AddCameraCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<CaptureOptions>();
  auto* c = app.add_subcommand("capture",
    "Record a sequence from a GigE Vision camera (Aravis): every frame to disk with its pattern index, frame id and "
    "timestamps, as a corpus sequence that articulate decode reads");
  c->add_option("--camera", o->Camera, "Camera id: Fake_1 (Aravis's fake camera), a device name or an IP address")
    ->capture_default_str();
  c->add_option("-o,--out", o->Out, "Corpus folder (created, or the sequence added)")->required();
  c->add_option("--sequence", o->Sequence, "Sequence id")->capture_default_str();
  c->add_option("--frames", o->Frames, "Camera images to record")->required();
  c->add_option("--pixel-format", o->PixelFormat, "Mono8 or Mono16")->capture_default_str();
  c->add_option("--size", o->Size, "Region WIDTHxHEIGHT (default: the camera's)");
  c->add_option("--rate", o->Rate, "Frames per second")->capture_default_str()->check(FiniteNumber(0.0, true));
  c->add_option("--exposure", o->Exposure, "Exposure in microseconds (default: the camera's)");
  c->add_option("--trigger", o->Trigger, "Trigger source (Software, Line1, ...; default: free running)");
  c->add_option("--schedule", o->Schedule, "thesis (the images follow the thesis's pattern schedule) or none")
    ->capture_default_str();
  c->add_option("--calibration", o->Calibration, "calibration.json to put in the corpus");
  c->add_option("--timeout", o->Timeout, "Seconds without a frame after which the camera is lost")->capture_default_str();
  c->add_flag("--force", o->Force, "Replace an existing sequence of that id (after the new recording is complete)");
  c->add_flag("--view", o->View, "Show the frames live in a render window while recording");
  c->add_flag("--live-decode", o->LiveDecode,
    "With --view and --schedule thesis: show each 3D frame decoded (projector columns mod 256) instead");
  commands.push_back({ c, [o] { RunCapture(*o); } });
}
} // namespace cli
} // namespace articulate
