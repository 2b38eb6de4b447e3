// The `articulate` command: one subcommand per pipeline stage (DESIGN.md
// section 5). Each stage reads the files the stage before it wrote; `demo`
// runs every stage that exists.
#include "ArticulateAcquisitionCommands.h"
#include "ArticulateAnalysisCommands.h"
#include "ArticulateCommandLine.h"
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

#include "ArticulateArrayNames.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkCorpusCheck.h"
#include "vtkCorpusManifest.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkPhonemeSegmentReader.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkScannerCalibration.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>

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

// ---------------------------------------------------------------- segments
struct SegmentsOptions
{
  std::string Input;
  std::string Output;
  std::string Tier;
  std::string Format;
  std::string OutputFormat;
  bool Raw = false;
  bool ShortTextGrid = false;
  bool UTF16 = false;
};

int FormatCode(const std::string& name, const char* option)
{
  if (name.empty())
  {
    return 0;
  }
  const auto format = articulate::SegmentFormatFromName(name);
  if (format == articulate::SegmentFormat::Unknown)
  {
    throw CommandError(std::string(option) + " '" + name +
      "' is not one of tsv, textgrid, ctm, htk, festival, sphinx");
  }
  return static_cast<int>(format);
}

void RunSegments(const SegmentsOptions& o)
{
  vtkNew<vtkPhonemeSegmentReader> reader;
  articulate::cli::ObserveErrors(reader); // the error line below says it once
  reader->SetFileName(o.Input.c_str());
  reader->SetFormat(FormatCode(o.Format, "--format"));
  reader->SetTierName(o.Tier.c_str());
  reader->SetMapPhonemes(!o.Raw);
  articulate::cli::ProgressReporter progress("reading " + o.Input);
  if (articulate::cli::IsVerbose())
  {
    progress.Observe(reader);
  }
  reader->Update();
  progress.Finish();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  vtkTable* table = reader->GetOutput();
  Verbose(std::to_string(table->GetNumberOfRows()) + " segments, format " +
    articulate::SegmentFormatName(static_cast<articulate::SegmentFormat>(reader->GetDetectedFormat())));
  if (o.Output.empty())
  {
    std::cout << articulate::FormatSegments(
      articulate::TableToSegments(table), articulate::SegmentFormat::TSV);
    return;
  }
  vtkNew<vtkPhonemeSegmentWriter> writer;
  articulate::cli::ObserveErrors(writer);
  writer->SetInputData(table);
  writer->SetFileName(o.Output.c_str());
  writer->SetFormat(FormatCode(o.OutputFormat, "--to"));
  writer->SetShortTextGrid(o.ShortTextGrid);
  writer->SetUTF16(o.UTF16);
  writer->Write();
  if (!std::string(writer->GetErrorMessage()).empty())
  {
    throw CommandError(writer->GetErrorMessage());
  }
  Say("wrote " + o.Output + " (" + std::to_string(table->GetNumberOfRows()) + " segments)");
}

// ---------------------------------------------------------------- phonemes
void RunPhonemes(bool groupings, const std::vector<std::string>& labels)
{
  using P = vtkPhonemeInventory;
  if (!labels.empty())
  {
    for (const auto& label : labels)
    {
      const std::string symbol = P::Normalize(label);
      if (symbol.empty())
      {
        throw CommandError("unknown phoneme '" + label + "'");
      }
      Say(label + "\t" + symbol + "\t" + P::GetClass(symbol) + "\t" + P::GetManner(symbol) + "\t" +
        P::GetPlace(symbol));
    }
    return;
  }
  if (groupings)
  {
    vtkSmartPointer<vtkTable> table;
    table.TakeReference(P::NewVisemeGroupingTable());
    Say("scheme\tgroup\tphonemes\tvowel_context");
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      Say(table->GetValue(r, 0).ToString() + "\t" + table->GetValue(r, 1).ToString() + "\t" +
        table->GetValue(r, 2).ToString() + "\t" + table->GetValue(r, 3).ToString());
    }
    return;
  }
  Say("symbol\tclass\tmanner\tplace\tvoiced\trounded\tipa");
  for (int i = 0; i < P::GetNumberOfPhonemes(); ++i)
  {
    const std::string s = P::GetPhoneme(i);
    Say(s + "\t" + P::GetClass(s) + "\t" + P::GetManner(s) + "\t" + P::GetPlace(s) + "\t" +
      (P::IsVoiced(s) ? "1" : "0") + "\t" + (P::IsRounded(s) ? "1" : "0") + "\t" + P::GetIPA(s));
  }
}

