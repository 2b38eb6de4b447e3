#include "vtkAnimationVideoWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateFigureFiles.h"
#include "ArticulateTimeSteps.h"
#include "ProcessPipe.h"
#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkAnimationVideoWriter);

namespace
{
// How the face is framed: the camera's distance in face heights and its
// view angle (degrees), as the model's figures show it (vtkModelFigureWriter).
constexpr double CameraDistanceInHeights = 4.0;
constexpr double ViewAngle = 18.0;
// Skin where the mesh has no texture (RGB), and the background.
constexpr double Skin[3] = { 0.85, 0.78, 0.72 };
constexpr double Background[3] = { 0.12, 0.12, 0.14 };

std::string Seconds(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.6f", value);
  return text;
}
} // namespace

vtkAnimationVideoWriter::vtkAnimationVideoWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

int vtkAnimationVideoWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

bool vtkAnimationVideoWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection || this->FileName.empty())
    {
      throw std::runtime_error("vtkAnimationVideoWriter: no input or no FileName");
    }
    if (!ProcessPipe::Available(this->FFmpegExecutable))
    {
      throw std::runtime_error(this->FileName + ": " + this->FFmpegExecutable +
        " is not installed (the Debian package ffmpeg makes the video)");
    }
    vtkAlgorithm* producer = connection->GetProducer();
    const std::vector<double> times = articulate::TimeStepsOf(connection);
    if (times.empty())
    {
      throw std::runtime_error(this->FileName + ": the input has no time steps (not an animation)");
    }
    const double frame = 1.0 / this->FramesPerSecond;
    // The input's last sample lasts one sample period, as each before it.
    const double period = SamplePeriodOf(times, frame);
    const double duration = this->Duration > 0.0 ? this->Duration : times.back() - times.front() + period;
    const int frames = std::max(1, static_cast<int>(std::ceil(duration * this->FramesPerSecond - 1e-9)));
    const int width = this->Width - this->Width % 2;
    const int height = this->Height - this->Height % 2;

    // The scene: the face, lit, seen from the scanner's camera.
    vtkNew<vtkPolyData> face;
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(face);
    normals->SplittingOff();
    vtkNew<vtkLookupTable> grey;
    grey->SetSaturationRange(0, 0);
    grey->SetHueRange(0, 0);
    grey->SetValueRange(0, 1);
    grey->Build();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(normals->GetOutputPort());
    mapper->SetLookupTable(grey);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(Skin[0], Skin[1], Skin[2]);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(Background[0], Background[1], Background[2]);
    renderer->AddActor(actor);
    vtkSmartPointer<vtkRenderWindow> window = figures::NewFigureWindow(width, height);
    // Mesa's software renderer (Xvfb) spends most of a frame resolving 8x
    // multisampling: FXAA smooths the edges at a fraction of the cost.
    window->SetMultiSamples(0);
    renderer->UseFXAAOn();
    figures::ShowRenderer(window, renderer);
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff(); // each frame is rendered just before it is read

    AtomicFile atomic(this->FileName);
    std::vector<std::string> command{ this->FFmpegExecutable, "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size", std::to_string(width) + "x" + std::to_string(height),
      "-framerate", Seconds(this->FramesPerSecond), "-i", "pipe:0" };
    if (!this->AudioFile.empty())
    {
      if (this->AudioOffset >= 0.0)
      {
        command.insert(command.end(), { "-ss", Seconds(this->AudioOffset) });
      }
      else
      {
        command.insert(command.end(), { "-itsoffset", Seconds(-this->AudioOffset) });
      }
      command.insert(command.end(), { "-i", this->AudioFile, "-map", "0:v:0", "-map", "1:a:0", "-c:a", "aac", "-b:a", "160k" });
    }
    // VTK's images start at the bottom row: flipped for the video.
    command.insert(command.end(), { "-vf", "vflip", "-c:v", "libx264", "-preset", "veryfast", "-crf",
      std::to_string(this->Quality), "-pix_fmt", "yuv420p", "-t", Seconds(frames * frame), "-movflags", "+faststart",
      "-f", "mp4", atomic.GetTemporaryPath() });
    ProcessPipe ffmpeg(command);

    for (int f = 0; f < frames; ++f)
    {
      producer->UpdateTimeStep(times.front() + f * frame);
      auto* mesh = vtkPolyData::SafeDownCast(producer->GetOutputDataObject(connection->GetIndex()));
      if (!mesh || mesh->GetNumberOfPoints() == 0)
      {
        throw std::runtime_error(this->FileName + ": frame " + std::to_string(f) + " gave no mesh");
      }
      face->ShallowCopy(mesh);
      vtkDataArray* texture = face->GetPointData()->GetArray(names::Texture);
      if (texture)
      {
        face->GetPointData()->SetScalars(texture);
        mapper->SetScalarRange(0.0, texture->GetRange(0)[1] > 1.0 ? 255.0 : 1.0);
      }
      mapper->SetScalarVisibility(texture != nullptr);
      if (f == 0)
      {
        double bounds[6];
        mesh->GetBounds(bounds);
        const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
          0.5 * (bounds[4] + bounds[5]) };
        const double faceHeight = bounds[3] - bounds[2];
        vtkCamera* camera = renderer->GetActiveCamera();
        camera->SetFocalPoint(centre);
        camera->SetPosition(centre[0], centre[1], centre[2] - CameraDistanceInHeights * faceHeight);
        camera->SetViewUp(0, -1, 0);
        camera->SetViewAngle(ViewAngle);
        renderer->ResetCameraClippingRange();
      }
      window->Render();
      grab->Modified();
      grab->Update();
      vtkUnsignedCharArray* pixels = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
      if (!pixels || pixels->GetNumberOfComponents() < 3 ||
        pixels->GetNumberOfTuples() != static_cast<vtkIdType>(width) * height)
      {
        throw std::runtime_error(this->FileName + ": the rendered frame has another size than the video");
      }
      if (pixels->GetNumberOfComponents() == 3)
      {
        ffmpeg.Write(pixels->GetPointer(0), static_cast<std::size_t>(width) * height * 3);
      }
      else
      {
        std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
        const int c = pixels->GetNumberOfComponents();
        for (std::size_t p = 0; p < rgb.size() / 3; ++p)
        {
          for (int k = 0; k < 3; ++k)
          {
            rgb[3 * p + k] = pixels->GetValue(static_cast<vtkIdType>(p * c + k));
          }
        }
        ffmpeg.Write(rgb.data(), rgb.size());
      }
      double progress = static_cast<double>(f + 1) / frames;
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
    ffmpeg.Finish();
    atomic.Commit();
    this->NumberOfFrames = frames;
  }) != 0;
}

void vtkAnimationVideoWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "AudioFile: " << this->AudioFile << "\n";
  os << indent << "AudioOffset: " << this->AudioOffset << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
  os << indent << "Duration: " << this->Duration << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "Quality: " << this->Quality << "\n";
  os << indent << "FFmpegExecutable: " << this->FFmpegExecutable << "\n";
}
