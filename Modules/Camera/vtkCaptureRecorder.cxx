#include "vtkCaptureRecorder.h"

#include "AravisCamera.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "BeepSynchronization.h"
#include "CaptureSessionFile.h"
#include "FrameWriter.h"
#include "SpeechAudio.h"
#include "StructuredLightDecoding.h"
#include "vtkAravisCameraSource.h"
#include "vtkCorpusManifest.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkScannerCalibration.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <spawn.h>
#include <stdexcept>
#include <unistd.h>

extern char** environ;

vtkStandardNewMacro(vtkCaptureRecorder);

namespace
{
/// The thesis schedule's first images (Gray code and phase shifting, thesis
/// 3.2) before the 5-image tracking cycles.
constexpr int AbsoluteImages = 7;
constexpr int ImagesPerCycle = 5;
/// Fringe period of the thesis schedule, projector pixels.
constexpr double ThesisPeriod = 128.0;
/// Progress is reported every so many images (a render or a print per image
/// would slow a 200 Hz recording).
constexpr int ProgressInterval = 20;
/// The beep is written at this rate for aplay.
constexpr double BeepSampleRate = 44100.0;

double Now()
{
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The beep (thesis 7.1) on the sound output, when there is one: the
// toolkit's beep played by ALSA's aplay in the background. Returns whether it
// could be started.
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
  if (!std::filesystem::exists(wav))
  {
    articulate::BeepOptions beep;
    beep.Frequency = articulate::rates::BeepFrequency;
    beep.Duration = articulate::rates::BeepDuration;
    beep.Ramp = articulate::rates::BeepRamp;
    articulate::WriteAudio(wav, articulate::MakeBeep(BeepSampleRate, beep, 0.5));
  }
  pid_t pid = 0;
  const char* argv[] = { aplay.c_str(), "-q", wav.c_str(), nullptr };
  return posix_spawn(&pid, aplay.c_str(), nullptr, nullptr, const_cast<char* const*>(argv), environ) == 0;
}

/// A camera image as the decoder's grey values.
std::vector<float> GreyValues(const articulate::CameraFrame& frame)
{
  std::vector<float> grey(static_cast<std::size_t>(frame.Width) * frame.Height);
  for (std::size_t k = 0; k < grey.size(); ++k)
  {
    grey[k] = frame.Bits <= 8 ? frame.Pixels[k]
                              : static_cast<float>(frame.Pixels[2 * k] | (frame.Pixels[2 * k + 1] << 8));
  }
  return grey;
}

/// The decoded projector columns mod 256 as an upright grey picture.
void Preview(const articulate::DecodedStack& d, vtkImageData* picture)
{
  picture->SetDimensions(d.Width, d.Height, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* out = static_cast<unsigned char*>(picture->GetScalarPointer());
  for (int j = 0; j < d.Height; ++j)
  {
    for (int i = 0; i < d.Width; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(d.Height - 1 - j) * d.Width + i;
      const bool ok = d.HasAxis[0] && d.Valid[0][k];
      out[static_cast<std::size_t>(j) * d.Width + i] =
        ok ? static_cast<unsigned char>(static_cast<long>(d.Coordinate[0][k]) % 256) : 0;
    }
  }
  picture->Modified();
}
}

vtkCaptureRecorder::vtkCaptureRecorder()
  : Camera(vtkSmartPointer<vtkAravisCameraSource>::New())
  , DecodedPreview(vtkSmartPointer<vtkImageData>::New())
{
  // The camera's failures reach the user once, as this class's ErrorMessage.
  articulate::QuietMessages(this->Camera);
}

vtkCaptureRecorder::~vtkCaptureRecorder() = default;

vtkAravisCameraSource* vtkCaptureRecorder::GetCamera()
{
  return this->Camera;
}

// The camera's own counts, since its last Start (the recording's).
vtkTypeUInt64 vtkCaptureRecorder::GetNumberOfDroppedBuffers()
{
  return this->Camera->GetNumberOfDroppedBuffers();
}

vtkTypeUInt64 vtkCaptureRecorder::GetNumberOfFailedBuffers()
{
  return this->Camera->GetNumberOfFailedBuffers();
}

vtkImageData* vtkCaptureRecorder::GetDecodedPreview()
{
  return this->DecodedPreview;
}

bool vtkCaptureRecorder::Run()
{
  this->SequenceFolder.clear();
  this->NumberOfRecordedFrames = 0;
  this->NumberOfDecodedFrames = 0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] { this->Record(); }) != 0;
}

