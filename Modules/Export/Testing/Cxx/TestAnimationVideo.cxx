// The video against what it shows and what it plays: a mouth of two lips
// that close at 0.8 s (a bilabial closure) and a tone that starts at the
// same time; in the decoded MP4 the first closed frame is within one frame
// of 0.8 s and the tone's onset within one frame of that frame (the audio
// and the mouth in sync, also with an audio that starts earlier and an
// AudioOffset); the video has the frames asked for; a missing ffmpeg and an
// input without time steps are refused with nothing left behind. Skips
// without an X display or ffmpeg.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateTestCheck.h"
#include "MorphableModel.h"
#include "ProcessPipe.h"
#include "vtkAnimationVideoWriter.h"
#include "vtkArticulateArrayNames.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkModelReconstruction.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace
{
using namespace articulate;

constexpr double Rate = 25.0;
constexpr double Closure = 0.8;   // s: the lips meet, the tone starts
constexpr double Release = 1.2;   // s
constexpr double Length = 2.0;    // s
constexpr int Width = 320, Height = 240;
constexpr int AudioRate = 16000;

/// Two lips (quad strips) 4 mm apart; component 1 opens them (upper up, lower down).
vtkSmartPointer<vtkPolyData> LipModel(WeightedPCABasis& basis)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  constexpr int Columns = 31, Rows = 10;
  for (int lip = 0; lip < 2; ++lip)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int r = 0; r < Rows; ++r)
    {
      for (int c = 0; c < Columns; ++c)
      {
        const double y = lip == 0 ? -2.0 - 2.0 * r : 2.0 + 2.0 * r;
        points->InsertNextPoint(-30.0 + 2.0 * c, y, 300.0);
      }
    }
    for (int r = 0; r + 1 < Rows; ++r)
    {
      for (int c = 0; c + 1 < Columns; ++c)
      {
        const vtkIdType q[4] = { first + r * Columns + c, first + r * Columns + c + 1,
          first + (r + 1) * Columns + c + 1, first + (r + 1) * Columns + c };
        quads->InsertNextCell(4, q);
      }
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  const vtkIdType n = points->GetNumberOfPoints();
  basis.Mean.resize(3 * n);
  basis.Components = Eigen::MatrixXd::Zero(3 * n, 1);
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    points->GetPoint(v, p);
    basis.Mean.segment<3>(3 * v) << p[0], p[1], p[2];
    basis.Components(3 * v + 1, 0) = (p[1] < 0 ? -1.0 : 1.0) / std::sqrt(static_cast<double>(n));
  }
  basis.VertexWeights = Eigen::VectorXd::Ones(n);
  basis.Variances = Eigen::VectorXd::Constant(1, 100.0);
  basis.SingularValues = Eigen::VectorXd::Constant(1, 100.0);
  basis.TotalVariance = 100.0;
  basis.NumberOfSamples = 10;
  basis.UpdateReducedComponents();
  auto model = vtkSmartPointer<vtkPolyData>::New();
  BasisToPolyData(basis, std::vector<double>(n, 230.0), {}, mesh, model);
  return model;
}

/// 100 Hz: open (gap 20 mm) but closed (gap 0) from Closure to Release.
vtkSmartPointer<vtkTable> Trajectory(vtkIdType vertices)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> time, a1;
  time->SetName(names::Time);
  a1->SetName("a1");
  const double perMillimetre = std::sqrt(static_cast<double>(vertices));
  for (int i = 0; i < static_cast<int>(Length * 100); ++i)
  {
    const double t = i / 100.0;
    const bool closed = t >= Closure - 1e-9 && t < Release - 1e-9;
    time->InsertNextValue(t);
    a1->InsertNextValue((closed ? -2.0 : 8.0) * perMillimetre);
  }
  table->AddColumn(time);
  table->AddColumn(a1);
  return table;
}

