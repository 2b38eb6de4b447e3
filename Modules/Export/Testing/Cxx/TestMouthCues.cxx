// Mouth cues: the shapes of Rhubarb Lip Sync's documentation for each kind
// of phoneme; segments become cues that cover the utterance without gaps
// (gaps and pauses rest, X), one cue per run of a shape; short cues join the
// one before; both layouts round-trip through the writer and the reader,
// and files in Rhubarb's own layout (its README's example) read; broken
// files are refused with the line.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "MouthCues.h"
#include "PhonemeSegmentTable.h"
#include "vtkMouthCueReader.h"
#include "vtkMouthCueWriter.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"

#include <fstream>

namespace
{
using namespace articulate;

bool Refused(const std::string& text)
{
  try
  {
    cues::Parse(text, "cues.tsv");
  }
  catch (const std::runtime_error&)
  {
    return true;
  }
  return false;
}
} // namespace

int TestMouthCues(int, char*[])
{
  int failures = 0;
  const std::pair<const char*, char> shapes[] = { { "P", 'A' }, { "m", 'A' }, { "T", 'B' }, { "IY1", 'B' },
    { "AE", 'C' }, { "AA2", 'D' }, { "ER", 'E' }, { "UW", 'F' }, { "W", 'F' }, { "F", 'G' }, { "V", 'G' },
    { "L", 'H' }, { "SIL", 'X' }, { "PIT", 'X' }, { "", 'X' } };
  for (const auto& s : shapes)
  {
    ARTICULATE_CHECK(failures, cues::ShapeOf(s.first) == s.second, s.first << " -> " << cues::ShapeOf(s.first));
  }

  // "No time": SIL N OW T AY M SIL, with a gap between T and AY.
  const std::vector<PhonemeSegment> segments{ { 0.0, 0.30, "SIL" }, { 0.30, 0.36, "N" }, { 0.36, 0.52, "OW" },
    { 0.52, 0.60, "T" }, { 0.65, 0.80, "AY" }, { 0.80, 0.87, "M" }, { 0.87, 0.88, "B" }, { 0.88, 1.20, "SIL" } };
  const std::vector<cues::MouthCue> all = cues::CuesOf(segments, 1.5);
  const std::string expected = "XBFBXCAX";
  std::string got;
  for (const auto& cue : all)
  {
    got += cue.Shape;
  }
  ARTICULATE_CHECK(failures, got == expected, "cues " << got << " (expected " << expected << ")");
  bool covered = !all.empty() && all.front().Start == 0.0 && all.back().End == 1.5;
  for (std::size_t i = 1; i < all.size(); ++i)
  {
    covered = covered && all[i].Start == all[i - 1].End;
  }
  ARTICULATE_CHECK(failures, covered, "the cues cover 0 to the duration without gaps");
  ARTICULATE_CHECK(failures, all.size() > 6 && all[6].Start == 0.80 && all[6].End == 0.88, "M and B are one closure");
  // At 25 fps the 0.05 s gap (X) before AY is never seen: it joins T's B.
  const std::vector<cues::MouthCue> held = cues::CuesOf(segments, 1.5, 0.06);
  got.clear();
  for (const auto& cue : held)
  {
    got += cue.Shape;
  }
  ARTICULATE_CHECK(failures, got == "XBFBCAX", "short cues join the one before: " << got);

  // Writer and reader, both layouts.
  vtkNew<vtkTable> table;
  SegmentsToTable(segments, table);
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(table);
  for (const std::string name : { "TestMouthCues.tsv", "TestMouthCues.json" })
  {
    vtkNew<vtkMouthCueWriter> writer;
    writer->SetInputConnection(source->GetOutputPort());
    writer->SetFileName(articulate_test::Output(name).c_str());
    writer->SetSoundFile("audio.wav");
    writer->SetDuration(1.5);
    writer->SetShortestCue(0.0);
    ARTICULATE_CHECK(failures, writer->Write() && writer->GetNumberOfCues() == 8, writer->GetErrorMessage());
    vtkNew<vtkMouthCueReader> reader;
    reader->SetFileName(articulate_test::Output(name).c_str());
    reader->Update();
    vtkTable* back = reader->GetOutput();
    bool same = back->GetNumberOfRows() == static_cast<vtkIdType>(all.size());
    for (vtkIdType r = 0; same && r < back->GetNumberOfRows(); ++r)
    {
      same = std::abs(back->GetValueByName(r, names::Start).ToDouble() - all[r].Start) < 0.005 &&
        std::abs(back->GetValueByName(r, names::End).ToDouble() - all[r].End) < 0.005 &&
        back->GetValueByName(r, names::MouthShape).ToString() == std::string(1, all[r].Shape);
    }
    ARTICULATE_CHECK(failures, same, name << " reads back as written");
  }
  std::ifstream json(articulate_test::Output("TestMouthCues.json"));
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  ARTICULATE_CHECK(failures, text.find("\"soundFile\": \"audio.wav\"") != std::string::npos &&
      text.find("\"duration\": 1.50") != std::string::npos &&
      text.find("{ \"start\": 0.80, \"end\": 0.88, \"value\": \"A\" }") != std::string::npos,
    "Rhubarb's JSON layout");

  // Rhubarb's own files (the example of its README).
  const std::string rhubarbJSON = "{\n  \"metadata\": {\n    \"soundFile\": \"C:\\\\Users\\\\Daniel\\\\abc.wav\",\n"
                                  "    \"duration\": 2.45\n  },\n  \"mouthCues\": [\n"
                                  "    { \"start\": 0.00, \"end\": 0.05, \"value\": \"X\" },\n"
                                  "    { \"start\": 0.05, \"end\": 0.27, \"value\": \"D\" },\n"
                                  "    { \"start\": 0.27, \"end\": 0.31, \"value\": \"C\" },\n"
                                  "    { \"start\": 0.31, \"end\": 0.43, \"value\": \"B\" },\n"
                                  "    { \"start\": 0.43, \"end\": 2.45, \"value\": \"X\" }\n  ]\n}\n";
  const std::vector<cues::MouthCue> fromJSON = cues::Parse(rhubarbJSON, "abc.json");
  ARTICULATE_CHECK(failures, fromJSON.size() == 5 && fromJSON[1].Shape == 'D' && fromJSON[1].End == 0.27,
    "Rhubarb's JSON reads");
  const std::vector<cues::MouthCue> fromTSV = cues::Parse("0.00\tX\n0.05\tD\n0.27\tC\n0.31\tB\n0.43\tX\n2.45\tX\n", "abc.tsv");
  ARTICULATE_CHECK(failures, fromTSV.size() == 5 && fromTSV[3].Shape == 'B' && fromTSV[3].End == 0.43 &&
      fromTSV[4].End == 2.45,
    "Rhubarb's TSV reads");

  ARTICULATE_CHECK(failures, Refused("0.00\tX\n0.10\tQ\n"), "a shape that is not A-H or X");
  ARTICULATE_CHECK(failures, Refused("0.50\tX\n0.10\tA\n"), "times that decrease");
  ARTICULATE_CHECK(failures, Refused("{\"mouthCues\": [{\"start\": 0, \"value\": \"A\"}]}"), "a JSON cue without end");
  vtkNew<vtkMouthCueReader> missing;
  QuietMessages(missing);
  missing->SetFileName(articulate_test::Output("no-such-cues.tsv").c_str());
  missing->Update();
  ARTICULATE_CHECK(failures, std::string(missing->GetErrorMessage()).find("no-such-cues.tsv") != std::string::npos,
    "a missing file is named: " << missing->GetErrorMessage());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
