#include "ArticulateCameraCommands.h"

#include "ArticulateProgress.h"

#include "vtkAravisCamera.h"
#include "vtkArticulateAtomicFile.h"
#include "vtkCorpusManifest.h"
#include "vtkFrameWriter.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkNew.h"
#include "vtkPhonemeSegmentFormats.h"
#include "vtkScannerCalibration.h"
#include "vtkStructuredLightDecoding.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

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
  int Shown = 0;

private:
  vtkNew<vtkImageData> Image;
  vtkNew<vtkImageActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
};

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
  const std::string folder = o.Out + "/sequences/" + o.Sequence;
  RemoveDirectory(folder);
  MakeDirectories(folder + "/patterns");
  FrameWriter writer;
  std::unique_ptr<LiveView> view;
  if (o.View)
  {
    view = std::make_unique<LiveView>(camera->GetWidth(), camera->GetHeight());
  }
  std::ostringstream frames;
  int recorded = 0;
  std::string stopped;
  camera->Start();
  const double startBeep = Now();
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
    if (view && i % 8 == 0)
    {
      view->Show(frame);
    }
    writer.Write(folder + "/patterns/" + name, std::move(frame));
    ++recorded;
    if (i % 20 == 0)
    {
      progress.Report((i + 1.0) / o.Frames);
    }
  }
  const double endBeep = Now();
  camera->Stop();
  writer.Finish();
  progress.Finish();
  const auto stats = camera->GetStatistics();
  // The session file: every frame with its pattern, id and times; where it
  // stopped; the beeps' times (no sound output is driven yet: see README).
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
          << ", \"played\": false},\n  \"statistics\": {\"completed\": " << stats.Completed << ", \"failed\": "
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
    throw CommandError(stopped + "; " + std::to_string(recorded) + " frames recorded in " + folder +
      " (capture.json says where it stopped)");
  }
  Say("[capture] " + std::to_string(recorded) + " frames from " + camera->Describe() + " to " + folder + " (" +
    std::to_string(stats.Dropped) + " dropped, " + std::to_string(stats.Failed) + " failed buffers" +
    (view ? ", " + std::to_string(view->Shown) + " shown" : std::string()) + ")");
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
  c->add_option("--rate", o->Rate, "Frames per second")->capture_default_str();
  c->add_option("--exposure", o->Exposure, "Exposure in microseconds (default: the camera's)");
  c->add_option("--trigger", o->Trigger, "Trigger source (Software, Line1, ...; default: free running)");
  c->add_option("--schedule", o->Schedule, "thesis (the images follow the thesis's pattern schedule) or none")
    ->capture_default_str();
  c->add_option("--calibration", o->Calibration, "calibration.json to put in the corpus");
  c->add_option("--timeout", o->Timeout, "Seconds without a frame after which the camera is lost")->capture_default_str();
  c->add_flag("--view", o->View, "Show the frames live in a render window while recording");
  commands.push_back({ c, [o] { RunCapture(*o); } });
}
} // namespace cli
} // namespace articulate
