#include "vtkUtteranceSynthesis.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ExpressionVector.h"
#include "EyelidMotion.h"
#include "SpeechAudio.h"
#include "vtkCoefficientTableReader.h"
#include "vtkDelimitedTableReader.h"
#include "vtkDelimitedTableWriter.h"
#include "vtkAbstractArray.h"
#include "vtkDoubleArray.h"
#include "vtkVariant.h"
#include "vtkForcedAligner.h"
#include "vtkMeshSequenceWriter.h"
#include "vtkModelReconstruction.h"
#include "vtkMorphableModelReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeSegmentReader.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSpeechSynthesizer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTriphoneSynthesizer.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

vtkStandardNewMacro(vtkUtteranceSynthesis);

vtkUtteranceSynthesis::vtkUtteranceSynthesis() = default;
vtkUtteranceSynthesis::~vtkUtteranceSynthesis() = default;

vtkTriphoneSynthesizer* vtkUtteranceSynthesis::GetSynthesizer()
{
  return this->Synthesizer;
}

vtkTable* vtkUtteranceSynthesis::GetTrajectory()
{
  return this->Synthesizer ? this->Synthesizer->GetOutput(0) : nullptr;
}

namespace
{
/// The synthesis rate of thesis 8.6 (the recognizer's frames).
constexpr double SynthesisRate = 100.0;

void Check(const char* message)
{
  if (message && *message)
  {
    throw std::runtime_error(message);
  }
}

} // namespace

void vtkUtteranceSynthesis::CheckInputs(const std::string& modelFolder, const std::string& analysisFolder)
{
  using namespace articulate;
  const bool recording = !this->AudioFile.empty();
  if (recording ? !this->PhonemeFile.empty() : this->PhonemeFile.empty() == this->Text.empty())
  {
    throw std::runtime_error(recording
        ? "a recording (--audio) brings its own timing: give its transcript (--text), not --phonemes"
        : "give the phonemes (--phonemes FILE) or a text to speak (--text \"...\"), one of them");
  }
  if (this->OutputDirectory.empty())
  {
    throw std::runtime_error("vtkUtteranceSynthesis: no OutputDirectory");
  }
  for (const std::string& file : { layout::ModelMesh(modelFolder), layout::Coefficients(modelFolder) })
  {
    if (!std::ifstream(file))
    {
      throw std::runtime_error(file + ": not found (make the model first: articulate model " + this->Corpus + ")");
    }
  }
  if (this->Method == vtkTriphoneSynthesizer::TRIPHONE && !std::ifstream(layout::VisemeTable(analysisFolder)))
  {
    throw std::runtime_error(layout::VisemeTable(analysisFolder) +
      ": not found (analyze the corpus first: articulate analyze " + this->Corpus + ")");
  }
  CheckOutputAgainstInputs(this->OutputDirectory, { modelFolder, analysisFolder, this->PhonemeFile, this->AudioFile });
}

void vtkUtteranceSynthesis::ReadTargets(vtkTable* targets, vtkSpeechSynthesizer* speech)
{
  if (!this->AudioFile.empty())
  {
    vtkNew<vtkForcedAligner> aligner;
    articulate::QuietMessages(aligner);
    aligner->SetFileName(this->AudioFile.c_str());
    aligner->SetText(this->Text.c_str());
    aligner->SetRecognizePhones(this->Text.empty());
    aligner->Update();
    Check(aligner->GetErrorMessage());
    targets->ShallowCopy(aligner->GetOutput(0));
  }
  else if (!this->PhonemeFile.empty())
  {
    vtkNew<vtkPhonemeSegmentReader> segments;
    segments->SetFileName(this->PhonemeFile.c_str());
    articulate::QuietMessages(segments);
    segments->Update();
    Check(segments->GetErrorMessage());
    targets->ShallowCopy(segments->GetOutput());
  }
  else
  {
    speech->SetText(this->Text.c_str());
    speech->SetVoice(this->Voice.c_str());
    speech->SetWordsPerMinute(this->WordsPerMinute);
    if (!speech->Synthesize())
    {
      throw std::runtime_error(speech->GetErrorMessage());
    }
    targets->ShallowCopy(speech->GetPhonemes());
  }
}

