#include "vtkMeshInspector.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateFigureFiles.h"
#include "ArticulateTimeSteps.h"
#include "PhonemeSegmentTable.h"
#include "SpeechAudio.h"
#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCoordinate.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeInventory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

vtkStandardNewMacro(vtkMeshInspector);

namespace
{
// The window's layout (normalized): the strip below, the faces above it.
constexpr double StripHeight = 0.28;
// The strip's rows (normalized within the strip): waveform, bars, labels.
constexpr double WaveCentre = 0.66, WaveHalfHeight = 0.24;
constexpr double BarBottom = 0.08, VowelTop = 0.36, ConsonantTop = 0.28, SilenceTop = 0.16;
constexpr double LabelHeight = 0.39;
// Envelope columns of the waveform.
constexpr int WaveColumns = 800;
// Playback timer (ms).
constexpr int PlaybackTick = 40;
// As the video shows the face (vtkAnimationVideoWriter).
constexpr double CameraDistanceInHeights = 4.0;
constexpr double ViewAngle = 18.0;
constexpr double Skin[3] = { 0.85, 0.78, 0.72 };
constexpr double Background[3] = { 0.12, 0.12, 0.14 };
constexpr double StripBackground[3] = { 0.08, 0.08, 0.09 };

std::string Seconds(double t)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f s", t);
  return text;
}

/// A 2D actor drawing a polydata given in the renderer's normalized viewport coordinates.
vtkSmartPointer<vtkActor2D> Overlay(vtkPolyData* data, const double colour[3])
{
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(data);
  mapper->SetTransformCoordinate(coordinate);
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  return actor;
}

/// Text at (x, y) of the renderer (normalized), its top there when `top`, centred on x when `centred`.
vtkSmartPointer<vtkTextActor> Label(const std::string& text, double x, double y, int size, bool centred, bool top = false)
{
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(x, y);
  actor->GetTextProperty()->SetFontSize(size);
  actor->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  if (centred)
  {
    actor->GetTextProperty()->SetJustificationToCentered();
  }
  if (top)
  {
    actor->GetTextProperty()->SetVerticalJustificationToTop();
  }
  return actor;
}
} // namespace

struct vtkMeshInspector::Internals
{
  struct Panel
  {
    vtkSmartPointer<vtkAlgorithmOutput> Port;
    std::vector<double> Times;
    vtkNew<vtkPolyData> Face;
    vtkNew<vtkPolyDataNormals> Normals;
    vtkNew<vtkPolyDataMapper> Mapper;
    vtkNew<vtkActor> Actor;
    vtkNew<vtkRenderer> Renderer;
    vtkSmartPointer<vtkTextActor> Caption;
  };
  Panel Faces[2];
  int Panels = 0;
  vtkSmartPointer<vtkTable> Segments;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Strip;
  vtkNew<vtkPolyData> Cursor;
  vtkSmartPointer<vtkTextActor> Clock;
  bool Built = false;
  bool Playing = false;
  double PlayFrom = 0.0;
  std::chrono::steady_clock::time_point PlayStart;
  double Duration = 0.0;
  double Period = 0.04;

  /// One panel of faces per port, side by side above the strip, with their captions.
  void BuildPanels(vtkRenderWindow* window, const std::string& title, const std::string& comparisonTitle);
  /// The strip below: the waveform, the phoneme bars and labels, the cursor and the clock.
  void BuildStrip(vtkRenderWindow* window, const std::string& audioFile, double audioOffset);
  /// Every panel's face at `time` (from each one's first time step).
  void ShowFaces(double time);
  /// The cursor and the clock (with the phoneme spoken) at `time`.
  void ShowCursor(double time);
};

vtkMeshInspector::vtkMeshInspector()
  : Scene(new Internals)
{
}

vtkMeshInspector::~vtkMeshInspector() = default;

void vtkMeshInspector::SetMeshConnection(vtkAlgorithmOutput* port)
{
  this->Scene->Faces[0].Port = port;
  this->Scene->Built = false;
  this->Modified();
}

void vtkMeshInspector::SetComparisonConnection(vtkAlgorithmOutput* port)
{
  this->Scene->Faces[1].Port = port;
  this->Scene->Built = false;
  this->Modified();
}

void vtkMeshInspector::SetSegments(vtkTable* segments)
{
  this->Scene->Segments = segments;
  this->Scene->Built = false;
  this->Modified();
}

vtkRenderWindow* vtkMeshInspector::GetRenderWindow()
{
  if (!this->Scene->Window)
  {
    this->Scene->Window = articulate::figures::NewFigureWindow(this->Size[0], this->Size[1]);
  }
  return this->Scene->Window;
}

