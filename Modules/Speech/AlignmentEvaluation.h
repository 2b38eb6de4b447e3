/**
 * @file AlignmentEvaluation.h
 * @brief How far an alignment's phone boundaries are from a reference.
 *
 * The measure of forced aligners (TIMIT inter-annotator agreement, the
 * Montreal Forced Aligner's papers): the phones of both are matched in order
 * (an edit-distance alignment of the non-silence labels, so an extra or
 * missing phone costs only its own boundaries), and for each matched phone
 * the start, and the end where silence or an unmatched phone follows, is a
 * boundary whose error is the time difference.
 */
#ifndef AlignmentEvaluation_h
#define AlignmentEvaluation_h

#include "ArticulateSpeechModule.h"   // For export macro
#include "PhonemeSegmentFormats.h" // For PhonemeSegment

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATESPEECH_EXPORT BoundaryAccuracy
{
  int ReferencePhones = 0;
  int MatchedPhones = 0;
  int Boundaries = 0;
  double Within10ms = 0.0; ///< share of boundaries, 0-1
  double Within20ms = 0.0;
  double Within30ms = 0.0;
  double MeanError = 0.0; ///< seconds
  double MedianError = 0.0;
  double MaxError = 0.0;
  double MeanSignedError = 0.0; ///< hypothesis - reference: the bias
  std::vector<double> Errors;   ///< signed, one per boundary
  /// Per boundary, the kinds of the reference's phones on either side
  /// ("vowel>pause"; BoundaryKind), so that errors can be told by type.
  std::vector<std::string> Kinds;
};

/**
 * The kind of a phone for boundary statistics: "vowel", "stop", "fricative"
 * (affricates too), "nasal", "liquid" (liquids, glides, HH), "pause" or "other" (not in the inventory).
 */
ARTICULATESPEECH_EXPORT std::string BoundaryKind(const std::string& phone);

/// The boundaries of `all` whose kind is `kind` ("vowel>pause"), summarized.
ARTICULATESPEECH_EXPORT BoundaryAccuracy BoundariesOfKind(const BoundaryAccuracy& all, const std::string& kind);

ARTICULATESPEECH_EXPORT BoundaryAccuracy CompareBoundaries(
  const std::vector<PhonemeSegment>& reference, const std::vector<PhonemeSegment>& hypothesis);

/// Pools several comparisons (boundaries of all utterances together).
ARTICULATESPEECH_EXPORT BoundaryAccuracy PoolBoundaries(const std::vector<BoundaryAccuracy>& parts);
} // namespace articulate

#endif
