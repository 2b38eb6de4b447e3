/**
 * @file MouthCues.h
 * @brief Mouth cues for 2D animators: phoneme segments as Rhubarb Lip Sync's mouth shapes A-H and X, in its TSV and JSON layouts.
 *
 * Rhubarb Lip Sync (D. Wolf) drives a cartoon mouth of nine drawings; tools
 * that read its output (After Effects, Moho, OpenToonz, Spine, Godot and
 * Unity importers) read ours. Its shapes, and the phonemes (ARPAbet, the CMU
 * 39) we give each, following its documentation of what each shape is for:
 *
 * | shape | mouth | phonemes |
 * |---|---|---|
 * | A | closed, lips pressed | P B M |
 * | B | slightly open, teeth clenched | K G NG S Z T D N TH DH SH ZH CH JH HH Y IY IH |
 * | C | open | EH AE AH EY AY |
 * | D | wide open | AA AW |
 * | E | slightly rounded | AO ER R OY UH |
 * | F | puckered | UW OW W |
 * | G | upper teeth on the lower lip | F V |
 * | H | tongue raised (long L) | L |
 * | X | rest | SIL, PIT, pauses, anything else |
 *
 * Consecutive segments of one shape make one cue; the cues cover 0 to the
 * duration without gaps (a gap is rest, X). TSV: one line per cue,
 * `start<TAB>shape`, and a last line at the end with X, as Rhubarb writes;
 * JSON: `{"metadata": {"soundFile", "duration"}, "mouthCues": [{"start",
 * "end", "value"}]}`, times to the centisecond as Rhubarb gives them. Both
 * read back (ours and Rhubarb's files). Not wrapped: a plain C++ helper of
 * Export.
 */
#ifndef MouthCues_h
#define MouthCues_h

#include "ArticulateExportModule.h" // For export macro
#include "PhonemeSegmentFormats.h" // For PhonemeSegment

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
namespace cues
{
/// Rhubarb's shape of an ARPAbet phoneme (any case, stress digits ignored).
ARTICULATEEXPORT_EXPORT char ShapeOf(const std::string& phoneme);

struct ARTICULATEEXPORT_EXPORT MouthCue
{
  double Start = 0.0;
  double End = 0.0;
  char Shape = 'X';
};

/**
 * The cues of `segments` over [0, duration] (duration 0: the last
 * segment's end); cues shorter than `shortest` seconds are merged into the
 * one before (Rhubarb's animators hold a drawing at least a frame or two).
 */
ARTICULATEEXPORT_EXPORT std::vector<MouthCue> CuesOf(
  const std::vector<PhonemeSegment>& segments, double duration, double shortest = 0.0);

ARTICULATEEXPORT_EXPORT std::string ToTSV(const std::vector<MouthCue>& cues);
ARTICULATEEXPORT_EXPORT std::string ToJSON(
  const std::vector<MouthCue>& cues, const std::string& soundFile, double duration);

/// Reads either layout (by content); std::runtime_error "SOURCE: reason".
ARTICULATEEXPORT_EXPORT std::vector<MouthCue> Parse(const std::string& text, const std::string& source);
} // namespace cues
} // namespace articulate

#endif