double vtkMeshInspector::GetDuration()
{
  return this->Scene->Duration;
}

namespace
{
// The waveform as min/max bars, WaveColumns across the strip.
vtkSmartPointer<vtkActor2D> WaveformOverlay(const articulate::AudioSignal& audio, double duration, double offset)
{
  float peak = 1e-6f;
  for (float v : audio.Samples)
  {
    peak = std::max(peak, std::abs(v));
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (int c = 0; c < WaveColumns; ++c)
  {
    const double t0 = duration * c / WaveColumns + offset;
    const double t1 = duration * (c + 1) / WaveColumns + offset;
    const auto i0 = static_cast<long long>(std::max(0.0, t0 * audio.SampleRate));
    const auto i1 = std::min(static_cast<long long>(audio.Samples.size()), static_cast<long long>(t1 * audio.SampleRate));
    float lo = 0.0f, hi = 0.0f;
    for (long long i = i0; i < i1; ++i)
    {
      lo = std::min(lo, audio.Samples[static_cast<std::size_t>(i)]);
      hi = std::max(hi, audio.Samples[static_cast<std::size_t>(i)]);
    }
    const double x = (c + 0.5) / WaveColumns;
    const vtkIdType a = points->InsertNextPoint(x, WaveCentre + WaveHalfHeight * lo / peak, 0);
    const vtkIdType b = points->InsertNextPoint(x, WaveCentre + WaveHalfHeight * hi / peak, 0);
    const vtkIdType ids[2] = { a, b };
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> wave;
  wave->SetPoints(points);
  wave->SetLines(lines);
  const double colour[3] = { 0.55, 0.75, 0.95 };
  return Overlay(wave, colour);
}

// The phonemes as bars (vowels red and tallest, consonants blue, silence
// grey), labelled, added to the strip.
void AddPhonemeBars(vtkRenderer* strip, const std::vector<articulate::PhonemeSegment>& segments, double duration)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> bars;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (const articulate::PhonemeSegment& segment : segments)
  {
    const double x0 = std::clamp(segment.Start / duration, 0.0, 1.0);
    const double x1 = std::clamp(segment.End / duration, 0.0, 1.0);
    if (x1 <= x0)
    {
      continue;
    }
    const bool vowel = vtkPhonemeInventory::IsVowel(segment.Label);
    const bool consonant = vtkPhonemeInventory::IsConsonant(segment.Label);
    const double top = vowel ? VowelTop : consonant ? ConsonantTop : SilenceTop;
    const double gap = 0.0008;
    const vtkIdType first = points->InsertNextPoint(x0 + gap, BarBottom, 0);
    points->InsertNextPoint(x1 - gap, BarBottom, 0);
    points->InsertNextPoint(x1 - gap, top, 0);
    points->InsertNextPoint(x0 + gap, top, 0);
    const vtkIdType ids[4] = { first, first + 1, first + 2, first + 3 };
    bars->InsertNextCell(4, ids);
    const unsigned char vowelColour[3] = { 220, 60, 50 }, consonantColour[3] = { 50, 90, 220 },
                        silenceColour[3] = { 110, 110, 110 };
    colours->InsertNextTypedTuple(vowel ? vowelColour : consonant ? consonantColour : silenceColour);
    if (vowel || consonant)
    {
      strip->AddActor2D(Label(segment.Label, 0.5 * (x0 + x1), LabelHeight, 11, true));
    }
  }
  vtkNew<vtkPolyData> timeline;
  timeline->SetPoints(points);
  timeline->SetPolys(bars);
  timeline->GetCellData()->SetScalars(colours);
  const double white[3] = { 1, 1, 1 };
  vtkSmartPointer<vtkActor2D> actor = Overlay(timeline, white);
  auto* mapper = vtkPolyDataMapper2D::SafeDownCast(actor->GetMapper());
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  strip->AddActor2D(actor);
}
} // namespace

void vtkMeshInspector::Internals::BuildPanels(
  vtkRenderWindow* window, const std::string& title, const std::string& comparisonTitle)
{
  using namespace articulate;
  this->Panels = this->Faces[1].Port ? 2 : 1;
  this->Duration = 0.0;
  for (int p = 0; p < this->Panels; ++p)
  {
    Panel& panel = this->Faces[p];
    panel.Times = TimeStepsOf(panel.Port);
    if (panel.Times.empty())
    {
      throw std::runtime_error(std::string("vtkMeshInspector: the ") + (p ? "comparison" : "faces") +
        " have no time steps (not an animation)");
    }
    const double period = SamplePeriodOf(panel.Times, 0.04);
    if (p == 0)
    {
      this->Period = period;
    }
    this->Duration = std::max(this->Duration, panel.Times.back() - panel.Times.front() + period);
    panel.Normals->SetInputData(panel.Face);
    panel.Normals->SplittingOff();
    panel.Mapper->SetInputConnection(panel.Normals->GetOutputPort());
    vtkNew<vtkLookupTable> grey;
    grey->SetSaturationRange(0, 0);
    grey->SetHueRange(0, 0);
    grey->SetValueRange(0, 1);
    grey->Build();
    panel.Mapper->SetLookupTable(grey);
    panel.Actor->SetMapper(panel.Mapper);
    panel.Actor->GetProperty()->SetColor(Skin[0], Skin[1], Skin[2]);
    panel.Renderer->RemoveAllViewProps();
    panel.Renderer->AddActor(panel.Actor);
    panel.Renderer->SetBackground(Background[0], Background[1], Background[2]);
    panel.Renderer->SetViewport(p * 1.0 / this->Panels, StripHeight, (p + 1) * 1.0 / this->Panels, 1.0);
    panel.Caption = Label(p ? comparisonTitle : title, 0.02, 0.97, 14, false, true);
    panel.Renderer->AddActor2D(panel.Caption);
    window->AddRenderer(panel.Renderer);
  }
}

void vtkMeshInspector::Internals::BuildStrip(vtkRenderWindow* window, const std::string& audioFile, double audioOffset)
{
  using namespace articulate;
  this->Strip->RemoveAllViewProps();
  this->Strip->SetViewport(0.0, 0.0, 1.0, StripHeight);
  this->Strip->SetBackground(StripBackground[0], StripBackground[1], StripBackground[2]);
  std::vector<PhonemeSegment> segments;
  if (this->Segments)
  {
    segments = TableToSegments(this->Segments);
    for (const PhonemeSegment& segment : segments)
    {
      this->Duration = std::max(this->Duration, segment.End);
    }
  }
  AudioSignal audio;
  if (!audioFile.empty())
  {
    audio = ReadAudio(audioFile);
    this->Duration = std::max(this->Duration, audio.GetDuration() - audioOffset);
  }
  if (!audio.Samples.empty())
  {
    this->Strip->AddActor2D(WaveformOverlay(audio, this->Duration, audioOffset));
  }
  if (!segments.empty())
  {
    AddPhonemeBars(this->Strip, segments, this->Duration);
  }
  vtkNew<vtkPoints> cursorPoints;
  cursorPoints->InsertNextPoint(0, 0, 0);
  cursorPoints->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> cursorLine;
  const vtkIdType ids[2] = { 0, 1 };
  cursorLine->InsertNextCell(2, ids);
  this->Cursor->SetPoints(cursorPoints);
  this->Cursor->SetLines(cursorLine);
  const double yellow[3] = { 1.0, 0.85, 0.2 };
  this->Strip->AddActor2D(Overlay(this->Cursor, yellow));
  this->Clock = Label("", 0.005, 0.96, 13, false, true);
  this->Strip->AddActor2D(this->Clock);
  window->AddRenderer(this->Strip);
}

void vtkMeshInspector::Internals::ShowFaces(double time)
{
  using namespace articulate;
  for (int p = 0; p < this->Panels; ++p)
  {
    Panel& panel = this->Faces[p];
    vtkAlgorithm* producer = panel.Port->GetProducer();
    producer->UpdateTimeStep(panel.Times.front() + time);
    auto* mesh = vtkPolyData::SafeDownCast(producer->GetOutputDataObject(panel.Port->GetIndex()));
    if (!mesh || mesh->GetNumberOfPoints() == 0)
    {
      throw std::runtime_error("vtkMeshInspector: no face at " + Seconds(time));
    }
    const bool first = panel.Face->GetNumberOfPoints() == 0;
    panel.Face->ShallowCopy(mesh);
    vtkDataArray* texture = panel.Face->GetPointData()->GetArray(names::Texture);
    if (texture)
    {
      panel.Face->GetPointData()->SetScalars(texture);
      panel.Mapper->SetScalarRange(0.0, texture->GetRange(0)[1] > 1.0 ? 255.0 : 1.0);
    }
    panel.Mapper->SetScalarVisibility(texture != nullptr);
    if (first)
    {
      // Seen as the scanner's camera sees it: from the origin, image rows downwards.
      double bounds[6];
      panel.Face->GetBounds(bounds);
      const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
        0.5 * (bounds[4] + bounds[5]) };
      vtkCamera* camera = panel.Renderer->GetActiveCamera();
      camera->SetFocalPoint(centre);
      camera->SetPosition(centre[0], centre[1], centre[2] - CameraDistanceInHeights * (bounds[3] - bounds[2]));
      camera->SetViewUp(0, -1, 0);
      camera->SetViewAngle(ViewAngle);
      panel.Renderer->ResetCameraClippingRange();
    }
  }
}

