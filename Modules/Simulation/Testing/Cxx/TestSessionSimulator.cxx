// A simulated session: the corpus format, beeps where the truth says, truth
// tables that agree with the frames, closed lips on bilabials, the same seed
// giving the same bytes, and clear errors for bad arguments.
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateTestCheck.h"
#include "BeepSynchronization.h"
#include "PhonemeSegmentFormats.h"
#include "vtkCorpusManifest.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkSessionSimulator.h"
#include "vtkXMLImageDataReader.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <sys/resource.h>

namespace
{
std::string Bytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

double JsonNumber(const std::string& text, const std::string& key)
{
  const std::size_t at = text.find("\"" + key + "\": ");
  return at == std::string::npos ? -1e9 : std::stod(text.substr(at + key.size() + 4));
}

bool Simulate(const std::string& out, unsigned seed, std::string* error = nullptr, int width = 64)
{
  vtkNew<vtkSessionSimulator> s;
  s->SetOutputDirectory(out.c_str());
  s->SetImageSize(width, 48);
  s->SetSeed(seed);
  s->AddSentence("bilabial", "Bobby bought a map.");
  s->AddSentence("round", "We knew you would.");
  s->AddExpression("happy", "happiness");
  const bool ok = s->Write();
  if (error)
  {
    *error = s->GetErrorMessage();
  }
  return ok;
}
} // namespace

