// Malformed segment files fail with "FILE:LINE: reason" and never crash.
#include "ArticulateTestCheck.h"

#include <cmath>
#include "PhonemeSegmentFormats.h"
#include "vtkNew.h"
#include "vtkPhonemeSegmentReader.h"
#include "vtkTable.h"

#include <fstream>

namespace
{
const char* const GoodTextGrid = "File type = \"ooTextFile\"\n"       // 1
                                 "Object class = \"TextGrid\"\n"      // 2
                                 "\n"                                 // 3
                                 "xmin = 0\n"                         // 4
                                 "xmax = 0.3\n"                       // 5
                                 "tiers? <exists>\n"                  // 6
                                 "size = 1\n"                         // 7
                                 "item []:\n"                         // 8
                                 "    item [1]:\n"                    // 9
                                 "        class = \"IntervalTier\"\n" // 10
                                 "        name = \"phones\"\n"        // 11
                                 "        xmin = 0\n"                 // 12
                                 "        xmax = 0.3\n"               // 13
                                 "        intervals: size = 2\n"      // 14
                                 "        intervals [1]:\n"           // 15
                                 "            xmin = 0\n"             // 16
                                 "            xmax = 0.1\n"           // 17
                                 "            text = \"M\"\n"         // 18
                                 "        intervals [2]:\n"           // 19
                                 "            xmin = 0.1\n"           // 20
                                 "            xmax = 0.3\n"           // 21
                                 "            text = \"AA1\"\n";      // 22

std::string Replace(std::string s, const std::string& from, const std::string& to)
{
  const std::size_t at = s.find(from);
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// Writes bytes to a file, reads it; returns the reader's error message.
std::string ReadError(const std::string& name, const std::string& bytes)
{
  const std::string path = articulate_test::Output(name);
  {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
  }
  vtkNew<vtkPhonemeSegmentReader> reader;
  reader->SetFileName(path.c_str());
  reader->GlobalWarningDisplayOff();
  reader->Update();
  return reader->GetErrorMessage();
}

int ExpectError(const std::string& name, const std::string& bytes, const std::string& expected)
{
  int failures = 0;
  const std::string error = ReadError(name, bytes);
  ARTICULATE_CHECK(failures, error.find(name + ":" + expected) != std::string::npos,
    name << ": got '" << error << "', expected '" << name << ":" << expected << "'");
  return failures;
}
} // namespace

int TestPhonemeSegmentMalformed(int, char*[])
{
  int failures = 0;
  ARTICULATE_CHECK(failures, ReadError("good.TextGrid", GoodTextGrid).empty(), "the good file reads");

  // TextGrid: truncated, overlapping, negative, reversed, unknown phoneme,
  // wrong encoding, not a number.
  const std::string tg = GoodTextGrid;
  failures += ExpectError("truncated.TextGrid", tg.substr(0, tg.find("            text = \"AA1\"")),
    "22: file ends where interval text was expected");
  failures += ExpectError("overlap.TextGrid", Replace(tg, "xmin = 0.1", "xmin = 0.05"),
    "20: segment starting at 0.05 overlaps the one before it (ends at 0.1)");
  failures += ExpectError("negative.TextGrid", Replace(Replace(tg, "xmin = 0\n", "xmin = -1\n"),
    "            xmin = 0\n", "            xmin = -0.2\n"), "16: negative start time -0.2");
  failures += ExpectError("reversed.TextGrid", Replace(tg, "xmax = 0.1", "xmax = -0.01"),
    "16: segment ends (-0.01) before it starts (0)");
  failures += ExpectError("unknown.TextGrid", Replace(tg, "\"AA1\"", "\"XQ\""),
    "20: unknown phoneme 'XQ'");
  failures += ExpectError("latin1.TextGrid", Replace(tg, "\"M\"", "\"\xE9\""),
    "18: invalid UTF-8 byte");
  failures += ExpectError("notanumber.TextGrid", Replace(tg, "xmax = 0.1", "xmax = 0.1x"),
    "17: '0.1x' is not a number");
  failures += ExpectError("unclosed.TextGrid", Replace(tg, "\"AA1\"", "\"AA1"),
    "22: string not closed");
  failures += ExpectError("counts.TextGrid", Replace(tg, "size = 2", "size = 1.5"),
    "14: bad number of intervals");
  failures += ExpectError("notgrid.TextGrid", Replace(tg, "\"TextGrid\"", "\"Pitch\""),
    "2: a Praat 'Pitch', not a TextGrid");
  // A declared size smaller than the intervals that follow (silently cut once).
  failures += ExpectError("undersized.TextGrid", Replace(tg, "intervals: size = 2", "intervals: size = 1"),
    "20: more than the TextGrid declares");
  // UTF-16 with an odd byte count (cut in the middle of a character).
  failures += ExpectError("odd-utf16.TextGrid", std::string("\xFE\xFF\x00", 3),
    " UTF-16 text with an odd number of bytes");

  // Line formats.
  failures += ExpectError("truncated.tsv", "start\tend\tphoneme\n0\t0.1\tM\n0.1\t0.2\n",
    "3: no phoneme after the times");
  failures += ExpectError("overlap.tsv", "0 0.1 M\n0.08 0.2 AA\n", "2: segment starting at 0.08 overlaps");
  failures += ExpectError("negative.tsv", "-0.5 0.1 M\n", "1: negative start time -0.5");
  failures += ExpectError("unknown.tsv", "0 0.1 M\n0.1 0.2 ZZ9\n", "2: unknown phoneme 'ZZ9'");
  failures += ExpectError("latin1.tsv", "0 0.1 M\n0.1 0.2 \xC0\n", "2: invalid UTF-8 byte");
  failures += ExpectError("truncated.ctm", "utt 1 0.0 0.1 M\nutt 1 0.1\n", "2: expected 'utterance channel start duration label'");
  failures += ExpectError("negative.ctm", "utt 1 0.0 -0.1 M\n", "1: negative duration -0.1");
  failures += ExpectError("confidence.tsv", "start\tend\tphoneme\tconfidence\n0\t0.1\tAA\t2.5\n",
    "2: confidence 2.5 is not between 0 and 1");
  failures += ExpectError("confidence.ctm", "utt 1 0.0 0.1 M -0.2\n", "1: confidence -0.2 is not between 0 and 1");
  failures += ExpectError("truncated.seg", "M 0.000 0.090 1.0\nAA 0.100\n", "2: expected 'label start end [posterior]'");
  failures += ExpectError("htk-float.htk.lab", "0 1000000 M\n1000000 2.5e6 AA\n",
    "2: HTK times must be integers");
  failures += ExpectError("reversed.festival.lab", "#\n0.3 125 M\n0.2 125 AA\n",
    "3: segment ends (0.2) before it starts (0.3)");
  {
    vtkNew<vtkPhonemeSegmentReader> reader;
    reader->GlobalWarningDisplayOff();
    reader->SetFileName(articulate_test::Output("no-such-file.tsv").c_str());
    reader->Update();
    ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("no-such-file.tsv: cannot open the file") != std::string::npos,
      reader->GetErrorMessage());
  }

