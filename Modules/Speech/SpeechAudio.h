/**
 * @file SpeechAudio.h
 * @brief Audio signals: reading and writing with libsndfile, resampling.
 *
 * Plain C++ kernel of the Speech module. A signal is mono float samples in
 * [-1, 1] at a sample rate; multi-channel files are mixed down on reading
 * (the scanner's audio track and the beeps are mono). WAV, FLAC and OGG
 * Vorbis by file extension. Resampling (to the recognizer's 16 kHz) uses
 * libsamplerate's best sinc converter, which has no group delay, so times are
 * preserved.
 */
#ifndef SpeechAudio_h
#define SpeechAudio_h

#include "ArticulateSpeechModule.h" // For export macro

#include <cstdint> // For int16_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATESPEECH_EXPORT AudioSignal
{
  double SampleRate = 0.0;
  std::vector<float> Samples;
  /// What ReadAudio noticed but could read past (a file cut short).
  std::vector<std::string> Warnings;

  double GetDuration() const
  {
    return this->SampleRate > 0 ? static_cast<double>(this->Samples.size()) / this->SampleRate : 0.0;
  }
};

/**
 * Reads an audio file (any format libsndfile reads), mixed down to mono.
 * Throws std::runtime_error "FILE: reason" (unreadable, empty, unsupported,
 * a sample that is not a finite number). A file that holds less audio than
 * its header announces (a WAV cut short by a full disk or a killed recorder)
 * is read as far as it goes, with a warning in Warnings.
 */
ARTICULATESPEECH_EXPORT AudioSignal ReadAudio(const std::string& fileName);

/**
 * Writes a signal atomically; the format comes from the extension (.wav:
 * 16-bit PCM, .flac: 16-bit FLAC, .ogg: Vorbis). Samples are clipped to [-1, 1].
 */
ARTICULATESPEECH_EXPORT void WriteAudio(const std::string& fileName, const AudioSignal& signal);

/// The signal at another sample rate (a copy when the rate is the same).
ARTICULATESPEECH_EXPORT AudioSignal Resample(const AudioSignal& signal, double sampleRate);

/// libsamplerate's converters, from the most exact to the fastest.
enum class ResamplingQuality
{
  Best,   ///< SRC_SINC_BEST_QUALITY: the beeps' sub-millisecond onsets
  Medium, ///< SRC_SINC_MEDIUM_QUALITY: 97 dB, 90 % of the band; the recognizer's features
};

/// Resample with the converter of `quality`.
ARTICULATESPEECH_EXPORT AudioSignal Resample(const AudioSignal& signal, double sampleRate, ResamplingQuality quality);

/// 16-bit samples (rounded, clipped), as pocketsphinx wants them.
ARTICULATESPEECH_EXPORT std::vector<int16_t> ToInt16(const AudioSignal& signal);

/// Largest |sample| and the share of samples at or beyond 0.999 (clipping).
ARTICULATESPEECH_EXPORT double Peak(const AudioSignal& signal);

/**
 * The periodicity of `frames` frames centred at firstCentre + f * shift
 * seconds: the largest normalized autocorrelation of the `window` seconds
 * around each centre at the lags of a voice's pitch (1/maxPitch to
 * 1/minPitch), in [0, 1]; about 0.8-1 where the voice is, below 0.4 in
 * silence and frication. 0 where the window leaves the audio.
 */
ARTICULATESPEECH_EXPORT std::vector<float> Periodicity(const AudioSignal& signal, double firstCentre, double shift,
  int frames, double window = 0.03, double minPitch = 70.0, double maxPitch = 400.0);
ARTICULATESPEECH_EXPORT double ClippedFraction(const AudioSignal& signal);
} // namespace articulate

#endif
