// The phoneme inventory: the 39 ARPAbet phonemes + SIL, the mappings from
// TIMIT/Sphinx and IPA symbols, the classes, and the Table 12.1 groupings.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkTable.h"

#include <set>
#include <vtkSmartPointer.h>

int TestPhonemeInventory(int, char*[])
{
  int failures = 0;
  using P = vtkPhonemeInventory;

  ARTICULATE_CHECK(failures, P::GetNumberOfPhonemes() == 40, P::GetNumberOfPhonemes());
  int vowels = 0, consonants = 0, silences = 0;
  std::set<std::string> symbols;
  for (int i = 0; i < P::GetNumberOfPhonemes(); ++i)
  {
    const std::string s = P::GetPhoneme(i);
    symbols.insert(s);
    vowels += P::IsVowel(s);
    consonants += P::IsConsonant(s);
    silences += P::IsSilence(s);
    ARTICULATE_CHECK(failures, P::GetPhonemeIndex(s) == i, s);
    ARTICULATE_CHECK(failures, P::Normalize(s) == s, s);
  }
  ARTICULATE_CHECK(failures, symbols.size() == 40, "symbols are distinct");
  ARTICULATE_CHECK(failures, vowels == 15 && consonants == 24 && silences == 1,
    vowels << " vowels, " << consonants << " consonants");
  ARTICULATE_CHECK(failures, P::GetPhoneme(40).empty() && P::GetPhonemeIndex("AX") == -1, "");

  // Stress digits, case, TIMIT/Sphinx extras, silences.
  const std::pair<const char*, const char*> mapped[] = { { "AA1", "AA" }, { "ih0", "IH" },
    { "er2", "ER" }, { "AX", "AH" }, { "axr", "ER" }, { "IX", "IH" }, { "DX", "T" }, { "h#", "SIL" },
    { "pau", "SIL" }, { "sp", "SIL" }, { "<sil>", "SIL" }, { "</s>", "SIL" }, { "+NSN+", "SIL" },
    { "", "SIL" }, { "  ", "SIL" }, { "hv", "HH" }, { "EN", "N" }, { "tcl", "SIL" } };
  for (const auto& m : mapped)
  {
    ARTICULATE_CHECK(failures, P::Normalize(m.first) == m.second,
      "'" << m.first << "' -> '" << P::Normalize(m.first) << "', expected " << m.second);
  }
  // IPA as Praat and the Montreal Forced Aligner write it (with diacritics).
  const std::pair<const char*, const char*> ipa[] = { { "\u0251", "AA" }, { "\u0259", "AH" },
    { "t\u02B2", "T" }, { "\u0279", "R" }, { "i\u02D0", "IY" }, { "\u026B", "L" }, { "aj", "AY" },
    { "\u025A", "ER" }, { "\u03B8", "TH" }, { "\u00F0", "DH" }, { "\u0283", "SH" },
    { "t\u0283", "CH" }, { "d\u0292", "JH" }, { "\u014B", "NG" }, { "j", "Y" }, { "i", "IY" },
    { "p\u02B0", "P" }, { "n\u0329", "N" }, { "\u027E", "T" }, { "\u0261", "G" }, { "ow", "OW" } };
  for (const auto& m : ipa)
  {
    ARTICULATE_CHECK(failures, P::Normalize(m.first) == m.second,
      "'" << m.first << "' -> '" << P::Normalize(m.first) << "', expected " << m.second);
  }
  for (const char* unknown : { "XX", "QQ1", "\u0298", "hello", "A1B" })
  {
    ARTICULATE_CHECK(failures, P::Normalize(unknown).empty() && !P::IsKnown(unknown), unknown);
  }

  // Classes (place and manner as phonetics has them).
  ARTICULATE_CHECK(failures, P::GetPlace("P") == "bilabial" && P::GetManner("P") == "stop", "");
  ARTICULATE_CHECK(failures, P::GetPlace("F") == "labiodental" && P::GetManner("V") == "fricative", "");
  ARTICULATE_CHECK(failures, P::GetPlace("TH") == "dental" && P::GetPlace("DH") == "dental", "");
  ARTICULATE_CHECK(failures, P::GetManner("AY") == "diphthong" && P::IsVowel("ay1"), "");
  ARTICULATE_CHECK(failures, P::IsVoiced("B") && !P::IsVoiced("P") && P::IsRounded("UW") &&
      !P::IsRounded("IY"), "");
  ARTICULATE_CHECK(failures, P::GetIPA("SH") == "\u0283", P::GetIPA("SH"));
  ARTICULATE_CHECK(failures, std::string(articulate::NeutralClusterName) == "PIT", "");
  ARTICULATE_CHECK(failures, P::GetClass("nonsense").empty(), "");

  vtkSmartPointer<vtkTable> inventory;
  inventory.TakeReference(P::NewInventoryTable());
  ARTICULATE_CHECK(failures, inventory->GetNumberOfRows() == 40 &&
      inventory->GetColumnByName("manner") != nullptr, inventory->GetNumberOfRows());

  // Thesis Table 12.1: three schemes, P B M together everywhere, W and R apart
  // in MPEG-4 but together in Owens & Blazek, T D S Z K G N L one group in Walden.
  ARTICULATE_CHECK(failures, P::GetNumberOfGroupingSchemes() == 3, P::GetNumberOfGroupingSchemes());
  for (int i = 0; i < P::GetNumberOfGroupingSchemes(); ++i)
  {
    const std::string scheme = P::GetGroupingScheme(i);
    const int g = P::GetVisemeGroup(scheme, "P");
    ARTICULATE_CHECK(failures, g > 0 && P::GetVisemeGroup(scheme, "B") == g &&
        P::GetVisemeGroup(scheme, "m") == g && P::GetVisemeGroup(scheme, "F") != g, scheme);
    ARTICULATE_CHECK(failures, P::GetVisemeGroup(scheme, "AA") == 0, scheme);
  }
  ARTICULATE_CHECK(failures, P::GetVisemeGroup("mpeg4-binnie", "W") != P::GetVisemeGroup("mpeg4-binnie", "R"), "");
  ARTICULATE_CHECK(failures, P::GetVisemeGroup("owens-blazek", "W") == P::GetVisemeGroup("owens-blazek", "R"), "");
  ARTICULATE_CHECK(failures, P::GetVisemeGroup("walden", "T") == P::GetVisemeGroup("walden", "L"), "");
  ARTICULATE_CHECK(failures, P::GetVisemeGroup("owens-blazek", "T") != P::GetVisemeGroup("owens-blazek", "K"), "");
  ARTICULATE_CHECK(failures, P::GetVisemeGroup("no-such-scheme", "P") == -1, "");
  vtkSmartPointer<vtkTable> groupings;
  groupings.TakeReference(P::NewVisemeGroupingTable());
  ARTICULATE_CHECK(failures, groupings->GetNumberOfRows() == 23, groupings->GetNumberOfRows());

  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
