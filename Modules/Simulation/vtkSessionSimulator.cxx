#include "vtkSessionSimulator.h"

#include "ScanFrameFile.h"

#include "ArticulateCollectionFile.h"
#include "ArticulateCorpusLock.h"

#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "BeepSynchronization.h"
#include "CoarticulationModel.h"
#include "EspeakSpeech.h"
#include "FaceMesh.h"
#include "ParametricHead.h"
#include "PhonemeSegmentFormats.h"
#include "StructuredLightDecoding.h"
#include "VirtualScanner.h"
#include "vtkCommand.h"
#include "vtkCorpusManifest.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkScannerCalibration.h"
#include "vtkSMPTools.h"
#include "vtkStructuredLightPatternSource.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>

vtkStandardNewMacro(vtkSessionSimulator);

namespace
{
constexpr double Pi = 3.14159265358979323846;
// The still second before speech (thesis 7.1) and a pause after it.
constexpr double StillSeconds = 1.0;
constexpr double TailSeconds = 0.5;
constexpr double AudioRate = 44100.0;
// The pattern level's projector images: the thesis's 200 Hz camera, 7 still
// patterns, 5-image cycles; fringes of 128 columns so that 3 Gray bits cover
// the 1024 columns of the virtual projector.
constexpr double ImageRate = 200.0;
constexpr int StillImages = 7, CycleImages = 5;
constexpr double FringePeriod = 128.0;

// The first camera image of 3D frame f in the pattern level.
int FirstImage(int f)
{
  return f == 0 ? 0 : StillImages + CycleImages * (f - 1);
}

using Pose = std::array<double, 12>; // head to camera, 3 x 4 row major

// Rotation about y (yaw), then x (pitch), then z (roll), in degrees.
std::array<double, 9> Rotation(double yaw, double pitch, double roll)
{
  const double a = yaw * Pi / 180, b = pitch * Pi / 180, c = roll * Pi / 180;
  const std::array<double, 9> ry = { std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a) };
  const std::array<double, 9> rx = { 1, 0, 0, 0, std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b) };
  const std::array<double, 9> rz = { std::cos(c), -std::sin(c), 0, std::sin(c), std::cos(c), 0, 0, 0, 1 };
  auto mul = [](const std::array<double, 9>& p, const std::array<double, 9>& q) {
    std::array<double, 9> r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          r[3 * i + j] += p[3 * i + k] * q[3 * k + j];
    return r;
  };
  return mul(rz, mul(rx, ry));
}

// Head to camera: the head turned and moved, then the default placement
// (face 400 mm in front of the camera; camera y down, z away).
Pose HeadToCamera(double yaw, double pitch, double roll, const articulate::Vector3& shift)
{
  const auto r = Rotation(yaw, pitch, roll);
  Pose p{};
  for (int i = 0; i < 3; ++i)
  {
    const double sign = i == 0 ? 1.0 : -1.0;
    for (int j = 0; j < 3; ++j)
    {
      p[4 * i + j] = sign * r[3 * i + j];
    }
    p[4 * i + 3] = sign * shift[i] + (i == 2 ? 400.0 : 0.0);
  }
  return p;
}

std::string Number(double x)
{
  return articulate::FormatDouble(x);
}

void WriteSegments(const std::string& file, const std::vector<articulate::PhonemeSegment>& s)
{
  articulate::WriteFileAtomically(file, articulate::FormatSegments(s, articulate::SegmentFormat::TSV));
}
} // namespace

void vtkSessionSimulator::AddSentence(const std::string& id, const std::string& text)
{
  this->Ids.push_back(id);
  this->Texts.push_back(text);
  this->Expressions.emplace_back();
  this->Modified();
}

void vtkSessionSimulator::AddExpression(const std::string& id, const std::string& expression)
{
  this->Ids.push_back(id);
  this->Texts.emplace_back();
  this->Expressions.push_back(expression);
  this->Modified();
}

void vtkSessionSimulator::RemoveAllSentences()
{
  this->Ids.clear();
  this->Texts.clear();
  this->Expressions.clear();
  this->Modified();
}