void vtkMeshInspector::Internals::ShowCursor(double time)
{
  using namespace articulate;
  const double x = this->Duration > 0 ? time / this->Duration : 0.0;
  this->Cursor->GetPoints()->SetPoint(0, x, 0.0, 0.0);
  this->Cursor->GetPoints()->SetPoint(1, x, 1.0, 0.0);
  this->Cursor->GetPoints()->Modified();
  std::string phoneme;
  if (this->Segments)
  {
    for (const PhonemeSegment& segment : TableToSegments(this->Segments))
    {
      if (segment.Start <= time && time < segment.End)
      {
        phoneme = segment.Label;
      }
    }
  }
  this->Clock->SetInput((Seconds(time) + " of " + Seconds(this->Duration) + (phoneme.empty() ? "" : "   " + phoneme)).c_str());
}

bool vtkMeshInspector::SetTime(double t)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    Internals& s = *this->Scene;
    vtkRenderWindow* window = this->GetRenderWindow();
    if (!s.Built)
    {
      if (!s.Faces[0].Port)
      {
        throw std::runtime_error("vtkMeshInspector: no faces (SetMeshConnection)");
      }
      window->GetRenderers()->RemoveAllItems();
      s.BuildPanels(window, this->Title, this->ComparisonTitle);
      s.BuildStrip(window, this->AudioFile, this->AudioOffset);
      s.Built = true;
      s.Faces[0].Renderer->SetActiveCamera(nullptr);
    }
    this->Time = std::clamp(t, 0.0, s.Duration);
    s.ShowFaces(this->Time);
    s.ShowCursor(this->Time);
  }) != 0;
}