void vtkUtteranceSynthesis::CheckKeyframes(vtkMorphableModelReader* model)
{
  model->Update();
  Check(model->GetErrorMessage());
  for (const Keyframe& k : this->Keyframes)
  {
    if (!std::isfinite(k.Time) || !std::isfinite(k.Weight))
    {
      throw std::runtime_error("the keyframe of expression '" + k.Expression + "' is not a finite time and weight");
    }
    articulate::ExpressionField(model->GetOutput(), k.Expression);
  }
}

void vtkUtteranceSynthesis::WriteExpressionKeyframes(const std::string& file)
{
  vtkNew<vtkTable> keyframes;
  vtkNew<vtkDoubleArray> time, weight;
  vtkNew<vtkStringArray> name;
  time->SetName(articulate::names::Time);
  name->SetName("Expression");
  weight->SetName("Weight");
  for (const Keyframe& k : this->Keyframes)
  {
    time->InsertNextValue(k.Time);
    name->InsertNextValue(k.Expression);
    weight->InsertNextValue(k.Weight);
  }
  keyframes->AddColumn(time);
  keyframes->AddColumn(name);
  keyframes->AddColumn(weight);
  vtkNew<vtkDelimitedTableWriter> writer;
  writer->SetInputData(keyframes);
  writer->SetFileName(file.c_str());
  articulate::QuietMessages(writer);
  if (!writer->Write())
  {
    throw std::runtime_error(writer->GetErrorMessage());
  }
}

void vtkUtteranceSynthesis::ScheduleEyes(vtkMorphableModelReader* model, double duration)
{
  using namespace articulate;
  const bool given = !this->Eyes.Blinks.empty() || !this->Eyes.Gaze.empty();
  this->ScheduledEyes = EyeKeyframes();
  if (!given && !this->EyeMotion)
  {
    return;
  }
  model->Update();
  Check(model->GetErrorMessage());
  const bool moving = !EyelidMotionOf(model->GetOutput()).IsEmpty();
  if (given)
  {
    if (!moving)
    {
      throw std::runtime_error("the model has no eyelid motion to blink or move the eyes with: its corpus recorded "
                               "no blink (no frame flagged for closed eyes)");
    }
    for (const double b : this->Eyes.Blinks)
    {
      if (!std::isfinite(b))
      {
        throw std::runtime_error("a blink's start is not a finite time");
      }
    }
    for (const GazeKeyframe& g : this->Eyes.Gaze)
    {
      if (!std::isfinite(g.Time) || !std::isfinite(g.X) || !std::isfinite(g.Y))
      {
        throw std::runtime_error("a gaze keyframe is not a finite time and angles");
      }
    }
    this->ScheduledEyes = this->Eyes;
  }
  else if (moving)
  {
    const unsigned seed = static_cast<unsigned>(this->Seed);
    this->ScheduledEyes.Blinks = DrawBlinks(duration, this->BlinksPerMinute, seed);
    this->ScheduledEyes.Gaze = DrawSaccades(duration, this->GazeRange, seed + 1);
  }
  std::stable_sort(this->ScheduledEyes.Gaze.begin(), this->ScheduledEyes.Gaze.end(),
    [](const GazeKeyframe& a, const GazeKeyframe& b) { return a.Time < b.Time; });
}

void vtkUtteranceSynthesis::WriteFaces(const std::string& folder, vtkMorphableModelReader* model)
{
  vtkNew<vtkModelReconstruction> faces;
  faces->SetModelConnection(model->GetOutputPort());
  faces->SetCoefficientsConnection(this->Synthesizer->GetOutputPort(0));
  for (const Keyframe& k : this->Keyframes)
  {
    faces->AddExpressionKeyframe(k.Expression.c_str(), k.Time, k.Weight);
  }
  for (const double b : this->ScheduledEyes.Blinks)
  {
    faces->AddBlink(b);
  }
  for (const articulate::GazeKeyframe& g : this->ScheduledEyes.Gaze)
  {
    faces->AddGazeKeyframe(g.Time, g.X, g.Y);
  }
  articulate::QuietMessages(faces);
  vtkNew<vtkMeshSequenceWriter> meshes;
  meshes->SetInputConnection(faces->GetOutputPort());
  meshes->SetDirectory(folder.c_str());
  articulate::QuietMessages(meshes);
  articulate::ForwardProgress(this, meshes, 0.0, 1.0);
  if (!meshes->Write())
  {
    throw std::runtime_error(*model->GetErrorMessage() ? model->GetErrorMessage() : meshes->GetErrorMessage());
  }
  this->NumberOfFrames = meshes->GetNumberOfFrames();
}