namespace
{
using namespace articulate;

// What is drawn per utterance, in this order, from the session's generator:
// speaking rate, articulation strength, jitter and seed; the audio lead;
// where the actor sits; the phases of its head's sways.
struct UtteranceDraw
{
  SpeechVoice Voice;
  UtteranceStyle Style;
  double Lead = 0.0;
  double SitYaw = 0.0, SitPitch = 0.0;
  Vector3 Sit{};
  double Phase[4] = { 0, 0, 0, 0 };
};

UtteranceDraw DrawUtterance(std::mt19937& random)
{
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  UtteranceDraw d;
  d.Voice.WordsPerMinute = static_cast<int>(150 + 40 * uniform(random));
  d.Style.Strength = 0.85 + 0.3 * uniform(random);
  d.Style.Jitter = 0.03;
  d.Style.Seed = static_cast<unsigned>(random());
  d.Lead = 0.2 + 0.6 * uniform(random);
  d.SitYaw = 16 * uniform(random) - 8;
  d.SitPitch = 10 * uniform(random) - 5;
  d.Sit = { 40 * uniform(random) - 20, 30 * uniform(random) - 15, 40 * uniform(random) - 20 };
  for (double& phase : d.Phase)
  {
    phase = 2 * Pi * uniform(random);
  }
  return d;
}

// The projector's patterns of a sequence of `frames` 3D frames, each distinct
// one once (row 0 at the top); `schedule` gets their description.
std::vector<std::vector<float>> ProjectorPatterns(const ScannerGeometry& geometry, int frames, PatternDescription& schedule)
{
  vtkNew<vtkStructuredLightPatternSource> source;
  source->SetProjectorSize(geometry.Projector.Width, geometry.Projector.Height);
  source->SetPeriod(FringePeriod);
  source->SetNumberOfCycles(frames - 1);
  source->SetImageRate(ImageRate);
  source->UpdateInformation();
  schedule = *source->GetDescription();
  const int distinct = std::min(static_cast<int>(schedule.Images.size()), StillImages + CycleImages);
  std::vector<std::vector<float>> images;
  for (int i = 0; i < distinct; ++i)
  {
    source->UpdateTimeStep(i / ImageRate);
    auto* pixels = vtkUnsignedCharArray::SafeDownCast(source->GetOutput()->GetPointData()->GetScalars());
    const int pw = geometry.Projector.Width, ph = geometry.Projector.Height;
    std::vector<float> image(static_cast<std::size_t>(pw) * ph);
    for (int v = 0; v < ph; ++v)
    {
      for (int u = 0; u < pw; ++u)
      {
        image[static_cast<std::size_t>(v) * pw + u] = pixels->GetValue(static_cast<vtkIdType>(ph - 1 - v) * pw + u);
      }
    }
    images.push_back(std::move(image));
  }
  return images;
}

// One frame's rows of the truth tables (articulation, pose, markers, eyelids,
// expression weight).
struct FrameTruth
{
  std::string Articulation, Pose, Markers, Eyelids, Expression;
};

// The virtual actor of one sequence and its scanner: where every vertex is
// at any time, and each 3D frame with its camera images (pattern level) or
// its scan (scan level), written into the sequence's folders.
class SequenceFrames
{
public:
  struct Settings
  {
    const ParametricHead* Head = nullptr;
    const std::vector<Triangle>* Triangles = nullptr;
    const ScannerGeometry* Geometry = nullptr;
    const CoarticulationModel* Model = nullptr;
    const UtteranceDraw* Draw = nullptr;
    std::vector<double> Blinks;
    std::string Expression; ///< empty: speech
    bool Patterns = false;
    const PatternDescription* Schedule = nullptr;
    const std::vector<std::vector<float>>* ProjectorImages = nullptr;
    double DepthNoise = 0.0, CameraNoise = 0.0;
    std::string Folder, TruthFolder; ///< where the images/scans and the truth go
  };
  explicit SequenceFrames(Settings settings)
    : S(std::move(settings))
  {
  }

  // The pattern level's still start takes 7 images, not 5: its first 2 come
  // before the start beep, so that frames f >= 1 start at f / 40 s after it,
  // as in the scan level.
  static double ImageTime(int i) { return (i - (StillImages - CycleImages) + 0.5) / ImageRate; }

