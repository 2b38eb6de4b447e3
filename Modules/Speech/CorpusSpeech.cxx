#include "CorpusSpeech.h"

#include "PhonemeSegmentFormats.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace articulate
{
std::string SequenceTranscript(const std::string& folder, const std::string& manifestText)
{
  std::string text = manifestText;
  if (std::ifstream(folder + "/transcript.txt").good())
  {
    text = ReadFileBytes(folder + "/transcript.txt");
  }
  return text.find_first_not_of(" \t\r\n") == std::string::npos ? std::string() : text;
}

AudioSignal SpeechBetweenBeeps(const AudioSignal& audio, const SessionSync& sync, double& offset)
{
  AudioSignal speech;
  speech.SampleRate = audio.SampleRate;
  const auto from = static_cast<std::size_t>(std::ceil(sync.StartBeep.Offset * audio.SampleRate));
  const auto to = std::min(audio.Samples.size(), static_cast<std::size_t>(sync.EndBeep.Onset * audio.SampleRate));
  speech.Samples.assign(audio.Samples.begin() + static_cast<long>(std::min(from, audio.Samples.size())),
    audio.Samples.begin() + static_cast<long>(std::max(std::min(from, audio.Samples.size()), to)));
  offset = static_cast<double>(from) / audio.SampleRate;
  return speech;
}
} // namespace articulate