bool vtkMeshInspector::Screenshot(const char* fileName)
{
  if (!this->Scene->Built && !this->SetTime(this->Time))
  {
    return false;
  }
  return articulate::RunReportingErrors(this, this->ErrorMessage,
           [&] { articulate::figures::SaveWindow(this->GetRenderWindow(), fileName ? fileName : ""); }) != 0;
}

void vtkMeshInspector::Start()
{
  if (!this->Scene->Built && !this->SetTime(this->Time))
  {
    return;
  }
  vtkRenderWindow* window = this->GetRenderWindow();
  window->SetOffScreenRendering(0);
  window->SetWindowName(this->Title.empty() ? "Articulate" : this->Title.c_str());
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  interactor->Initialize();
  vtkNew<vtkCallbackCommand> events;
  events->SetClientData(this);
  events->SetCallback([](vtkObject* caller, unsigned long event, void* client, void*) {
    auto* self = static_cast<vtkMeshInspector*>(client);
    auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
    Internals& s = *self->Scene;
    if (event == vtkCommand::KeyPressEvent)
    {
      const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
      if (key == "space")
      {
        s.Playing = !s.Playing;
        if (s.Playing)
        {
          s.PlayFrom = self->Time >= s.Duration ? 0.0 : self->Time;
          s.PlayStart = std::chrono::steady_clock::now();
          interactor->CreateRepeatingTimer(PlaybackTick);
        }
      }
      else if (key == "Left" || key == "Right" || key == "Home")
      {
        s.Playing = false;
        self->SetTime(key == "Home" ? 0.0 : self->Time + (key == "Left" ? -s.Period : s.Period));
      }
    }
    else if (event == vtkCommand::TimerEvent && s.Playing)
    {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.PlayStart).count();
      self->SetTime(s.PlayFrom + elapsed);
      s.Playing = self->Time < s.Duration;
    }
    else if (event == vtkCommand::LeftButtonPressEvent)
    {
      int* position = interactor->GetEventPosition();
      int* size = interactor->GetRenderWindow()->GetSize();
      if (position[1] < StripHeight * size[1])
      {
        s.Playing = false;
        self->SetTime(s.Duration * position[0] / std::max(1, size[0]));
      }
    }
    interactor->Render();
  });
  interactor->AddObserver(vtkCommand::KeyPressEvent, events);
  interactor->AddObserver(vtkCommand::TimerEvent, events);
  interactor->AddObserver(vtkCommand::LeftButtonPressEvent, events, 1.0);
  window->Render();
  interactor->Start();
}

void vtkMeshInspector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Title: " << this->Title << "\n";
  os << indent << "AudioFile: " << this->AudioFile << "\n";
  os << indent << "AudioOffset: " << this->AudioOffset << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "Time: " << this->Time << "\n";
}
