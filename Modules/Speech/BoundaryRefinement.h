/**
 * @file BoundaryRefinement.h
 * @brief Moves the aligner's phone boundaries to where the spectrum changes most (thesis 8.4.2's segmentation, refined).
 *
 * A 3-state phone HMM places a boundary where the likelihoods of two phones'
 * states cross, which at gradual transitions (a vowel into L or R, a final
 * vowel into silence) is tens of milliseconds from where a labeller puts it.
 * Each boundary between two segments is moved, within +-Search seconds and
 * without making a segment shorter than MinimumDuration, to the frame that
 * maximizes the distance between the mean cepstra of the Window seconds on
 * either side (the spectral change), penalized by Prior times the distance
 * moved (in frames, so that flat stretches keep the aligner's choice). Only
 * the boundary kinds listed (AlignmentEvaluation.h's BoundaryKind,
 * "vowel>liquid") are moved; none listed: all. Not wrapped: a plain kernel
 * of PhoneAligner.
 */
#ifndef BoundaryRefinement_h
#define BoundaryRefinement_h

#include "ArticulateSpeechModule.h" // For export macro
#include "PhonemeSegmentFormats.h"  // For PhonemeSegment

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATESPEECH_EXPORT BoundaryRefinementOptions
{
  /// Seconds of features averaged on each side of a candidate boundary.
  double Window = 0.03;
  /// Seconds a boundary may move either way.
  double Search = 0.03;
  /// No segment is made shorter than this, seconds (-1: three frames, what
  /// the HMM's three states allow).
  double MinimumDuration = -1.0;
  /// A segment this short or shorter is collapsed (the HMM's 3-frame
  /// minimum, where the pronunciation did not fit): its boundary with the
  /// longer neighbour is searched up to CollapsedSearch seconds into that
  /// neighbour, whatever the kinds. -1: three frames; 0: off. It brought the
  /// phones at the minimum from 5.8 % to 2.0 % (espeak-ng) and 5.9 % to
  /// 4.8 % (real; the references: 0.6 and 0.4 %) with the boundaries within
  /// 20 ms -0.2 and +0.0 points (BENCHMARKS.md): the boundaries are no
  /// better, but more phones last long enough to get a frame of their own.
  double CollapsedDuration = -1.0;
  double CollapsedSearch = 0.04;
  /// Duration priors (0: off): a collapsed segment and its two neighbours
  /// are re-placed together, their two boundaries searched within
  /// +-DurationSearch seconds, maximizing the spectral change at both minus
  /// DurationPrior times the sum of z^2 / 2 over the three phones'
  /// log-durations. Each phone's expected log-duration is the median of the
  /// utterance's uncollapsed phones of its label (of its class, vowel,
  /// stop..., where the label has fewer than DurationSamples; of all
  /// phones where the class has fewer), its spread the phones' median
  /// absolute deviation from those (at least 0.25). Where on, it replaces the
  /// CollapsedSearch. The priors come from the utterance itself: the
  /// speaker's rate, no table of another speaker's durations. Off by
  /// default: at weights 0.25-4 and searches of 40 and 80 ms it moved the
  /// boundaries within 20 ms by -1.0 to +0.6 points on espeak-ng's speech
  /// and -1.4 to -0.7 on the real recordings, while the phones at the
  /// minimum fell to 1.6 and 2.2 % at weight 4 (BENCHMARKS.md): a phone
  /// collapses where its pronunciation does not fit, and lengthening it
  /// does not place its boundaries better.
  double DurationPrior = 0.0;
  double DurationSearch = 0.06;
  int DurationSamples = 3;
  /// Boundaries between a pause and a voiced phone placed where the voice
  /// stops or starts: of the kinds listed ("vowel>pause", "pause>vowel";
  /// empty: none), the frame within +-VoicingSearch seconds that best splits
  /// the periodicity (SpeechAudio.h) into a part above VoicingThreshold on
  /// the phone's side and a part below it on the pause's side. Needs the
  /// periodicity given to RefineBoundaries. None by default: listing the
  /// vowels', liquids' and nasals' boundaries with pauses took the
  /// boundaries within 20 ms from 83.0 to 82.2-82.8 % on espeak-ng's speech
  /// and from 81.0 to 78.8-79.9 % on the real recordings, at searches of
  /// 30-80 ms, thresholds 0.4-0.6 and windows of 15 and 30 ms (BENCHMARKS.md):
  /// the labellers end a final vowel before its voice fades out.
  std::vector<std::string> VoicingKinds;
  double VoicingSearch = 0.05;
  double VoicingThreshold = 0.5;
  /// Seconds of audio whose periodicity is measured at each frame.
  double VoicingWindow = 0.03;
  /// Penalty per frame moved, in units of the cepstral distance.
  double Prior = 0.0;
  /// The boundary kinds to refine; empty: every kind. By default those
  /// between vowels and liquids or glides, the only kinds the refinement
  /// improved on both espeak-ng's speech and the real recordings (+10
  /// points each; every kind refined lost 10 points on the real ones:
  /// BENCHMARKS.md).
  std::vector<std::string> Kinds = { "vowel>liquid", "liquid>vowel" };
};

/**
 * Refines the boundaries of `segments` (tiling the audio) from `cepstra`:
 * frames x `size` values, frame f centred at firstCentre + f * shift seconds
 * of the segments' time; `periodicity` (one value per frame, or empty) for
 * the VoicingKinds.
 */
ARTICULATESPEECH_EXPORT void RefineBoundaries(std::vector<PhonemeSegment>& segments, const std::vector<float>& cepstra,
  int size, double firstCentre, double shift, const BoundaryRefinementOptions& options = {},
  const std::vector<float>& periodicity = {});
} // namespace articulate

#endif
