#include "ArticulateSpeechCommands.h"

#include "ArticulateProgress.h"

#include "vtkCorpusLabeling.h"
#include "vtkLabelingAccuracy.h"
#include "vtkNew.h"
#include "vtkSpeakerAdaptation.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
// ---------------------------------------------------------------- label
struct LabelOptions
{
  std::string Corpus;
  double Lead = 0.15;
  double Lag = 0.15;
  std::string Segments;
  std::string Motion;
  bool MotionFromScans = false;
  std::string Keep;
  int Passes = 1;
  std::string Model;
  bool Adapt = false;
};

// ---------------------------------------------------------------- adapt
struct AdaptOptions
{
  std::string Corpus;
  std::string Out;
  std::string Model;
  int Iterations = 2;
  bool NoMllr = false;
  bool NoMap = false;
  bool Force = false;
};

void RunAdapt(const AdaptOptions& o)
{
  vtkNew<vtkSpeakerAdaptation> adaptation;
  adaptation->SetCorpus(o.Corpus.c_str());
  adaptation->SetOutputDirectory(o.Out.c_str());
  adaptation->SetBaseModel(o.Model.c_str());
  adaptation->SetMaximumIterations(o.Iterations);
  adaptation->SetMllr(!o.NoMllr);
  adaptation->SetMap(!o.NoMap);
  adaptation->SetForce(o.Force);
  ObserveErrors(adaptation);
  ProgressReporter progress("adapting the acoustic model to " + o.Corpus);
  progress.Observe(adaptation);
  const bool ok = adaptation->Run();
  progress.Finish();
  ReportStageMessages(adaptation, "adapt");
  if (!ok)
  {
    throw CommandError(adaptation->GetErrorMessage());
  }
  Say("adapted the acoustic model to " + std::to_string(adaptation->GetNumberOfUtterances()) + " sequences (" +
    Fixed(adaptation->GetSeconds(), 1) + " s of speech): " + adaptation->GetAdaptedModel());
  for (int i = 0; i < adaptation->GetNumberOfIterations(); ++i)
  {
    Say("  iteration " + std::to_string(i + 1) + ": log-likelihood per frame " +
      Fixed(adaptation->GetLogLikelihoodBefore(i), 2) + " -> " + Fixed(adaptation->GetLogLikelihoodAfter(i), 2));
  }
}

void RunLabel(const LabelOptions& o)
{
  int keepFirst = -1, keepLast = -1;
  if (!o.Keep.empty() && (std::sscanf(o.Keep.c_str(), "%d:%d", &keepFirst, &keepLast) != 2 ||
                           keepFirst < 0 || keepLast < keepFirst))
  {
    throw CommandError("--keep '" + o.Keep + "' is not FIRST:LAST (frame numbers, FIRST <= LAST)");
  }
  vtkNew<vtkCorpusLabeling> labeling;
  labeling->SetCorpus(o.Corpus.c_str());
  labeling->SetLead(o.Lead);
  labeling->SetLag(o.Lag);
  labeling->SetSegmentsFile(o.Segments.c_str());
  labeling->SetMotionFile(o.Motion.c_str());
  labeling->SetMotionFromScans(o.MotionFromScans);
  labeling->SetKeepFirst(keepFirst);
  labeling->SetKeepLast(keepLast);
  labeling->SetPasses(o.Passes);
  labeling->SetAcousticModel(o.Model.c_str());
  labeling->SetAdaptToSpeaker(o.Adapt);
  ObserveErrors(labeling);
  ProgressReporter progress("labelling " + o.Corpus);
  progress.Observe(labeling);
  const bool ok = labeling->Run();
  progress.Finish();
  for (int w = 0; w < labeling->GetNumberOfWarnings(); ++w)
  {
    std::fprintf(stderr, "articulate: warning: %s\n", labeling->GetWarning(w).c_str());
  }
  for (int i = 0; i < labeling->GetNumberOfNotes(); ++i)
  {
    Say(labeling->GetNote(i));
  }
  if (!ok)
  {
    throw CommandError(labeling->GetErrorMessage());
  }
  const int labelled = labeling->GetNumberOfLabelled(), n = labeling->GetNumberOfSequences();
  Say("labelled " + std::to_string(labelled) + " sequences of " + o.Corpus +
    " (phonemes.tsv, labels.tsv, triphones.tsv, sync.json in each)" +
    (labelled < n ? "; " + std::to_string(n - labelled) + " expression sequences have nothing to label" : ""));
}
} // namespace

