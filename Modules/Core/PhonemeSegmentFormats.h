/**
 * @file PhonemeSegmentFormats.h
 * @brief Plain C++ kernel of the phoneme segment file formats.
 *
 * Parsing and formatting of time-aligned phoneme (or word) segments, used by
 * vtkPhonemeSegmentReader and vtkPhonemeSegmentWriter and testable without a
 * pipeline. Formats (times in seconds unless noted):
 *
 * - TSV: `start end phoneme [confidence]`, tab or space separated, optional
 *   header row, `#` comments. Times are written in shortest round-trip form.
 * - TextGrid: Praat's text TextGrid, long or short form, UTF-8 or UTF-16
 *   (BE/LE, with byte order mark); interval tiers chosen by name, point tiers
 *   skipped.
 * - CTM: `utterance channel start duration label [confidence]`, `;;` comments.
 * - HTK .lab: `start end label ...` in integer units of 100 ns.
 * - Festival .lab (CMU ARCTIC): header up to a `#` line, then `end colour
 *   label` per line; a segment starts where the one before it ended (0 first).
 * - Sphinx: pocketsphinx's `-time yes` lines `label start end [posterior]`;
 *   times are 10 ms frame indices and a segment's end is the start of its last
 *   frame, so one frame (FrameShift) is added to each end when read, and taken
 *   off when written. Alternate-pronunciation suffixes `word(2)` are removed.
 *
 * Every error is a SegmentFormatError whose message is "FILE:LINE: reason".
 */
#ifndef PhonemeSegmentFormats_h
#define PhonemeSegmentFormats_h

#include "ArticulateCoreModule.h" // For export macro

#include <stdexcept> // For std::runtime_error
#include <string>    // For std::string
#include <vector>    // For std::vector

