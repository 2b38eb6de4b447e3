#include "vtkForcedAligner.h"

#include "PhonemeSegmentTable.h"
#include "PocketsphinxAligner.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPronunciationDictionary.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkForcedAligner);

struct vtkForcedAligner::vtkInternals
{
  vtkNew<vtkPronunciationDictionary> Dictionary;
  std::string LoadedDictionary = "\n"; // none yet
  std::unique_ptr<articulate::PhoneAligner> Aligner;
  articulate::AlignmentOptions AlignerOptions;
};

vtkForcedAligner::vtkForcedAligner()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkForcedAligner::~vtkForcedAligner() = default;

int vtkForcedAligner::FillInputPortInformation(int, vtkInformation*)
{
  return 1;
}

int vtkForcedAligner::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* phones = vtkTable::GetData(outputVector, 0);
  vtkTable* words = vtkTable::GetData(outputVector, 1);
  this->ErrorMessage.clear();
  this->Warnings.clear();
  try
  {
    if (this->FileName.empty())
    {
      throw std::runtime_error("vtkForcedAligner: no audio FileName set");
    }
    auto& in = *this->Internals;
    this->UpdateProgress(0.1);
    const auto audio = articulate::ReadAudio(this->FileName);
    this->AudioDuration = audio.GetDuration();
    for (const auto& w : audio.Warnings)
    {
      this->Warnings += w + "\n";
    }
    articulate::AlignmentOptions options;
    options.Passes = this->Passes;
    options.OptionalSilence = this->OptionalSilence;
    options.FrameRate = this->FrameRate;
    options.ScoreMatch = this->MatchScoring;
    if (!this->AcousticModel.empty())
    {
      options.Model = this->AcousticModel;
    }
    const auto& made = in.AlignerOptions;
    if (!in.Aligner || made.Passes != options.Passes || made.OptionalSilence != options.OptionalSilence ||
      made.FrameRate != options.FrameRate || made.ScoreMatch != options.ScoreMatch || made.Model != options.Model)
    {
      in.Aligner = std::make_unique<articulate::PhoneAligner>(options);
      in.AlignerOptions = options;
    }
    this->UpdateProgress(0.3);
    if (this->RecognizePhones)
    {
      articulate::SegmentsToTable(in.Aligner->Recognize(audio), phones);
      articulate::SegmentsToTable({}, words);
      this->MatchFactor = 0.0;
    }
    else
    {
      if (in.LoadedDictionary != this->DictionaryFileName)
      {
        if (!in.Dictionary->Load(this->DictionaryFileName))
        {
          throw std::runtime_error(in.Dictionary->GetErrorMessage());
        }
        in.LoadedDictionary = this->DictionaryFileName;
      }
      const auto transcript = articulate::Transcribe(this->Text, in.Dictionary);
      const auto alignment = in.Aligner->Align(audio, transcript);
      articulate::SegmentsToTable(alignment.Phones, phones);
      articulate::SegmentsToTable(alignment.Words, words);
      this->MatchFactor = alignment.MatchFactor;
      for (const auto& w : alignment.Warnings)
      {
        this->Warnings += w + "\n";
      }
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    phones->Initialize();
    words->Initialize();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkForcedAligner::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Text: " << this->Text << "\n";
  os << indent << "DictionaryFileName: " << this->DictionaryFileName << "\n";
  os << indent << "AcousticModel: " << this->AcousticModel << "\n";
  os << indent << "Passes: " << this->Passes << "\n";
  os << indent << "OptionalSilence: " << this->OptionalSilence << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "MatchScoring: " << this->MatchScoring << "\n";
  os << indent << "RecognizePhones: " << this->RecognizePhones << "\n";
  os << indent << "MatchFactor: " << this->MatchFactor << "\n";
}
