#include "ArticulateSynthesisCommands.h"

#include "ArticulateCorpusLayout.h"
#include "ArticulateProgress.h"

#include "vtkArticulateArrayNames.h"
#include "vtkArticulateAtomicFile.h"
#include "vtkCoefficientTableReader.h"
#include "vtkDelimitedTableReader.h"
#include "vtkDelimitedTableWriter.h"
#include "vtkMeshSequenceWriter.h"
#include "vtkModelReconstruction.h"
#include "vtkMorphableModelReader.h"
#include "vtkNew.h"
#include "vtkPhonemeSegmentReader.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkSpeechSynthesizer.h"
#include "vtkTable.h"
#include "vtkTriphoneSynthesizer.h"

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
  std::string Concatenation = "tangent";
  std::string Method = "triphone";
  int Candidates = 50;
  bool Meshes = true;
  bool Force = false;
  std::string CommandLine;
};

template <typename Reader>
void Check(Reader* reader)
{
  if (*reader->GetErrorMessage())
  {
    throw CommandError(reader->GetErrorMessage());
  }
}

void RunSynthesize(const SynthesizeOptions& o)
{
  if (o.Phonemes.empty() == o.Text.empty())
  {
    throw CommandError("give the phonemes (--phonemes FILE) or a text to speak (--text \"...\"), one of them");
  }
  if (o.Method != "triphone" && o.Method != "average" && o.Method != "pca")
  {
    throw CommandError("--method '" + o.Method + "' is not triphone, average or pca");
  }
  if (o.Concatenation != "tangent" && o.Concatenation != "distance")
  {
    throw CommandError("--concatenation '" + o.Concatenation + "' is not tangent or distance");
  }
  const std::string modelFolder = o.Model.empty() ? layout::ModelFolder(o.Corpus) : o.Model;
  const std::string analysisFolder = o.Analysis.empty() ? layout::AnalysisFolder(o.Corpus) : o.Analysis;
  for (const std::string& file : { layout::ModelMesh(modelFolder), layout::Coefficients(modelFolder) })
  {
    if (!Exists(file))
    {
      throw CommandError(file + ": not found (make the model first: articulate model " + o.Corpus + ")");
    }
  }
  const bool triphone = o.Method == "triphone";
  if (triphone && !Exists(layout::VisemeTable(analysisFolder)))
  {
    throw CommandError(layout::VisemeTable(analysisFolder) + ": not found (analyze the corpus first: articulate analyze " +
      o.Corpus + ")");
  }
  CheckOutputAgainstInputs(o.Out, { modelFolder, analysisFolder, o.Phonemes });

  // The target phonemes: a segment file, or the text spoken by espeak-ng.
  vtkNew<vtkTable> targets;
  vtkNew<vtkSpeechSynthesizer> speech;
  if (!o.Phonemes.empty())
  {
    vtkNew<vtkPhonemeSegmentReader> segments;
    segments->SetFileName(o.Phonemes.c_str());
    ObserveErrors(segments);
    segments->Update();
    Check(segments.Get());
    targets->ShallowCopy(segments->GetOutput());
  }
  else
  {
    speech->SetText(o.Text.c_str());
    ObserveErrors(speech);
    if (!speech->Synthesize())
    {
      throw CommandError(speech->GetErrorMessage());
    }
    targets->ShallowCopy(speech->GetPhonemes());
  }

  vtkNew<vtkCoefficientTableReader> coefficients;
  coefficients->SetFileName(layout::Coefficients(modelFolder).c_str());
  ObserveErrors(coefficients);
  vtkNew<vtkDelimitedTableReader> visemes;
  visemes->SetFileName(layout::VisemeTable(analysisFolder).c_str());
  visemes->AddTextColumn(names::Code);
  visemes->AddTextColumn(names::Phoneme);
  ObserveErrors(visemes);
  vtkNew<vtkTriphoneSynthesizer> synthesizer;
  synthesizer->SetInputData(targets);
  synthesizer->SetCoefficientsConnection(coefficients->GetOutputPort());
  if (triphone)
  {
    synthesizer->SetVisemeTableConnection(visemes->GetOutputPort());
  }
  synthesizer->SetMethod(triphone ? vtkTriphoneSynthesizer::TRIPHONE
      : o.Method == "average"     ? vtkTriphoneSynthesizer::AVERAGE
                                  : vtkTriphoneSynthesizer::PCA);
  // Below 100 Hz, the 100 Hz synthesis is shown with sub-frames combined into
  // each frame (thesis 8.6: 25 fps, 4 sub-frames), where they divide evenly.
  const double base = 100.0;
  const int subframes = o.Rate < base && std::abs(base / o.Rate - std::round(base / o.Rate)) < 1e-9
    ? static_cast<int>(std::round(base / o.Rate)) : 1;
  synthesizer->SetRate(subframes > 1 ? base : o.Rate);
  synthesizer->SetMotionBlur(subframes);
  synthesizer->SetLongPause(o.LongPause);
  synthesizer->SetCutOff(o.CutOff);
  synthesizer->SetMaximumCandidates(o.Candidates);
  synthesizer->SetConcatenationCost(o.Concatenation == "distance" ? vtkTriphoneSynthesizer::DISTANCE : vtkTriphoneSynthesizer::TANGENT);
  ObserveErrors(synthesizer);
  synthesizer->Update();
  Check(coefficients.Get());
  Check(visemes.Get());
  Check(synthesizer.Get());

  TemporaryFolder folder(o.Out, "articulate synthesize", o.Force);
  const std::string path = folder.GetPath();
  auto writeTable = [](vtkAlgorithmOutput* port, const std::string& file) {
    vtkNew<vtkDelimitedTableWriter> writer;
    writer->SetInputConnection(port);
    writer->SetFileName(file.c_str());
    ObserveErrors(writer);
    if (!writer->Write())
    {
      throw CommandError(writer->GetErrorMessage());
    }
  };
  writeTable(synthesizer->GetOutputPort(0), path + "/trajectory.tsv");
  writeTable(synthesizer->GetOutputPort(1), path + "/triphones.tsv");
  vtkNew<vtkPhonemeSegmentWriter> segments;
  segments->SetInputData(targets);
  segments->SetFileName((path + "/phonemes.tsv").c_str());
  ObserveErrors(segments);
  segments->Write();
  Check(segments.Get());
  if (!o.Text.empty() && !speech->WriteAudio(path + "/audio.wav"))
  {
    throw CommandError(speech->GetErrorMessage());
  }
  if (!synthesizer->WriteReport((path + "/report.json").c_str(), o.CommandLine.c_str()))
  {
    throw CommandError(synthesizer->GetErrorMessage());
  }
  int frames = 0;
  if (o.Meshes)
  {
    vtkNew<vtkMorphableModelReader> model;
    model->SetFileName(layout::ModelMesh(modelFolder).c_str());
    ObserveErrors(model);
    vtkNew<vtkModelReconstruction> faces;
    faces->SetModelConnection(model->GetOutputPort());
    faces->SetCoefficientsConnection(synthesizer->GetOutputPort(0));
    ObserveErrors(faces);
    vtkNew<vtkMeshSequenceWriter> meshes;
    meshes->SetInputConnection(faces->GetOutputPort());
    meshes->SetDirectory(path.c_str());
    ObserveErrors(meshes);
    ProgressReporter progress("faces of the synthesis");
    progress.Observe(meshes);
    const bool ok = meshes->Write();
    progress.Finish();
    if (!ok)
    {
      throw CommandError(*model->GetErrorMessage() ? model->GetErrorMessage() : meshes->GetErrorMessage());
    }
    frames = meshes->GetNumberOfFrames();
  }
  folder.Commit();
  Say("[synthesize] " + std::to_string(synthesizer->GetNumberOfTriphones()) + " triphones from a database of " +
    std::to_string(synthesizer->GetDatabaseSize()) + ": " + std::to_string(synthesizer->GetNumberOfSubstituted()) +
    " substituted, " + std::to_string(synthesizer->GetNumberOfNeutral()) + " given the neutral face; mean cost " +
    Fixed(synthesizer->GetMeanCost(), 3) + " per triphone (Eq. 11.6)");
  Say("[synthesize] " + std::to_string(synthesizer->GetOutput(0)->GetNumberOfRows()) + " samples at " + Fixed(o.Rate, 0) +
    " Hz to " + o.Out + "/trajectory.tsv" + (o.Meshes ? ", " + std::to_string(frames) + " faces to " + o.Out + "/frames.pvd" : "") +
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
  s->add_option("--concatenation", o->Concatenation, "tangent (Eq. 11.5) or distance (Eq. 11.4)")->capture_default_str();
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
