/**
 * @file SpeakerAdaptation.h
 * @brief Adapts pocketsphinx's acoustic model to the speaker of a corpus (MLLR, then MAP), from the corpus itself.
 *
 * Plain C++ kernel of vtkSpeakerAdaptation (thesis 8.4.2: the phoneme
 * segmentation is only as good as the acoustic model fits the speaker; a
 * corpus is one speaker reading 100+ sentences). Each iteration:
 * 1. aligns every utterance with the current model (PocketsphinxAligner.h),
 *    which chooses each word's pronunciation and where the pauses are;
 * 2. writes the recognizer's own cepstra of each utterance (the features the
 *    aligner sees, at its frame rate) and the aligned transcripts;
 * 3. runs sphinxtrain (Debian package `sphinxtrain`): `bw` collects the
 *    Baum-Welch counts, `mllr_solve` one global MLLR transform of the means,
 *    `mllr_transform` applies it; `bw` again over the transformed means, and
 *    `map_adapt` moves means, variances, mixture weights and transition
 *    matrices towards the speaker (MAP, with the MLLR-adapted model as the
 *    prior: MLLR moves every Gaussian with little data, MAP refines the ones
 *    the corpus covers);
 * 4. writes the adapted model folder.
 * It iterates while the average log-likelihood per frame that `bw` measures
 * under the model grows by at least MinimumGain, at most MaximumIterations
 * times; the model kept is the last one that gained.
 *
 * Debian's en-us model is phonetically tied (PTM) and ships its mixture
 * weights only as the decoder's 8-bit `sendump`: they are expanded into the
 * `mixture_weights` file that sphinxtrain reads (WriteMixtureWeightsFromSendump).
 * The adapted folder holds `mixture_weights` and no `sendump`, and pocketsphinx
 * reads it as it reads the original (AlignmentOptions::Model).
 */
#ifndef SpeakerAdaptation_h
#define SpeakerAdaptation_h

#include "ArticulateSpeechModule.h" // For export macro
#include "SpeechAudio.h"            // For AudioSignal

#include <functional> // For std::function
#include <string>     // For std::string
#include <vector>     // For std::vector

class vtkPronunciationDictionary;

namespace articulate
{
/// One utterance of the speaker: the audio of the speech and what is said.
struct ARTICULATESPEECH_EXPORT AdaptationUtterance
{
  std::string Id;
  AudioSignal Audio;
  std::string Text;
};

struct ARTICULATESPEECH_EXPORT SpeakerAdaptationOptions
{
  /// The model to adapt (a pocketsphinx acoustic model folder).
  std::string Model = "/usr/share/pocketsphinx/model/en-us/en-us";
  /// Where sphinxtrain's programs are (bw, mllr_solve, mllr_transform, map_adapt).
  std::string TrainerDirectory = "/usr/lib/sphinxtrain";
  /// Where pocketsphinx_mdef_convert is (Debian package `pocketsphinx`).
  std::string MdefConverter = "/usr/bin/pocketsphinx_mdef_convert";
  /// Recognizer frames per second, as the aligner runs (AlignmentOptions).
  int FrameRate = 200;
  /// At most this many align-and-adapt iterations. On the thesis corpus read
  /// by one espeak-ng voice (116 sentences) the boundaries within 20 ms went
  /// 73.4 -> 76.0 -> 76.3 -> 76.4 % over three (BENCHMARKS.md).
  int MaximumIterations = 2;
  /// An iteration that raises the log-likelihood per frame by less (natural
  /// log) is the last one (there: gains of 10.7, 2.0 and 1.0).
  double MinimumGain = 1.0;
  /// The global MLLR transform of the means before MAP.
  bool Mllr = true;
  /// MAP adaptation of the means, and of which of the other parameters.
  bool Map = true;
  bool MapVariances = true;
  bool MapMixtureWeights = true;
  bool MapTransitions = true;
};

/// One iteration: the log-likelihood per frame (natural log) of the corpus
/// under the model it started from, and under the model it made.
struct ARTICULATESPEECH_EXPORT AdaptationIteration
{
  double LogLikelihoodBefore = 0.0;
  double LogLikelihoodAfter = 0.0;
  long long Frames = 0;
  bool Kept = false;
};

struct ARTICULATESPEECH_EXPORT AdaptationResult
{
  std::vector<AdaptationIteration> Iterations;
  int Utterances = 0;
  /// Seconds of speech adapted to.
  double Seconds = 0.0;
  /// Utterances left out ("ID: reason"), and other notes.
  std::vector<std::string> Warnings;
};

/**
 * Adapts options.Model to the utterances and writes the adapted model into
 * the existing, empty folder `output` (and `adaptation.json` there: the
 * iterations). `progress` (may be empty) is called with 0..1. Throws
 * std::runtime_error when sphinxtrain is missing, when `output` is not an
 * empty folder, when neither Mllr nor Map is on, when no utterance can be
 * aligned, or when a tool fails (its last error line).
 */
ARTICULATESPEECH_EXPORT AdaptationResult AdaptSpeaker(const std::vector<AdaptationUtterance>& utterances,
  vtkPronunciationDictionary* dictionary, const std::string& output, const SpeakerAdaptationOptions& options = {},
  const std::function<void(double)>& progress = {});

/**
 * Expands pocketsphinx's 8-bit mixture weights (`sendump`: per feature
 * stream and codeword, one byte per senone, -log base 1.0001 shifted right
 * by `mixw_shift`) into a sphinxtrain `mixture_weights` file (senones x
 * streams x codewords, each senone's weights normalized). Throws
 * std::runtime_error naming the file on a read or write failure.
 */
ARTICULATESPEECH_EXPORT void WriteMixtureWeightsFromSendump(const std::string& sendump, const std::string& mixtureWeights);

/// Reads a sphinxtrain `mixture_weights` file (senones x streams x codewords, flattened).
ARTICULATESPEECH_EXPORT std::vector<float> ReadMixtureWeights(
  const std::string& fileName, int& senones, int& streams, int& codewords);

/// Writes cepstra (frames x size, row-major) as a Sphinx feature file (.mfc).
ARTICULATESPEECH_EXPORT void WriteSphinxFeatures(const std::string& fileName, const std::vector<float>& cepstra);

/// Reads adaptation.json's iterations (AdaptSpeaker's record of a model folder).
ARTICULATESPEECH_EXPORT std::vector<AdaptationIteration> ReadAdaptationRecord(const std::string& fileName);
} // namespace articulate

#endif
