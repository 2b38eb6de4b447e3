#include "vtkSpeechSynthesizer.h"

#include "EspeakSpeech.h"
#include "PhonemeSegmentTable.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkSpeechSynthesizer);

struct vtkSpeechSynthesizer::vtkInternals
{
  articulate::SpokenText Spoken;
  vtkNew<vtkTable> Phonemes;
  vtkNew<vtkTable> Words;
};

vtkSpeechSynthesizer::vtkSpeechSynthesizer()
  : Internals(new vtkInternals)
{
}

vtkSpeechSynthesizer::~vtkSpeechSynthesizer() = default;

bool vtkSpeechSynthesizer::Synthesize()
{
  try
  {
    articulate::SpeechVoice voice;
    voice.Name = this->Voice;
    voice.WordsPerMinute = this->WordsPerMinute;
    this->Internals->Spoken = articulate::SpeakText(this->Text, voice);
    articulate::SegmentsToTable(this->Internals->Spoken.Phonemes, this->Internals->Phonemes);
    articulate::SegmentsToTable(this->Internals->Spoken.Words, this->Internals->Words);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  this->ErrorMessage.clear();
  return true;
}

bool vtkSpeechSynthesizer::WriteAudio(const std::string& fileName)
{
  try
  {
    if (this->Internals->Spoken.Audio.Samples.empty())
    {
      throw std::runtime_error(fileName + ": nothing synthesized yet");
    }
    articulate::WriteAudio(fileName, this->Internals->Spoken.Audio);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  return true;
}

vtkTable* vtkSpeechSynthesizer::GetPhonemes()
{
  return this->Internals->Phonemes;
}

vtkTable* vtkSpeechSynthesizer::GetWords()
{
  return this->Internals->Words;
}

double vtkSpeechSynthesizer::GetDuration() const
{
  return this->Internals->Spoken.Audio.GetDuration();
}

double vtkSpeechSynthesizer::GetSampleRate() const
{
  return this->Internals->Spoken.Audio.SampleRate;
}

void vtkSpeechSynthesizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Text: " << this->Text << "\n";
  os << indent << "Voice: " << this->Voice << "\n";
  os << indent << "WordsPerMinute: " << this->WordsPerMinute << "\n";
}
