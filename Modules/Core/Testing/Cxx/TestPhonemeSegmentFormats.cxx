// Round trips of phoneme segment tables through every file format, with the
// pipeline classes vtkPhonemeSegmentWriter -> vtkPhonemeSegmentReader.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPhonemeSegmentReader.h"
#include "vtkPhonemeSegmentWriter.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cstdio>
#include <vector>

namespace
{
using articulate::PhonemeSegment;

// A sentence-like sequence: contiguous, starting at 0, awkward binary fractions.
std::vector<PhonemeSegment> Sentence(double quantum)
{
  const char* labels[] = { "SIL", "DH", "AH", "K", "AE", "T", "S", "AE", "T", "SIL" };
  std::vector<PhonemeSegment> segments;
  double t = 0.0;
  int k = 0;
  for (const char* label : labels)
  {
    PhonemeSegment s;
    s.Start = t;
    // Durations of 30-130 ms, on the format's time grid when it has one.
    double d = 0.03 + 0.0137 * ((k * 7) % 8) + 1.0 / 3.0 * 0.01;
    if (quantum > 0)
    {
      d = std::round(d / quantum) * quantum;
    }
    t += d;
    s.End = t;
    if (quantum > 0)
    {
      s.End = std::round(s.End / quantum) * quantum;
      t = s.End;
    }
    s.Label = label;
    segments.push_back(s);
    ++k;
  }
  return segments;
}

int Compare(const std::vector<PhonemeSegment>& expected, vtkTable* table, double tolerance,
  const std::string& what)
{
  int failures = 0;
  std::vector<PhonemeSegment> got;
  try
  {
    got = articulate::TableToSegments(table);
  }
  catch (const std::exception& e)
  {
    std::cerr << what << ": " << e.what() << "\n";
    return 1;
  }
  ARTICULATE_CHECK(failures, got.size() == expected.size(), what << ": " << got.size() << " rows");
  for (std::size_t i = 0; i < std::min(got.size(), expected.size()); ++i)
  {
    ARTICULATE_CHECK(failures, std::abs(got[i].Start - expected[i].Start) <= tolerance,
      what << " row " << i << " start " << got[i].Start << " vs " << expected[i].Start);
    ARTICULATE_CHECK(failures, std::abs(got[i].End - expected[i].End) <= tolerance,
      what << " row " << i << " end " << got[i].End << " vs " << expected[i].End);
    ARTICULATE_CHECK(failures, got[i].Label == expected[i].Label,
      what << " row " << i << " '" << got[i].Label << "' vs '" << expected[i].Label << "'");
  }
  return failures;
}

int RoundTrip(const std::vector<PhonemeSegment>& segments, const std::string& fileName,
  int format, double tolerance, bool shortTextGrid = false, bool utf16 = false)
{
  vtkNew<vtkTable> table;
  articulate::SegmentsToTable(segments, table);
  const std::string path = articulate_test::Output(fileName);
  std::remove(path.c_str());
  vtkNew<vtkPhonemeSegmentWriter> writer;
  writer->SetInputData(table);
  writer->SetFileName(path.c_str());
  writer->SetFormat(format);
  writer->SetShortTextGrid(shortTextGrid);
  writer->SetUTF16(utf16);
  writer->Write();
  int failures = 0;
  ARTICULATE_CHECK(failures, std::string(writer->GetErrorMessage()).empty(), writer->GetErrorMessage());
  vtkNew<vtkPhonemeSegmentReader> reader;
  reader->SetFileName(path.c_str()); // format found from name and content
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).empty(), reader->GetErrorMessage());
  const int expectedFormat = format ? format : vtkPhonemeSegmentReader::TSV;
  ARTICULATE_CHECK(failures, reader->GetDetectedFormat() == expectedFormat,
    fileName << " detected as " << reader->GetDetectedFormat());
  failures += Compare(segments, reader->GetOutput(), tolerance, fileName);
  return failures;
}
} // namespace

