/**
 * @class   vtkCorpusAnalysis
 * @brief   The nonlinear viseme analysis of a corpus (thesis chapter 10): what `articulate analyze` runs.
 *
 * For C++ and Python users alike. Reads the model folder (default
 * `CORPUS/model`: `model.vtp` by vtkMorphableModelReader, `coefficients.tsv`
 * by vtkCoefficientTableReader, the frames labelled) and runs, connected by
 * ports:
 *  - vtkLipTrajectories: the lip vertices' coordinates of every frame of the
 *    speech span, PCA-denoised (10.1.1);
 *  - vtkHomogeneousSubsampler: the reduction curve and the frames kept at
 *    its knee or at the given Threshold (10.1.2);
 *  - vtkLLEEmbedding of the kept frames, the others placed out of sample (6.3);
 *  - vtkVisemeStarAnalysis: the branches and every phoneme's code (10.2);
 *  - vtkSubstitutionGraph (10.3) and vtkVisemeGroupingComparison (12.1).
 * The output folder (default `CORPUS/analysis`) is written under a
 * temporary name and replaced only when complete: `embedding.tsv` (every
 * frame: labels, Lip1..., Retained, Representative, Labels, LLE01...,
 * Branch, BranchPosition), `reduction.tsv`, `branches.tsv`, `visemes.tsv`,
 * `comparison.tsv` (vtkDelimitedTableWriter; vtkDelimitedTableReader reads
 * them), `substitution.dot` and `substitution.json`
 * (vtkSubstitutionGraphWriter), and `analysis.json` (parameters, the lip
 * vertices, the threshold, the eigenvalues, provenance). A folder the
 * toolkit did not write is refused unless Force is on.
 */
#ifndef vtkCorpusAnalysis_h
#define vtkCorpusAnalysis_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkCorpusStage.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string
#include <vector> // For std::vector

class vtkDirectedGraph;
class vtkTable;

class ARTICULATEANALYSIS_EXPORT vtkCorpusAnalysis : public vtkCorpusStage
{
public:
  static vtkCorpusAnalysis* New();
  vtkTypeMacro(vtkCorpusAnalysis, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The model folder (default empty: CORPUS/model) and the output folder
  /// (default empty: CORPUS/analysis).
  vtkSetStdStringFromCharMacro(ModelDirectory);
  vtkGetCharFromStdStringMacro(ModelDirectory);
  vtkSetStdStringFromCharMacro(OutputDirectory);
  vtkGetCharFromStdStringMacro(OutputDirectory);
  ///@}

  ///@{
  /// Lip vertices (default 9) and the dimensions of their denoising (8).
  vtkSetClampMacro(NumberOfLipVertices, int, 1, 1000);
  vtkGetMacro(NumberOfLipVertices, int);
  vtkSetClampMacro(LipDimensions, int, 1, 3000);
  vtkGetMacro(LipDimensions, int);
  ///@}

  ///@{
  /// The subsampling threshold (default -1: the reduction curve's knee).
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// LLE: neighbours k (default 6), dimensions d (default 6), reg (1e-3).
  vtkSetClampMacro(NumberOfNeighbors, int, 1, 1000);
  vtkGetMacro(NumberOfNeighbors, int);
  vtkSetClampMacro(NumberOfDimensions, int, 1, 1000);
  vtkGetMacro(NumberOfDimensions, int);
  vtkSetClampMacro(Regularization, double, 0.0, 1e6);
  vtkGetMacro(Regularization, double);
  ///@}

  ///@{
  /// Q of the codes (default 6), and branch tips given as rows of
  /// `embedding.tsv` (none: found).
  vtkSetClampMacro(Quantization, int, 1, 9);
  vtkGetMacro(Quantization, int);
  void AddTip(vtkIdType row) { this->Tips.push_back(row); }
  void RemoveAllTips() { this->Tips.clear(); }
  ///@}

  ///@{
  /// Replace an output folder the toolkit did not write (default off).
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);
  ///@}

  ///@{
  /// What ran the analysis, kept in analysis.json.
  vtkSetStdStringFromCharMacro(CommandLine);
  vtkGetCharFromStdStringMacro(CommandLine);
  ///@}

  /// Runs and writes; false with ErrorMessage. Progress events.
  bool Run();

  ///@{
  /// After Run: the tables and the graph written, and what was measured.
  vtkTable* GetEmbedding();
  vtkTable* GetReductionCurve();
  vtkTable* GetBranches();
  vtkTable* GetVisemeTable();
  vtkTable* GetComparison();
  vtkDirectedGraph* GetSubstitutionGraph();
  vtkIdType GetNumberOfFrames() const { return this->Frames; }
  vtkIdType GetNumberOfRetainedFrames() const { return this->RetainedFrames; }
  double GetUsedThreshold() const { return this->UsedThreshold; }
  double GetLipVarianceShare() const { return this->LipVarianceShare; }
  int GetNumberOfBranches() const { return this->Branches; }
  /// "dense" or "shift-invert".
  vtkGetCharFromStdStringMacro(UsedSolver);
  /// LLE's sentence on a neighbour graph that was not one closed, connected
  /// part (vtkLLEEmbedding::GetNeighborGraphNote), empty otherwise.
  vtkGetCharFromStdStringMacro(NeighborGraphNote);
  vtkGetCharFromStdStringMacro(WrittenDirectory);
  ///@}

  /**
   * The viseme table printed as thesis Table 10.1: phonemes of one code
   * together, codes in order, `columns` entries a line.
   */
  static std::string FormatVisemeTable(vtkTable* visemes, int columns = 3);

protected:
  vtkCorpusAnalysis();
  ~vtkCorpusAnalysis() override;

  std::string ModelDirectory;
  std::string OutputDirectory;
  int NumberOfLipVertices = 9;
  int LipDimensions = 8;
  double Threshold = -1.0;
  int NumberOfNeighbors = 6;
  int NumberOfDimensions = 6;
  double Regularization = 1e-3;
  int Quantization = 6;
  std::vector<vtkIdType> Tips;
  bool Force = false;
  std::string CommandLine;
  std::string NeighborGraphNote;
  vtkSmartPointer<vtkTable> Embedding;
  vtkSmartPointer<vtkTable> ReductionCurve;
  vtkSmartPointer<vtkTable> BranchTable;
  vtkSmartPointer<vtkTable> VisemeTable;
  vtkSmartPointer<vtkTable> Comparison;
  vtkSmartPointer<vtkDirectedGraph> Graph;
  vtkIdType Frames = 0;
  vtkIdType RetainedFrames = 0;
  double UsedThreshold = 0.0;
  double LipVarianceShare = 0.0;
  int Branches = 0;
  std::string UsedSolver;
  std::string WrittenDirectory;

private:
  vtkCorpusAnalysis(const vtkCorpusAnalysis&) = delete;
  void operator=(const vtkCorpusAnalysis&) = delete;
};

#endif
