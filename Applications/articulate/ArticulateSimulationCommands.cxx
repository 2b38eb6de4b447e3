#include "ArticulateSimulationCommands.h"

#include "ArticulateProgress.h"

#include "vtkCorpusSentences.h"
#include "vtkNew.h"
#include "vtkSessionSimulator.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
void RunSimulate(const SimulateOptions& o)
{
  int width = 0, height = 0;
  ParseSize(o.Size, width, height);
  if (width < 32 || height < 24 || width % 2 || height % 2)
  {
    throw CommandError("--size '" + o.Size + "' is not WIDTHxHEIGHT with even sizes of at least 32x24");
  }
  if (o.Level != "scans" && o.Level != "patterns")
  {
    throw CommandError("--level '" + o.Level + "' is not 'scans' or 'patterns'");
  }
  if (o.Face.empty() != o.Landmarks.empty())
  {
    throw CommandError("--face and --landmarks go together (a mesh and the map of its lips, corners and eyes)");
  }
  vtkNew<vtkSessionSimulator> simulator;
  simulator->SetOutputDirectory(o.Out.c_str());
  simulator->SetImageSize(width, height);
  simulator->SetSeed(o.Seed);
  simulator->SetLevel(o.Level == "patterns" ? vtkSessionSimulator::PATTERNS : vtkSessionSimulator::SCANS);
  simulator->SetFaceFileName(o.Face.c_str());
  simulator->SetLandmarksFileName(o.Landmarks.c_str());
  simulator->SetFaceShape(o.Identity.c_str());
  if (vtkCorpusSentences::IsSet(o.Sentences))
  {
    const int n = vtkCorpusSentences::GetNumberOfSentences(o.Sentences);
    for (int i = 0; i < n && (o.Count <= 0 || i < o.Count); ++i)
    {
      simulator->AddSentence(
        vtkCorpusSentences::GetSentenceId(o.Sentences, i), vtkCorpusSentences::GetSentence(o.Sentences, i));
    }
  }
  else if (Exists(o.Sentences))
  {
    // A file: one sentence a line.
    std::istringstream lines(ReadText(o.Sentences));
    std::string line;
    int k = 0;
    while (std::getline(lines, line))
    {
      if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#')
      {
        continue;
      }
      char id[32];
      std::snprintf(id, sizeof(id), "sentence-%03d", ++k);
      simulator->AddSentence(id, line);
      if (o.Count > 0 && k >= o.Count)
      {
        break;
      }
    }
    if (k == 0)
    {
      throw CommandError(o.Sentences + ": no sentences in the file");
    }
  }
  else
  {
    throw CommandError("--sentences '" + o.Sentences + "' is not short, long-a, long-b, all, perception or a file");
  }
  if (o.Expressions)
  {
    for (const char* expression : { "happiness", "sadness", "fear", "disgust" })
    {
      simulator->AddExpression(std::string("expression-") + expression, expression);
    }
  }
  ProgressReporter progress("simulating " + std::to_string(simulator->GetNumberOfSentences()) + " sequences");
  progress.Observe(simulator);
  if (!simulator->Write())
  {
    progress.Finish();
    throw CommandError(simulator->GetErrorMessage());
  }
  progress.Finish();
  Say("[simulate] " + std::to_string(simulator->GetNumberOfSentences()) + " sequences (" + std::to_string(width) +
    "x" + std::to_string(height) +
    (o.Level == "patterns" ? " camera images of the patterns at 200 Hz" : " scan frames at 40 Hz") +
    ", audio with beeps) in " + o.Out + ", truth in " + o.Out + "/truth");
}

void AddSimulationCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<SimulateOptions>();
  auto* s = app.add_subcommand("simulate", "Record a session of the virtual actor with the virtual scanner (with truth)");
  s->add_option("-o,--out", o->Out, "Corpus folder to write")->required();
  s->add_option("--sentences", o->Sentences, "short, long-a, long-b, all (thesis Appendix 16.1), perception (the lip-reading test of 13.3) or a file, one sentence a line")
    ->capture_default_str();
  s->add_option("--count", o->Count, "Only the first N sentences (default: every sentence of the set)")
    ->check(CLI::Range(1, 100000));
  s->add_option("--size", o->Size, "Camera image size WIDTHxHEIGHT")->capture_default_str();
  s->add_option("--level", o->Level, "scans (decoded-equivalent scan frames) or patterns (camera images)")
    ->capture_default_str();
  s->add_option("--seed", o->Seed, "Seed of everything random")->capture_default_str();
  s->add_flag("--expressions", o->Expressions,
    "Also record neutral-to-expression sequences: happiness, sadness, fear, disgust (thesis 8.5)");
  s->add_option("--face", o->Face, "A user face mesh (.obj, .ply, .vtp) instead of the built-in head");
  s->add_option("--landmarks", o->Landmarks,
    "The landmark map of --face (JSON; Data/landmarks/mediapipe-canonical.json for MediaPipe's face)");
  s->add_option("--identity", o->Identity,
    "Who the actor is: a seed (a person drawn at random) or a JSON file of face shape parameters "
    "(truth/face-shape.json of a session); default the built-in actor");
  commands.push_back({ s, [o] { RunSimulate(*o); } });
}
} // namespace cli
} // namespace articulate
