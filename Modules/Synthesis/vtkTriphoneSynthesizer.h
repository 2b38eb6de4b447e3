/**
 * @class   vtkTriphoneSynthesizer
 * @brief   A new utterance's coefficient trajectory by triphone concatenation (thesis chapter 11, Eqs 11.1-11.6).
 *
 * Input 0: the target phoneme segments (`Start`, `End`, `Phoneme`: the
 * output of vtkPhonemeSegmentReader for any segment file Core reads, of
 * vtkForcedAligner for a new recording, of vtkSpeechSynthesizer for a text).
 * Input 1: the corpus's coefficient table (vtkCoefficientTableReader): the
 * triphone database is built from it (TriphoneDatabase.h: every three
 * consecutive phoneme spans of a sequence; and each phoneme's average viseme
 * for the baselines). Input 2 (for TRIPHONE): the viseme table
 * (`analysis/visemes.tsv` by vtkDelimitedTableReader with `Code` as text, or
 * vtkVisemeStarAnalysis's output 0): the codes the substitution rule works
 * on. Input 3 (optional): a stored triphone database (vtkTriphoneDatabase's
 * table, e.g. `model/triphone-database.tsv` read by vtkDelimitedTableReader):
 * its triphones are the candidates, their curves taken from the coefficient
 * table, which they must belong to (TriphonesFromTable: an error names the
 * first that does not). The kernel is articulate::synthesis::Synthesize
 * (TriphoneSynthesis.h).
 *
 * Output 0: the trajectory, `Time` (s, from the first segment's start) and
 * `a1`...`aN` at Rate samples per second, low-pass filtered at CutOff: what
 * vtkModelReconstruction turns into faces. Output 1: one row per target
 * triphone: `Phoneme`, `Start`, `End`, the chosen triphone's `Sequence`,
 * `Previous`, `Central`, `Next` and `CentralFrame` (empty and -1 for the
 * neutral face), `SubstitutionCost` (theta) and `ConcatenationCost` (phi to
 * the previous choice). The neutral face (PIT: no candidate, or a silence
 * longer than LongPause) is the mean of the corpus's silent frames (the
 * mouth at rest); after a long pause the mouth restarts as fast as the next
 * triphone's own transition into its central viseme.
 */