namespace articulate
{
/// One time-aligned segment. Confidence < 0 means "not given".
struct PhonemeSegment
{
  double Start = 0.0;
  double End = 0.0;
  std::string Label;
  double Confidence = -1.0;
  /// 1-based line of the source file it was read from (0 when not read).
  int Line = 0;
};

enum class SegmentFormat
{
  Unknown = 0,
  TSV,
  TextGrid,
  CTM,
  HTKLab,
  FestivalLab,
  Sphinx
};

/// "FILE:LINE: reason" (LINE left out when 0).
class ARTICULATECORE_EXPORT SegmentFormatError : public std::runtime_error
{
public:
  SegmentFormatError(const std::string& source, int line, const std::string& reason);
  const std::string& GetSource() const { return this->Source; }
  int GetLine() const { return this->Line; }
  const std::string& GetReason() const { return this->Reason; }

private:
  std::string Source;
  int Line;
  std::string Reason;
};

struct SegmentReadOptions
{
  /// TextGrid: the interval tier to read. Empty: the first interval tier whose
  /// name contains "phone" (any case), else the first interval tier.
  std::string TierName;
  /// Sphinx: seconds per recognizer frame.
  double FrameShift = 0.01;
};

struct SegmentWriteOptions
{
  /// TextGrid: tier name.
  std::string TierName = "phones";
  /// TextGrid: Praat's short text form instead of the long one.
  bool ShortTextGrid = false;
  /// TextGrid: write UTF-16 (big endian, with byte order mark), as Praat does
  /// for text that is not ASCII. UTF-8 otherwise.
  bool UTF16 = false;
  /// CTM: utterance id and channel.
  std::string Utterance = "utterance";
  std::string Channel = "1";
  /// Sphinx: seconds per recognizer frame.
  double FrameShift = 0.01;
};

/// Lower-case name ("tsv", "textgrid", "ctm", "htk", "festival", "sphinx").
ARTICULATECORE_EXPORT const char* SegmentFormatName(SegmentFormat format);
/// The format of a name as above (any case), Unknown otherwise.
ARTICULATECORE_EXPORT SegmentFormat SegmentFormatFromName(const std::string& name);

/**
 * Bytes of a text file as UTF-8: a UTF-16 (BE/LE) or UTF-8 byte order mark is
 * honoured, and UTF-16 without a mark is recognised by its zero bytes; the
 * result is checked to be valid UTF-8 (SegmentFormatError with the line of the
 * first bad byte otherwise).
 */
ARTICULATECORE_EXPORT std::string DecodeText(const std::string& bytes, const std::string& source);

/// Reads a whole file as bytes; SegmentFormatError when it cannot be opened.
ARTICULATECORE_EXPORT std::string ReadFileBytes(const std::string& fileName);

/// The format of a file from its extension, then from its content.
ARTICULATECORE_EXPORT SegmentFormat GuessSegmentFormat(
  const std::string& fileName, const std::string& text);

/// Names of the interval tiers of a TextGrid (decoded text).
ARTICULATECORE_EXPORT std::vector<std::string> ListTextGridTiers(
  const std::string& text, const std::string& source);

/**
 * Parses decoded text in the given format. Labels are returned as written
 * (blank labels as ""). The segments are checked by ValidateSegments; times
 * within its 1 ns tolerance are snapped, so that no segment starts before 0
 * or before the previous one ends, or ends before it starts.
 */
ARTICULATECORE_EXPORT std::vector<PhonemeSegment> ParseSegments(const std::string& text,
  SegmentFormat format, const std::string& source, const SegmentReadOptions& options = {});

/**
 * Reads a segment file: its bytes decoded (DecodeText), its format taken
 * from `format` or, when Unknown, guessed from the name and content (the
 * format used goes to *detected), parsed and checked (ParseSegments).
 */
ARTICULATECORE_EXPORT std::vector<PhonemeSegment> ReadSegmentFile(const std::string& fileName,
  SegmentFormat format = SegmentFormat::Unknown, const SegmentReadOptions& options = {},
  SegmentFormat* detected = nullptr);

/**
 * Throws std::runtime_error "SOURCE: reason" when `segments` is empty or a
 * segment lies outside [begin, end] (seconds, with `tolerance`): segments of
 * another recording, or in another time unit.
 */
ARTICULATECORE_EXPORT void CheckSegmentsWithin(const std::vector<PhonemeSegment>& segments, double begin, double end,
  const std::string& source, double tolerance = 0.05);

/**
 * Throws when a segment has a negative start, an end before its start, or
 * begins before the previous one ends (1 ns tolerance).
 */
ARTICULATECORE_EXPORT void ValidateSegments(
  const std::vector<PhonemeSegment>& segments, const std::string& source);

/**
 * Maps every label to the phoneme inventory (vtkPhonemeInventory::Normalize);
 * throws with the segment's line for a label it does not know, or, with
 * keepUnknown, leaves such a label as written (a reference tier's "PT" then
 * matches no phoneme and costs an evaluation only its own boundaries).
 */
ARTICULATECORE_EXPORT void NormalizePhonemeLabels(
  std::vector<PhonemeSegment>& segments, const std::string& source, bool keepUnknown = false);

/**
 * The file content (bytes) of segments in a format. TextGrid and Festival
 * fill gaps between segments with empty/SIL segments, since neither format
 * can leave a gap.
 */
ARTICULATECORE_EXPORT std::string FormatSegments(const std::vector<PhonemeSegment>& segments,
  SegmentFormat format, const SegmentWriteOptions& options = {});

/**
 * Segments moved by `offset` seconds and set in [0, total]: SIL fills the
 * time before, after and between them, and neighbouring SILs become one. For
 * segments of a part of a recording (speech between the beeps, a sentence
 * after the still second) placed in the whole.
 */
ARTICULATECORE_EXPORT std::vector<PhonemeSegment> PlaceSegments(
  const std::vector<PhonemeSegment>& segments, double offset, double total);

/// Shortest text that reads back as the same double.
ARTICULATECORE_EXPORT std::string FormatDouble(double value);
} // namespace articulate

#endif
