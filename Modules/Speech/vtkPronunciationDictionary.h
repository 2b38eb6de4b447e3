/**
 * @class   vtkPronunciationDictionary
 * @brief   Words to ARPAbet phonemes: the CMU pronouncing dictionary, then espeak-ng.
 *
 * Loads a dictionary in CMU format (`word PH PH ...`, alternates as
 * `word(2) ...`; Debian's `pocketsphinx-en-us` ships `cmudict-en-us.dict`),
 * stress digits stripped. A word it lacks is pronounced by espeak-ng's
 * letter-to-sound rules (when UseEspeak is on, the default) and remembered as
 * such, so the aligner can say which words it guessed. Function words also
 * get their reduced forms in running speech (Reductions, on by default).
 */
#ifndef vtkPronunciationDictionary_h
#define vtkPronunciationDictionary_h

#include "ArticulateSpeechModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATESPEECH_EXPORT vtkPronunciationDictionary : public vtkObject
{
public:
  static vtkPronunciationDictionary* New();
  vtkTypeMacro(vtkPronunciationDictionary, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Debian's CMU dictionary: /usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict.
  static const char* GetDefaultFileName();

  /**
   * Loads a dictionary (the default one when fileName is empty), replacing
   * what was loaded. False with ErrorMessage "FILE:LINE: reason" on failure.
   */
  bool Load(const std::string& fileName = std::string());

  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// Pronounce words missing from the dictionary with espeak-ng (default on).
  vtkSetMacro(UseEspeak, bool);
  vtkGetMacro(UseEspeak, bool);
  vtkBooleanMacro(UseEspeak, bool);
  /// Add the reduced pronunciations of function words (`Data/pronunciation_reductions.tsv`:
  /// "her" as ER, "and" as AH N) to the dictionary's own (default on).
  vtkSetMacro(Reductions, bool);
  vtkGetMacro(Reductions, bool);
  vtkBooleanMacro(Reductions, bool);
  ///@}

  ///@{
  /// espeak-ng voice for missing words (default "en-us").
  vtkSetStdStringFromCharMacro(EspeakVoice);
  vtkGetCharFromStdStringMacro(EspeakVoice);
  ///@}

  /// Number of distinct words loaded.
  int GetNumberOfWords() const;

  /// True when the dictionary (not espeak-ng) knows the word.
  bool Contains(const std::string& word) const;

  /**
   * The first pronunciation as space-separated ARPAbet ("DH AH"); from
   * espeak-ng when the dictionary lacks the word; empty when neither knows it.
   */
  std::string Pronounce(const std::string& word);

  /**
   * All pronunciations of a word (dictionary order), each a list of ARPAbet
   * symbols; espeak-ng's one when the dictionary lacks it. Sets *guessed to
   * true in that case.
   */
  std::vector<std::vector<std::string>> GetPronunciations(const std::string& word, bool* guessed = nullptr);

  /**
   * The words of a text as the dictionary spells them: lower case, letters,
   * digits and apostrophes; everything else separates words.
   */
  static std::vector<std::string> SplitWords(const std::string& text);

protected:
  vtkPronunciationDictionary();
  ~vtkPronunciationDictionary() override;

  std::string ErrorMessage;
  bool UseEspeak = true;
  bool Reductions = true;
  std::string EspeakVoice = "en-us";

private:
  vtkPronunciationDictionary(const vtkPronunciationDictionary&) = delete;
  void operator=(const vtkPronunciationDictionary&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