void RunSpeechDemo(const std::string& corpus)
{
  LabelOptions options;
  options.Corpus = corpus;
  RunLabel(options);

  // Against the simulator's truth.
  vtkNew<vtkLabelingAccuracy> accuracy;
  ObserveErrors(accuracy);
  accuracy->SetCorpus(corpus.c_str());
  if (!accuracy->Run())
  {
    throw CommandError(accuracy->GetErrorMessage());
  }
  Say("[label] against the truth: beeps within " + Fixed(1000 * accuracy->GetWorstBeepError(), 3) +
    " ms; phone boundaries " + Fixed(100 * accuracy->GetWithin20ms(), 1) + " % within 20 ms, mean error " +
    Fixed(1000 * accuracy->GetMeanBoundaryError(), 1) + " ms (" + std::to_string(accuracy->GetNumberOfBoundaries()) +
    " boundaries)");
}

void AddLabelCommand(CLI::App& app, std::vector<Command>& commands)
{
  auto label = std::make_shared<LabelOptions>();
  auto* l = app.add_subcommand("label", "Beeps, alignment and frame labels for every sequence of a corpus");
  l->add_option("corpus", label->Corpus, "Corpus folder")->required();
  l->add_option("--lead", label->Lead, "Seconds kept before the speech")->capture_default_str()->check(FiniteNumber(0.0));
  l->add_option("--lag", label->Lag, "Seconds kept after the speech")->capture_default_str()->check(FiniteNumber(0.0));
  l->add_option("--segments", label->Segments,
    "Use this segment file of each sequence (another aligner's TextGrid, CTM, .lab, TSV) instead of aligning");
  l->add_option("--motion", label->Motion,
    "Per-frame motion energy file of each sequence (one number per line): widens the kept frames to the movement");
  l->add_flag("--motion-from-scans", label->MotionFromScans,
    "Widen the kept frames to where the scans (scans.pvd) show the face moving");
  l->add_option("--keep", label->Keep, "Frames to keep, FIRST:LAST, instead of the automatic crop");
  l->add_option("--passes", label->Passes, "Averaged alignment passes")->capture_default_str()->check(CLI::Range(1, 16));
  l->add_option("--model", label->Model,
    "Acoustic model folder to align with (default: Debian's en-us; e.g. one written by `articulate adapt`)");
  l->add_flag("--adapt", label->Adapt,
    "Adapt the acoustic model to the corpus's speaker first (MLLR and MAP; CORPUS/acoustic-model) and align with it");
  commands.push_back({ l, [label] { RunLabel(*label); } });

  auto adapt = std::make_shared<AdaptOptions>();
  auto* a = app.add_subcommand("adapt",
    "Adapt the acoustic model to the corpus's speaker from its own sentences (sphinxtrain: MLLR, then MAP)");
  a->add_option("corpus", adapt->Corpus, "Corpus folder")->required();
  a->add_option("-o,--out", adapt->Out, "Model folder to write (default: CORPUS/acoustic-model)");
  a->add_option("--model", adapt->Model, "Acoustic model to adapt (default: Debian's en-us)");
  a->add_option("--iterations", adapt->Iterations, "At most this many align-and-adapt iterations")
    ->capture_default_str()->check(CLI::Range(1, 10));
  a->add_flag("--no-mllr", adapt->NoMllr, "Skip the global MLLR transform (MAP only)");
  a->add_flag("--no-map", adapt->NoMap, "Skip MAP (MLLR only)");
  a->add_flag("--force", adapt->Force, "Replace an output folder that articulate did not write");
  commands.push_back({ a, [adapt] { RunAdapt(*adapt); } });
}
} // namespace cli
} // namespace articulate
