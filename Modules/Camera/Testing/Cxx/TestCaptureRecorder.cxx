// vtkCaptureRecorder, what `articulate capture` runs, against Aravis's
// in-process fake camera: 22 images of the thesis schedule recorded into a
// corpus sequence; capture.json read back by ReadCaptureSession (every image,
// its pattern, increasing frame ids and times, the file on disk); the events
// a live view observes, one per image and one per live-decoded 3D frame;
// patterns.json and corpus.json; an existing recording refused without Force
// and left byte for byte; a bad camera id refused with nothing written.
// CaptureSessionFile round trip with a reason holding quotes and a newline
// (the hand-written JSON it replaced broke on them), and a file whose frame
// list contradicts its count refused.
#include "ArticulateTestCheck.h"
#include "CaptureSessionFile.h"
#include "vtkAravisCameraSource.h"
#include "vtkCallbackCommand.h"
#include "vtkCaptureRecorder.h"
#include "vtkCorpusManifest.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
std::string Bytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Counts
{
  int Images = 0;
  int Decoded = 0;
};
}

int TestCaptureRecorder(int, char*[])
{
  using namespace articulate;
  using articulate_test::ErrorOf;
  int failures = 0;
  const std::string corpus = articulate_test::Output("recorder-corpus");
  std::filesystem::remove_all(corpus);

  vtkNew<vtkCaptureRecorder> recorder;
  recorder->GetCamera()->SetCameraId("Fake_1");
  recorder->GetCamera()->SetRegion(0, 0, 160, 120);
  recorder->GetCamera()->SetExposureTime(10000);
  recorder->GetCamera()->SetFrameRate(200);
  recorder->SetCorpus(corpus.c_str());
  recorder->SetNumberOfFrames(22);
  recorder->SetLiveDecoding(true);
  recorder->PlayBeepsOff();
  Counts counts;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&counts);
  counter->SetCallback([](vtkObject*, unsigned long event, void* data, void*) {
    auto* c = static_cast<Counts*>(data);
    (event == vtkCommand::UpdateDataEvent ? c->Images : c->Decoded) += 1;
  });
  recorder->AddObserver(vtkCommand::UpdateDataEvent, counter);
  recorder->AddObserver(vtkCaptureRecorder::DecodedFrameEvent, counter);
  ARTICULATE_CHECK(failures, recorder->Run(), recorder->GetErrorMessage());
  const std::string folder = corpus + "/sequences/capture";
  ARTICULATE_CHECK(failures, recorder->GetSequenceFolder() == folder, recorder->GetSequenceFolder());
  ARTICULATE_CHECK(failures, recorder->GetNumberOfRecordedFrames() == 22, recorder->GetNumberOfRecordedFrames());
  // 22 images: 7 absolute ones, then 3 tracking cycles of 5: 4 3D frames decoded.
  ARTICULATE_CHECK(failures, counts.Images == 22 && counts.Decoded == 4 && recorder->GetNumberOfDecodedFrames() == 4,
    counts.Images << " images, " << counts.Decoded << " decoded");
  const int* preview = recorder->GetDecodedPreview()->GetDimensions();
  ARTICULATE_CHECK(failures, preview[0] == 160 && preview[1] == 120, preview[0] << "x" << preview[1]);

  CaptureSession session;
  ARTICULATE_CHECK(failures, ErrorOf([&] { session = ReadCaptureSession(folder + "/capture.json"); }).empty(),
    ErrorOf([&] { ReadCaptureSession(folder + "/capture.json"); }));
  ARTICULATE_CHECK(failures, session.Complete && session.FramesRequested == 22 && session.FramesRecorded == 22 &&
      session.Images.size() == 22 && session.Camera.find("Fake_1") != std::string::npos && !session.BeepsPlayed,
    session.FramesRecorded << " recorded, camera " << session.Camera);
  int ordered = 0, onDisk = 0;
  for (std::size_t k = 0; k < session.Images.size(); ++k)
  {
    const CaptureSession::Image& image = session.Images[k];
    ordered += image.Index == static_cast<int>(k) && image.Pattern == static_cast<int>(k) &&
      (k == 0 || (image.FrameId > session.Images[k - 1].FrameId && image.TimestampNs > session.Images[k - 1].TimestampNs));
    onDisk += articulate_test::FileExists(folder + "/" + image.File);
  }
  ARTICULATE_CHECK(failures, ordered == 22 && onDisk == 22, ordered << " in order, " << onDisk << " on disk");
  ARTICULATE_CHECK(failures, articulate_test::FileExists(folder + "/patterns/patterns.json"), "patterns.json");
  vtkNew<vtkCorpusManifest> manifest;
  ARTICULATE_CHECK(failures, manifest->Read(corpus + "/corpus.json") && manifest->FindSequence("capture") == 0 &&
      manifest->GetImageSize()[0] == 160 && manifest->GetImageSize()[1] == 120,
    manifest->GetErrorMessage());

  // A recording cannot be redone: refused without Force, nothing touched.
  const std::string recorded = Bytes(folder + "/capture.json");
  recorder->RemoveAllObservers();
  recorder->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
  recorder->SetNumberOfFrames(5);
  ARTICULATE_CHECK(failures, !recorder->Run() && std::string(recorder->GetErrorMessage()).find("the sequence exists") != std::string::npos,
    recorder->GetErrorMessage());
  ARTICULATE_CHECK(failures, Bytes(folder + "/capture.json") == recorded, "capture.json changed");
  // With Force, still not when the calibration to copy lives in the recording replaced.
  std::ofstream(folder + "/calibration.json") << "{}";
  recorder->SetForce(true);
  recorder->SetCalibrationFileName((folder + "/calibration.json").c_str());
  ARTICULATE_CHECK(failures,
    !recorder->Run() && std::string(recorder->GetErrorMessage()).find("holding the input") != std::string::npos,
    recorder->GetErrorMessage());
  ARTICULATE_CHECK(failures, Bytes(folder + "/capture.json") == recorded && articulate_test::FileExists(folder + "/calibration.json"),
    "the recording or its calibration changed");
  recorder->SetForce(false);
  recorder->SetCalibrationFileName("");

  // A camera that is not there: one reason, no sequence.
  vtkNew<vtkCaptureRecorder> nowhere;
  nowhere->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
  nowhere->GetCamera()->SetCameraId("no-such-camera");
  nowhere->SetCorpus(corpus.c_str());
  nowhere->SetSequenceId("elsewhere");
  nowhere->SetNumberOfFrames(3);
  ARTICULATE_CHECK(failures, !nowhere->Run() && std::string(nowhere->GetErrorMessage()).find("no-such-camera") != std::string::npos,
    nowhere->GetErrorMessage());
  ARTICULATE_CHECK(failures, !std::filesystem::exists(corpus + "/sequences/elsewhere"), "a folder for a camera that never opened");

  // The session file round trip: a reason with quotes and a newline.
  CaptureSession stopped = session;
  stopped.Complete = false;
  stopped.Reason = "camera \"GV-1\" lost\nafter a cable pull";
  stopped.FramesRecorded = 3;
  stopped.Images.resize(3);
  stopped.Images[2].Pattern = -1;
  const std::string file = articulate_test::Output("stopped-capture.json");
  WriteCaptureSession(stopped, file);
  CaptureSession back;
  ARTICULATE_CHECK(failures, ErrorOf([&] { back = ReadCaptureSession(file); }).empty(), ErrorOf([&] { ReadCaptureSession(file); }));
  ARTICULATE_CHECK(failures, !back.Complete && back.Reason == stopped.Reason && back.Images.size() == 3 &&
      back.Images[2].Pattern == -1 && back.Images[1].FrameId == stopped.Images[1].FrameId &&
      back.StartBeep == stopped.StartBeep,
    back.Reason);
  std::string text = Bytes(file);
  const std::size_t at = text.find("\"frames_recorded\": 3");
  ARTICULATE_CHECK(failures, at != std::string::npos, text.substr(0, 200));
  if (at != std::string::npos)
  {
    text.replace(at, std::string("\"frames_recorded\": 3").size(), "\"frames_recorded\": 4");
    std::ofstream(file, std::ios::binary) << text;
    const std::string error = ErrorOf([&] { ReadCaptureSession(file); });
    ARTICULATE_CHECK(failures, error.find("lists 3 images for 4 frames recorded") != std::string::npos, error);
  }
  return failures == 0 ? 0 : 1;
}