  // Every truncation of a valid TextGrid, in both forms and encodings, either
  // reads or fails with a located message; none crashes or loops.
  const std::vector<articulate::PhonemeSegment> segments = { { 0.0, 0.1, "M" },
    { 0.1, 0.25, "AA" }, { 0.25, 0.4, "SIL" } };
  for (bool shortForm : { false, true })
  {
    for (bool utf16 : { false, true })
    {
      articulate::SegmentWriteOptions options;
      options.ShortTextGrid = shortForm;
      options.UTF16 = utf16;
      const std::string bytes =
        articulate::FormatSegments(segments, articulate::SegmentFormat::TextGrid, options);
      int readWhole = 0;
      for (std::size_t n = 0; n <= bytes.size(); ++n)
      {
        try
        {
          const auto got = articulate::ParseSegments(
            articulate::DecodeText(bytes.substr(0, n), "cut.TextGrid"),
            articulate::SegmentFormat::TextGrid, "cut.TextGrid");
          readWhole += got.size() == segments.size();
        }
        catch (const articulate::SegmentFormatError& e)
        {
          ARTICULATE_CHECK(failures, std::string(e.what()).compare(0, 13, "cut.TextGrid:") == 0, e.what());
        }
      }
      // Only cuts within the final white space read the whole grid.
      ARTICULATE_CHECK(failures, readWhole >= 1 && readWhole <= 4,
        "short " << shortForm << " utf16 " << utf16 << ": " << readWhole);
    }
  }
  // Segments outside the recording (another recording's, or milliseconds), or none.
  for (const auto& [segments, expected] : std::vector<std::pair<std::vector<articulate::PhonemeSegment>, std::string>>{
         { { { 0.0, 500.0, "AA" } }, "segment 1 (AA, 0-500 s) lies outside the recording (0-4.2 s)" },
         { {}, "holds no segment" } })
  {
    try
    {
      articulate::CheckSegmentsWithin(segments, 0.0, 4.2, "wide.tsv");
      ARTICULATE_CHECK(failures, false, "accepted: " << expected);
    }
    catch (const std::runtime_error& e)
    {
      ARTICULATE_CHECK(failures, std::string(e.what()).find("wide.tsv: " + expected) != std::string::npos, e.what());
    }
  }
  articulate::CheckSegmentsWithin({ { 0.0, 4.22, "AA" } }, 0.0, 4.2, "edge.tsv"); // within the tolerance

  // praatio writes an interval starting at -0: it is 0 (not "-0" in the TSV).
  {
    const auto read = articulate::ParseSegments("-0 0.1 M\n0.1 0.2 AA\n", articulate::SegmentFormat::TSV, "negative-zero.tsv");
    ARTICULATE_CHECK(failures, read.size() == 2 && read[0].Start == 0.0 && !std::signbit(read[0].Start) &&
        articulate::FormatSegments(read, articulate::SegmentFormat::TSV).find("-0") == std::string::npos,
      "-0 reads as 0");
  }
  // A label with a line break (a TextGrid's may) cannot be written to a line format.
  {
    const std::vector<articulate::PhonemeSegment> broken = { { 0.0, 0.1, "m\nx" } };
    for (auto format : { articulate::SegmentFormat::TSV, articulate::SegmentFormat::CTM })
    {
      try
      {
        articulate::FormatSegments(broken, format);
        ARTICULATE_CHECK(failures, false, "a label with a line break written to a line format");
      }
      catch (const std::runtime_error& e)
      {
        ARTICULATE_CHECK(failures, std::string(e.what()).find("segment 1 holds a line break") != std::string::npos, e.what());
      }
    }
    ARTICULATE_CHECK(failures,
      articulate::FormatSegments(broken, articulate::SegmentFormat::TextGrid).find("\"m\nx\"") != std::string::npos,
      "a TextGrid keeps it");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
