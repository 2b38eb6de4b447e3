#include "EspeakSpeech.h"

#include "ArticulateArrayNames.h"
#include "vtkPhonemeInventory.h"

#include <espeak-ng/speak_lib.h>

#include <cctype>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace articulate
{
namespace
{
std::mutex EspeakMutex;

struct SynthesisState
{
  std::vector<short> Samples;
  struct Event
  {
    int Sample;
    std::string Phoneme;
  };
  std::vector<Event> Phonemes;
  struct Word
  {
    int Sample;
    int TextPosition;
    int Length;
  };
  std::vector<Word> Words;
};
SynthesisState* CurrentState = nullptr;

int OnSynthesis(short* wav, int count, espeak_EVENT* events)
{
  if (!CurrentState)
  {
    return 1;
  }
  if (wav && count > 0)
  {
    CurrentState->Samples.insert(CurrentState->Samples.end(), wav, wav + count);
  }
  for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e)
  {
    if (e->type == espeakEVENT_PHONEME)
    {
      const std::size_t n = strnlen(e->id.string, sizeof(e->id.string));
      CurrentState->Phonemes.push_back({ e->sample, std::string(e->id.string, n) });
    }
    else if (e->type == espeakEVENT_WORD)
    {
      CurrentState->Words.push_back({ e->sample, e->text_position, e->length });
    }
  }
  return 0;
}

// espeak-ng's sample rate, after a one-time initialization.
int Initialize()
{
  static int rate = -1;
  if (rate < 0)
  {
    rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
      espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_PHONEME_IPA | espeakINITIALIZE_DONT_EXIT);
    if (rate <= 0)
    {
      throw std::runtime_error("espeak-ng: cannot initialize (is espeak-ng-data installed?)");
    }
    espeak_SetSynthCallback(OnSynthesis);
  }
  return rate;
}

void SelectVoice(const std::string& name)
{
  if (espeak_SetVoiceByName(name.c_str()) != EE_OK)
  {
    throw std::runtime_error("espeak-ng: unknown voice '" + name + "'");
  }
}