int TestSessionSimulator(int, char*[])
{
  int failures = 0;
  const std::string a = articulate_test::Output("session-a"), b = articulate_test::Output("session-b"),
                    c = articulate_test::Output("session-c");
  std::string error;
  ARTICULATE_CHECK(failures, Simulate(a, 5, &error), error);
  ARTICULATE_CHECK(failures, Simulate(b, 5, &error), error);
  ARTICULATE_CHECK(failures, Simulate(c, 6, &error), error);

  vtkNew<vtkCorpusManifest> manifest;
  ARTICULATE_CHECK(failures, manifest->Read(a + "/corpus.json"), manifest->GetErrorMessage());
  ARTICULATE_CHECK(failures, manifest->GetNumberOfSequences() == 3 && manifest->GetSequenceKind(2) == "expression" &&
      manifest->GetSequenceNumberOfFrames(2) == 120 && manifest->GetSequenceText(2).empty(), "expression sequence");
  {
    // Neutral for a second, then the expression's weight rises to 1 and holds.
    std::istringstream rows(Bytes(a + "/truth/happy/expression.tsv"));
    std::string header, line;
    std::getline(rows, header);
    std::vector<double> weight;
    while (std::getline(rows, line))
    {
      weight.push_back(std::stod(line.substr(line.rfind('\t') + 1)));
    }
    ARTICULATE_CHECK(failures, header == "frame\ttime\thappiness" && weight.size() == 120 && weight[39] == 0.0 &&
        weight[60] > 0.3 && weight[60] < 0.7 && weight[85] == 1.0 && weight[119] == 1.0, "expression weights");
    ARTICULATE_CHECK(failures, !articulate_test::FileExists(a + "/sequences/happy/transcript.txt") &&
        articulate_test::FileExists(a + "/sequences/happy/audio.wav"), "expression: no transcript, beeps only");
  }
  ARTICULATE_CHECK(failures, manifest->GetNumberOfSequences() == 3 && manifest->GetSimulated() &&
      manifest->GetImageSize()[0] == 64 && std::string(manifest->GetReferenceSequence()) == "bilabial", "manifest");
  for (int i = 0; i < 2; ++i)
  {
    const std::string id = manifest->GetSequenceId(i);
    const std::string seq = a + "/sequences/" + id, truth = a + "/truth/" + id;
    const int frames = manifest->GetSequenceNumberOfFrames(i);
    // Beeps where the truth says, to a millisecond.
    const std::string session = Bytes(truth + "/session.json");
    const auto sync = articulate::SynchronizeSession(articulate::ReadAudio(seq + "/audio.wav"), frames, 40.0);
    ARTICULATE_CHECK(failures, std::abs(sync.StartBeep.Onset - JsonNumber(session, "start_beep")) < 0.001 &&
        std::abs(sync.EndBeep.Onset - JsonNumber(session, "end_beep")) < 0.001 && std::abs(sync.MismatchFrames) < 0.05,
      id << ": beeps at " << sync.StartBeep.Onset << ", " << sync.EndBeep.Onset);
    ARTICULATE_CHECK(failures, std::abs(JsonNumber(session, "audio_lead") - JsonNumber(session, "start_beep")) < 1e-12,
      "the lead is the start beep");
    // One truth row per frame; the frames are there and readable.
    std::istringstream rows(Bytes(truth + "/articulation.tsv"));
    std::string line;
    std::vector<std::vector<double>> articulation;
    std::getline(rows, line);
    while (std::getline(rows, line))
    {
      std::istringstream cells(line);
      std::vector<double> v;
      double x;
      while (cells >> x)
      {
        v.push_back(x);
      }
      articulation.push_back(v);
    }
    ARTICULATE_CHECK(failures, static_cast<int>(articulation.size()) == frames, id << ": articulation rows");
    vtkNew<vtkXMLImageDataReader> reader;
    char name[64];
    std::snprintf(name, sizeof(name), "/scans/frame_%05d.vti", frames - 1);
    reader->SetFileName((seq + name).c_str());
    reader->Update();
    vtkImageData* last = reader->GetOutput();
    ARTICULATE_CHECK(failures, last->GetDimensions()[0] == 64 &&
        last->GetPointData()->GetArray(articulate::names::Coordinates) &&
        last->GetPointData()->GetArray(articulate::names::TrueCorrespondence), id << ": last frame");
    ARTICULATE_CHECK(failures, Bytes(seq + "/scans.pvd").find(std::string("file=\"") + (name + 1) + "\"") != std::string::npos,
      "pvd lists the frames");
    // Bilabials: at the frame nearest each P/B/M middle, the lips are closed.
    const std::string grid = truth + "/phonemes.tsv";
    const auto phonemes = articulate::ParseSegments(Bytes(grid), articulate::SegmentFormat::TSV, grid);
    const double lead = JsonNumber(session, "audio_lead");
    int bilabials = 0;
    for (const auto& p : phonemes)
    {
      if ((p.Label == "P" || p.Label == "B" || p.Label == "M") && p.End - p.Start > 0.025)
      {
        const int f = static_cast<int>(std::lround((0.5 * (p.Start + p.End) - lead) * 40.0 - 0.5));
        ++bilabials;
        ARTICULATE_CHECK(failures, articulation[static_cast<std::size_t>(f)][3] < 0.1,
          id << ": " << p.Label << " at frame " << f << " lip_open " << articulation[static_cast<std::size_t>(f)][3]);
      }
    }
    ARTICULATE_CHECK(failures, i != 0 || bilabials >= 4, "bilabials in 'Bobby bought a map': " << bilabials);
  }

  // Same seed, same choices (espeak-ng carries state between syntheses in one
  // process, so sample-level speech may differ here; the same bytes from two
  // runs of `articulate simulate` are checked by the command-line test).
  for (const char* file : { "/corpus.json", "/truth/round/session.json", "/truth/bilabial/session.json" })
  {
    ARTICULATE_CHECK(failures, !Bytes(a + file).empty() && Bytes(a + file) == Bytes(b + file), file << " differs");
  }
  ARTICULATE_CHECK(failures, Bytes(a + "/truth/round/session.json") != Bytes(c + "/truth/round/session.json"),
    "seed ignored");

  // Output folders: each sequence and truth folder is marked as the
  // toolkit's, nothing temporary is left, a second run replaces the first,
  // and a user's folder under a sequence's name is refused and kept.
  for (const char* folder : { "/sequences/bilabial", "/sequences/happy", "/truth/round" })
  {
    ARTICULATE_CHECK(failures, articulate::IsOutputFolder(a + folder), folder << " is not marked");
  }
  ARTICULATE_CHECK(failures, Simulate(a, 5, &error), "simulated again into its own corpus: " << error);
  std::string leftovers;
  if (FILE* ls = ::popen(("ls -a '" + a + "/sequences' '" + a + "/truth'").c_str(), "r"))
  {
    char line[512];
    while (std::fgets(line, sizeof(line), ls))
    {
      leftovers += std::string(line).find(".part-") != std::string::npos || std::string(line).find(".old-") != std::string::npos
        ? line : "";
    }
    ::pclose(ls);
  }
  ARTICULATE_CHECK(failures, leftovers.empty(), "temporary folders left: " << leftovers);
  const std::string d = articulate_test::Output("session-user");
  articulate::RemoveDirectory(d);
  articulate::MakeDirectories(d + "/sequences/bilabial");
  { std::ofstream(d + "/sequences/bilabial/notes.txt") << "mine"; }
  ARTICULATE_CHECK(failures, !Simulate(d, 5, &error) && error.find("not written by articulate") != std::string::npos &&
      std::ifstream(d + "/sequences/bilabial/notes.txt").good(), "a user's folder: " << error);

  // A new corpus appears whole or not at all: with files limited to 16 kB (a
  // write past it fails as on a full disk), nothing is left under its name or
  // beside it (a folder without corpus.json was left once).
  {
    const std::string full = articulate_test::Output("session-full");
    articulate::RemoveDirectory(full);
    rlimit before{};
    ::getrlimit(RLIMIT_FSIZE, &before);
    const rlimit small{ 16384, before.rlim_max < 16384 ? before.rlim_max : 16384 };
    auto* const previous = std::signal(SIGXFSZ, SIG_IGN);
    ::setrlimit(RLIMIT_FSIZE, &small);
    vtkObject::GlobalWarningDisplayOff(); // the writers' own complaints, not the test's
    const bool wrote = Simulate(full, 3, &error);
    vtkObject::GlobalWarningDisplayOn();
    ::setrlimit(RLIMIT_FSIZE, &before);
    std::signal(SIGXFSZ, previous);
    bool leftover = false;
    for (const auto& entry : std::filesystem::directory_iterator(articulate_test::Output("")))
    {
      leftover = leftover || entry.path().filename().string().rfind(".session-full.", 0) == 0;
    }
    ARTICULATE_CHECK(failures, !wrote && error.find("write failed") != std::string::npos &&
        !articulate_test::FileExists(full) && !leftover,
      "a full disk: " << error);
  }

  // Bad arguments.
  ARTICULATE_CHECK(failures, !Simulate(articulate_test::Output("session-odd"), 1, &error, 65) &&
      error.find("image size 65x48 is not an even size") == 0, error);
  vtkNew<vtkSessionSimulator> empty;
  empty->SetOutputDirectory(articulate_test::Output("session-empty").c_str());
  ARTICULATE_CHECK(failures, !empty->Write() && std::string(empty->GetErrorMessage()) == "no sentences to record",
    empty->GetErrorMessage());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
