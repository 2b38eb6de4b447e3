#include "ArticulateSpeechCommands.h"

#include "ArticulateProgress.h"

#include "vtkCorpusLabeling.h"
#include "vtkLabelingAccuracy.h"
#include "vtkNew.h"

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
};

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
  ObserveErrors(labeling);
  ProgressReporter progress("labelling " + o.Corpus);
  progress.Observe(labeling);
  const bool ok = labeling->Run();
  progress.Finish();
  for (int w = 0; w < labeling->GetNumberOfWarnings(); ++w)
  {
    std::fprintf(stderr, "articulate: warning: %s\n", labeling->GetWarning(w).c_str());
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
  commands.push_back({ l, [label] { RunLabel(*label); } });
}
} // namespace cli
} // namespace articulate
