// TextGrids written by other people's tools (praatio, the Montreal Forced
// Aligner, Praat's short form with CRLF and a point tier) read exactly.
// The expected values are the files' own text, copied from them.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkNew.h"
#include "vtkPhonemeSegmentReader.h"
#include "vtkTable.h"

#include <vector>

namespace
{
struct Interval
{
  double Start, End;
  const char* Label;
};

int Expect(vtkPhonemeSegmentReader* reader, const std::vector<Interval>& expected, const char* what)
{
  int failures = 0;
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).empty(), reader->GetErrorMessage());
  const auto got = articulate::TableToSegments(reader->GetOutput());
  ARTICULATE_CHECK(failures, got.size() == expected.size(), what << ": " << got.size() << " intervals");
  for (std::size_t i = 0; i < std::min(got.size(), expected.size()); ++i)
  {
    // Exact: the decimal text of the file parsed to the nearest double.
    ARTICULATE_CHECK(failures, got[i].Start == expected[i].Start && got[i].End == expected[i].End &&
        got[i].Label == expected[i].Label,
      what << " interval " << i + 1 << ": " << got[i].Start << " " << got[i].End << " '"
           << got[i].Label << "'");
  }
  return failures;
}
} // namespace

int TestPhonemeSegmentRealFiles(int, char*[])
{
  const std::string bobby = articulate_test::SharedData("speech/praatio/bobby_phones.TextGrid");
  const std::string michael = articulate_test::SharedData("speech/mfa/mfa_michael.TextGrid");
  const std::string mary = articulate_test::SharedData("speech/praatio/mary.TextGrid");
  if (!articulate_test::FileExists(bobby) || !articulate_test::FileExists(michael))
  {
    std::cout << "Skipping: the shared real recordings are not at " << ARTICULATE_SHARED_DATA_DIR
              << "\n";
    return articulate_test::SkipReturnCode;
  }
  int failures = 0;

  // praatio's long form, ARPAbet with stress, as written.
  const std::vector<Interval> bobbyRaw = { { 0.0124716553288, 0.06469123242311078, "" },
    { 0.06469123242311078, 0.08438971390281873, "B" },
    { 0.08438971390281873, 0.23285789838876556, "AA1" },
    { 0.23285789838876556, 0.2788210218414174, "B" }, { 0.2788210218414174, 0.41156462585, "IY0" },
    { 0.41156462585, 0.47094510353588265, "R" }, { 0.47094510353588265, 0.521315192744, "IH1" },
    { 0.521315192744, 0.658052967538796, "PT" }, { 0.658052967538796, 0.680952380952, "DH" },
    { 0.680952380952, 0.740816326531, "AH0" }, { 0.740816326531, 0.807647261005538, "L" },
    { 0.807647261005538, 0.910430839002, "EH1" }, { 0.910430839002, 0.980272108844, "JH" },
    { 0.980272108844, 1.1171482864527198, "ER0" }, { 1.1171482864527198, 1.194625, "" } };
  vtkNew<vtkPhonemeSegmentReader> reader;
  reader->SetFileName(bobby.c_str());
  reader->MapPhonemesOff();
  failures += Expect(reader, bobbyRaw, "bobby (as written)");
  ARTICULATE_CHECK(failures, reader->GetDetectedFormat() == vtkPhonemeSegmentReader::TEXTGRID, "");

  // Mapped to the inventory, the annotator's "PT" (two phones in one
  // interval) is no phoneme: the error names the file and the interval's line.
  vtkObject::GlobalWarningDisplayOff(); // the failures below are expected
  reader->MapPhonemesOn();
  reader->Update();
  const std::string error = reader->GetErrorMessage();
  ARTICULATE_CHECK(failures, error.find("bobby_phones.TextGrid:44: unknown phoneme 'PT'") != std::string::npos,
    error);
  ARTICULATE_CHECK(failures, reader->GetOutput()->GetNumberOfRows() == 0, "no partial table");

  // The MFA reference alignment: tiers chosen by name; IPA mapped to ARPAbet.
  const std::vector<Interval> michaelWords = { { 0.0, 0.55, "montreal" }, { 0.55, 0.91, "forced" },
    { 0.91, 1.358685, "aligner" } };
  reader->SetFileName(michael.c_str());
  reader->SetTierName("words");
  reader->MapPhonemesOff();
  failures += Expect(reader, michaelWords, "michael words");
  const std::vector<Interval> michaelPhones = { { 0.0, 0.11, "M" }, { 0.11, 0.2, "AA" },
    { 0.2, 0.23, "N" }, { 0.23, 0.33, "T" }, { 0.33, 0.37, "R" }, { 0.37, 0.41, "IY" },
    { 0.41, 0.49, "AA" }, { 0.49, 0.55, "L" }, { 0.55, 0.66, "F" }, { 0.66, 0.73, "AA" },
    { 0.73, 0.8, "R" }, { 0.8, 0.85, "S" }, { 0.85, 0.91, "T" }, { 0.91, 0.95, "AH" },
    { 0.95, 1.03, "L" }, { 1.03, 1.15, "AY" }, { 1.15, 1.2, "N" }, { 1.2, 1.358685, "ER" } };
  reader->SetTierName("phones");
  reader->MapPhonemesOn();
  failures += Expect(reader, michaelPhones, "michael phones");
  // Without a tier name, the tier called "phones" is preferred over "words".
  reader->SetTierName("");
  failures += Expect(reader, michaelPhones, "michael default tier");
  reader->SetTierName("syllables");
  reader->Update();
  ARTICULATE_CHECK(failures,
    std::string(reader->GetErrorMessage()).find("no interval tier 'syllables' (it has 'words', 'phones')") !=
      std::string::npos,
    reader->GetErrorMessage());

  // Praat's short form, CRLF line ends, UTF-8 IPA, with a point tier ("pitch").
  if (articulate_test::FileExists(mary))
  {
    const std::vector<Interval> maryWords = { { 0, 0.3154201182247563, "" },
      { 0.3154201182247563, 0.6755499913498981, "mary" },
      { 0.6755499913498981, 0.9839070294779999, "rolled" },
      { 0.9839070294779999, 1.063725623583, "the" },
      { 1.063725623583, 1.5182538944627297, "barrel" }, { 1.5182538944627297, 1.869687, "" } };
    reader->SetFileName(mary.c_str());
    reader->SetTierName("word");
    reader->MapPhonemesOff();
    failures += Expect(reader, maryWords, "mary words");
    reader->SetTierName("phone");
    reader->MapPhonemesOn();
    reader->Update();
    const auto phones = articulate::TableToSegments(reader->GetOutput());
    ARTICULATE_CHECK(failures, phones.size() == 16 && phones[1].Label == "M" &&
        phones[2].Label == "AH" && phones[9].Label == "TH" && phones[15].Label == "SIL",
      phones.size() << " phones; " << reader->GetErrorMessage());
    const auto tiers = articulate::ListTextGridTiers(
      articulate::DecodeText(articulate::ReadFileBytes(mary), mary), mary);
    ARTICULATE_CHECK(failures, tiers.size() == 2, tiers.size() << " interval tiers");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
