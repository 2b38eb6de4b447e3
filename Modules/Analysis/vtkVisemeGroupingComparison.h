/**
 * @class   vtkVisemeGroupingComparison
 * @brief   The recovered viseme codes beside the literature's groupings (thesis 12.1, Table 12.1).
 *
 * The input is a viseme table (`Phoneme`, `Code`). For every group of the
 * consonant groupings in Core's data (`Data/viseme_groupings.tsv`: MPEG-4
 * after Binnie et al., Owens and Blazek, Walden et al.; vtkPhonemeInventory)
 * the output has a row: `Scheme`, `Group`, `Phonemes`, `Codes` (each
 * phoneme's code, `-` where the corpus had no sample), `LargestDistance`
 * (the largest sum of digit differences between two of the group's codes; -1
 * with fewer than two codes) and `Matches` (1 when that is at most
 * MatchDistance, default 1: the codes agree as the thesis's bold entries do).
 */
#ifndef vtkVisemeGroupingComparison_h
#define vtkVisemeGroupingComparison_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEANALYSIS_EXPORT vtkVisemeGroupingComparison : public vtkTableAlgorithm
{
public:
  static vtkVisemeGroupingComparison* New();
  vtkTypeMacro(vtkVisemeGroupingComparison, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The largest distance within a group that still counts as a match (default 1).
  vtkSetClampMacro(MatchDistance, int, 0, 100);
  vtkGetMacro(MatchDistance, int);
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkVisemeGroupingComparison() = default;
  ~vtkVisemeGroupingComparison() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MatchDistance = 1;
  std::string ErrorMessage;

private:
  vtkVisemeGroupingComparison(const vtkVisemeGroupingComparison&) = delete;
  void operator=(const vtkVisemeGroupingComparison&) = delete;
};

#endif