// ---------------------------------------------------------------- info
void RunInfo(const std::string& corpus)
{
  vtkNew<vtkCorpusManifest> manifest;
  if (!manifest->Read(corpus + "/corpus.json"))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  vtkNew<vtkScannerCalibration> calibration;
  const std::string calibrationFile = corpus + "/calibration.json";
  const bool hasCalibration = articulate::cli::Exists(calibrationFile);
  if (hasCalibration && !calibration->Read(calibrationFile))
  {
    throw CommandError(calibration->GetErrorMessage());
  }
  int frames = 0;
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    frames += manifest->GetSequenceNumberOfFrames(i);
  }
  std::ostringstream s;
  s << "corpus '" << manifest->GetName() << "'" << (manifest->GetSimulated() ? " (simulated)" : "")
    << ": " << manifest->GetNumberOfSequences() << " sequences, " << frames << " scan frames at "
    << manifest->GetScanFrameRate() << " Hz, images " << manifest->GetImageSize()[0] << "x"
    << manifest->GetImageSize()[1] << ", units " << manifest->GetUnits()
    << (hasCalibration ? ", calibrated" : ", no calibration.json");
  Say(s.str());
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    Verbose("  " + manifest->GetSequenceId(i) + "\t" + manifest->GetSequenceKind(i) + "\t" +
      std::to_string(manifest->GetSequenceNumberOfFrames(i)) + " frames\t" +
      manifest->GetSequenceText(i));
  }
  // The folder against the manifest: every problem a line, then one error.
  vtkNew<vtkCorpusCheck> check;
  check->SetCorpus(corpus.c_str());
  articulate::cli::ObserveErrors(check);
  const bool ok = check->Run();
  for (int i = 0; i < check->GetNumberOfNotes(); ++i)
  {
    Say("  " + check->GetNote(i));
  }
  for (int i = 0; i < check->GetNumberOfProblems(); ++i)
  {
    std::fprintf(stderr, "articulate: problem: %s\n", check->GetProblem(i).c_str());
  }
  if (!ok)
  {
    throw CommandError(*check->GetErrorMessage() ? std::string(check->GetErrorMessage())
                                                 : corpus + ": " + std::to_string(check->GetNumberOfProblems()) +
          " problem" + (check->GetNumberOfProblems() > 1 ? "s" : "") + " (above)");
  }
}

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

  SegmentsOptions segments;
  auto* seg = app.add_subcommand("segments",
    "Read, check and convert phoneme segment files (TSV, TextGrid, CTM, HTK/Festival .lab, "
    "pocketsphinx -time output)");
  seg->add_option("input", segments.Input, "Segment file to read")->required();
  seg->add_option("-o,--out", segments.Output,
    "File to write (format from its extension); without it, TSV on stdout");
  seg->add_option("--tier", segments.Tier,
    "TextGrid interval tier (default: the first whose name holds 'phone')");
  seg->add_option("--format", segments.Format, "Input format when the name does not say it");
  seg->add_option("--to", segments.OutputFormat, "Output format when the name does not say it");
  seg->add_flag("--raw", segments.Raw, "Keep labels as written (word tiers); default maps to ARPAbet");
  seg->add_flag("--short", segments.ShortTextGrid, "TextGrid output in Praat's short text form");
  seg->add_flag("--utf16", segments.UTF16, "TextGrid output in UTF-16 (as Praat writes non-ASCII)");

  bool groupings = false;
  std::vector<std::string> labels;
  auto* phon = app.add_subcommand("phonemes", "List the phoneme inventory, or map labels to it");
  phon->add_flag("--groupings", groupings, "List the viseme groupings of thesis Table 12.1");
  phon->add_option("labels", labels, "Labels (ARPAbet, TIMIT, IPA) to map");

  std::string corpus;
  auto* info = app.add_subcommand("info", "Check and summarize a corpus folder (corpus.json, calibration.json)");
  info->add_option("corpus", corpus, "Corpus folder")->required();

  std::vector<articulate::cli::Command> commands;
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
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands([&](const CLI::App* c) {
          return c->get_name() == argv[1];
        }).empty())
    {
      std::cerr << "articulate: error: unknown command '" << argv[1] << "' (see articulate --help)"
                << std::endl;
      return 2;
    }
    std::cerr << "articulate: error: " << e.what() << " (see articulate --help)" << std::endl;
    return 2;
  }
  articulate::cli::SetVerbose(verbose);

  if (*demo)
  {
    return articulate::cli::Run([&] { RunDemo(demoOut); });
  }
  if (*seg)
  {
    return articulate::cli::Run([&] { RunSegments(segments); });
  }
  if (*phon)
  {
    return articulate::cli::Run([&] { RunPhonemes(groupings, labels); });
  }
  if (*info)
  {
    return articulate::cli::Run([&] { RunInfo(corpus); });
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
