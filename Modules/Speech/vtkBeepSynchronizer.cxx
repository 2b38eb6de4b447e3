#include "vtkBeepSynchronizer.h"

#include "ArticulateArrayNames.h"
#include "BeepSynchronization.h"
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
    this->HasSpeech = articulate::FindSpeechSpan(audio, { sync.StartBeep, sync.EndBeep }, this->SpeechStart,
      this->SpeechEnd, 20.0, sync.StartBeep.Offset, sync.EndBeep.Onset);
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