  // A frame stands for the middle of its fringe images (the time its
  // geometry shows): images 3-6 of the still start, 0-3 of a cycle.
  double FrameTime(int f) const
  {
    return this->S.Patterns ? ImageTime(FirstImage(f) + (f == 0 ? 3 : 0)) + 1.5 / ImageRate
                            : (f + 0.5) / rates::ScanFrameRate;
  }

  // The actor at time t, in camera coordinates.
  struct Moment
  {
    Articulation A;
    Pose HeadPose;
    double Closure, Weight;
    std::vector<Vector3> Camera;
  };
  Moment At(double t) const
  {
    const UtteranceDraw& d = *this->S.Draw;
    Moment m;
    m.A = this->S.Model->Evaluate(t);
    // Small head motion within the sequence: slow sways of a degree or two.
    const double yaw = d.SitYaw + 1.5 * std::sin(2 * Pi * 0.31 * t + d.Phase[0]);
    const double pitch = d.SitPitch + 1.0 * std::sin(2 * Pi * 0.23 * t + d.Phase[1]);
    const double roll = 0.8 * std::sin(2 * Pi * 0.17 * t + d.Phase[2]);
    const Vector3 shift = { d.Sit[0] + 2.0 * std::sin(2 * Pi * 0.19 * t + d.Phase[3]), d.Sit[1], d.Sit[2] };
    m.HeadPose = HeadToCamera(yaw, pitch, roll, shift);
    m.Closure = EyelidClosureAt(t, this->S.Blinks);
    // The expression's onset over the second after the neutral one.
    const bool isExpression = !this->S.Expression.empty();
    const double onset = std::min(1.0, std::max(0.0, t - StillSeconds));
    m.Weight = isExpression ? onset * onset * (3 - 2 * onset) : 0.0;
    const Expression expression = isExpression ? MakeExpression(this->S.Expression, m.Weight) : Expression{};
    const auto moved = this->S.Head->Articulate(m.A, m.Closure, expression);
    const Pose& pose = m.HeadPose;
    m.Camera.resize(moved.size());
    for (std::size_t i = 0; i < moved.size(); ++i)
    {
      for (int r = 0; r < 3; ++r)
      {
        m.Camera[i][r] = pose[4 * r] * moved[i][0] + pose[4 * r + 1] * moved[i][1] + pose[4 * r + 2] * moved[i][2] +
          pose[4 * r + 3];
      }
    }
    return m;
  }

  // Frame f: its files written, its truth rows returned. Throws on failure.
  FrameTruth Make(int f) const
  {
    const double t = this->FrameTime(f);
    ScanOptions options;
    options.DepthNoise = this->S.DepthNoise;
    options.Seed = this->S.Draw->Style.Seed + static_cast<unsigned>(f);
    vtkNew<vtkImageData> image;
    Moment middle;
    if (this->S.Patterns)
    {
      this->WriteCameraImages(f);
      // The truth frame at the frame's time: no decoded coordinates, those
      // come from the images.
      middle = this->At(t);
      ScanFrameToImage(SimulateScanFrame(this->View(middle), options), image);
      image->GetPointData()->RemoveArray(names::Coordinates);
      image->GetPointData()->RemoveArray(names::Valid);
    }
    else
    {
      middle = this->At(t);
      ScanFrameToImage(SimulateScanFrame(middle.Camera, *this->S.Triangles, this->S.Head->GetRegions(),
                         this->S.Head->Albedo(middle.Closure), *this->S.Geometry, options),
        image);
    }
    char name[64];
    std::snprintf(name, sizeof(name), "scans/frame_%05d.vti", f);
    WriteScanFrame(image, (this->S.Patterns ? this->S.TruthFolder : this->S.Folder) + "/" + name);
    return this->Truth(f, t, middle);
  }

private:
  SurfaceView View(const Moment& m) const
  {
    return ViewSurface(m.Camera, *this->S.Triangles, this->S.Head->GetRegions(), this->S.Head->Albedo(m.Closure),
      *this->S.Geometry);
  }

