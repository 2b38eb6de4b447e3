// Fuzz target: the phoneme segment formats (TSV, Praat TextGrid, CTM, HTK and
// Festival .lab, pocketsphinx), read as `articulate label --segments` and
// `align --reference` read them. The first byte chooses the format (or, as a
// user's file of unknown kind, the guess from name and content); the rest is
// the file. A file the reader accepts must hold valid segments and survive
// being written as TSV and read back unchanged.
#include "ArticulateFuzzing.h"

#include "PhonemeSegmentFormats.h"

#include <cmath>

using namespace articulate;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
    return 0;
  static const struct
  {
    SegmentFormat Format;
    const char* Name;
  } kinds[] = { { SegmentFormat::Unknown, "segments.txt" }, { SegmentFormat::Unknown, "segments.TextGrid" },
    { SegmentFormat::Unknown, "segments.lab" }, { SegmentFormat::TSV, "segments.tsv" },
    { SegmentFormat::TextGrid, "segments.TextGrid" }, { SegmentFormat::CTM, "segments.ctm" },
    { SegmentFormat::HTKLab, "segments.lab" }, { SegmentFormat::FestivalLab, "segments.lab" },
    { SegmentFormat::Sphinx, "segments.seg" } };
  const auto& kind = kinds[data[0] % (sizeof(kinds) / sizeof(kinds[0]))];
  const std::string file = fuzzing::InputFile(kind.Name, data + 1, size - 1);

  std::vector<PhonemeSegment> segments;
  if (!fuzzing::Accepted([&] { segments = ReadSegmentFile(file, kind.Format); }))
    return 0;
  for (const auto& s : segments)
  {
    if (!std::isfinite(s.Start) || !std::isfinite(s.End) || s.Start < 0 || s.End < s.Start ||
      s.Confidence > 1.0)
      fuzzing::Broken("an accepted segment is not valid: " + FormatDouble(s.Start) + " " + FormatDouble(s.End));
  }
  std::string text;
  if (!fuzzing::Accepted([&] { text = FormatSegments(segments, SegmentFormat::TSV); }))
    return 0; // labels TSV cannot hold (tabs, line breaks) are refused when written
  std::vector<PhonemeSegment> again;
  if (!fuzzing::Accepted([&] { again = ParseSegments(text, SegmentFormat::TSV, "round trip"); }))
    fuzzing::Broken("segments written as TSV do not read back:\n" + text);
  if (again.size() != segments.size())
    fuzzing::Broken("the TSV round trip changed the number of segments:\n" + text);
  for (std::size_t i = 0; i < again.size(); ++i)
  {
    if (again[i].Start != segments[i].Start || again[i].End != segments[i].End ||
      again[i].Label != segments[i].Label)
      fuzzing::Broken("the TSV round trip changed segment " + std::to_string(i) + ":\n" + text);
  }
  return 0;
}
