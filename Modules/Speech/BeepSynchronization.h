/**
 * @file BeepSynchronization.h
 * @brief Aligning a session's audio with its scan frames by the beeps (thesis 7.1, 8.4.2).
 *
 * Plain C++ kernel. The scanner beeps when the recording starts and when it
 * ends; the audio is recorded on a separate system and starts earlier, at an
 * offset nobody knows, so the beeps are the only link between audio time and
 * scan frames. A beep is a sine of known frequency with raised-cosine ramps
 * (ArticulateArrayNames.h). It is found by complex demodulation at its
 * frequency: the envelope of the narrow band, smoothed over one ramp length,
 * crosses half its plateau in the middle of the ramp; linear interpolation
 * between samples gives that instant to a fraction of a sample, and the onset
 * is half a ramp earlier. A narrow-band share of the energy near 1 tells a
 * beep from speech, which spreads its energy over many frequencies.
 */
#ifndef BeepSynchronization_h
#define BeepSynchronization_h

#include "ArticulateSpeechModule.h"   // For export macro
#include "PhonemeSegmentFormats.h" // For PhonemeSegment
#include "SpeechAudio.h"           // For AudioSignal

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATESPEECH_EXPORT BeepOptions
{
  double Frequency = 2000.0;
  double Duration = 0.1;
  double Ramp = 0.005;
  /// Shortest tone taken as a beep, as a share of Duration.
  double MinimumShare = 0.5;
  /// Narrow-band share of the energy a beep has at least.
  double MinimumPurity = 0.6;
};

struct ARTICULATESPEECH_EXPORT Beep
{
  double Onset = 0.0;  ///< seconds from the start of the audio
  double Offset = 0.0; ///< end of the tone
  double Amplitude = 0.0;
  double Purity = 0.0; ///< narrow-band share of the energy while it sounds
};

/// A beep as the scanner plays it, for simulation and capture.
ARTICULATESPEECH_EXPORT AudioSignal MakeBeep(double sampleRate, const BeepOptions& options = {}, double amplitude = 0.5);

/// Adds a signal into another at a time (the other grows as needed).
ARTICULATESPEECH_EXPORT void MixInto(AudioSignal& target, const AudioSignal& source, double at);

/// Every beep in the audio, in time order.
ARTICULATESPEECH_EXPORT std::vector<Beep> FindBeeps(const AudioSignal& audio, const BeepOptions& options = {});

struct ARTICULATESPEECH_EXPORT SessionSync
{
  Beep StartBeep, EndBeep;
  int NumberOfFrames = 0;
  double FrameRate = 40.0;
  /// End beep onset - start beep onset, and what the frame count says.
  double MeasuredDuration = 0.0;
  double ExpectedDuration = 0.0;
  /// Measured - expected, seconds and frames (non-zero: frames were lost or
  /// the clocks differ).
  double Mismatch = 0.0;
  double MismatchFrames = 0.0;
  std::vector<std::string> Warnings;

  /// Audio time of the start of scan frame i (the first image of its cycle).
  double FrameStart(int i) const { return this->StartBeep.Onset + i / this->FrameRate; }
  /// Audio time a scan frame stands for: the middle of its 5-image cycle.
  double FrameTime(int i) const { return this->StartBeep.Onset + (i + 0.5) / this->FrameRate; }
};

/**
 * The start and end beeps of a sequence of numberOfFrames scan frames.
 * Throws std::runtime_error when there is no beep, or only one; with more
 * than two the first and last are taken (and a warning says so).
 */
ARTICULATESPEECH_EXPORT SessionSync SynchronizeSession(
  const AudioSignal& audio, int numberOfFrames, double frameRate, const BeepOptions& options = {});

/**
 * Where speech is heard: the first and last 10 ms frame whose energy is
 * `margin` dB (default 20) over the noise floor (the 10th percentile of frame
 * energies) and above -60 dBFS, beeps left out, within [from, to] seconds
 * (default: all of it; a session's speech lies between its beeps). Returns
 * false when no such frame exists (silence or stationary noise only).
 */
ARTICULATESPEECH_EXPORT bool FindSpeechSpan(const AudioSignal& audio, const std::vector<Beep>& beeps,
  double& start, double& end, double margin = 20.0, double from = 0.0, double to = 1e300);

/**
 * The scan frames to keep (thesis Fig 8.9): from `lead` seconds before the
 * speech starts (the mouth opens before the sound is heard) to `lag` after it
 * ends, widened to where the per-frame motion energy (optional, e.g. of the
 * model coefficients or scans) stays above 10 % of its maximum next to the
 * span. Clamped to the sequence.
 */
ARTICULATESPEECH_EXPORT void CropFrames(const SessionSync& sync, double speechStart, double speechEnd,
  const std::vector<double>& motionEnergy, double lead, double lag, int& firstFrame, int& lastFrame);

/// A frame's phoneme (thesis 8.4.2): the segment holding the frame's time.
struct ARTICULATESPEECH_EXPORT FrameLabel
{
  int Frame = 0;
  double Time = 0.0;
  std::string Phoneme;
  /// The first frame of its phoneme's span: the viseme (thesis 8.4.2, ch. 10).
  bool IsViseme = false;
  int Segment = -1;
};

/// A phoneme in its context with its frame range: the synthesis unit (8.6).
struct ARTICULATESPEECH_EXPORT Triphone
{
  std::string Previous, Phoneme, Next;
  int FirstFrame = 0, LastFrame = 0;
  double Start = 0.0, End = 0.0;
};

/**
 * Labels frames: frame i stands for time firstFrameTime + (i + 0.5) / frameRate
 * (the middle of its capture), in the segments' time. Frames outside every
 * segment are SIL.
 */
ARTICULATESPEECH_EXPORT std::vector<FrameLabel> LabelFrames(const std::vector<PhonemeSegment>& segments,
  double firstFrameTime, double frameRate, int numberOfFrames);

/// The triphones of labelled frames: one per phoneme span, with SIL at the ends.
ARTICULATESPEECH_EXPORT std::vector<Triphone> ExtractTriphones(const std::vector<FrameLabel>& frames);
} // namespace articulate

#endif