bool vtkUtteranceSynthesis::Run()
{
  this->ScheduledEyes = articulate::EyeKeyframes();
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string modelFolder = this->ModelDirectory.empty() ? layout::ModelFolder(this->Corpus) : this->ModelDirectory;
    const std::string analysisFolder =
      this->AnalysisDirectory.empty() ? layout::AnalysisFolder(this->Corpus) : this->AnalysisDirectory;
    this->CheckInputs(modelFolder, analysisFolder);
    const bool triphone = this->Method == vtkTriphoneSynthesizer::TRIPHONE;

    // The targets: a segment file, a recording aligned to its transcript, or
    // the text spoken by espeak-ng.
    vtkNew<vtkTable> targets;
    vtkNew<vtkSpeechSynthesizer> speech;
    QuietMessages(speech);
    this->ReadTargets(targets, speech);

    vtkNew<vtkCoefficientTableReader> coefficients;
    coefficients->SetFileName(layout::Coefficients(modelFolder).c_str());
    QuietMessages(coefficients);
    vtkNew<vtkDelimitedTableReader> visemes;
    visemes->SetFileName(layout::VisemeTable(analysisFolder).c_str());
    visemes->AddTextColumn(names::Code);
    visemes->AddTextColumn(names::Phoneme);
    QuietMessages(visemes);
    this->Synthesizer = vtkSmartPointer<vtkTriphoneSynthesizer>::New();
    vtkTriphoneSynthesizer* synthesizer = this->Synthesizer;
    synthesizer->SetInputData(targets);
    synthesizer->SetCoefficientsConnection(coefficients->GetOutputPort());
    // The database stored beside the model, where there is one.
    vtkNew<vtkDelimitedTableReader> database;
    this->DatabaseFile.clear();
    if (std::ifstream(layout::TriphoneDatabase(modelFolder)))
    {
      this->DatabaseFile = layout::TriphoneDatabase(modelFolder);
      database->SetFileName(this->DatabaseFile.c_str());
      for (const char* column : { names::Sequence, "Previous", "Central", "Next", "PreviousCode", "CentralCode", "NextCode" })
      {
        database->AddTextColumn(column);
      }
      QuietMessages(database);
      synthesizer->SetDatabaseConnection(database->GetOutputPort());
    }
    if (triphone)
    {
      synthesizer->SetVisemeTableConnection(visemes->GetOutputPort());
    }
    synthesizer->SetMethod(this->Method);
    // Below 100 Hz, sub-frames of the 100 Hz synthesis combined into each
    // frame (thesis 8.6: 25 fps, 4 sub-frames), where they divide evenly.
    const double ratio = SynthesisRate / this->FramesPerSecond;
    const int subframes =
      this->FramesPerSecond < SynthesisRate && std::abs(ratio - std::round(ratio)) < 1e-9 ? static_cast<int>(std::round(ratio)) : 1;
    synthesizer->SetRate(subframes > 1 ? SynthesisRate : this->FramesPerSecond);
    synthesizer->SetMotionBlur(subframes);
    synthesizer->SetLongPause(this->LongPause);
    synthesizer->SetCutOff(this->CutOff);
    synthesizer->SetMaximumCandidates(this->MaximumCandidates);
    synthesizer->SetConcatenationCost(this->ConcatenationCost);
    QuietMessages(synthesizer);
    synthesizer->Update();
    Check(coefficients->GetErrorMessage());
    if (triphone)
    {
      Check(visemes->GetErrorMessage());
    }
    if (!this->DatabaseFile.empty())
    {
      Check(database->GetErrorMessage());
    }
    Check(synthesizer->GetErrorMessage());

    // The model's expression vectors the keyframes name.
    vtkNew<vtkMorphableModelReader> model;
    model->SetFileName(layout::ModelMesh(modelFolder).c_str());
    QuietMessages(model);
    if (!this->Keyframes.empty())
    {
      this->CheckKeyframes(model);
    }

    vtkTable* trajectory = synthesizer->GetOutput(0);
    vtkAbstractArray* times = trajectory->GetColumnByName(names::Time);
    const vtkIdType rows = trajectory->GetNumberOfRows();
    this->ScheduleEyes(model, times && rows > 0 ? times->GetVariantValue(rows - 1).ToDouble() : 0.0);

    TemporaryFolder folder(this->OutputDirectory, "vtkUtteranceSynthesis", this->Force);
    const std::string path = folder.GetPath();
    for (const auto& output : { std::make_pair(0, layout::AnimationTrajectory(path)),
           std::make_pair(1, layout::AnimationTriphones(path)) })
    {
      vtkNew<vtkDelimitedTableWriter> writer;
      writer->SetInputConnection(synthesizer->GetOutputPort(output.first));
      writer->SetFileName(output.second.c_str());
      QuietMessages(writer);
      if (!writer->Write())
      {
        throw std::runtime_error(writer->GetErrorMessage());
      }
    }
    vtkNew<vtkPhonemeSegmentWriter> segments;
    segments->SetInputData(targets);
    segments->SetFileName(layout::AnimationPhonemes(path).c_str());
    QuietMessages(segments);
    segments->Write();
    Check(segments->GetErrorMessage());
    if (!this->AudioFile.empty())
    {
      WriteAudio(layout::AnimationAudio(path), ReadAudio(this->AudioFile));
    }
    else if (!this->Text.empty() && !speech->WriteAudio(layout::AnimationAudio(path)))
    {
      throw std::runtime_error(speech->GetErrorMessage());
    }
    if (!synthesizer->WriteReport(layout::AnimationReport(path).c_str(), this->CommandLine.c_str()))
    {
      throw std::runtime_error(synthesizer->GetErrorMessage());
    }
    if (!this->Keyframes.empty())
    {
      this->WriteExpressionKeyframes(layout::AnimationExpressions(path));
    }
    if (this->GetNumberOfBlinks() + this->GetNumberOfGazeKeyframes() > 0)
    {
      WriteEyeKeyframes(this->ScheduledEyes, layout::AnimationEyes(path));
    }
    this->NumberOfFrames = 0;
    if (this->Meshes)
    {
      this->WriteFaces(path, model);
    }
    folder.Commit();
    this->WrittenDirectory = this->OutputDirectory;
  }) != 0;
}

