#include "ArticulateSynthesisCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateAtomicFile.h"
#include "vtkCorpusTriphones.h"
#include "vtkNew.h"
#include "vtkRegistrationAccuracy.h"
#include "vtkSynthesisEvaluation.h"
#include "vtkTable.h"
#include "vtkTriphoneSynthesizer.h"
#include "vtkUtteranceSynthesis.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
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
  std::string Audio;
  std::vector<std::string> Expressions; // NAME:TIME:WEIGHT
  std::vector<double> Blinks;
  std::vector<std::string> Gaze; // TIME:X:Y
  bool EyeMotion = true;
  int Seed = 1;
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
  synthesis->SetAudioFile(o.Audio.c_str());
  for (const std::string& keyframe : o.Expressions)
  {
    // NAME:TIME:WEIGHT, the name itself free of colons.
    const std::size_t first = keyframe.find(':'), second = keyframe.find(':', first + 1);
    char* end = nullptr;
    const double time = first == std::string::npos ? 0.0 : std::strtod(keyframe.c_str() + first + 1, &end);
    const bool timeOk = first != std::string::npos && second != std::string::npos && end == keyframe.c_str() + second;
    const double weight = timeOk ? std::strtod(keyframe.c_str() + second + 1, &end) : 0.0;
    if (!timeOk || first == 0 || *end != '\0' || second + 1 == keyframe.size())
    {
      throw CommandError("--expression '" + keyframe.substr(0, 60) + "' is not NAME:TIME:WEIGHT (e.g. happiness:0.5:1)");
    }
    synthesis->AddExpressionKeyframe(keyframe.substr(0, first).c_str(), time, weight);
  }
  for (double start : o.Blinks)
  {
    synthesis->AddBlink(start);
  }
  for (const std::string& keyframe : o.Gaze)
  {
    double time = 0, x = 0, y = 0;
    char rest = 0;
    if (std::sscanf(keyframe.c_str(), "%lf:%lf:%lf%c", &time, &x, &y, &rest) != 3)
    {
      throw CommandError("--gaze '" + keyframe.substr(0, 60) + "' is not TIME:X:Y (seconds, degrees; e.g. 1.5:10:-5)");
    }
    synthesis->AddGazeKeyframe(time, x, y);
  }
  synthesis->SetEyeMotion(o.EyeMotion);
  synthesis->SetSeed(o.Seed);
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
    std::to_string(synthesizer->GetDatabaseSize()) +
    (*synthesis->GetDatabaseFile() ? std::string(" (") + synthesis->GetDatabaseFile() + ")" : std::string()) + ": " + std::to_string(synthesizer->GetNumberOfSubstituted()) +
    " substituted, " + std::to_string(synthesizer->GetNumberOfNeutral()) + " given the neutral face; mean cost " +
    Fixed(synthesizer->GetMeanCost(), 3) + " per triphone (Eq. 11.6)");
  Say("[synthesize] " + std::to_string(synthesis->GetTrajectory()->GetNumberOfRows()) + " samples at " + Fixed(o.Rate, 0) +
    " Hz to " + o.Out + "/trajectory.tsv" +
    (o.Meshes ? ", " + std::to_string(synthesis->GetNumberOfFrames()) + " faces to " + o.Out + "/frames.pvd" : "") +
    (o.Audio.empty() ? (o.Text.empty() ? "" : ", the speech to " + o.Out + "/audio.wav")
                     : ", the recording (aligned to " + std::string(o.Text.empty() ? "its recognized phones" : "its transcript") +
                         ") to " + o.Out + "/audio.wav"));
  if (synthesis->GetNumberOfBlinks() + synthesis->GetNumberOfGazeKeyframes() > 0)
  {
    Say("[synthesize] the eyes (thesis 12.2): " + std::to_string(synthesis->GetNumberOfBlinks()) + " blinks and " +
      std::to_string(synthesis->GetNumberOfGazeKeyframes()) + " gaze keyframes" +
      (o.Blinks.empty() && o.Gaze.empty() ? " of their own schedule" : "") + " to " + o.Out + "/eyes.tsv");
  }
  else if (o.EyeMotion)
  {
    Say("[synthesize] the model has no recorded blink: the eyes stay still");
  }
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

void RunTriphoneDatabase(const std::string& corpus, const std::string& model, const std::string& analysis, const std::string& out)
{
  vtkNew<vtkCorpusTriphones> triphones;
  ObserveErrors(triphones);
  triphones->SetCorpus(corpus.c_str());
  triphones->SetModelDirectory(model.c_str());
  triphones->SetAnalysisDirectory(analysis.c_str());
  triphones->SetOutputFileName(out.c_str());
  if (!triphones->Run())
  {
    throw CommandError(triphones->GetErrorMessage());
  }
  Say("[triphones] " + std::to_string(triphones->GetNumberOfTriphones()) + " triphones of " +
    std::to_string(triphones->GetNumberOfSequences()) + " sequences to " + triphones->GetWrittenFile() +
    (*triphones->GetCodesFile() ? ", indexed by the codes of " + std::string(triphones->GetCodesFile())
                                : std::string(" (no viseme table yet: no codes; articulate analyze)")));
}