void vtkCaptureRecorder::Record()
{
  using namespace articulate;
  if (this->Corpus.empty())
  {
    throw std::runtime_error("vtkCaptureRecorder: no Corpus");
  }
  if (this->LiveDecoding && this->Schedule != THESIS)
  {
    throw std::runtime_error("live decoding needs the thesis schedule (the images' patterns)");
  }
  const std::string target = layout::SequenceFolder(this->Corpus, this->SequenceId);
  if (!this->Force && std::filesystem::exists(target))
  {
    throw std::runtime_error(
      target + ": the sequence exists (a recording); --force replaces it once the new one is complete");
  }
  CheckReplaceableFolder(target, this->Force);
  // The calibration is copied in at the end: it may not live in what is replaced.
  CheckOutputAgainstInputs(target, { this->CalibrationFileName });
  vtkAravisCameraSource* camera = this->Camera;
  if (!camera->Start())
  {
    throw std::runtime_error(camera->GetErrorMessage());
  }
  // The projector's schedule the images follow (thesis 3.2), for decode.
  PatternDescription schedule;
  if (this->Schedule == THESIS)
  {
    const int cycles = std::max(0, (this->NumberOfFrames - AbsoluteImages + ImagesPerCycle - 1) / ImagesPerCycle);
    schedule = MakeThesisSchedule(this->ProjectorSize[0], this->ProjectorSize[1], 0, ThesisPeriod, cycles);
    schedule.Images.resize(std::min(schedule.Images.size(), static_cast<std::size_t>(this->NumberOfFrames)));
  }
  // The new images go to a hidden folder beside the sequence, which an error
  // leaves in place: the frames recorded so far are not thrown away.
  const std::string folder = TemporaryFolderFor(target);
  MakeOutputFolder(folder, "articulate capture");
  MakeDirectories(folder + "/patterns");
  FrameWriter writer;
  CaptureSession session;
  session.FramesRequested = this->NumberOfFrames;
  session.FrameRate = camera->GetFrameRate();
  // Live decoding: the images of the current 3D frame, the frame before.
  std::vector<std::vector<float>> pending;
  std::unique_ptr<DecodedStack> previous;
  session.StartBeep = Now();
  bool played = this->PlayBeeps && PlayBeep(folder);
  for (int i = 0; i < this->NumberOfFrames; ++i)
  {
    if (!camera->Grab())
    {
      session.Complete = false;
      session.Reason = camera->GetErrorMessage();
      break;
    }
    CameraFrame frame = std::move(*camera->TakeLastFrame());
    char name[32];
    std::snprintf(name, sizeof(name), "image_%05d.png", i);
    const bool patterned = i < static_cast<int>(schedule.Images.size());
    session.Images.push_back({ i, std::string("patterns/") + name, patterned ? i : -1, frame.FrameId,
      frame.Timestamp, frame.SystemTimestamp });
    this->InvokeEvent(vtkCommand::UpdateDataEvent, &i);
    if (this->LiveDecoding && patterned)
    {
      // Each complete 3D frame decoded (its images as the schedule says),
      // tracked from the one before.
      pending.push_back(GreyValues(frame));
      const int f = schedule.Images[static_cast<std::size_t>(i)].Frame;
      const bool last = i + 1 == static_cast<int>(schedule.Images.size()) ||
        schedule.Images[static_cast<std::size_t>(i + 1)].Frame != f;
      if (last)
      {
        try
        {
          const PatternDescription d = schedule.SelectFrame(f);
          previous = std::make_unique<DecodedStack>(previous && !d.IsAbsolute(0)
              ? TrackStack(d, pending, frame.Width, frame.Height, *previous)
              : DecodeStack(d, pending, frame.Width, frame.Height));
          Preview(*previous, this->DecodedPreview);
          ++this->NumberOfDecodedFrames;
          int decoded = f;
          this->InvokeEvent(DecodedFrameEvent, &decoded);
        }
        catch (const std::exception& e)
        {
          vtkDebugMacro(<< "frame " << f << " not decoded live: " << e.what());
        }
        pending.clear();
      }
    }
    writer.Write(folder + "/patterns/" + name, std::move(frame));
    ++this->NumberOfRecordedFrames;
    if (i % ProgressInterval == 0)
    {
      double progress = (i + 1.0) / this->NumberOfFrames;
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
  }
  session.EndBeep = Now();
  played = this->PlayBeeps && PlayBeep(folder) && played;
  camera->Stop();
  writer.Finish();
  session.BeepsPlayed = played;
  session.Camera = camera->GetDescription();
  session.FramesRecorded = this->NumberOfRecordedFrames;
  session.Completed = camera->GetNumberOfCompletedBuffers();
  session.Failed = camera->GetNumberOfFailedBuffers();
  session.MissingPackets = camera->GetNumberOfMissingPacketBuffers();
  session.Dropped = camera->GetNumberOfDroppedBuffers();
  WriteCaptureSession(session, folder + "/capture.json");
  schedule.Images.resize(std::min(schedule.Images.size(), static_cast<std::size_t>(this->NumberOfRecordedFrames)));
  if (!schedule.Images.empty())
  {
    WritePatternDescription(schedule, folder + "/patterns/patterns.json");
  }
  CheckReplaceableFolder(target, this->Force); // again: the name may have been taken meanwhile
  ReplaceFolder(folder, target);
  this->SequenceFolder = target;
  vtkNew<vtkCorpusManifest> manifest;
  const std::string manifestFile = layout::Manifest(this->Corpus);
  if (std::filesystem::exists(manifestFile) && !manifest->Read(manifestFile))
  {
    throw std::runtime_error(manifest->GetErrorMessage());
  }
  manifest->SetName(manifest->GetName()[0] ? manifest->GetName() : "capture");
  manifest->SetImageSize(camera->GetFrameWidth(), camera->GetFrameHeight());
  manifest->SetCameraFrameRate(session.FrameRate);
  if (manifest->FindSequence(this->SequenceId) < 0)
  {
    const int frames3D = schedule.Images.empty() ? this->NumberOfRecordedFrames : schedule.GetNumberOfFrames();
    manifest->AddSequence(this->SequenceId, std::max(1, frames3D));
  }
  if (!manifest->Write(manifestFile))
  {
    throw std::runtime_error(manifest->GetErrorMessage());
  }
  if (!this->CalibrationFileName.empty())
  {
    vtkNew<vtkScannerCalibration> calibration;
    if (!calibration->Read(this->CalibrationFileName) || !calibration->Write(layout::Calibration(this->Corpus)))
    {
      throw std::runtime_error(calibration->GetErrorMessage());
    }
  }
  if (!session.Complete)
  {
    throw std::runtime_error(session.Reason + "; " + std::to_string(this->NumberOfRecordedFrames) +
      " frames recorded in " + target + " (capture.json says where it stopped)");
  }
}

void vtkCaptureRecorder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Corpus: " << this->Corpus << "\n";
  os << indent << "SequenceId: " << this->SequenceId << "\n";
  os << indent << "NumberOfFrames: " << this->NumberOfFrames << "\n";
  os << indent << "Schedule: " << (this->Schedule == THESIS ? "thesis" : "none") << "\n";
  os << indent << "Force: " << this->Force << "\n";
  os << indent << "LiveDecoding: " << this->LiveDecoding << "\n";
  os << indent << "PlayBeeps: " << this->PlayBeeps << "\n";
}