void vtkUtteranceSynthesis::AddBlink(double start)
{
  this->Eyes.Blinks.push_back(start);
  this->Modified();
}

void vtkUtteranceSynthesis::AddGazeKeyframe(double time, double x, double y)
{
  this->Eyes.Gaze.push_back({ time, x, y });
  this->Modified();
}

void vtkUtteranceSynthesis::RemoveAllEyeKeyframes()
{
  this->Eyes = articulate::EyeKeyframes();
  this->Modified();
}

void vtkUtteranceSynthesis::AddExpressionKeyframe(const char* expression, double time, double weight)
{
  this->Keyframes.push_back({ expression ? expression : "", time, weight });
  this->Modified();
}

void vtkUtteranceSynthesis::RemoveAllExpressionKeyframes()
{
  this->Keyframes.clear();
  this->Modified();
}

void vtkUtteranceSynthesis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Corpus: " << this->Corpus << "\n";
  os << indent << "OutputDirectory: " << this->OutputDirectory << "\n";
  os << indent << "PhonemeFile: " << this->PhonemeFile << "\n";
  os << indent << "Text: " << this->Text << "\n";
  os << indent << "AudioFile: " << this->AudioFile << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
  os << indent << "CutOff: " << this->CutOff << "\n";
  os << indent << "LongPause: " << this->LongPause << "\n";
  os << indent << "Meshes: " << this->Meshes << "\n";
  os << indent << "Force: " << this->Force << "\n";
  os << indent << "EyeMotion: " << this->EyeMotion << " (" << this->BlinksPerMinute << " blinks a minute, gaze within "
     << this->GazeRange << " degrees, seed " << this->Seed << "); given: " << this->Eyes.Blinks.size() << " blinks, "
     << this->Eyes.Gaze.size() << " gaze keyframes\n";
}