  // Every camera image of frame f at its own time: the face moves between them.
  void WriteCameraImages(int f) const
  {
    const int first = FirstImage(f), last = FirstImage(f + 1);
    for (int i = first; i < last; ++i)
    {
      const Moment m = this->At(ImageTime(i));
      thread_local SurfaceView view;
      ViewSurface(m.Camera, *this->S.Triangles, this->S.Head->GetRegions(), this->S.Head->Albedo(m.Closure),
        *this->S.Geometry, view);
      CameraOptions camera;
      camera.Seed = this->S.Draw->Style.Seed * 7919u + static_cast<unsigned>(i);
      camera.Noise = this->S.CameraNoise;
      const std::size_t pattern = static_cast<std::size_t>(i < StillImages ? i : StillImages + (i - StillImages) % CycleImages);
      const auto pixels = RenderCameraImage(view, (*this->S.ProjectorImages)[pattern],
        this->S.Geometry->Projector.Width, this->S.Geometry->Projector.Height, camera);
      vtkNew<vtkImageData> png;
      png->SetDimensions(view.Width, view.Height, 1);
      vtkNew<vtkUnsignedCharArray> values;
      values->SetNumberOfTuples(static_cast<vtkIdType>(pixels.size()));
      std::copy(pixels.begin(), pixels.end(), values->GetPointer(0));
      png->GetPointData()->SetScalars(values);
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(png);
      writer->SetCompressionLevel(1); // noisy images: more compression buys little
      const std::string file = this->S.Folder + "/patterns/" + this->S.Schedule->Images[static_cast<std::size_t>(i)].File;
      writer->SetFileName(file.c_str());
      writer->Write();
      if (writer->GetErrorCode())
      {
        throw std::runtime_error(file + ": cannot write (disk full?)");
      }
    }
  }

  FrameTruth Truth(int f, double t, const Moment& m) const
  {
    const ParametricHead& head = *this->S.Head;
    FrameTruth truth;
    std::ostringstream row, poseRow, markerRow;
    row << f << "\t" << Number(t);
    for (double v : m.A)
    {
      row << "\t" << Number(v);
    }
    truth.Articulation = row.str() + "\n";
    poseRow << f << "\t" << Number(t);
    for (double v : m.HeadPose)
    {
      poseRow << "\t" << Number(v);
    }
    truth.Pose = poseRow.str() + "\n";
    for (int k = 0; k < head.GetNumberOfMarkers(); ++k)
    {
      const auto& c = m.Camera[static_cast<std::size_t>(head.GetMarkerVertex(k))];
      markerRow << f << "\t" << Number(t) << "\t" << k << "\t" << head.GetMarkerName(k) << "\t" << head.IsMarkerRigid(k)
                << "\t" << Number(c[0]) << "\t" << Number(c[1]) << "\t" << Number(c[2]) << "\n";
    }
    truth.Markers = markerRow.str();
    truth.Eyelids = std::to_string(f) + "\t" + Number(t) + "\t" + Number(m.Closure) + "\n";
    truth.Expression = std::to_string(f) + "\t" + Number(t) + "\t" + Number(m.Weight) + "\n";
    return truth;
  }