void RunSynthesisEvaluation(const std::string& corpus)
{
  // Against the recording projected into the model (the synthesis alone),
  // the registered recording (and the model's error) and the simulator's
  // truth (and the registration's).
  const std::pair<const char*, int> references[] = { { "the recordings projected into the model", vtkSynthesisEvaluation::PROJECTED },
    { "the registered recordings", vtkSynthesisEvaluation::REGISTERED }, { "the simulator's truth", -1 } };
  for (const auto& reference : references)
  {
    vtkNew<vtkSynthesisEvaluation> evaluation;
    evaluation->SetCorpus(corpus.c_str());
    if (reference.second >= 0)
    {
      evaluation->SetReference(reference.second);
    }
    else
    {
      vtkRegistrationAccuracy::SetTruthReference(evaluation, corpus.c_str());
    }
    ObserveErrors(evaluation);
    if (!evaluation->Run())
    {
      throw CommandError(evaluation->GetErrorMessage());
    }
    Say("[synthesize] leave-one-sentence-out against " + std::string(reference.first) + " (" +
      std::to_string(evaluation->GetNumberOfHeldOut()) + " sentences, " + std::to_string(evaluation->GetNumberOfFrames()) +
      " frames, " + std::to_string(evaluation->GetNumberOfLipVertices()) + " lip vertices of the model): LVE triphone " +
      Fixed(evaluation->GetLVE(vtkSynthesisEvaluation::TRIPHONE), 2) + " mm, PCA substitution " +
      Fixed(evaluation->GetLVE(vtkSynthesisEvaluation::PCA), 2) + " mm, average visemes " +
      Fixed(evaluation->GetLVE(vtkSynthesisEvaluation::AVERAGE), 2) + " mm");
  }
}

void AddSynthesisCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<SynthesizeOptions>();
  auto* s = app.add_subcommand("synthesize",
    "A new utterance's face from the corpus's triphones (thesis chapter 11): candidates by the substitution rule, the "
    "shortest path of Eq. 11.6, the quadriphone morph, low-pass filtering");
  s->add_option("corpus", o->Corpus, "Corpus folder with model/ (articulate model) and analysis/ (articulate analyze)")->required();
  s->add_option("--phonemes", o->Phonemes, "The target phoneme segments (any segment file: TSV, TextGrid, ...)");
  s->add_option("--text", o->Text, "A text to speak with espeak-ng (the audio is written too), or --audio's transcript");
  s->add_option("--expression", o->Expressions,
    "An expression keyframe NAME:TIME:WEIGHT (the model's expression vectors, thesis 8.5 and 12.2; linear between "
    "keyframes; repeat the option)");
  s->add_option("--audio", o->Audio,
    "A new recording to animate (WAV, FLAC, OGG), aligned to its transcript (--text) or, without one, its phones recognized");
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
  s->add_option("--blink", o->Blinks, "A blink starting at this time, s (the model's recorded eyelid motion, thesis 12.2; repeat the option)");
  s->add_option("--gaze", o->Gaze,
    "A gaze keyframe TIME:X:Y (s, degrees: x along the eyes' horizontal axis, y up; linear between keyframes; repeat the option)");
  s->add_flag("--still-eyes", [o](std::int64_t) { o->EyeMotion = false; },
    "Without --blink or --gaze, keep the eyes still (default: blinks about 15 a minute and saccades of their own)");
  s->add_option("--seed", o->Seed, "Seed of the eyes' own schedule")->capture_default_str();
  s->add_flag("--no-meshes", [o](std::int64_t) { o->Meshes = false; }, "Write the trajectory only, not the faces");
  s->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
  commands.push_back({ s, [o] {
    SynthesizeOptions options = *o;
    options.CommandLine = "articulate synthesize " + o->Corpus;
    RunSynthesize(options);
  } });

  auto d = std::make_shared<SynthesizeOptions>();
  auto* t = app.add_subcommand("triphones",
    "The corpus's triphone database (thesis chapter 11) stored beside the model: every three consecutive phoneme spans "
    "of a sequence, with frames, times and viseme codes; synthesize uses it where it exists");
  t->add_option("corpus", d->Corpus, "Corpus folder with model/ (articulate model) and analysis/ (articulate analyze)")->required();
  t->add_option("--model", d->Model, "Model folder (default: CORPUS/model)");
  t->add_option("--analysis", d->Analysis, "Analysis folder with visemes.tsv, for the codes (default: CORPUS/analysis)");
  t->add_option("-o,--out", d->Out, "Output file (default: MODEL/triphone-database.tsv)");
  commands.push_back({ t, [d] { RunTriphoneDatabase(d->Corpus, d->Model, d->Analysis, d->Out); } });
}
} // namespace cli
} // namespace articulate
