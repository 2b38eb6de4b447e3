/**
 * @class   vtkPhonemeInventory
 * @brief   The phoneme inventory of Articulate: ARPAbet's 39 phonemes and SIL.
 *
 * Every phoneme label that enters the toolkit (a TextGrid from Praat or the
 * Montreal Forced Aligner, a TIMIT label file, pocketsphinx output) is mapped
 * to one symbol of CMU's 39-phoneme ARPAbet set, without stress digits, or to
 * `SIL`. Normalize() does the mapping: ARPAbet in any case with stress digits
 * stripped, then TIMIT/Sphinx extras (AX, AXR, IX, DX, closures, fillers) and
 * IPA symbols from `Data/phoneme_aliases.tsv`, then IPA with its diacritics
 * removed. The inventory with its classes (vowel, consonant; manner; place;
 * voicing; lip rounding) is `Data/phonemes.tsv`; the viseme groupings of the
 * literature compared in thesis Table 12.1 are `Data/viseme_groupings.tsv`.
 * All three files are compiled into the library, so nothing is looked up on
 * disk at run time.
 *
 * `PIT` names the neutral, non-viseme cluster of the substitution graph
 * (thesis chapter 10); it is a cluster name, not a phoneme.
 */
#ifndef vtkPhonemeInventory_h
#define vtkPhonemeInventory_h

#include "ArticulateCoreModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class vtkTable;

class ARTICULATECORE_EXPORT vtkPhonemeInventory : public vtkObject
{
public:
  static vtkPhonemeInventory* New();
  vtkTypeMacro(vtkPhonemeInventory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Number of symbols of the inventory: 39 phonemes + SIL = 40.
   */
  static int GetNumberOfPhonemes();

  /**
   * The i-th symbol, in the order of `Data/phonemes.tsv` (vowels, consonants,
   * SIL); an empty string when i is out of range.
   */
  static std::string GetPhoneme(int i);

  /**
   * Index of a symbol of the inventory (exact, upper case, no stress), or -1.
   */
  static int GetPhonemeIndex(const std::string& symbol);

  /**
   * The inventory symbol a label stands for, or an empty string when the label
   * is unknown. Blank labels are SIL.
   */
  static std::string Normalize(const std::string& label);

  /**
   * True when Normalize() knows the label.
   */
  static bool IsKnown(const std::string& label);

  ///@{
  /**
   * Classes of an inventory symbol (normalized first; empty/false when unknown).
   * Class is "vowel", "consonant" or "silence"; manner and place use the words
   * of `Data/phonemes.tsv`.
   */
  static std::string GetClass(const std::string& label);
  static std::string GetManner(const std::string& label);
  static std::string GetPlace(const std::string& label);
  static std::string GetIPA(const std::string& label);
  static bool IsVowel(const std::string& label);
  static bool IsConsonant(const std::string& label);
  static bool IsSilence(const std::string& label);
  static bool IsVoiced(const std::string& label);
  static bool IsRounded(const std::string& label);
  ///@}

  /**
   * The inventory as a new table (one row per symbol, the columns of
   * `Data/phonemes.tsv`). The caller owns it.
   */
  static vtkTable* NewInventoryTable();

  /**
   * The viseme groupings of thesis Table 12.1 as a new table: columns Scheme,
   * Group (int), Phonemes (space separated), VowelContext (int). The caller
   * owns it.
   */
  static vtkTable* NewVisemeGroupingTable();

  /**
   * Names of the grouping schemes: "mpeg4-binnie", "owens-blazek", "walden".
   */
  static int GetNumberOfGroupingSchemes();
  static std::string GetGroupingScheme(int i);

  /**
   * The group number of a phoneme in a scheme; 0 when the phoneme forms a group
   * of its own there (every vowel, for example), -1 for an unknown scheme.
   */
  static int GetVisemeGroup(const std::string& scheme, const std::string& label);

protected:
  vtkPhonemeInventory() = default;
  ~vtkPhonemeInventory() override = default;

private:
  vtkPhonemeInventory(const vtkPhonemeInventory&) = delete;
  void operator=(const vtkPhonemeInventory&) = delete;
};

#endif
