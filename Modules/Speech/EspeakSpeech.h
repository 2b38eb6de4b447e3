/**
 * @file EspeakSpeech.h
 * @brief Speech and phonemes from text with espeak-ng's C API.
 *
 * SpeakText synthesizes a sentence and returns the audio with its phoneme and
 * word timing, taken from the synthesizer's own phoneme events (IPA names,
 * sample-exact positions), mapped to ARPAbet: for new sentences no
 * recognition is needed (thesis chapter 11), and for simulated sessions this
 * timing is the truth the aligner is measured against. TextToPhonemes gives
 * the pronunciation of words the CMU dictionary lacks. espeak-ng keeps global
 * state, so calls are serialized.
 */
#ifndef EspeakSpeech_h
#define EspeakSpeech_h

#include "ArticulateSpeechModule.h"   // For export macro
#include "PhonemeSegmentFormats.h" // For PhonemeSegment
#include "SpeechAudio.h"           // For AudioSignal

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATESPEECH_EXPORT SpeechVoice
{
  /// espeak-ng voice ("en-us", "en", "en-gb-x-rp", ...).
  std::string Name = "en-us";
  /// Speaking rate in words per minute (espeak-ng's default 175).
  int WordsPerMinute = 175;
  /// Base pitch 0-100 (espeak-ng's default 50).
  int Pitch = 50;
};

struct ARTICULATESPEECH_EXPORT SpokenText
{
  AudioSignal Audio;
  /// ARPAbet phonemes tiling the audio from 0 to its end (SIL in pauses).
  std::vector<PhonemeSegment> Phonemes;
  /// Words as written in the text (lower case), pauses left out.
  std::vector<PhonemeSegment> Words;
};

/// Speaks a text; throws std::runtime_error when espeak-ng fails or the text
/// has nothing to speak.
ARTICULATESPEECH_EXPORT SpokenText SpeakText(const std::string& text, const SpeechVoice& voice = {});

/// ARPAbet pronunciation of a text by espeak-ng's letter-to-sound rules.
ARTICULATESPEECH_EXPORT std::vector<std::string> TextToPhonemes(
  const std::string& text, const std::string& voice = "en-us");

/**
 * ARPAbet phonemes of one IPA phoneme name of espeak-ng ("ɑːɹ" -> AA R,
 * "iə" -> IY AH): the name as a whole when the inventory knows it, else split
 * into the longest known pieces; empty when no split exists.
 */
ARTICULATESPEECH_EXPORT std::vector<std::string> MapIPAPhoneme(const std::string& ipa);
} // namespace articulate

#endif
