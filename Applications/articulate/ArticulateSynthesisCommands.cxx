#include "ArticulateSynthesisCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateAtomicFile.h"
#include "vtkNew.h"
#include "vtkSynthesisEvaluation.h"
#include "vtkTable.h"
#include "vtkTriphoneSynthesizer.h"
#include "vtkUtteranceSynthesis.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
struct SynthesizeOptions
{
  std::string Corpus;
  std::string Model;
  std::string Analysis;
  std::string Phonemes;
  std::string Text;
  std::string Out;
  double Rate = 100.0;
  double CutOff = 12.0;
  double LongPause = 0.3;
  std::string Voice = "en-us";
  int WordsPerMinute = 175;
  std::string Concatenation = "tangent";
  std::string Method = "triphone";
  int Candidates = 50;
  bool Meshes = true;
  bool Force = false;
  std::string CommandLine;
};

void RunSynthesize(const SynthesizeOptions& o)
{
  if (o.Method != "triphone" && o.Method != "average" && o.Method != "pca")
  {
    throw CommandError("--method '" + o.Method + "' is not triphone, average or pca");
  }
  const int concatenation = vtkTriphoneSynthesizer::GetConcatenationCostFromName(o.Concatenation.c_str());
  if (concatenation < 0)
  {
    throw CommandError("--concatenation '" + o.Concatenation + "' is not tangent, distance, continuity or signed-continuity");
  }
  vtkNew<vtkUtteranceSynthesis> synthesis;
  synthesis->SetCorpus(o.Corpus.c_str());
  synthesis->SetModelDirectory(o.Model.c_str());
  synthesis->SetAnalysisDirectory(o.Analysis.c_str());
  synthesis->SetOutputDirectory(o.Out.c_str());
  synthesis->SetPhonemeFile(o.Phonemes.c_str());
  synthesis->SetText(o.Text.c_str());
  synthesis->SetVoice(o.Voice.c_str());
  synthesis->SetWordsPerMinute(o.WordsPerMinute);
  synthesis->SetMethod(o.Method == "average" ? vtkTriphoneSynthesizer::AVERAGE
      : o.Method == "pca"                    ? vtkTriphoneSynthesizer::PCA
                                             : vtkTriphoneSynthesizer::TRIPHONE);
  synthesis->SetConcatenationCost(concatenation);
  synthesis->SetFramesPerSecond(o.Rate);
  synthesis->SetCutOff(o.CutOff);
  synthesis->SetLongPause(o.LongPause);
  synthesis->SetMaximumCandidates(o.Candidates);
  synthesis->SetMeshes(o.Meshes);
  synthesis->SetForce(o.Force);
  synthesis->SetCommandLine(o.CommandLine.c_str());
  ObserveErrors(synthesis);
  ProgressReporter progress("faces of the synthesis");
  progress.Observe(synthesis);
  const bool ok = synthesis->Run();
  progress.Finish();
  if (!ok)
  {
    throw CommandError(synthesis->GetErrorMessage());
  }
  vtkTriphoneSynthesizer* synthesizer = synthesis->GetSynthesizer();
  Say("[synthesize] " + std::to_string(synthesizer->GetNumberOfTriphones()) + " triphones from a database of " +
    std::to_string(synthesizer->GetDatabaseSize()) + ": " + std::to_string(synthesizer->GetNumberOfSubstituted()) +
    " substituted, " + std::to_string(synthesizer->GetNumberOfNeutral()) + " given the neutral face; mean cost " +
    Fixed(synthesizer->GetMeanCost(), 3) + " per triphone (Eq. 11.6)");
  Say("[synthesize] " + std::to_string(synthesis->GetTrajectory()->GetNumberOfRows()) + " samples at " + Fixed(o.Rate, 0) +
    " Hz to " + o.Out + "/trajectory.tsv" +
    (o.Meshes ? ", " + std::to_string(synthesis->GetNumberOfFrames()) + " faces to " + o.Out + "/frames.pvd" : "") +
    (o.Text.empty() ? "" : ", the speech to " + o.Out + "/audio.wav"));
}
} // namespace

void RunSynthesizeText(const std::string& corpus, const std::string& text, const std::string& out)
{
  SynthesizeOptions o;
  o.Corpus = corpus;
  o.Text = text;
  o.Out = out;
  o.Force = true;
  o.CommandLine = "articulate demo";
  RunSynthesize(o);
}

