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

    const auto triangles = Triangulate(head.GetCells());
    std::mt19937 random(this->Seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<float> noise(0.0f, 0.001f); // room noise, -60 dBFS
    const auto n = static_cast<int>(this->Ids.size());
    for (int s = 0; s < n; ++s)
    {
      const std::string& id = this->Ids[static_cast<std::size_t>(s)];
      const std::string& text = this->Texts[static_cast<std::size_t>(s)];
      const std::string& expressionName = this->Expressions[static_cast<std::size_t>(s)];
      const bool isExpression = !expressionName.empty();
      if (isExpression)
      {
        MakeExpression(expressionName); // refuses unknown names before any work
      }
      // Per utterance: speaking rate, articulation strength, jitter; the
      // audio lead; where the actor sits.
      SpeechVoice voice;
      voice.WordsPerMinute = static_cast<int>(150 + 40 * uniform(random));
      UtteranceStyle style;
      style.Strength = 0.85 + 0.3 * uniform(random);
      style.Jitter = 0.03;
      style.Seed = static_cast<unsigned>(random());
      const double lead = 0.2 + 0.6 * uniform(random);
      const double sitYaw = 16 * uniform(random) - 8, sitPitch = 10 * uniform(random) - 5;
      const Vector3 sit = { 40 * uniform(random) - 20, 30 * uniform(random) - 15, 40 * uniform(random) - 20 };
      const double phase[4] = { 2 * Pi * uniform(random), 2 * Pi * uniform(random), 2 * Pi * uniform(random),
        2 * Pi * uniform(random) };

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
        spoken = SpeakText(text, voice);
      }
      const int frames = static_cast<int>(std::ceil((StillSeconds + spoken.Audio.GetDuration() + TailSeconds) *
        rates::ScanFrameRate));
      const bool patterns = this->Level == PATTERNS;
      const double scanSeconds = frames / rates::ScanFrameRate;
      // The pattern level's still start takes 7 images, not 5: its first 2
      // come before the start beep, so that frames f >= 1 start at f / 40 s
      // after it, as in the scan level.
      auto imageTime = [](int i) { return (i - (StillImages - CycleImages) + 0.5) / ImageRate; };
      // A frame stands for the middle of its fringe images (the time its
      // geometry shows): images 3-6 of the still start, 0-3 of a cycle.
      auto frameTime = [patterns, imageTime](int f) {
        return patterns ? imageTime(FirstImage(f) + (f == 0 ? 3 : 0)) + 1.5 / ImageRate
                        : (f + 0.5) / rates::ScanFrameRate;
      };
      // Phonemes in scanner time: silence for the still second and the tail.
      const auto phonemes = PlaceSegments(spoken.Phonemes, StillSeconds, scanSeconds);
      const CoarticulationModel model(phonemes, style);
      // About 15 blinks a minute (the still second may hold one as well).
      const auto blinks = DrawBlinks(scanSeconds, 15.0, static_cast<unsigned>(random()));

      const std::string folder = out + "/sequences/" + id;
      const std::string truthFolder = out + "/truth/" + id;
      TemporaryFolder sequenceOutput(folder, "vtkSessionSimulator");
      TemporaryFolder truthOutput(truthFolder, "vtkSessionSimulator");
      const std::string& partial = sequenceOutput.GetPath();
      const std::string& truthPartial = truthOutput.GetPath();
      MakeOutputFolder(partial + (patterns ? "/patterns" : "/scans"), "vtkSessionSimulator");
      if (patterns)
      {
        MakeOutputFolder(truthPartial + "/scans", "vtkSessionSimulator");
      }
      // The projector's patterns, each distinct one once (row 0 at the top).
      PatternDescription schedule;
      std::vector<std::vector<float>> projectorImages;
      if (patterns)
      {
        vtkNew<vtkStructuredLightPatternSource> source;
        source->SetProjectorSize(geometry.Projector.Width, geometry.Projector.Height);
        source->SetPeriod(FringePeriod);
        source->SetNumberOfCycles(frames - 1);
        source->SetImageRate(ImageRate);
        source->UpdateInformation();
        schedule = *source->GetDescription();
        const int distinct = std::min(static_cast<int>(schedule.Images.size()), StillImages + CycleImages);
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
          projectorImages.push_back(std::move(image));
        }
        WritePatternDescription(schedule, partial + "/patterns/patterns.json");
      }

      std::ostringstream articulation, poses, markers, lids;
      std::vector<CollectionEntry> scanFrames(static_cast<std::size_t>(frames));
      markers << "frame\ttime\tmarker\tname\trigid\tx\ty\tz\n";
      lids << "frame\ttime\teyelid_closure\n";
      articulation << "frame\ttime";
      for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
      {
        articulation << "\t" << ArticulatoryParameterName(p);
      }
      articulation << "\n";
      poses << "frame\ttime\tr00\tr01\tr02\ttx\tr10\tr11\tr12\tty\tr20\tr21\tr22\ttz\n";
      // Frames are independent (each has its own time and seed): threads
      // make them in batches, and the main thread reports progress between.
      std::vector<std::string> articulationRows(static_cast<std::size_t>(frames)),
        poseRows(static_cast<std::size_t>(frames)), markerRows(static_cast<std::size_t>(frames)),
        lidRows(static_cast<std::size_t>(frames)), expressionRows(static_cast<std::size_t>(frames));
      std::string failure;
      std::mutex failureMutex;
      // The actor at time t, in camera coordinates.
      struct Moment
      {
        Articulation A;
        Pose HeadPose;
        double Closure, Weight;
        std::vector<Vector3> Camera;
      };
      auto momentAt = [&](double t) {
        Moment m;
        const Articulation a = model.Evaluate(t);
        // Small head motion within the sequence: slow sways of a degree or two.
        const double yaw = sitYaw + 1.5 * std::sin(2 * Pi * 0.31 * t + phase[0]);
        const double pitch = sitPitch + 1.0 * std::sin(2 * Pi * 0.23 * t + phase[1]);
        const double roll = 0.8 * std::sin(2 * Pi * 0.17 * t + phase[2]);
        const Vector3 shift = { sit[0] + 2.0 * std::sin(2 * Pi * 0.19 * t + phase[3]), sit[1], sit[2] };
        const Pose pose = HeadToCamera(yaw, pitch, roll, shift);
        const double closure = EyelidClosureAt(t, blinks);
        // The expression's onset over the second after the neutral one.
        const double onset = std::min(1.0, std::max(0.0, t - StillSeconds));
        const double weight = isExpression ? onset * onset * (3 - 2 * onset) : 0.0;
        const Expression expression = isExpression ? MakeExpression(expressionName, weight) : Expression{};
        const auto moved = head.Articulate(a, closure, expression);
        std::vector<Vector3> camera(moved.size());
        for (std::size_t i = 0; i < moved.size(); ++i)
        {
          for (int r = 0; r < 3; ++r)
          {
            camera[i][r] = pose[4 * r] * moved[i][0] + pose[4 * r + 1] * moved[i][1] + pose[4 * r + 2] * moved[i][2] +
              pose[4 * r + 3];
          }
        }
        m.A = a;
        m.HeadPose = pose;
        m.Closure = closure;
        m.Weight = weight;
        m.Camera = std::move(camera);
        return m;
      };
      auto makeFrame = [&](int f) {
        const double t = frameTime(f);
        Moment middle;
        ScanOptions options;
        options.DepthNoise = this->DepthNoise;
        options.Seed = style.Seed + static_cast<unsigned>(f);
        vtkNew<vtkImageData> image;
        if (patterns)
        {
          // Every camera image at its own time: the face moves between them.
          const int first = FirstImage(f), last = FirstImage(f + 1);
          for (int i = first; i < last; ++i)
          {
            const double ti = imageTime(i);
            Moment m = momentAt(ti);
            thread_local SurfaceView view;
            ViewSurface(m.Camera, triangles, head.GetRegions(), head.Albedo(m.Closure), geometry, view);
            CameraOptions camera;
            camera.Seed = style.Seed * 7919u + static_cast<unsigned>(i);
            camera.Noise = this->CameraNoise;
            const auto pixels = RenderCameraImage(view,
              projectorImages[static_cast<std::size_t>(i < StillImages ? i : StillImages + (i - StillImages) % CycleImages)],
              geometry.Projector.Width, geometry.Projector.Height, camera);
            vtkNew<vtkImageData> png;
            png->SetDimensions(view.Width, view.Height, 1);
            vtkNew<vtkUnsignedCharArray> values;
            values->SetNumberOfTuples(static_cast<vtkIdType>(pixels.size()));
            std::copy(pixels.begin(), pixels.end(), values->GetPointer(0));
            png->GetPointData()->SetScalars(values);
            vtkNew<vtkPNGWriter> writer;
            writer->SetInputData(png);
            writer->SetCompressionLevel(1); // noisy images: more compression buys little
            const std::string file = partial + "/patterns/" + schedule.Images[static_cast<std::size_t>(i)].File;
            writer->SetFileName(file.c_str());
            writer->Write();
            if (writer->GetErrorCode())
            {
              std::lock_guard<std::mutex> lock(failureMutex);
              failure = file + ": cannot write (disk full?)";
            }
          }
          // The truth frame at the frame's time: no decoded coordinates,
          // those come from the images.
          middle = momentAt(t);
          ScanFrameToImage(SimulateScanFrame(ViewSurface(middle.Camera, triangles, head.GetRegions(),
                                               head.Albedo(middle.Closure), geometry),
                             options),
            image);
          image->GetPointData()->RemoveArray(names::Coordinates);
          image->GetPointData()->RemoveArray(names::Valid);
        }
        else
        {
          middle = momentAt(t);
          ScanFrameToImage(SimulateScanFrame(middle.Camera, triangles, head.GetRegions(), head.Albedo(middle.Closure),
                             geometry, options),
            image);
        }
        const Articulation& a = middle.A;
        const Pose& pose = middle.HeadPose;
        const double closure = middle.Closure, weight = middle.Weight;
        const std::vector<Vector3>& camera = middle.Camera;
        char name[64];
        std::snprintf(name, sizeof(name), "scans/frame_%05d.vti", f);
        const std::string frameFile = (patterns ? truthPartial : partial) + "/" + name;
        try
        {
          WriteScanFrame(image, frameFile);
        }
        catch (const std::exception& e)
        {
          std::lock_guard<std::mutex> lock(failureMutex);
          failure = e.what();
        }
        std::ostringstream row, poseRow, markerRow;
        row << f << "\t" << Number(t);
        for (double v : a)
        {
          row << "\t" << Number(v);
        }
        articulationRows[static_cast<std::size_t>(f)] = row.str() + "\n";
        poseRow << f << "\t" << Number(t);
        for (double v : pose)
        {
          poseRow << "\t" << Number(v);
        }
        poseRows[static_cast<std::size_t>(f)] = poseRow.str() + "\n";
        for (int m = 0; m < head.GetNumberOfMarkers(); ++m)
        {
          const auto& c = camera[static_cast<std::size_t>(head.GetMarkerVertex(m))];
          markerRow << f << "\t" << Number(t) << "\t" << m << "\t" << head.GetMarkerName(m) << "\t"
                    << head.IsMarkerRigid(m) << "\t" << Number(c[0]) << "\t" << Number(c[1]) << "\t"
                    << Number(c[2]) << "\n";
        }
        markerRows[static_cast<std::size_t>(f)] = markerRow.str();
        lidRows[static_cast<std::size_t>(f)] = std::to_string(f) + "\t" + Number(t) + "\t" + Number(closure) + "\n";
        expressionRows[static_cast<std::size_t>(f)] = std::to_string(f) + "\t" + Number(t) + "\t" + Number(weight) + "\n";
      };
      const int batch = 16;
      for (int first = 0; first < frames; first += batch)
      {
        const int last = std::min(frames, first + batch);
        vtkSMPTools::For(first, last, [&](int begin, int end) {
          for (int f = begin; f < end; ++f)
          {
            try
            {
              makeFrame(f);
            }
            catch (const std::exception& e)
            {
              std::lock_guard<std::mutex> lock(failureMutex);
              failure = e.what();
            }
          }
        });
        if (!failure.empty())
        {
          throw std::runtime_error(failure);
        }
        double progress = (s + static_cast<double>(last) / frames) / n;
        this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
      }
      for (int f = 0; f < frames; ++f)
      {
        char name[64];
        std::snprintf(name, sizeof(name), "scans/frame_%05d.vti", f);
        scanFrames[static_cast<std::size_t>(f)].Time = f / rates::ScanFrameRate;
        scanFrames[static_cast<std::size_t>(f)].File = name;
        articulation << articulationRows[static_cast<std::size_t>(f)];
        poses << poseRows[static_cast<std::size_t>(f)];
        markers << markerRows[static_cast<std::size_t>(f)];
        lids << lidRows[static_cast<std::size_t>(f)];
      }
      WriteCollection((patterns ? truthPartial : partial) + "/scans.pvd", scanFrames);

      // Audio as a separate recorder hears it: lead, beep, the still second,
      // speech, the end beep after the last frame, room noise.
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
      if (!isExpression)
      {
        MixInto(audio, Resample(spoken.Audio, AudioRate), lead + StillSeconds);
      }
      MixInto(audio, MakeBeep(AudioRate, beep, 0.4), lead + scanSeconds);
      WriteAudio(partial + "/audio.wav", audio);
      if (!isExpression)
      {
        WriteFileAtomically(partial + "/transcript.txt", text + "\n");
      }

      // Truth, in audio time where it is about the audio.
      const auto audioPhonemes = PlaceSegments(phonemes, lead, audio.GetDuration());
      std::vector<PhonemeSegment> words = spoken.Words;
      for (auto& w : words)
      {
        w.Start += lead + StillSeconds;
        w.End += lead + StillSeconds;
      }
      WriteSegments(truthPartial + "/phonemes.tsv", audioPhonemes);
      WriteSegments(truthPartial + "/words.tsv", words);
      WriteFileAtomically(truthPartial + "/articulation.tsv", articulation.str());
      WriteFileAtomically(truthPartial + "/pose.tsv", poses.str());
      WriteFileAtomically(truthPartial + "/markers.tsv", markers.str());
      WriteFileAtomically(truthPartial + "/eyelids.tsv", lids.str());
      if (isExpression)
      {
        std::string table = "frame\ttime\t" + expressionName + "\n";
        for (const auto& row : expressionRows)
        {
          table += row;
        }
        WriteFileAtomically(truthPartial + "/expression.tsv", table);
      }
      std::ostringstream session;
      session << "{\n  \"audio_lead\": " << Number(lead) << ",\n  \"start_beep\": " << Number(lead)
              << ",\n  \"end_beep\": " << Number(lead + scanSeconds) << ",\n  \"frames\": " << frames
              << ",\n  \"still_seconds\": " << Number(StillSeconds) << ",\n  \"expression\": \""
              << expressionName << "\",\n  \"words_per_minute\": "
              << voice.WordsPerMinute << ",\n  \"strength\": " << Number(style.Strength)
              << ",\n  \"jitter\": " << Number(style.Jitter) << ",\n  \"sitting\": {\"yaw\": " << Number(sitYaw)
              << ", \"pitch\": " << Number(sitPitch) << ", \"shift\": [" << Number(sit[0]) << ", "
              << Number(sit[1]) << ", " << Number(sit[2]) << "]}\n}\n";
      WriteFileAtomically(truthPartial + "/session.json", session.str());

      // Complete: the sequence appears under its name.
      sequenceOutput.Commit();
      truthOutput.Commit();
      const int index = manifest->AddSequence(id, frames);
      if (index < 0)
      {
        throw std::runtime_error("sequence id '" + id + "' is used twice or not a plain name");
      }
      manifest->SetSequenceText(index, text);
      if (isExpression)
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