/// 16-bit mono WAV: silence, a 1 kHz tone from `onset` for 0.4 s.
void WriteTone(const std::string& file, double length, double onset)
{
  const int samples = static_cast<int>(length * AudioRate);
  std::vector<std::int16_t> pcm(samples, 0);
  for (int i = static_cast<int>(onset * AudioRate); i < std::min(samples, static_cast<int>((onset + 0.4) * AudioRate)); ++i)
  {
    pcm[i] = static_cast<std::int16_t>(12000 * std::sin(2 * M_PI * 1000.0 * i / AudioRate));
  }
  std::ofstream out(file, std::ios::binary);
  auto word = [&out](std::uint32_t v, int bytes) { out.write(reinterpret_cast<const char*>(&v), bytes); };
  out << "RIFF";
  word(36 + 2 * samples, 4);
  out << "WAVEfmt ";
  word(16, 4), word(1, 2), word(1, 2), word(AudioRate, 4), word(2 * AudioRate, 4), word(2, 2), word(16, 2);
  out << "data";
  word(2 * samples, 4);
  out.write(reinterpret_cast<const char*>(pcm.data()), 2 * samples);
}

std::vector<unsigned char> Decode(const std::string& command)
{
  std::vector<unsigned char> bytes;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
  {
    return bytes;
  }
  unsigned char buffer[65536];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;)
  {
    bytes.insert(bytes.end(), buffer, buffer + got);
  }
  ::pclose(pipe);
  return bytes;
}

struct Measured
{
  int Frames = 0;
  int FirstClosedFrame = -1;
  double ToneOnset = -1.0;
};

Measured Measure(const std::string& video)
{
  Measured m;
  const std::vector<unsigned char> grey =
    Decode("ffmpeg -v error -i '" + video + "' -f rawvideo -pix_fmt gray - 2>/dev/null");
  m.Frames = static_cast<int>(grey.size() / (Width * Height));
  for (int f = 0; f < m.Frames; ++f)
  {
    // The centre of the picture: between the lips (dark) or on them (bright).
    const unsigned char centre = grey[static_cast<std::size_t>(f) * Width * Height + (Height / 2) * Width + Width / 2];
    if (centre > 128)
    {
      m.FirstClosedFrame = f;
      break;
    }
  }
  const std::vector<unsigned char> audio =
    Decode("ffmpeg -v error -i '" + video + "' -f s16le -ac 1 -ar 16000 - 2>/dev/null");
  for (std::size_t i = 0; i + 1 < audio.size(); i += 2)
  {
    const std::int16_t s = static_cast<std::int16_t>(audio[i] | (audio[i + 1] << 8));
    if (std::abs(s) > 3000)
    {
      m.ToneOnset = static_cast<double>(i / 2) / AudioRate;
      break;
    }
  }
  return m;
}
} // namespace

