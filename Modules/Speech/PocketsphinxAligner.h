/**
 * @file PocketsphinxAligner.h
 * @brief Forced alignment of speech to phonemes with Debian's pocketsphinx.
 *
 * Plain C++ kernel (thesis section 8.4.2: the Sphinx phoneme segmentation).
 * What works with pocketsphinx 5prealpha and its en-us model: a JSGF grammar
 * of the expected phone sequence (each word a choice of its pronunciations,
 * optional silence between words), a dictionary mapping each phone to itself,
 * very wide beams (1e-200), no silence removal, and silence padding around
 * the audio.
 *
 * Boundary refinement, both from how the recognizer works rather than fitted
 * to data: (1) a frame's features describe a window of wlen seconds starting
 * at the frame's index times the frame shift; a boundary between frames f-1 and
 * f lies, in the middle, (wlen - shift)/2 after f * shift, so every boundary is
 * moved by that much (7.8 ms for the en-us model); (2) the recognizer's 10 ms
 * frames quantize every boundary, so the audio is aligned Passes times with
 * the padding grown by shift/Passes each time and the boundaries averaged.
 *
 * (3) Between vowels and liquids, where the HMM's boundary came out 18 ms
 * early on average and within 20 ms for under half of them, each boundary
 * moves to the largest spectral change within 30 ms (BoundaryRefinement.h).
 *
 * Confidence per segment (a goodness-of-pronunciation measure): the forced
 * path's acoustic score over the segment's frames, per frame. pocketsphinx
 * scores each frame's senones relative to the frame's best, so this is
 * already a deficit against the best any phones could do there. A logistic
 * maps it, with its midpoint (-3.2 nats per frame) between what right
 * transcripts score (-1.97 to -2.67, measured on espeak-ng speech and the
 * shared real recordings) and what wrong ones do (-3.5 and below but for
 * one); times the share of passes that put both boundaries within one frame
 * of the average. MatchFactor is the same logistic of the whole utterance's
 * score: below 0.5 the transcript probably does not fit the audio.
 * ConfidenceFromPhoneLoop scores against a free phone loop (-allphone with
 * context-independent phones) instead, midpoint -2.3: three times slower,
 * and it misjudged more transcripts (BENCHMARKS.md).
 */
#ifndef PocketsphinxAligner_h
#define PocketsphinxAligner_h

#include "ArticulateSpeechModule.h"   // For export macro
#include "BoundaryRefinement.h"    // For BoundaryRefinementOptions
#include "PhonemeSegmentFormats.h" // For PhonemeSegment
#include "SpeechAudio.h"           // For AudioSignal

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class vtkPronunciationDictionary;

namespace articulate
{
/// A word of the transcript with its possible pronunciations (ARPAbet).
struct ARTICULATESPEECH_EXPORT WordPronunciation
{
  std::string Word;
  std::vector<std::vector<std::string>> Alternatives;
  /// True when no dictionary had it and espeak-ng's rules gave it.
  bool Guessed = false;
};

/**
 * The words of a transcript with their pronunciations. Throws
 * std::runtime_error naming the words that neither the dictionary nor
 * espeak-ng can pronounce, or when the text has no word.
 */
ARTICULATESPEECH_EXPORT std::vector<WordPronunciation> Transcribe(
  const std::string& text, vtkPronunciationDictionary* dictionary);

struct ARTICULATESPEECH_EXPORT AlignmentOptions
{
  /// The acoustic model folder (Debian's pocketsphinx-en-us).
  std::string Model = "/usr/share/pocketsphinx/model/en-us/en-us";
  /// The phone language model for -allphone (the free phone loop).
  std::string PhoneModel = "/usr/share/pocketsphinx/model/en-us/en-us-phone.lm.bin";
  /// Silence added before and after the audio, seconds.
  double Padding = 0.1;
  /// Recognizer frames per second. 200 (not the model's 100): its phones are
  /// 3-state HMMs that take at least 3 frames, so at 100 frames/s no phone
  /// can be shorter than 30 ms, and many consonants are (15-30 ms).
  int FrameRate = 200;
  /// Alignments with shifted padding, averaged (1 = no averaging).
  int Passes = 1;
  /// Allow a pause between any two words.
  bool OptionalSilence = true;
  /// Move boundaries by (wlen - shift) / 2 (see above).
  bool CorrectWindowDelay = true;
  /// Score the match of audio and transcript (MatchScore, MatchFactor, the
  /// phones' Confidence).
  bool ScoreMatch = true;
  /// Score it against a second decode with the free phone loop (about twice
  /// the alignment's time) rather than from the forced path's own scores,
  /// which pocketsphinx gives relative to each frame's best senone: those
  /// told right from wrong transcripts as well (BENCHMARKS.md) at no cost.
  bool ConfidenceFromPhoneLoop = false;
  /// Move the boundaries of Refinement's kinds to the largest spectral
  /// change near them (BoundaryRefinement.h).
  bool RefineBoundaries = true;
  BoundaryRefinementOptions Refinement;
};

struct ARTICULATESPEECH_EXPORT Alignment
{
  /// Phones (ARPAbet and SIL) tiling [0, audio duration].
  std::vector<PhonemeSegment> Phones;
  /// Words of the transcript, pauses left out.
  std::vector<PhonemeSegment> Words;
  /// Passes that followed the same phone sequence as the first.
  int UsablePasses = 0;
  /// Per frame, natural log: the forced path's acoustic score, each frame's
  /// relative to its best senone (ConfidenceFromPhoneLoop: minus the free
  /// phone loop's); 0: the transcript explains the audio as well as any
  /// phones do.
  double MatchScore = 0.0;
  /// The logistic of MatchScore, in (0, 1) (see above).
  double MatchFactor = 1.0;
  /// The forced path's own acoustic score per frame (natural log), whole
  /// and per spoken phone in order: what the alignment knows without the
  /// phone loop.
  double ForcedScore = 0.0;
  std::vector<double> PhoneScores;
  /// The recognizer's own cepstra of the audio as the first pass aligned it
  /// (resampled, padded with Padding seconds of silence on both sides):
  /// frames x PhoneAligner::GetCepstrumSize() values, row-major. What
  /// speaker adaptation trains on, so that the adapted model sees the
  /// features it will align.
  std::vector<float> Cepstra;
  /// Notes for the user (guessed pronunciations, dropped passes, poor match).
  std::vector<std::string> Warnings;
};

/**
 * A pocketsphinx decoder set up for forced alignment. Creating one loads the
 * acoustic model (about 0.1 s); reuse it for many utterances. Not thread
 * safe: one per thread.
 */
class ARTICULATESPEECH_EXPORT PhoneAligner
{
public:
  /// Throws std::runtime_error when the model cannot be loaded.
  explicit PhoneAligner(const AlignmentOptions& options = {});
  ~PhoneAligner();
  PhoneAligner(const PhoneAligner&) = delete;
  PhoneAligner& operator=(const PhoneAligner&) = delete;

  /**
   * Aligns audio (any sample rate; resampled to the model's) to the words.
   * Throws std::runtime_error when no path through the grammar fits (audio
   * and transcript do not match at all) or the audio is unusable (empty,
   * silence only).
   */
  Alignment Align(const AudioSignal& audio, const std::vector<WordPronunciation>& words);

  /// Phones without a transcript (-allphone mode), with their times.
  std::vector<PhonemeSegment> Recognize(const AudioSignal& audio);

  /// The values per frame of Alignment::Cepstra.
  int GetCepstrumSize() const;

  /// The model's frame shift and analysis window, seconds.
  double GetFrameShift() const;
  double GetWindowLength() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
} // namespace articulate

#endif