#ifndef vtkTriphoneSynthesizer_h
#define vtkTriphoneSynthesizer_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATESYNTHESIS_EXPORT vtkTriphoneSynthesizer : public vtkTableAlgorithm
{
public:
  static vtkTriphoneSynthesizer* New();
  vtkTypeMacro(vtkTriphoneSynthesizer, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The corpus's coefficient table (port 1) and the viseme table (port 2).
  void SetCoefficientsConnection(vtkAlgorithmOutput* table) { this->SetInputConnection(1, table); }
  void SetVisemeTableConnection(vtkAlgorithmOutput* table) { this->SetInputConnection(2, table); }
  /// A stored triphone database (port 3, optional).
  void SetDatabaseConnection(vtkAlgorithmOutput* table) { this->SetInputConnection(3, table); }

  enum Methods
  {
    TRIPHONE = 0, ///< the thesis's method: the LLE codes' substitution rule (chapter 11)
    AVERAGE = 1,  ///< baseline: average visemes with Eq. 8.16's context weights, linear (8.6)
    PCA = 2       ///< baseline: triphones substituted by the distance of average visemes (13.4)
  };
  ///@{
  /// The method (default TRIPHONE); the viseme table (port 2) is read by TRIPHONE only.
  vtkSetClampMacro(Method, int, TRIPHONE, PCA);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /// The PCA baseline's limits (thesis 13.4): each phoneme's K closest
  /// clusters (default 5) within D (default 0: no limit).
  vtkSetClampMacro(NearestClusters, int, 1, 1000);
  vtkGetMacro(NearestClusters, int);
  vtkSetClampMacro(MaximumDistance, double, 0.0, 1e12);
  vtkGetMacro(MaximumDistance, double);
  ///@}

  ///@{
  /// Candidates kept per target triphone, least substitution cost first (default 50).
  vtkSetClampMacro(MaximumCandidates, int, 1, 100000);
  vtkGetMacro(MaximumCandidates, int);
  ///@}

  enum ConcatenationCosts
  {
    TANGENT = 0,   ///< -cos of the angle of the central visemes' tangents (Eq. 11.5, default)
    DISTANCE = 1,  ///< the integral of the distance between the blended transitions (Eq. 11.4)
    CONTINUITY = 2, ///< appendix 16.3's continuity and direction, Eq. 16.1
    SIGNED_CONTINUITY = 3 ///< the same with the continuity's sign, Eq. 16.2
  };
  ///@{
  vtkSetClampMacro(ConcatenationCost, int, TANGENT, SIGNED_CONTINUITY);
  vtkGetMacro(ConcatenationCost, int);
  ///@}

  ///@{
  /// The costs' names ("tangent", "distance", "continuity",
  /// "signed-continuity"), as the report and `articulate synthesize
  /// --concatenation` spell them; -1 for a name that is none of them.
  static const char* GetConcatenationCostName(int cost);
  static int GetConcatenationCostFromName(const char* name);
  ///@}

  ///@{
  /// Output samples per second (default 100, thesis 8.6) and the low-pass
  /// cut-off in Hz (default 12, above natural mouth motion; 0: none).
  vtkSetClampMacro(Rate, double, 1.0, 10000.0);
  vtkGetMacro(Rate, double);
  vtkSetClampMacro(CutOff, double, 0.0, 1000.0);
  vtkGetMacro(CutOff, double);
  ///@}

  ///@{
  /// A silence longer than LongPause seconds takes the neutral face and the
  /// mouth restarts before the next word (thesis 12.2; default 0.3, 0:
  /// never); MotionBlur sub-frames are averaged into each output frame
  /// (thesis 8.6: 4, for 25 fps from 100 Hz; default 1: none).
  vtkSetClampMacro(LongPause, double, 0.0, 1e6);
  vtkGetMacro(LongPause, double);
  vtkSetClampMacro(MotionBlur, int, 1, 100);
  vtkGetMacro(MotionBlur, int);
  ///@}

  ///@{
  /// After an update: Eq. 11.6's cost per triphone (the thesis's quality
  /// measure), the triphones substituted (theta > 0) and those given the
  /// neutral face, and the database's size.
  vtkGetMacro(MeanCost, double);
  vtkGetMacro(NumberOfSubstituted, int);
  vtkGetMacro(NumberOfNeutral, int);
  vtkGetMacro(NumberOfTriphones, int);
  vtkGetMacro(DatabaseSize, int);
  /// Whether the triphones came from a stored database (port 3).
  vtkGetMacro(UsedStoredDatabase, bool);
  ///@}

  /**
   * After an update: the synthesis's report as JSON (`articulate-synthesis`,
   * version 1: triphones, substituted, neutral, mean_cost, database_triphones,
   * stored_database,
   * rate, cut_off_hz, concatenation, candidates, provenance {command_line,
   * toolkit}), written atomically; false with ErrorMessage.
   */
  bool WriteReport(const char* fileName, const char* commandLine = "");

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkTriphoneSynthesizer();
  ~vtkTriphoneSynthesizer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = TRIPHONE;
  int NearestClusters = 5;
  double MaximumDistance = 0.0;
  int MaximumCandidates = 50;
  int ConcatenationCost = TANGENT;
  double Rate = 100.0;
  double CutOff = 12.0;
  double LongPause = 0.3;
  int MotionBlur = 1;
  double MeanCost = 0.0;
  int NumberOfSubstituted = 0;
  int NumberOfNeutral = 0;
  int NumberOfTriphones = 0;
  int DatabaseSize = 0;
  bool UsedStoredDatabase = false;
  std::string ErrorMessage;

private:
  vtkTriphoneSynthesizer(const vtkTriphoneSynthesizer&) = delete;
  void operator=(const vtkTriphoneSynthesizer&) = delete;
};

#endif
