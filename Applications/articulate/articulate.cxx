// The `articulate` command: one subcommand per pipeline stage (DESIGN.md
// section 5). Each stage reads the files the stage before it wrote; `demo`
// runs every stage that exists.
#include "ArticulateAcquisitionCommands.h"
#include "ArticulateAnalysisCommands.h"
#include "ArticulateCommandLine.h"
#include "ArticulateCoreCommands.h"
#include "ArticulateExportCommands.h"
#include "ArticulateIdentityCommands.h"
#include "ArticulateModelCommands.h"
#include "ArticulatePreprocessingCommands.h"
#include "ArticulateProgress.h"
#include "ArticulateRegistrationCommands.h"
#include "ArticulateSynthesisCommands.h"
#include "ArticulateViewCommands.h"
#if ARTICULATE_HAVE_CAMERA
#include "ArticulateCameraCommands.h"
#endif
#include "ArticulateSimulationCommands.h"
#include "ArticulateSpeechCommands.h"

#include "vtkPhonemeInventory.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>

using articulate::cli::CommandError;
using articulate::cli::Say;
using articulate::cli::Verbose;

namespace
{
// The stages of DESIGN.md section 1, in data-flow order, and whether this
// build has them. A stage's issue switches it on here and in RunDemo().
struct Stage
{
  const char* Command;
  const char* Module;
  bool Available;
};
const Stage Stages[] = { { "simulate", "Simulation", true }, { "decode", "Acquisition", true },
  { "preprocess", "Preprocessing", true }, { "register", "Registration", true },
  { "label", "Speech", true }, { "model", "Model", true }, { "analyze", "Analysis", true },
  { "synthesize", "Synthesis", true }, { "export", "Export", true } };

// ---------------------------------------------------------------- demo
void RunDemo(const std::string& out)
{
  Say("Articulate " ARTICULATE_VERSION " demo in " + out);
  articulate::cli::MakeDirectories(out);
  const auto begin = std::chrono::steady_clock::now();
  // Each stage, then its time.
  auto stage = [](const char* name, const std::function<void()>& run) {
    const auto start = std::chrono::steady_clock::now();
    run();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Say(std::string("[demo] ") + name + ": " + articulate::cli::Fixed(seconds, 1) + " s");
  };

  Say("[core] phoneme inventory: " + std::to_string(vtkPhonemeInventory::GetNumberOfPhonemes()) +
    " symbols (ARPAbet 39 + SIL), " + std::to_string(vtkPhonemeInventory::GetNumberOfGroupingSchemes()) +
    " viseme grouping schemes of thesis Table 12.1");

  // Simulation: a small session of the virtual actor (scan frames, audio).
  stage("simulate", [&] {
    articulate::cli::SimulateOptions simulate;
    simulate.Out = out;
    simulate.Sentences = "short";
    simulate.Count = 2;
    simulate.Size = "160x120";
    simulate.Level = "patterns";
    articulate::cli::RunSimulate(simulate);
  });

  // Acquisition: the camera images decoded (Gray code, phase shifting,
  // tracking) and triangulated into scan sequences.
  stage("decode", [&] { articulate::cli::RunDecodeDemo(out); });

  // Preprocessing: teeth and tongue out, the mouth closed, holes filled,
  // stripes smoothed.
  stage("preprocess", [&] { articulate::cli::RunPreprocessCorpus(out); });

  // Registration: markers, rigid alignment, cylindrical maps, the
  // multistage flow, registered meshes on the reference grid.
  stage("register", [&] { articulate::cli::RunRegisterDemo(out, "64x64"); });

  // Speech: beeps, alignment, frame labels, checked against the truth.
  stage("label", [&] { articulate::cli::RunSpeechDemo(out); });

  // Model: the weighted PCA of the registered meshes over the mouth, every
  // frame projected into the coefficient table with its label.
  stage("model", [&] {
    articulate::cli::RunModelCorpus(out, 20);
    articulate::cli::ReportRegistrationOverRegion(out);
  });

  // Analysis: the lips' trajectories, LLE, the star and the viseme codes,
  // the substitution graph.
  stage("analyze", [&] { articulate::cli::RunAnalyzeCorpus(out); });

  // Synthesis: a sentence not in the corpus, from its triphones.
  stage("synthesize", [&] {
    articulate::cli::RunTriphoneDatabase(out, "", "", "");
    articulate::cli::RunSynthesizeText(out, "No time for coffee breaks.", out + "/synthesis");
    articulate::cli::RunSynthesisEvaluation(out);
  });

  // Export: the synthesis as a glTF morph-target animation, mouth cues,
  // blendshape curves, a browser page and an MP4 with its sound.
  stage("export", [&] { articulate::cli::RunExportDemo(out + "/synthesis", out + "/export"); });
  Say("[demo] all stages: " +
    articulate::cli::Fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), 1) +
    " s; the synthesis plays in " + out + "/export/animation.html");

  std::string missing;
  for (const auto& stage : Stages)
  {
    if (!stage.Available)
    {
      missing += std::string(missing.empty() ? "" : ", ") + stage.Command;
    }
  }
  std::string ran;
  for (const auto& stage : Stages)
  {
    ran += stage.Available ? std::string(", ") + stage.Module + " (" + stage.Command + ")" : std::string();
  }
  Say("Stages run: Core" + ran + (missing.empty() ? std::string(".") : "; not built yet: " + missing + "."));
}
} // namespace