int TestAnimationVideo(int, char*[])
{
  if (!std::getenv("DISPLAY") || !ProcessPipe::Available("ffmpeg"))
  {
    std::cout << "no X display or no ffmpeg: the video is not tested (run under xvfb-run with ffmpeg installed)\n";
    return articulate_test::SkipReturnCode;
  }
  int failures = 0;
  WeightedPCABasis basis;
  vtkSmartPointer<vtkPolyData> model = LipModel(basis);
  vtkNew<vtkTrivialProducer> modelSource;
  modelSource->SetOutput(model);
  vtkNew<vtkTrivialProducer> tableSource;
  tableSource->SetOutput(Trajectory(model->GetNumberOfPoints()));
  vtkNew<vtkModelReconstruction> faces;
  faces->SetModelConnection(modelSource->GetOutputPort());
  faces->SetCoefficientsConnection(tableSource->GetOutputPort());

  // The tone at the closure (a synthesis's audio), and one recorded 0.5 s earlier (a recording's, with its offset).
  const std::string tone = articulate_test::Output("TestAnimationVideo-tone.wav");
  const std::string early = articulate_test::Output("TestAnimationVideo-early.wav");
  WriteTone(tone, Length, Closure);
  WriteTone(early, Length + 0.5, Closure + 0.5);
  const std::pair<std::string, double> cases[] = { { tone, 0.0 }, { early, 0.5 } };
  for (const auto& c : cases)
  {
    const std::string video = articulate_test::Output(c.second > 0 ? "TestAnimationVideo-offset.mp4" : "TestAnimationVideo.mp4");
    vtkNew<vtkAnimationVideoWriter> writer;
    writer->SetInputConnection(faces->GetOutputPort());
    writer->SetFileName(video.c_str());
    writer->SetAudioFile(c.first.c_str());
    writer->SetAudioOffset(c.second);
    writer->SetFramesPerSecond(Rate);
    writer->SetWidth(Width);
    writer->SetHeight(Height);
    ARTICULATE_CHECK(failures, writer->Write(), writer->GetErrorMessage());
    ARTICULATE_CHECK(failures, writer->GetNumberOfFrames() == static_cast<int>(Length * Rate),
      writer->GetNumberOfFrames() << " frames");
    const Measured m = Measure(video);
    ARTICULATE_CHECK(failures, m.Frames == static_cast<int>(Length * Rate), "decoded frames: " << m.Frames);
    ARTICULATE_CHECK(failures, m.FirstClosedFrame >= 0 && std::abs(m.FirstClosedFrame - Closure * Rate) <= 1.0,
      "the lips close in frame " << m.FirstClosedFrame << " (expected " << Closure * Rate << ")");
    ARTICULATE_CHECK(failures, m.ToneOnset >= 0 && std::abs(m.ToneOnset - m.FirstClosedFrame / Rate) <= 1.0 / Rate,
      "the tone starts at " << m.ToneOnset << " s, the closure's frame at " << m.FirstClosedFrame / Rate
                            << " s (audio offset " << c.second << ")");
  }

  // Refusals, nothing left behind.
  const std::string refused = articulate_test::Output("TestAnimationVideo-refused.mp4");
  std::remove(refused.c_str());
  vtkNew<vtkAnimationVideoWriter> noFFmpeg;
  QuietMessages(noFFmpeg);
  noFFmpeg->SetInputConnection(faces->GetOutputPort());
  noFFmpeg->SetFileName(refused.c_str());
  noFFmpeg->SetFFmpegExecutable("no-such-ffmpeg");
  ARTICULATE_CHECK(failures, !noFFmpeg->Write() && std::string(noFFmpeg->GetErrorMessage()).find("not installed") != std::string::npos,
    "a missing ffmpeg: " << noFFmpeg->GetErrorMessage());
  vtkNew<vtkSphereSource> still;
  vtkNew<vtkAnimationVideoWriter> noTime;
  QuietMessages(noTime);
  noTime->SetInputConnection(still->GetOutputPort());
  noTime->SetFileName(refused.c_str());
  ARTICULATE_CHECK(failures, !noTime->Write() && std::string(noTime->GetErrorMessage()).find("time steps") != std::string::npos,
    "no time steps: " << noTime->GetErrorMessage());
  vtkNew<vtkAnimationVideoWriter> badAudio;
  QuietMessages(badAudio);
  badAudio->SetInputConnection(faces->GetOutputPort());
  badAudio->SetFileName(refused.c_str());
  badAudio->SetAudioFile(articulate_test::Output("no-such-audio.wav").c_str());
  badAudio->SetWidth(Width);
  badAudio->SetHeight(Height);
  ARTICULATE_CHECK(failures, !badAudio->Write() && std::string(badAudio->GetErrorMessage()).find("ffmpeg") != std::string::npos,
    "a missing audio file, ffmpeg's message: " << badAudio->GetErrorMessage());
  ARTICULATE_CHECK(failures, !articulate_test::FileExists(refused), "nothing left behind");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
