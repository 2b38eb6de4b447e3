#include "vtkSpeakerAdaptation.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "BeepSynchronization.h"
#include "CorpusSpeech.h"
#include "SpeakerAdaptation.h"
#include "vtkCommand.h"
#include "vtkCorpusManifest.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPronunciationDictionary.h"

#include <stdexcept>

vtkStandardNewMacro(vtkSpeakerAdaptation);

bool vtkSpeakerAdaptation::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    this->Warnings.clear();
    this->Notes.clear();
    this->Before.clear();
    this->After.clear();
    this->AdaptedModel.clear();
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(layout::Manifest(this->Corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    const std::string target =
      this->OutputDirectory.empty() ? layout::AcousticModelFolder(this->Corpus) : this->OutputDirectory;
    CheckReplaceableFolder(target, this->Force);
    // Never the corpus, a sequence's folder or the model adapted from.
    std::vector<std::string> inputs = { layout::Manifest(this->Corpus), this->BaseModel };
    for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
    {
      inputs.push_back(this->Corpus + "/" + manifest->GetSequenceDirectory(i) + "/audio.wav");
    }
    CheckOutputAgainstInputs(target, inputs);
    const CorpusLock lock(this->Corpus, "adapt"); // the model folder is written into the corpus
    vtkNew<vtkPronunciationDictionary> dictionary;
    if (!dictionary->Load(""))
    {
      throw std::runtime_error(dictionary->GetErrorMessage());
    }
    std::vector<AdaptationUtterance> utterances;
    for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
    {
      const std::string id = manifest->GetSequenceId(i);
      const std::string folder = this->Corpus + "/" + manifest->GetSequenceDirectory(i);
      const std::string text = SequenceTranscript(folder, manifest->GetSequenceText(i));
      if (manifest->GetSequenceKind(i) == "expression" || text.empty())
      {
        continue; // nothing said to adapt to
      }
      try
      {
        const AudioSignal audio = ReadAudio(folder + "/audio.wav");
        const SessionSync sync =
          SynchronizeSession(audio, manifest->GetSequenceNumberOfFrames(i), manifest->GetSequenceFrameRate(i));
        double offset = 0.0;
        utterances.push_back({ id, SpeechBetweenBeeps(audio, sync, offset), text });
      }
      catch (const std::exception& e)
      {
        this->Warnings.push_back(id + ": left out (" + e.what() + ")");
      }
    }
    if (utterances.empty())
    {
      throw std::runtime_error(this->Corpus + ": no sequence that speaks to adapt to");
    }
    SpeakerAdaptationOptions options;
    if (!this->BaseModel.empty())
    {
      options.Model = this->BaseModel;
    }
    options.MaximumIterations = this->MaximumIterations;
    options.MinimumGain = this->MinimumGain;
    options.Mllr = this->Mllr;
    options.Map = this->Map;
    TemporaryFolder output(target, "vtkSpeakerAdaptation", this->Force);
    const AdaptationResult result = AdaptSpeaker(utterances, dictionary, output.GetPath(), options,
      [this](double p) { this->InvokeEvent(vtkCommand::ProgressEvent, &p); });
    output.Commit();
    this->AdaptedModel = target;
    this->NumberOfUtterances = result.Utterances;
    this->Seconds = result.Seconds;
    for (const auto& it : result.Iterations)
    {
      this->Before.push_back(it.LogLikelihoodBefore);
      this->After.push_back(it.LogLikelihoodAfter);
    }
    this->Warnings.insert(this->Warnings.end(), result.Warnings.begin(), result.Warnings.end());
  }) != 0;
}

void vtkSpeakerAdaptation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDirectory: " << this->OutputDirectory << "\n";
  os << indent << "Force: " << this->Force << "\n";
  os << indent << "BaseModel: " << this->BaseModel << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MinimumGain: " << this->MinimumGain << "\n";
  os << indent << "Mllr: " << this->Mllr << "\n";
  os << indent << "Map: " << this->Map << "\n";
}