int main(int argc, char* argv[])
{
  CLI::App app{ "Articulate: learning-based 3D speech animation (Bargmann 2008) on VTK.\n"
                "Each command is one stage of the pipeline; `articulate demo` runs them all.",
    "articulate" };
  app.set_version_flag("--version", "articulate " ARTICULATE_VERSION);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Print more about what is done, with progress");
  app.require_subcommand(1);
  app.fallthrough(); // -v after the command name too

  std::string demoOut = "articulate-demo";
  auto* demo = app.add_subcommand("demo", "Run every stage that exists on a corpus it makes itself");
  demo->add_option("-o,--out", demoOut, "Folder for the demo corpus and its results")
    ->capture_default_str();

  std::vector<articulate::cli::Command> commands;
  articulate::cli::AddCoreCommands(app, commands);
  articulate::cli::AddSimulationCommands(app, commands);
  articulate::cli::AddAcquisitionCommands(app, commands);
  articulate::cli::AddPreprocessingCommands(app, commands);
  articulate::cli::AddRegistrationCommands(app, commands);
  articulate::cli::AddModelCommands(app, commands);
  articulate::cli::AddIdentityCommands(app, commands);
  articulate::cli::AddAnalysisCommands(app, commands);
  articulate::cli::AddSynthesisCommands(app, commands);
  articulate::cli::AddExportCommands(app, commands);
  articulate::cli::AddViewCommands(app, commands);
#if ARTICULATE_HAVE_CAMERA
  articulate::cli::AddCameraCommands(app, commands);
#endif
  articulate::cli::AddSpeechCommands(app, commands);

  // An unknown command is an error even with --help after it (CLI11 would
  // print the main help and exit 0).
  if (argc > 1 && argv[1][0] != '-' &&
    app.get_subcommands([&](const CLI::App* c) { return c->get_name() == argv[1]; }).empty())
  {
    std::fprintf(stderr, "articulate: error: unknown command '%s' (see articulate --help)\n", argv[1]);
    return 2;
  }
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& e)
  {
    return app.exit(e);
  }
  catch (const CLI::CallForAllHelp& e)
  {
    return app.exit(e);
  }
  catch (const CLI::CallForVersion& e)
  {
    return app.exit(e);
  }
  catch (const CLI::ParseError& e)
  {
    std::cerr << "articulate: error: " << e.what() << " (see articulate --help)" << std::endl;
    return 2;
  }
  articulate::cli::SetVerbose(verbose);

  if (*demo)
  {
    return articulate::cli::Run([&] { RunDemo(demoOut); });
  }
  for (const auto& command : commands)
  {
    if (*command.App)
    {
      return articulate::cli::Run(command.Action);
    }
  }
  return 2;
}
