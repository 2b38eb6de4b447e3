// The video against what it shows and what it plays: a mouth of two lips
// that close at 0.8 s (a bilabial closure) and a tone that starts at the
// same time; in the decoded MP4 the first closed frame is within one frame
// of 0.8 s and the tone's onset within one frame of that frame (the audio
// and the mouth in sync, also with an audio that starts earlier and an
// AudioOffset); the video has the frames asked for; a missing ffmpeg and an
// input without time steps are refused with nothing left behind. Skips
// without an X display or ffmpeg.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "ArticulateTestMouth.h"
#include "MorphableModel.h"
#include "ProcessPipe.h"
#include "vtkAnimationVideoWriter.h"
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

using namespace articulate_test;

constexpr double Rate = 25.0;
constexpr int Width = 320, Height = 240;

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
  MouthAnimation mouth;
  vtkModelReconstruction* faces = mouth.Faces;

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
