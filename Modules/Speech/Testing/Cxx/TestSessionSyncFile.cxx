// sync.json and the labeling class: a record written and read back is the
// same (speech and match given, and both absent as null); a frame time maps
// to the middle of its capture in audio time; a file with a bad frame rate
// or missing keys is refused naming it; vtkCorpusLabeling refuses a corpus
// that is not there and frames to keep that end before they start.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateTestCheck.h"
#include "SessionSyncFile.h"
#include "vtkCorpusLabeling.h"
#include "vtkNew.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

int TestSessionSyncFile(int, char*[])
{
  using namespace articulate;
  int failures = 0;
  SessionSyncRecord r;
  r.StartBeep = 0.381449626;
  r.EndBeep = 3.0564362521;
  r.Frames = 107;
  r.FrameRate = 40.0;
  r.MismatchSeconds = -1.3e-5;
  r.MismatchFrames = -5.3e-4;
  r.Heard = true;
  r.SpeechStart = 1.38;
  r.SpeechEnd = 2.53;
  r.FirstKept = 33;
  r.LastKept = 91;
  r.Match = 0.9993;
  r.Warnings = { "a \"quoted\" warning", "another" };
  const std::string file = articulate_test::Output("TestSessionSyncFile.json");
  WriteSessionSync(file, r);
  const SessionSyncRecord back = ReadSessionSync(file);
  ARTICULATE_CHECK(failures, back.StartBeep == r.StartBeep && back.EndBeep == r.EndBeep && back.Frames == 107 &&
      back.FrameRate == 40.0 && back.MismatchSeconds == r.MismatchSeconds && back.Heard && back.SpeechStart == 1.38 &&
      back.SpeechEnd == 2.53 && back.FirstKept == 33 && back.LastKept == 91 && back.Match == r.Match &&
      back.Warnings == r.Warnings,
    "a record reads back as written");
  ARTICULATE_CHECK(failures, std::abs(back.AudioTime(0.025) - (r.StartBeep + 0.025 + 0.0125)) < 1e-12,
    "frame 1 stands for the middle of its capture");
  SessionSyncRecord silent = r;
  silent.Heard = false;
  silent.Match = -1.0;
  WriteSessionSync(file, silent);
  const SessionSyncRecord none = ReadSessionSync(file);
  ARTICULATE_CHECK(failures, !none.Heard && none.Match < 0, "no speech and no match read back as none");
  auto refused = [](const std::string& text) {
    const std::string bad = articulate_test::Output("TestSessionSyncFile-bad.json");
    std::ofstream(bad) << text;
    try
    {
      ReadSessionSync(bad);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what()).find("TestSessionSyncFile-bad.json") != std::string::npos;
    }
    return false;
  };
  ARTICULATE_CHECK(failures, refused("{\"start_beep\": 0.1, \"end_beep\": 2, \"frames\": 10, \"frame_rate\": 0}"),
    "a frame rate of 0 is refused");
  ARTICULATE_CHECK(failures, refused("{\"end_beep\": 2, \"frames\": 10, \"frame_rate\": 40}"), "no start beep is refused");

  vtkNew<vtkCorpusLabeling> labeling;
  QuietMessages(labeling);
  labeling->SetCorpus(articulate_test::Output("no-such-corpus").c_str());
  ARTICULATE_CHECK(failures, !labeling->Run() && std::string(labeling->GetErrorMessage()).find("no-such-corpus") != std::string::npos,
    "a corpus that is not there: " << labeling->GetErrorMessage());
  labeling->SetKeepFirst(10);
  labeling->SetKeepLast(5);
  ARTICULATE_CHECK(failures, !labeling->Run() && std::string(labeling->GetErrorMessage()).find("end before") != std::string::npos,
    "frames to keep that end before they start: " << labeling->GetErrorMessage());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