int TestPhonemeSegmentFormats(int, char*[])
{
  int failures = 0;
  using R = vtkPhonemeSegmentReader;
  const auto free = Sentence(0.0);
  // Formats that write shortest round-trip decimals give the same doubles back.
  failures += RoundTrip(free, "roundtrip.tsv", R::AUTOMATIC, 0.0);
  failures += RoundTrip(free, "roundtrip-long.TextGrid", R::TEXTGRID, 0.0);
  failures += RoundTrip(free, "roundtrip-short.TextGrid", R::TEXTGRID, 0.0, true);
  failures += RoundTrip(free, "roundtrip-utf16.TextGrid", R::TEXTGRID, 0.0, false, true);
  failures += RoundTrip(free, "roundtrip-utf16-short.TextGrid", R::TEXTGRID, 0.0, true, true);
  failures += RoundTrip(free, "roundtrip.festival.lab", R::FESTIVAL_LAB, 0.0);
  // CTM stores durations: end = start + duration, exact to rounding.
  failures += RoundTrip(free, "roundtrip.ctm", R::CTM, 1e-12);
  // HTK stores 100 ns units, Sphinx 10 ms frames: exact on their grids.
  failures += RoundTrip(Sentence(1e-7), "roundtrip.htk.lab", R::HTK_LAB, 1e-12);
  failures += RoundTrip(Sentence(0.01), "roundtrip.seg", R::SPHINX, 1e-9);

  // Confidence survives TSV, CTM and Sphinx.
  {
    auto segments = Sentence(0.01);
    for (std::size_t i = 0; i < segments.size(); ++i)
    {
      segments[i].Confidence = 0.5 + 0.05 * static_cast<double>(i);
    }
    for (auto format : { articulate::SegmentFormat::TSV, articulate::SegmentFormat::CTM,
           articulate::SegmentFormat::Sphinx })
    {
      const std::string text = articulate::FormatSegments(segments, format);
      const auto back = articulate::ParseSegments(text, format, "memory");
      ARTICULATE_CHECK(failures, back.size() == segments.size(), articulate::SegmentFormatName(format));
      for (std::size_t i = 0; i < std::min(back.size(), segments.size()); ++i)
      {
        ARTICULATE_CHECK(failures, std::abs(back[i].Confidence - segments[i].Confidence) < 1e-6,
          articulate::SegmentFormatName(format) << " row " << i);
      }
    }
  }

  // Formats that cannot leave gaps fill them: a TextGrid gains an empty
  // (SIL) interval, Festival a SIL segment; TSV keeps the gap.
  {
    std::vector<PhonemeSegment> gapped = { { 0.5, 0.6, "M" }, { 0.8, 1.0, "AA" } };
    const auto tg = articulate::ParseSegments(
      articulate::FormatSegments(gapped, articulate::SegmentFormat::TextGrid),
      articulate::SegmentFormat::TextGrid, "memory");
    ARTICULATE_CHECK(failures, tg.size() == 4 && tg[0].Label.empty() && tg[0].Start == 0.0 &&
        tg[2].Start == 0.6 && tg[2].End == 0.8 && tg[3].Label == "AA", tg.size() << " intervals");
    const auto fest = articulate::ParseSegments(
      articulate::FormatSegments(gapped, articulate::SegmentFormat::FestivalLab),
      articulate::SegmentFormat::FestivalLab, "memory");
    ARTICULATE_CHECK(failures, fest.size() == 4 && fest[1].Label == "M" && fest[2].Label == "SIL" &&
        fest[3].Start == 0.8, fest.size() << " segments");
    const auto tsv = articulate::ParseSegments(
      articulate::FormatSegments(gapped, articulate::SegmentFormat::TSV),
      articulate::SegmentFormat::TSV, "memory");
    ARTICULATE_CHECK(failures, tsv.size() == 2 && tsv[1].Start == 0.8, tsv.size());
  }

  // A part placed in the whole: SIL before, between and after, SILs merged.
  {
    const std::vector<PhonemeSegment> part = { { 0.0, 0.1, "M" }, { 0.1, 0.2, "SIL" }, { 0.25, 0.3, "AA" } };
    const auto placed = articulate::PlaceSegments(part, 1.0, 2.0);
    ARTICULATE_CHECK(failures, placed.size() == 5 && placed[0].Label == "SIL" && placed[0].End == 1.0 &&
        placed[1].Label == "M" && placed[2].Label == "SIL" && std::abs(placed[2].End - 1.25) < 1e-12 &&
        placed[3].Label == "AA" && placed[4].Label == "SIL" && placed[4].End == 2.0,
      placed.size() << " placed segments");
  }

  // pocketsphinx `-time yes` output as it prints it: ends are the start of the
  // last 10 ms frame, alternate pronunciations carry "(2)".
  {
    const std::string text = "<s> 0.000 0.090 0.999900\nthe(2) 0.100 0.210 0.871000\n"
                             "cat 0.220 0.550 0.650000\n</s> 0.560 0.700 1.000000\n";
    const auto words = articulate::ParseSegments(text, articulate::SegmentFormat::Sphinx, "memory");
    ARTICULATE_CHECK(failures, words.size() == 4 && words[1].Label == "the" &&
        std::abs(words[0].End - 0.1) < 1e-12 && std::abs(words[1].End - words[2].Start) < 1e-12 &&
        std::abs(words[2].Confidence - 0.65) < 1e-12, "sphinx word times");
    ARTICULATE_CHECK(failures,
      articulate::GuessSegmentFormat("out.txt", text) == articulate::SegmentFormat::Sphinx, "guess");
  }

  // CMU ARCTIC label files as distributed (Festival style, lower-case, pau).
  {
    const std::string arctic = "separator ;\nnfields 1\n#\n    0.17500 125 pau\n    0.24000 125 ao\n"
                               "    0.31000 125 th\n    0.42000 125 er\n";
    vtkNew<vtkTable> table;
    auto segments = articulate::ParseSegments(
      arctic, articulate::GuessSegmentFormat("arctic_a0001.lab", arctic), "arctic_a0001.lab");
    articulate::NormalizePhonemeLabels(segments, "arctic_a0001.lab");
    ARTICULATE_CHECK(failures, segments.size() == 4 && segments[0].Label == "SIL" &&
        segments[1].Label == "AO" && segments[1].Start == 0.175 && segments[3].End == 0.42,
      "arctic");
  }

  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
