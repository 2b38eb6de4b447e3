// corpus.json and calibration.json: round trips, keys of later stages kept,
// bad files rejected with the line or key and the object left unchanged;
// writes are atomic.
#include "ArticulateAtomicFile.h"
#include "ArticulateTestCheck.h"
#include "vtkCorpusManifest.h"
#include "vtkNew.h"
#include "vtkScannerCalibration.h"

#include <cstdio>
#include <dirent.h>
#include <fstream>

namespace
{
void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

int CountEntries(const std::string& folder)
{
  int n = 0;
  if (DIR* d = ::opendir(folder.c_str()))
  {
    while (dirent* e = ::readdir(d))
    {
      n += std::string(e->d_name) != "." && std::string(e->d_name) != "..";
    }
    ::closedir(d);
  }
  return n;
}
} // namespace

int TestCorpusManifest(int, char*[])
{
  int failures = 0;
  const std::string path = articulate_test::Output("corpus.json");

  vtkNew<vtkCorpusManifest> manifest;
  manifest->SetName("session-a");
  manifest->SimulatedOn();
  manifest->SetImageSize(160, 120);
  manifest->SetScanFrameRate(40);
  ARTICULATE_CHECK(failures, manifest->AddSequence("s001", 412) == 0, "");
  ARTICULATE_CHECK(failures, manifest->AddSequence("e-happy", 120, 50.0) == 1, "");
  ARTICULATE_CHECK(failures, manifest->AddSequence("s001", 3) == -1, "duplicate id refused");
  ARTICULATE_CHECK(failures, manifest->AddSequence("../x", 3) == -1, "path refused");
  manifest->SetSequenceText(0, "Bobby ripped the ledger.");
  manifest->SetSequenceKind(1, "expression");
  manifest->SetReferenceSequence("s001");
  manifest->SetReferenceFrame(7);
  ARTICULATE_CHECK(failures, manifest->Write(path), manifest->GetErrorMessage());

  // A later stage adds keys; they survive a read/write by this reader.
  {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find("\"name\"");
    text.insert(at, "\"registered\": {\"flow\": \"multistage\"},\n  ");
    const std::size_t seq = text.find("\"id\": \"s001\"");
    text.insert(seq, "\"cropped\": [3, 400],\n      ");
    WriteText(path, text);
  }
  vtkNew<vtkCorpusManifest> read;
  ARTICULATE_CHECK(failures, read->Read(path), read->GetErrorMessage());
  ARTICULATE_CHECK(failures, std::string(read->GetName()) == "session-a" && read->GetSimulated() &&
      read->GetImageSize()[0] == 160 && read->GetImageSize()[1] == 120, "");
  ARTICULATE_CHECK(failures, read->GetNumberOfSequences() == 2 && read->FindSequence("e-happy") == 1 &&
      read->GetSequenceNumberOfFrames(0) == 412 && read->GetSequenceFrameRate(0) == 40.0 &&
      read->GetSequenceFrameRate(1) == 50.0 && read->GetSequenceKind(1) == "expression" &&
      read->GetSequenceText(0) == "Bobby ripped the ledger." &&
      read->GetSequenceDirectory(1) == "sequences/e-happy", "sequences");
  ARTICULATE_CHECK(failures, std::string(read->GetReferenceSequence()) == "s001" &&
      read->GetReferenceFrame() == 7, "reference");
  const std::string again = articulate_test::Output("corpus-again.json");
  ARTICULATE_CHECK(failures, read->Write(again), read->GetErrorMessage());
  {
    std::ifstream in(again);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ARTICULATE_CHECK(failures, text.find("\"multistage\"") != std::string::npos &&
        text.find("\"cropped\"") != std::string::npos, "later stages' keys kept");
  }

  // Bad manifests: syntax error with its line, wrong types by key path; the
  // manifest keeps what it had.
  const std::pair<std::string, std::string> bad[] = {
    { "{\n  \"format\": \"articulate-corpus\",\n  \"image_size\": [160 120]\n}\n", ":3: invalid JSON" },
    { "{\"format\": \"articulate-corpus\", \"image_size\": [160, 120], \"sequences\": [{\"id\": \"a\", \"frames\": -3}]}",
      ": sequences[0].frames must be an integer from 0 to 2147483647" },
    // A size beyond an int (a cast of it was undefined; the fuzzer found it).
    { "{\"format\": \"articulate-corpus\", \"image_size\": [2e41, 120], \"sequences\": []}",
      ": image_size must be two positive integers of at most 65536" },
    { "{\"format\": \"articulate-corpus\", \"image_size\": [160], \"sequences\": []}",
      ": image_size must be an array of 2 numbers" },
    { "{\"format\": \"articulate-corpus\", \"image_size\": [160, 120], \"sequences\": [{\"id\": \"a/b\"}]}",
      ": sequences[0].id 'a/b' must be a plain folder name" },
    { "{\"format\": \"articulate-corpus\", \"image_size\": [160, 120], \"sequences\": [{\"id\": \"a\", \"frames\": 5}], \"reference\": {\"sequence\": \"a\", \"frame\": 5}}",
      ": reference.frame is past the end of sequence 'a'" },
    { "{\"format\": \"something-else\"}", ": format is 'something-else', expected 'articulate-corpus'" },
    { "", ":1: invalid JSON" },
    // A number beyond a double (nlohmann's out_of_range, not a parse error).
    { "{\"format\": \"articulate-corpus\", \"image_size\": [1e999, 120]}", ": invalid JSON (number overflow parsing '1e999')" },
  };
  int k = 0;
  for (const auto& b : bad)
  {
    const std::string name = articulate_test::Output("bad-corpus-" + std::to_string(k++) + ".json");
    WriteText(name, b.first);
    ARTICULATE_CHECK(failures, !read->Read(name), name);
    ARTICULATE_CHECK(failures, std::string(read->GetErrorMessage()).find(name + b.second) == 0,
      "got '" << read->GetErrorMessage() << "', expected '" << name << b.second << "'");
    ARTICULATE_CHECK(failures, read->GetNumberOfSequences() == 2, "unchanged after a failed read");
  }

  // Calibration round trip and validation.
  vtkNew<vtkScannerCalibration> calibration;
  calibration->SetCameraSize(160, 120);
  calibration->SetCameraFocalLength(210.5, 211.25);
  calibration->SetCameraPrincipalPoint(79.5, 59.5);
  calibration->SetCodedAxis(vtkScannerCalibration::CODED_Y);
  const double c = std::cos(0.3), s = std::sin(0.3);
  const double rotation[9] = { c, 0, s, 0, 1, 0, -s, 0, c };
  calibration->SetProjectorRotation(rotation);
  calibration->SetProjectorTranslation(-150.0, 2.5, 10.0);
  const std::string calibrationPath = articulate_test::Output("calibration.json");
  ARTICULATE_CHECK(failures, calibration->Write(calibrationPath), calibration->GetErrorMessage());
  vtkNew<vtkScannerCalibration> calibrationRead;
  ARTICULATE_CHECK(failures, calibrationRead->Read(calibrationPath), calibrationRead->GetErrorMessage());
  ARTICULATE_CHECK(failures, calibrationRead->GetCameraSize()[0] == 160 &&
      calibrationRead->GetCameraFocalLength()[1] == 211.25 &&
      calibrationRead->GetCodedAxis() == vtkScannerCalibration::CODED_Y &&
      calibrationRead->GetProjectorRotation()[2] == s && calibrationRead->GetProjectorTranslation()[0] == -150.0,
    "calibration round trip");
  const double reflection[9] = { -1, 0, 0, 0, 1, 0, 0, 0, 1 };
  calibration->SetProjectorRotation(reflection);
  ARTICULATE_CHECK(failures, !calibration->Write(articulate_test::Output("reflection.json")) &&
      std::string(calibration->GetErrorMessage()).find("determinant -1") != std::string::npos,
    calibration->GetErrorMessage());
  ARTICULATE_CHECK(failures, !articulate_test::FileExists(articulate_test::Output("reflection.json")), "");
  {
    std::ifstream in(calibrationPath);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find("\"coded_axis\": \"y\"");
    text.replace(at, 17, "\"coded_axis\": \"z\"");
    const std::string badPath = articulate_test::Output("bad-calibration.json");
    WriteText(badPath, text);
    ARTICULATE_CHECK(failures, !calibrationRead->Read(badPath) &&
        std::string(calibrationRead->GetErrorMessage()).find("projector.coded_axis must be \"x\" or \"y\"") !=
          std::string::npos,
      calibrationRead->GetErrorMessage());
    ARTICULATE_CHECK(failures, calibrationRead->GetCodedAxis() == vtkScannerCalibration::CODED_Y,
      "unchanged after a failed read");
  }

  // Atomic writes: a failure leaves no file and no temporary behind.
  const std::string folder = articulate_test::Output("atomic");
  std::remove((folder + "/out.txt").c_str());
  ::mkdir(folder.c_str(), 0755);
  ARTICULATE_CHECK(failures, CountEntries(folder) == 0, "empty folder to start");
  {
    articulate::AtomicFile file(folder + "/out.txt");
    WriteText(file.GetTemporaryPath(), "half");
    ARTICULATE_CHECK(failures, !articulate_test::FileExists(folder + "/out.txt"), "not visible before Commit");
    // Leaving the scope without Commit (as an exception would) removes it.
  }
  ARTICULATE_CHECK(failures, CountEntries(folder) == 0, "temporary removed");
  articulate::WriteFileAtomically(folder + "/out.txt", "whole");
  ARTICULATE_CHECK(failures, CountEntries(folder) == 1, "only the committed file");
  bool threw = false;
  try
  {
    articulate::WriteFileAtomically(folder + "/no-such-folder/out.txt", "x");
  }
  catch (const std::exception& e)
  {
    threw = std::string(e.what()).find("cannot write") != std::string::npos;
  }
  ARTICULATE_CHECK(failures, threw, "writing into a missing folder fails with a message");
  std::remove((folder + "/out.txt").c_str());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
