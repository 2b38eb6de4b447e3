/**
 * @class   vtkVisemeStarAnalysis
 * @brief   The star's branches and each phoneme's viseme code (thesis 10.2, Eqs 10.1-10.2, Table 10.1).
 *
 * The input is a vtkTable, one row a frame, with its LLE coordinates
 * (`LLE01`..., InputColumnPrefix) and the columns `Phoneme` and `IsViseme`
 * (vtkLLEEmbedding after vtkLipTrajectories). The branch tips are found
 * among all rows by the criterion of StarAnalysis.h (MinimumTipAngle,
 * MinimumTipRadius, MinimumBranchSamples, MaximumBranches), or given
 * (AddTip: row numbers). Every viseme row (IsViseme nonzero: the first frame
 * of a phoneme's span) is projected on its closest axis; each phoneme's
 * spread per axis, q_p(i) = (1/N) sum x^2 (Eq. 10.2), is scaled so that the
 * largest over all phonemes is Quantization (Q, default 6) and rounded: the
 * phoneme's code, one digit per branch.
 *
 * Output 0, the viseme table: `Phoneme`, `Code` (e.g. "2113"), `Samples`
 * (N), `Spread1`... (q_p(i)) and `OnBranch1`... (n_i), one row per phoneme
 * in order of code, then phoneme; the first row is `PIT`, all zeros, the
 * neutral cluster of thesis 10.3. Output 1, the branches: `Branch`,
 * `TipRow`, `TipSequence`, `TipFrame`, `TipPhoneme`, `Length` (the tip's
 * distance from the origin) and `Support` (rows beyond a quarter of the
 * axis). Output 2, the input with each row's `Branch` (1-based) and
 * `BranchPosition` (0 at the origin, 1 at the tip), the projection of
 * thesis Fig. 10.8.
 */
#ifndef vtkVisemeStarAnalysis_h
#define vtkVisemeStarAnalysis_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEANALYSIS_EXPORT vtkVisemeStarAnalysis : public vtkTableAlgorithm
{
public:
  static vtkVisemeStarAnalysis* New();
  vtkTypeMacro(vtkVisemeStarAnalysis, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Q, the largest digit (default 6, the thesis's large corpus; at most 9,
  /// so that a code is a string of digits).
  vtkSetClampMacro(Quantization, int, 1, 9);
  vtkGetMacro(Quantization, int);
  ///@}

  ///@{
  /// The tip criterion (StarAnalysis.h): degrees between branches (default
  /// 45), a tip's distance against the farthest row's (default 0.25), the
  /// share of rows a branch needs beyond a quarter of its length (default
  /// 0.01), and at most this many branches (default 8).
  vtkSetClampMacro(MinimumTipAngle, double, 0.0, 180.0);
  vtkGetMacro(MinimumTipAngle, double);
  vtkSetClampMacro(MinimumTipRadius, double, 0.0, 1.0);
  vtkGetMacro(MinimumTipRadius, double);
  vtkSetClampMacro(MinimumBranchSamples, double, 0.0, 1.0);
  vtkGetMacro(MinimumBranchSamples, double);
  vtkSetClampMacro(MaximumBranches, int, 1, 9);
  vtkGetMacro(MaximumBranches, int);
  ///@}

  ///@{
  /// Tips are peaks of the distance from the origin over PeakHops steps of
  /// the graph of PeakNeighbors nearest neighbours (defaults 5 and 10; 0
  /// hops: any row may be a tip).
  vtkSetClampMacro(PeakNeighbors, int, 1, 1000);
  vtkGetMacro(PeakNeighbors, int);
  vtkSetClampMacro(PeakHops, int, 0, 1000);
  vtkGetMacro(PeakHops, int);
  ///@}

  enum Origins
  {
    ORIGIN_MEAN = 0,   ///< the LLE space's origin, the mean of the rows (thesis 10.2)
    ORIGIN_NEUTRAL = 1 ///< the median of the rows labelled SIL: the neutral mouth at the star's centre
  };
  ///@{
  /// Where the axes start (default ORIGIN_MEAN).
  vtkSetClampMacro(Origin, int, ORIGIN_MEAN, ORIGIN_NEUTRAL);
  vtkGetMacro(Origin, int);
  ///@}

  ///@{
  /// Tips given as row numbers of the input (0-based); none (default): found.
  void AddTip(vtkIdType row);
  void RemoveAllTips();
  ///@}

  ///@{
  /// The coordinates' columns (default `LLE`).
  vtkSetStdStringFromCharMacro(InputColumnPrefix);
  vtkGetCharFromStdStringMacro(InputColumnPrefix);
  ///@}

  /// After an update: the number of branches.
  vtkGetMacro(NumberOfBranches, int);

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkVisemeStarAnalysis();
  ~vtkVisemeStarAnalysis() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Quantization = 6;
  double MinimumTipAngle = 45.0;
  double MinimumTipRadius = 0.25;
  double MinimumBranchSamples = 0.01;
  int MaximumBranches = 8;
  int PeakNeighbors = 10;
  int PeakHops = 5;
  int Origin = ORIGIN_MEAN;
  std::vector<vtkIdType> Tips;
  std::string InputColumnPrefix = "LLE";
  int NumberOfBranches = 0;
  std::string ErrorMessage;

private:
  vtkVisemeStarAnalysis(const vtkVisemeStarAnalysis&) = delete;
  void operator=(const vtkVisemeStarAnalysis&) = delete;
};

#endif