  Settings S;
};

// The truth tables of a sequence from its frames' rows.
void WriteTruthTables(const std::string& folder, const std::vector<FrameTruth>& rows, const std::string& expression)
{
  std::string articulation = "frame\ttime", poses = "frame\ttime\tr00\tr01\tr02\ttx\tr10\tr11\tr12\tty\tr20\tr21\tr22\ttz\n";
  std::string markers = "frame\ttime\tmarker\tname\trigid\tx\ty\tz\n", lids = "frame\ttime\teyelid_closure\n";
  std::string weights = "frame\ttime\t" + expression + "\n";
  for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
  {
    articulation += std::string("\t") + ArticulatoryParameterName(p);
  }
  articulation += "\n";
  for (const FrameTruth& row : rows)
  {
    articulation += row.Articulation;
    poses += row.Pose;
    markers += row.Markers;
    lids += row.Eyelids;
    weights += row.Expression;
  }
  WriteFileAtomically(folder + "/articulation.tsv", articulation);
  WriteFileAtomically(folder + "/pose.tsv", poses);
  WriteFileAtomically(folder + "/markers.tsv", markers);
  WriteFileAtomically(folder + "/eyelids.tsv", lids);
  if (!expression.empty())
  {
    WriteFileAtomically(folder + "/expression.tsv", weights);
  }
}

// Audio as a separate recorder hears it: lead, beep, the still second,
// speech, the end beep after the last frame, room noise (the session's one
// generator and distribution, `noise`).
AudioSignal RecordedAudio(const SpokenText& spoken, bool speech, double lead, double scanSeconds, std::mt19937& random,
  std::normal_distribution<float>& noise)
{
  AudioSignal audio;
  audio.SampleRate = AudioRate;
  audio.Samples.resize(static_cast<std::size_t>((lead + scanSeconds + 0.6) * AudioRate));
  for (auto& x : audio.Samples)
  {
    x = noise(random);
  }
  BeepOptions beep;
  beep.Frequency = rates::BeepFrequency;
  beep.Duration = rates::BeepDuration;
  beep.Ramp = rates::BeepRamp;
  MixInto(audio, MakeBeep(AudioRate, beep, 0.4), lead);
  if (speech)
  {
    MixInto(audio, Resample(spoken.Audio, AudioRate), lead + StillSeconds);
  }
  MixInto(audio, MakeBeep(AudioRate, beep, 0.4), lead + scanSeconds);
  return audio;
}

// The session's truth: when the beeps were played, how the utterance was drawn.
void WriteSessionTruth(const std::string& folder, const UtteranceDraw& d, double scanSeconds, int frames,
  const std::string& expression)
{
  std::ostringstream session;
  session << "{\n  \"audio_lead\": " << Number(d.Lead) << ",\n  \"start_beep\": " << Number(d.Lead)
          << ",\n  \"end_beep\": " << Number(d.Lead + scanSeconds) << ",\n  \"frames\": " << frames
          << ",\n  \"still_seconds\": " << Number(StillSeconds) << ",\n  \"expression\": \"" << expression
          << "\",\n  \"words_per_minute\": " << d.Voice.WordsPerMinute << ",\n  \"strength\": " << Number(d.Style.Strength)
          << ",\n  \"jitter\": " << Number(d.Style.Jitter) << ",\n  \"sitting\": {\"yaw\": " << Number(d.SitYaw)
          << ", \"pitch\": " << Number(d.SitPitch) << ", \"shift\": [" << Number(d.Sit[0]) << ", " << Number(d.Sit[1])
          << ", " << Number(d.Sit[2]) << "]}\n}\n";
  WriteFileAtomically(folder + "/session.json", session.str());
}
} // namespace