std::string Lower(std::string s)
{
  for (auto& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

// The length in bytes of the UTF-8 character starting at s[i].
std::size_t CharLength(const std::string& s, std::size_t i)
{
  const auto c = static_cast<unsigned char>(s[i]);
  return c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : 4;
}
} // namespace

std::vector<std::string> MapIPAPhoneme(const std::string& ipa)
{
  const std::string whole = vtkPhonemeInventory::Normalize(ipa);
  if (!whole.empty())
  {
    return { whole };
  }
  // Longest known prefix, then the rest (espeak-ng joins r-coloured vowels
  // and some vowel sequences into one phoneme name).
  std::vector<std::string> best;
  for (std::size_t cut = ipa.size(); cut > 0; --cut)
  {
    if (cut < ipa.size() && (static_cast<unsigned char>(ipa[cut]) >> 6) == 0x2)
    {
      continue; // inside a UTF-8 character
    }
    const std::string head = vtkPhonemeInventory::Normalize(ipa.substr(0, cut));
    if (head.empty() || head == SilenceName)
    {
      continue;
    }
    if (cut == ipa.size())
    {
      return { head };
    }
    auto tail = MapIPAPhoneme(ipa.substr(cut));
    if (!tail.empty())
    {
      tail.insert(tail.begin(), head);
      return tail;
    }
  }
  return {};
}

SpokenText SpeakText(const std::string& text, const SpeechVoice& voice)
{
  std::lock_guard<std::mutex> lock(EspeakMutex);
  const int rate = Initialize();
  SelectVoice(voice.Name);
  espeak_SetParameter(espeakRATE, voice.WordsPerMinute, 0);
  espeak_SetParameter(espeakPITCH, voice.Pitch, 0);
  SynthesisState state;
  CurrentState = &state;
  const espeak_ERROR error = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
    espeakCHARS_UTF8, nullptr, nullptr);
  espeak_Synchronize();
  CurrentState = nullptr;
  if (error != EE_OK)
  {
    throw std::runtime_error("espeak-ng: synthesis failed");
  }
  if (state.Samples.empty() || state.Phonemes.empty())
  {
    throw std::runtime_error("espeak-ng: nothing to speak in '" + text + "'");
  }

  SpokenText spoken;
  spoken.Audio.SampleRate = rate;
  spoken.Audio.Samples.reserve(state.Samples.size());
  for (short s : state.Samples)
  {
    spoken.Audio.Samples.push_back(static_cast<float>(s) / 32768.0f);
  }
  const double duration = spoken.Audio.GetDuration();
  auto append = [&spoken](double start, const std::string& phoneme) {
    auto& list = spoken.Phonemes;
    if (!list.empty() && list.back().Label == phoneme && phoneme == SilenceName)
    {
      return; // one pause, not several
    }
    if (!list.empty())
    {
      list.back().End = start;
    }
    PhonemeSegment s;
    s.Start = start;
    s.End = start;
    s.Label = phoneme;
    list.push_back(s);
  };
  append(0.0, SilenceName);
  for (std::size_t i = 0; i < state.Phonemes.size(); ++i)
  {
    const auto& e = state.Phonemes[i];
    const double start = static_cast<double>(e.Sample) / rate;
    // An event without a name starts a pause.
    if (e.Phoneme.empty())
    {
      append(start, SilenceName);
      continue;
    }
    auto phones = MapIPAPhoneme(e.Phoneme);
    if (phones.empty())
    {
      throw std::runtime_error("espeak-ng phoneme '" + e.Phoneme + "' has no ARPAbet equivalent");
    }
    // A joined phoneme ("ɑːɹ") shares its span evenly among its parts.
    const double end = i + 1 < state.Phonemes.size()
      ? static_cast<double>(state.Phonemes[i + 1].Sample) / rate
      : duration;
    for (std::size_t k = 0; k < phones.size(); ++k)
    {
      append(start + (end - start) * static_cast<double>(k) / phones.size(), phones[k]);
    }
  }
  spoken.Phonemes.back().End = duration;
  if (spoken.Phonemes.back().Start >= duration)
  {
    spoken.Phonemes.pop_back();
    spoken.Phonemes.back().End = duration;
  }
  // Drop zero-length segments (events at the same sample).
  std::vector<PhonemeSegment> kept;
  for (const auto& s : spoken.Phonemes)
  {
    if (s.End > s.Start)
    {
      kept.push_back(s);
    }
  }
  spoken.Phonemes = kept;

  // Words: a word event may come before the closure of its first stop, so a
  // word starts with its first phoneme at or after its event, and ends where
  // the next word starts or a pause begins.
  auto firstPhoneme = [&spoken](double t) {
    for (const auto& p : spoken.Phonemes)
    {
      if (p.Start >= t - 1e-9 && p.Label != SilenceName)
      {
        return p.Start;
      }
    }
    return spoken.Audio.GetDuration();
  };
  std::vector<double> starts;
  for (const auto& e : state.Words)
  {
    starts.push_back(firstPhoneme(static_cast<double>(e.Sample) / rate));
  }
  for (std::size_t w = 0; w < state.Words.size(); ++w)
  {
    const auto& e = state.Words[w];
    PhonemeSegment word;
    const std::size_t begin = e.TextPosition > 0 ? static_cast<std::size_t>(e.TextPosition - 1) : 0;
    // text_position and length count characters, not bytes.
    std::size_t byte = 0, character = 0;
    while (byte < text.size() && character < begin)
    {
      byte += CharLength(text, byte);
      ++character;
    }
    std::size_t endByte = byte;
    for (int c = 0; c < e.Length && endByte < text.size(); ++c)
    {
      endByte += CharLength(text, endByte);
    }
    word.Label = Lower(text.substr(byte, endByte - byte));
    word.Start = starts[w];
    word.End = w + 1 < starts.size() ? starts[w + 1] : duration;
    for (const auto& p : spoken.Phonemes)
    {
      if (p.Label == SilenceName && p.Start > word.Start + 1e-9 && p.Start < word.End)
      {
        word.End = p.Start;
      }
    }
    if (word.End > word.Start)
    {
      spoken.Words.push_back(word);
    }
  }
  return spoken;
}

std::vector<std::string> TextToPhonemes(const std::string& text, const std::string& voice)
{
  std::lock_guard<std::mutex> lock(EspeakMutex);
  Initialize();
  SelectVoice(voice);
  std::vector<std::string> phonemes;
  const void* position = text.c_str();
  // IPA names separated by '_' (bits 8-23 of phonememode: the separator).
  const int mode = espeakPHONEMES_IPA | (static_cast<int>('_') << 8);
  while (position)
  {
    const char* ipa = espeak_TextToPhonemes(&position, espeakCHARS_UTF8, mode);
    if (!ipa)
    {
      break;
    }
    std::string token;
    const std::string all = std::string(ipa) + " ";
    for (std::size_t i = 0; i < all.size();)
    {
      const std::size_t n = CharLength(all, i);
      const std::string c = all.substr(i, n);
      i += n;
      if (c == "_" || c == " ")
      {
        if (!token.empty())
        {
          auto mapped = MapIPAPhoneme(token);
          if (mapped.empty())
          {
            throw std::runtime_error("espeak-ng phoneme '" + token + "' has no ARPAbet equivalent");
          }
          phonemes.insert(phonemes.end(), mapped.begin(), mapped.end());
        }
        token.clear();
      }
      else if (c != "\u02C8" && c != "\u02CC") // stress marks
      {
        token += c;
      }
    }
  }
  return phonemes;
}
} // namespace articulate
