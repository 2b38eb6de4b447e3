#include "ArticulateCameraCommands.h"

#include "ArticulateProgress.h"

#include "vtkAravisCameraSource.h"
#include "vtkCallbackCommand.h"
#include "vtkCaptureRecorder.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkImageProperty.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <memory>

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

/// The live view: a recorder's latest image (every 8th: 25 Hz at 200 Hz,
/// the camera's ring absorbs the render) or, with live decoding, every other
/// decoded 3D frame, in a render window.
class LiveView
{
public:
  LiveView(vtkCaptureRecorder* recorder, bool decoded)
    : Shown(decoded ? recorder->GetDecodedPreview() : recorder->GetCamera()->GetOutput())
    , Every(decoded ? 2 : 8)
  {
    this->Renderer->AddActor(this->Actor);
    this->Window->AddRenderer(this->Renderer);
    this->Window->SetWindowName("articulate capture");
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* view, void* index) {
      static_cast<LiveView*>(view)->Show(*static_cast<int*>(index));
    });
    recorder->AddObserver(decoded ? vtkCaptureRecorder::DecodedFrameEvent : vtkCommand::UpdateDataEvent, this->Callback);
  }
  int GetNumberShown() const { return this->NumberShown; }

private:
  void Show(int index)
  {
    if (index % this->Every != 0)
    {
      return;
    }
    if (this->NumberShown == 0)
    {
      this->Actor->GetMapper()->SetInputData(this->Shown);
      const int* d = this->Shown->GetDimensions();
      this->Window->SetSize(std::min(d[0], 960), std::min(d[1], 720));
      if (this->Shown->GetScalarType() == VTK_UNSIGNED_SHORT)
      {
        this->Actor->GetProperty()->SetColorWindow(65535.0);
        this->Actor->GetProperty()->SetColorLevel(32767.5);
      }
      this->Renderer->ResetCamera();
    }
    this->Window->Render();
    ++this->NumberShown;
  }

  vtkImageData* Shown;
  int Every;
  int NumberShown = 0;
  vtkNew<vtkCallbackCommand> Callback;
  vtkNew<vtkImageActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
};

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
  vtkNew<vtkCaptureRecorder> recorder;
  ObserveErrors(recorder);
  vtkAravisCameraSource* camera = recorder->GetCamera();
  camera->SetCameraId(o.Camera.c_str());
  camera->SetPixelFormat(o.PixelFormat.c_str());
  camera->SetFrameRate(o.Rate);
  camera->SetExposureTime(o.Exposure);
  camera->SetTriggerSource(o.Trigger.c_str());
  camera->SetTimeout(o.Timeout);
  if (!o.Size.empty())
  {
    int width = 0, height = 0;
    ParseSize(o.Size, width, height);
    camera->SetRegion(0, 0, width, height);
  }
  recorder->SetCorpus(o.Out.c_str());
  recorder->SetSequenceId(o.Sequence.c_str());
  recorder->SetNumberOfFrames(o.Frames);
  recorder->SetSchedule(o.Schedule == "thesis" ? vtkCaptureRecorder::THESIS : vtkCaptureRecorder::NONE);
  recorder->SetCalibrationFileName(o.Calibration.c_str());
  recorder->SetForce(o.Force);
  recorder->SetLiveDecoding(o.LiveDecode);
  std::unique_ptr<LiveView> view;
  if (o.View)
  {
    view = std::make_unique<LiveView>(recorder, o.LiveDecode);
  }
  ProgressReporter progress("capturing " + std::to_string(o.Frames) + " frames from " + o.Camera);
  progress.Observe(recorder);
  const bool ok = recorder->Run();
  progress.Finish();
  if (!ok)
  {
    throw CommandError(recorder->GetErrorMessage());
  }
  Say("[capture] " + std::to_string(recorder->GetNumberOfRecordedFrames()) + " frames from " +
    camera->GetDescription() + " to " + recorder->GetSequenceFolder() + " (" +
    std::to_string(recorder->GetNumberOfDroppedBuffers()) + " dropped, " +
    std::to_string(recorder->GetNumberOfFailedBuffers()) + " failed buffers" +
    (o.LiveDecode ? ", " + std::to_string(recorder->GetNumberOfDecodedFrames()) + " decoded live" : std::string()) +
    (view ? ", " + std::to_string(view->GetNumberShown()) + " shown" : std::string()) + ")");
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