namespace
{
// One sequence of the session: what is said (or the expression) and how the
// scanner records it.
struct SequenceJob
{
  std::string Id, Text, Expression;
  bool Patterns = false;
  double DepthNoise = 0.0, CameraNoise = 0.0;
  std::function<void(double)> Progress; ///< the sequence's share done, 0-1
};

// Simulates and writes one sequence (its folder and its truth folder, each
// whole or not at all) into the corpus `out`; returns its 3D frames.
int SimulateSequence(const SequenceJob& job, const ParametricHead& head, const std::vector<Triangle>& triangles,
  const ScannerGeometry& geometry, std::mt19937& random, std::normal_distribution<float>& noise, const std::string& out)
{
  const std::string& id = job.Id;
  const std::string& text = job.Text;
  const std::string& expressionName = job.Expression;
  const bool isExpression = !expressionName.empty();
  if (isExpression)
  {
    MakeExpression(expressionName); // refuses unknown names before any work
  }
  const UtteranceDraw draw = DrawUtterance(random);
  // An expression sequence is three silent seconds: neutral, onset, held.
  SpokenText spoken;
  if (isExpression)
  {
    spoken.Audio.SampleRate = AudioRate;
    spoken.Audio.Samples.assign(static_cast<std::size_t>((3.0 - StillSeconds - TailSeconds) * AudioRate), 0.0f);
    spoken.Phonemes = { { 0.0, spoken.Audio.GetDuration(), SilenceName } };
  }
  else
  {
    spoken = SpeakText(text, draw.Voice);
  }
  const int frames =
    static_cast<int>(std::ceil((StillSeconds + spoken.Audio.GetDuration() + TailSeconds) * rates::ScanFrameRate));
  const bool patterns = job.Patterns;
  const double scanSeconds = frames / rates::ScanFrameRate;
  // Phonemes in scanner time: silence for the still second and the tail.
  const auto phonemes = PlaceSegments(spoken.Phonemes, StillSeconds, scanSeconds);
  const CoarticulationModel model(phonemes, draw.Style);

  TemporaryFolder sequenceOutput(out + "/sequences/" + id, "vtkSessionSimulator");
  TemporaryFolder truthOutput(out + "/truth/" + id, "vtkSessionSimulator");
  const std::string& partial = sequenceOutput.GetPath();
  const std::string& truthPartial = truthOutput.GetPath();
  MakeOutputFolder(partial + (patterns ? "/patterns" : "/scans"), "vtkSessionSimulator");
  PatternDescription schedule;
  std::vector<std::vector<float>> projectorImages;
  if (patterns)
  {
    MakeOutputFolder(truthPartial + "/scans", "vtkSessionSimulator");
    projectorImages = ProjectorPatterns(geometry, frames, schedule);
    WritePatternDescription(schedule, partial + "/patterns/patterns.json");
  }
  SequenceFrames::Settings settings;
  settings.Head = &head;
  settings.Triangles = &triangles;
  settings.Geometry = &geometry;
  settings.Model = &model;
  settings.Draw = &draw;
  // About 15 blinks a minute (the still second may hold one as well).
  settings.Blinks = DrawBlinks(scanSeconds, 15.0, static_cast<unsigned>(random()));
  settings.Expression = expressionName;
  settings.Patterns = patterns;
  settings.Schedule = &schedule;
  settings.ProjectorImages = &projectorImages;
  settings.DepthNoise = job.DepthNoise;
  settings.CameraNoise = job.CameraNoise;
  settings.Folder = partial;
  settings.TruthFolder = truthPartial;
  const SequenceFrames sequence(settings);

  // Frames are independent (each has its own time and seed): threads make
  // them in batches, and the main thread reports progress between.
  std::vector<FrameTruth> truth(static_cast<std::size_t>(frames));
  std::string failure;
  std::mutex failureMutex;
  const int batch = 16;
  for (int first = 0; first < frames; first += batch)
  {
    const int last = std::min(frames, first + batch);
    vtkSMPTools::For(first, last, [&](int begin, int end) {
      for (int f = begin; f < end; ++f)
      {
        try
        {
          truth[static_cast<std::size_t>(f)] = sequence.Make(f);
        }
        catch (const std::exception& e)
        {
          std::lock_guard<std::mutex> guard(failureMutex);
          failure = e.what();
        }
      }
    });
    if (!failure.empty())
    {
      throw std::runtime_error(failure);
    }
    job.Progress(static_cast<double>(last) / frames);
  }
  std::vector<CollectionEntry> scanFrames(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f)
  {
    char name[64];
    std::snprintf(name, sizeof(name), "scans/frame_%05d.vti", f);
    scanFrames[static_cast<std::size_t>(f)].Time = f / rates::ScanFrameRate;
    scanFrames[static_cast<std::size_t>(f)].File = name;
  }
  WriteCollection((patterns ? truthPartial : partial) + "/scans.pvd", scanFrames);

  const AudioSignal audio = RecordedAudio(spoken, !isExpression, draw.Lead, scanSeconds, random, noise);
  WriteAudio(partial + "/audio.wav", audio);
  if (!isExpression)
  {
    WriteFileAtomically(partial + "/transcript.txt", text + "\n");
  }
  // Truth, in audio time where it is about the audio.
  const auto audioPhonemes = PlaceSegments(phonemes, draw.Lead, audio.GetDuration());
  std::vector<PhonemeSegment> words = spoken.Words;
  for (auto& w : words)
  {
    w.Start += draw.Lead + StillSeconds;
    w.End += draw.Lead + StillSeconds;
  }
  WriteSegments(truthPartial + "/phonemes.tsv", audioPhonemes);
  WriteSegments(truthPartial + "/words.tsv", words);
  WriteTruthTables(truthPartial, truth, expressionName);
  WriteSessionTruth(truthPartial, draw, scanSeconds, frames, expressionName);
  // Complete: the sequence appears under its name.
  sequenceOutput.Commit();
  truthOutput.Commit();
  return frames;
}
} // namespace

