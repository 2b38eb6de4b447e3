/**
 * @class   vtkCorpusSentences
 * @brief   The sentences of the thesis corpus (Appendix 16.1).
 *
 * Three sets: "short" (Short Sentences, 50), "long-a" (Long Sentences A, 11,
 * the first corpus) and "long-b" (Long Sentences B, 55); "all" is the second
 * corpus, 116 sentences. "perception" holds the five sentences of the
 * lip-reading test (thesis 13.3, A-E), which are not in the corpus. From `Data/corpus_sentences.tsv`, compiled in. The
 * word lists (not recorded in the thesis) are `Data/corpus_words.tsv`.
 */
#ifndef vtkCorpusSentences_h
#define vtkCorpusSentences_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class vtkTable;

class ARTICULATESIMULATION_EXPORT vtkCorpusSentences : public vtkObject
{
public:
  static vtkCorpusSentences* New();
  vtkTypeMacro(vtkCorpusSentences, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True for "short", "long-a", "long-b", "all" and "perception".
  static bool IsSet(const std::string& set);

  /// Sentences in a set (0 for an unknown set).
  static int GetNumberOfSentences(const std::string& set);

  /// The i-th sentence of a set (0-based); empty when out of range.
  static std::string GetSentence(const std::string& set, int i);

  /// A short id for the i-th sentence of a set: "short-07", "long-b-12", ...
  static std::string GetSentenceId(const std::string& set, int i);

  /// The set as a new table (columns Set, Number, Text); the caller owns it.
  static vtkTable* NewSentenceTable(const std::string& set);

protected:
  vtkCorpusSentences() = default;
  ~vtkCorpusSentences() override = default;

private:
  vtkCorpusSentences(const vtkCorpusSentences&) = delete;
  void operator=(const vtkCorpusSentences&) = delete;
};

#endif