void RunSpeakWithModel(const std::string& text, const std::string& model, const std::string& out,
  const std::string& voice, int wordsPerMinute)
{
  SynthesizeOptions o;
  o.Corpus = ParentFolder(model);
  o.Model = model;
  o.Text = text;
  o.Out = out;
  o.Voice = voice;
  o.WordsPerMinute = wordsPerMinute;
  o.CommandLine = "articulate speak --model " + model;
  RunSynthesize(o);
}

void RunSynthesisEvaluation(const std::string& corpus)
{
  vtkNew<vtkSynthesisEvaluation> evaluation;
  evaluation->SetCorpus(corpus.c_str());
  ObserveErrors(evaluation);
  if (!evaluation->Run())
  {
    throw CommandError(evaluation->GetErrorMessage());
  }
  Say("[synthesize] leave-one-sentence-out on the corpus (" + std::to_string(evaluation->GetNumberOfHeldOut()) +
    " sentences, " + std::to_string(evaluation->GetNumberOfFrames()) + " frames, " +
    std::to_string(evaluation->GetNumberOfLipVertices()) + " lip vertices of the model): LVE triphone " +
    Fixed(evaluation->GetLVE(vtkSynthesisEvaluation::TRIPHONE), 2) + " mm, PCA substitution " +
    Fixed(evaluation->GetLVE(vtkSynthesisEvaluation::PCA), 2) + " mm, average visemes " +
    Fixed(evaluation->GetLVE(vtkSynthesisEvaluation::AVERAGE), 2) + " mm");
}

void AddSynthesisCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<SynthesizeOptions>();
  auto* s = app.add_subcommand("synthesize",
    "A new utterance's face from the corpus's triphones (thesis chapter 11): candidates by the substitution rule, the "
    "shortest path of Eq. 11.6, the quadriphone morph, low-pass filtering");
  s->add_option("corpus", o->Corpus, "Corpus folder with model/ (articulate model) and analysis/ (articulate analyze)")->required();
  s->add_option("--phonemes", o->Phonemes, "The target phoneme segments (any segment file: TSV, TextGrid, ...)");
  s->add_option("--text", o->Text, "A text to speak with espeak-ng (the audio is written too)");
  s->add_option("-o,--out", o->Out, "Output folder: trajectory.tsv, triphones.tsv, phonemes.tsv, report.json, frames.pvd")->required();
  s->add_option("--model", o->Model, "Model folder (default: CORPUS/model)");
  s->add_option("--voice", o->Voice, "espeak-ng voice for --text")->capture_default_str();
  s->add_option("--wpm", o->WordsPerMinute, "Words per minute for --text")->capture_default_str()->check(CLI::Range(80, 450));
  s->add_option("--analysis", o->Analysis, "Analysis folder with visemes.tsv (default: CORPUS/analysis)");
  s->add_option("--fps", o->Rate,
    "Frames per second (thesis 8.6: synthesized at 100; 25, 50 or 20 combine the 100 Hz sub-frames into each frame, a motion blur)")
    ->capture_default_str()->check(CLI::Range(1.0, 10000.0));
  s->add_option("--long-pause", o->LongPause, "A silence longer than this (s) takes the neutral face (thesis 12.2; 0: never)")
    ->capture_default_str()->check(CLI::Range(0.0, 1e6));
  s->add_option("--cutoff", o->CutOff, "Low-pass cut-off in Hz (0: none)")->capture_default_str()->check(CLI::Range(0.0, 1000.0));
  s->add_option("--method", o->Method,
    "triphone (the thesis's), average (average visemes, Eq. 8.16) or pca (substitution by the average visemes' distance, 13.4)")
    ->capture_default_str();
  s->add_option("--concatenation", o->Concatenation, "tangent (Eq. 11.5), distance (Eq. 11.4), continuity (Eq. 16.1) or signed-continuity (Eq. 16.2)")->capture_default_str();
  s->add_option("--candidates", o->Candidates, "Candidates kept per triphone")->capture_default_str()->check(CLI::Range(1, 100000));
  s->add_flag("--no-meshes", [o](std::int64_t) { o->Meshes = false; }, "Write the trajectory only, not the faces");
  s->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
  commands.push_back({ s, [o] {
    SynthesizeOptions options = *o;
    options.CommandLine = "articulate synthesize " + o->Corpus;
    RunSynthesize(options);
  } });
}
} // namespace cli
} // namespace articulate
