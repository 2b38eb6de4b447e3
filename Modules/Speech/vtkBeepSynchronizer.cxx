#include "vtkBeepSynchronizer.h"

#include "vtkArticulateArrayNames.h"
#include "vtkBeepSynchronization.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBeepSynchronizer);

bool vtkBeepSynchronizer::Update()
{
  this->ErrorMessage.clear();
  this->Warnings.clear();
  try
  {
    const auto audio = articulate::ReadAudio(this->FileName);
    articulate::BeepOptions options;
    options.Frequency = this->BeepFrequency;
    options.Duration = articulate::rates::BeepDuration;
    options.Ramp = articulate::rates::BeepRamp;
    const auto sync =
      articulate::SynchronizeSession(audio, this->NumberOfFrames, this->FrameRate, options);
    this->StartBeepTime = sync.StartBeep.Onset;
    this->EndBeepTime = sync.EndBeep.Onset;
    this->Mismatch = sync.Mismatch;
    this->MismatchFrames = sync.MismatchFrames;
    for (const auto& w : sync.Warnings)
    {
      this->Warnings += w + "\n";
    }
    // Speech between the beeps only.
    articulate::AudioSignal between = audio;
    const auto from = static_cast<std::size_t>(sync.StartBeep.Offset * audio.SampleRate);
    const auto to = std::min(audio.Samples.size(), static_cast<std::size_t>(sync.EndBeep.Onset * audio.SampleRate));
    for (std::size_t i = 0; i < between.Samples.size(); ++i)
    {
      if (i < from || i >= to)
      {
        between.Samples[i] = 0.0f;
      }
    }
    this->HasSpeech = articulate::FindSpeechSpan(
      between, { sync.StartBeep, sync.EndBeep }, this->SpeechStart, this->SpeechEnd);
    if (this->HasSpeech)
    {
      articulate::CropFrames(sync, this->SpeechStart, this->SpeechEnd, {}, this->Lead, this->Lag,
        this->FirstFrame, this->LastFrame);
    }
    else
    {
      this->FirstFrame = 0;
      this->LastFrame = this->NumberOfFrames - 1;
      this->Warnings += "no speech heard between the beeps\n";
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  return true;
}

void vtkBeepSynchronizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "NumberOfFrames: " << this->NumberOfFrames << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "BeepFrequency: " << this->BeepFrequency << "\n";
  os << indent << "StartBeepTime: " << this->StartBeepTime << "\n";
  os << indent << "EndBeepTime: " << this->EndBeepTime << "\n";
  os << indent << "Mismatch: " << this->Mismatch << "\n";
}
