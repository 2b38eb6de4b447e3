/**
 * @class   vtkCorpusModel
 * @brief   The morphable model of a whole registered corpus, and its coefficient table (thesis 8.4-8.5).
 *
 * What `articulate model` runs, for C++ and Python users alike: every speech
 * sequence of the corpus (`corpus.json`), its registered meshes
 * (vtkRegisteredMeshReader: flagged frames left out, a wholly flagged
 * sequence left out and listed) and its labels (`labels.tsv`, where
 * `articulate label` made them); vtkWeightedPCA over the Region (`mouth`,
 * found from the motion in speech, which needs the labels; `face`; or a
 * `.vtp` whose point array `Region` holds per-vertex weights);
 * vtkExpressionVectors for the sequences of kind `expression`
 * (`expression-happiness` gives `happiness`); vtkMorphableModelWriter;
 * vtkModelProjection of every speech frame; vtkCoefficientTableWriter. The
 * output folder (default `CORPUS/model`) is written under a temporary name
 * and replaced only when complete (ArticulateAtomicFile.h); a folder the
 * toolkit did not write is refused unless Force is on.
 *
 * Method AUTOMATIC (the default) takes the exact Gram SVD up to GramLimit
 * training frames and the randomized SVD beyond: BENCHMARKS.md (Model) has
 * the two's times, which cross near 1,000 frames; a randomized corpus
 * whose training vectors would take more than MemoryLimit is streamed. With a Controller of
 * several processes, rank r trains on its share of the sequences (in order,
 * so the model is the one process's) and rank 0 projects and writes; the
 * other ranks return after the model.
 */
#ifndef vtkCorpusModel_h
#define vtkCorpusModel_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkCorpusStage.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string
#include <utility> // For std::pair
#include <vector> // For std::vector

class vtkMultiProcessController;
class vtkPolyData;
class vtkRegisteredMeshReader;
class vtkTable;
class vtkWeightedPCA;

class ARTICULATEMODEL_EXPORT vtkCorpusModel : public vtkCorpusStage
{
public:
  static vtkCorpusModel* New();
  vtkTypeMacro(vtkCorpusModel, vtkCorpusStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The model's folder (default empty: CORPUS/model).
  vtkSetStdStringFromCharMacro(OutputDirectory);
  vtkGetCharFromStdStringMacro(OutputDirectory);
  ///@}

  ///@{
  /// Components (default 50), every n-th frame trained on (default 1).
  vtkSetClampMacro(NumberOfComponents, int, 1, 10000);
  vtkGetMacro(NumberOfComponents, int);
  vtkSetClampMacro(TrainEvery, int, 1, 100000);
  vtkGetMacro(TrainEvery, int);
  ///@}

  ///@{
  /// `mouth` (default), `face`, or a .vtp file of per-vertex `Region` weights.
  vtkSetStdStringFromCharMacro(Region);
  vtkGetCharFromStdStringMacro(Region);
  ///@}

  enum Methods
  {
    AUTOMATIC = 0,
    GRAM = 1,
    RANDOMIZED = 2,
    STREAMED = 3
  };
  /// AUTOMATIC's limit of the exact path (measured, BENCHMARKS.md: Model).
  static constexpr long GramLimit = 1000;
  ///@{
  vtkSetClampMacro(Method, int, AUTOMATIC, STREAMED);
  vtkGetMacro(Method, int);
  ///@}
  /// The method of a name ("automatic", "gram", "randomized", "streamed"),
  /// -1 for any other.
  static int GetMethodFromName(const std::string& name);

  ///@{
  /// vtkWeightedPCA's MemoryLimit (MB, default 8192): beyond it the
  /// randomized SVD streams the training frames from the registered meshes
  /// on every pass instead of holding them. 0: no limit.
  vtkSetClampMacro(MemoryLimit, double, 0.0, 1e9);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  ///@{
  /// Replace an output folder the toolkit did not write (default off).
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);
  ///@}

  ///@{
  /// What made the model, kept in model.json.
  vtkSetStdStringFromCharMacro(CommandLine);
  vtkGetCharFromStdStringMacro(CommandLine);
  ///@}

  ///@{
  /// The processes sharing the sequences (default nullptr: this one).
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  /// Builds, projects and writes; false with ErrorMessage. Progress events
  /// (0-0.8 the model, 0.8-1 the projection).
  bool Run();

  ///@{
  /// After Run (on rank 0 for the projection's results).
  vtkPolyData* GetModel();
  vtkTable* GetCoefficients();
  vtkIdType GetNumberOfTrainingFrames() const { return this->TrainingFrames; }
  int GetNumberOfSequences() const { return static_cast<int>(this->Used.size()); }
  long GetNumberOfFlaggedFrames() const { return this->FlaggedFrames; }
  long GetNumberOfProjectedFrames() const { return this->ProjectedFrames; }
  vtkIdType GetNumberOfRegionVertices() const { return this->RegionVertices; }
  double GetMeanResidual() const { return this->MeanResidual; }
  /// The recorded blinks the eyelid motion was learned from (vtkEyelidMotion), 0 where none; its opening's vertices.
  int GetNumberOfBlinks() const { return this->Blinks; }
  int GetNumberOfEyeVertices() const { return this->EyeVertices; }
  bool GetHasLabels() const { return this->HasLabels; }
  /// "gram", "randomized" or "streamed": the SVD the last run took.
  vtkGetCharFromStdStringMacro(UsedMethod);
  int GetNumberOfLeftOutSequences() const { return static_cast<int>(this->LeftOut.size()); }
  const char* GetLeftOutSequence(int i) const { return this->LeftOut[static_cast<std::size_t>(i)].c_str(); }
  /// The output folder written.
  vtkGetCharFromStdStringMacro(WrittenDirectory);
  ///@}

protected:
  vtkCorpusModel();
  ~vtkCorpusModel() override;

  /// The speech sequences and the frames of each the registration flagged for closed eyes.
  using ClosedEyeFrames = std::vector<std::pair<std::string, std::vector<int>>>;

  /// Rank 0's part of Run: the expression vectors and the eyelid motion
  /// beside the model, the model folder (model.vtp, model.json,
  /// coefficients.tsv: every frame projected, Eq. 8.14) replaced as a whole.
  void WriteModelFolder(vtkWeightedPCA* pca, const std::vector<vtkSmartPointer<vtkRegisteredMeshReader>>& readers,
    const std::vector<vtkSmartPointer<vtkTable>>& labels, const std::vector<std::string>& expressionIds,
    const ClosedEyeFrames& closedEyes, const std::string& out);

  std::string OutputDirectory;
  int NumberOfComponents = 50;
  int TrainEvery = 1;
  std::string Region = "mouth";
  int Method = AUTOMATIC;
  double MemoryLimit = 8192.0;
  bool Force = false;
  std::string CommandLine;
  vtkSmartPointer<vtkMultiProcessController> Controller;
  vtkSmartPointer<vtkPolyData> Model;
  vtkSmartPointer<vtkTable> Coefficients;
  vtkIdType TrainingFrames = 0;
  long FlaggedFrames = 0;
  long ProjectedFrames = 0;
  vtkIdType RegionVertices = 0;
  double MeanResidual = 0.0;
  int Blinks = 0;
  int EyeVertices = 0;
  bool HasLabels = false;
  std::string UsedMethod;
  std::vector<std::string> Used;
  std::vector<std::string> LeftOut;
  std::string WrittenDirectory;

private:
  vtkCorpusModel(const vtkCorpusModel&) = delete;
  void operator=(const vtkCorpusModel&) = delete;
};

#endif