bool vtkSessionSimulator::Write()
{
  using namespace articulate;
  this->ErrorMessage.clear();
  try
  {
    const int width = this->ImageSize[0], height = this->ImageSize[1];
    if (width < 32 || height < 24 || width % 2 || height % 2)
    {
      throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
        " is not an even size of at least 32x24");
    }
    if (this->Ids.empty())
    {
      throw std::runtime_error("no sentences to record");
    }
    if (this->OutputDirectory.empty())
    {
      throw std::runtime_error("no output folder");
    }
    // The face first: a bad mesh fails before anything is written.
    const ParametricHead head = LoadFace(this->FaceFileName, this->LandmarksFileName, 2, FaceShapeOf(this->FaceShape));
    // A new corpus appears whole or not at all (a full disk left a folder
    // without corpus.json once); into an existing one, each sequence is
    // replaced as a whole.
    std::unique_ptr<TemporaryFolder> whole;
    std::unique_ptr<CorpusLock> lock; // into an existing corpus: no other stage writes or reads it meanwhile
    std::error_code error;
    if (!std::filesystem::exists(this->OutputDirectory, error) || std::filesystem::is_empty(this->OutputDirectory, error))
    {
      whole = std::make_unique<TemporaryFolder>(this->OutputDirectory, "vtkSessionSimulator");
    }
    else
    {
      lock = std::make_unique<CorpusLock>(this->OutputDirectory, "simulate");
    }
    const std::string out = whole ? whole->GetPath() : this->OutputDirectory;
    MakeDirectories(out + "/sequences");
    MakeDirectories(out + "/truth");
    WriteFileAtomically(out + "/truth/face-shape.json", head.GetShape().ToJSON());
    const ScannerGeometry geometry = MakeScannerGeometry(width, height);
    vtkNew<vtkScannerCalibration> calibration;
    WriteCalibration(geometry, calibration);
    if (!calibration->Write(out + "/calibration.json"))
    {
      throw std::runtime_error(calibration->GetErrorMessage());
    }
    vtkNew<vtkCorpusManifest> manifest;
    manifest->SetName("simulated");
    manifest->SimulatedOn();
    manifest->SetImageSize(width, height);
    const std::vector<Triangle> triangles = Triangulate(head.GetCells());
    std::mt19937 random(this->Seed);
    std::normal_distribution<float> noise(0.0f, 0.001f); // room noise, -60 dBFS
    const int n = static_cast<int>(this->Ids.size());
    for (int s = 0; s < n; ++s)
    {
      SequenceJob job;
      job.Id = this->Ids[static_cast<std::size_t>(s)];
      job.Text = this->Texts[static_cast<std::size_t>(s)];
      job.Expression = this->Expressions[static_cast<std::size_t>(s)];
      job.Patterns = this->Level == PATTERNS;
      job.DepthNoise = this->DepthNoise;
      job.CameraNoise = this->CameraNoise;
      job.Progress = [this, s, n](double done) {
        double progress = (s + done) / n;
        this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
      };
      const int frames = SimulateSequence(job, head, triangles, geometry, random, noise, out);
      const std::string& id = job.Id;
      const int index = manifest->AddSequence(id, frames);
      if (index < 0)
      {
        throw std::runtime_error("sequence id '" + id + "' is used twice or not a plain name");
      }
      manifest->SetSequenceText(index, this->Texts[static_cast<std::size_t>(s)]);
      if (!this->Expressions[static_cast<std::size_t>(s)].empty())
      {
        manifest->SetSequenceKind(index, "expression");
      }
    }
    manifest->SetReferenceSequence(this->Ids.front().c_str());
    manifest->SetReferenceFrame(0);
    if (!manifest->Write(out + "/corpus.json"))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    if (whole)
    {
      whole->Commit();
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  return true;
}


void vtkSessionSimulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDirectory: " << this->OutputDirectory << "\n";
  os << indent << "NumberOfSentences: " << this->Ids.size() << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " " << this->ImageSize[1] << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "DepthNoise: " << this->DepthNoise << "\n";
  os << indent << "CameraNoise: " << this->CameraNoise << "\n";
  os << indent << "Level: " << (this->Level == PATTERNS ? "PATTERNS" : "SCANS") << "\n";
}
