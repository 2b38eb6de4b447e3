/**
 * @class   vtkWeightedPCA
 * @brief   The morphable model of articulation: weighted PCA of registered meshes (thesis 8.4.1, Eqs 8.11-8.13).
 *
 * Every input connection of port 0 is a sequence of registered meshes (time
 * steps of vtkRegisteredMeshReader: the reference grid's vertices in each
 * frame); the filter pulls every TrainEvery-th time step of each, one mesh
 * at a time, twice (the kernel's two passes, WeightedPCA.h). Port 1 takes
 * each sequence's frame labels (vtkTable with Frame and Phoneme, Core's
 * ReadFrameLabels), in the same order: the mouth region needs them. The region of
 * the PCA is the mouth by default (RegionToMouth: the vertices that move
 * when the actor speaks and rest when he is silent, the lips and the jaw,
 * with RegionMargin mm around them: MouthRegion.h),
 * the whole face (RegionToFace: plain PCA), or per-vertex weights given with
 * SetRegionWeights (RegionToWeights). The components span the data and keep
 * the correlation between the mouth and the rest of the face; blinks and
 * brows do not pull them.
 *
 * The output is the model polydata of MorphableModel.h: the mean mesh with
 * `MeanTexture`, `Region` and `PC01`... (3-component, per vertex), variances
 * in the field data. vtkMorphableModelWriter stores it; vtkModelProjection
 * projects sequences onto it (Eq. 8.14).
 *
 * With a Controller of several processes (vtkMPIController under mpirun),
 * each process's filter holds some of the sequences (rank r's after rank
 * r - 1's in the training order) and the kernel's sums are reduced over the
 * ranks: every process outputs the model one process would make of all the
 * sequences.
 */
#ifndef vtkWeightedPCA_h
#define vtkWeightedPCA_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string

class vtkDataArray;
class vtkMultiProcessController;

class ARTICULATEMODEL_EXPORT vtkWeightedPCA : public vtkPolyDataAlgorithm
{
public:
  static vtkWeightedPCA* New();
  vtkTypeMacro(vtkWeightedPCA, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The labels of the next sequence (port 1), in the order of port 0's.
  void AddLabelsData(vtkDataObject* labels) { this->AddInputDataObject(1, labels); }
  void AddLabelsConnection(vtkAlgorithmOutput* labels) { this->AddInputConnection(1, labels); }

  ///@{
  /// Components kept (default 50, thesis 8.4; at most the training frames - 1).
  vtkSetClampMacro(NumberOfComponents, int, 1, 10000);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

  ///@{
  /// Train on every n-th frame of each sequence (default 1: all; the thesis
  /// took every 10th "for numerical reasons").
  vtkSetClampMacro(TrainEvery, int, 1, 100000);
  vtkGetMacro(TrainEvery, int);
  ///@}

  enum Methods
  {
    GRAM = 0,       ///< exact, O(m^2) memory: up to a few thousand frames
    RANDOMIZED = 1, ///< Halko-Martinsson-Tropp: whole corpora
    STREAMED = 2    ///< RANDOMIZED with the frames read again on every pass
  };
  ///@{
  /// How the SVD of the reduced data is found (default GRAM; see
  /// WeightedPCA.h and BENCHMARKS.md for when each is faster).
  vtkSetClampMacro(Method, int, GRAM, STREAMED);
  vtkGetMacro(Method, int);
  void SetMethodToGram() { this->SetMethod(GRAM); }
  void SetMethodToRandomized() { this->SetMethod(RANDOMIZED); }
  void SetMethodToStreamed() { this->SetMethod(STREAMED); }
  ///@}

  ///@{
  /// RANDOMIZED: the most memory, in MB, the region's training vectors may
  /// take in memory (8 bytes per coordinate and frame; default 8192, the
  /// memory the thesis-size model may take: BENCHMARKS.md, Model); a larger
  /// corpus is STREAMED instead (2.3-2.9x the time), so that memory stops
  /// growing with the number of frames. 0: no limit.
  vtkSetClampMacro(MemoryLimit, double, 0.0, 1e9);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  /// Whether the last run streamed the training vectors (STREAMED, or
  /// RANDOMIZED above MemoryLimit).
  bool GetStreamed() const { return this->Streamed; }

  ///@{
  /// The randomized SVD's extra sketch columns (default 10), power
  /// iterations (default 2) and seed (default 1).
  vtkSetClampMacro(Oversampling, int, 0, 1000);
  vtkGetMacro(Oversampling, int);
  vtkSetClampMacro(PowerIterations, int, 0, 20);
  vtkGetMacro(PowerIterations, int);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  enum Regions
  {
    MOUTH = 0,  ///< the lips and jaw, found from their motion in speech (default; needs labels)
    FACE = 1,   ///< every vertex, weight 1: plain PCA
    WEIGHTS = 2 ///< the array given with SetRegionWeights
  };
  ///@{
  /// The region the variance is measured on.
  vtkSetClampMacro(Region, int, MOUTH, WEIGHTS);
  vtkGetMacro(Region, int);
  void SetRegionToMouth() { this->SetRegion(MOUTH); }
  void SetRegionToFace() { this->SetRegion(FACE); }
  void SetRegionToWeights() { this->SetRegion(WEIGHTS); }
  ///@}

  ///@{
  /// Per-vertex weights (>= 0, one per vertex of the reference grid) for
  /// RegionToWeights.
  void SetRegionWeights(vtkDataArray* weights);
  vtkDataArray* GetRegionWeights();
  ///@}

  ///@{
  /// The mouth region: vertices within this many mm of the moving patch (default 10).
  vtkSetClampMacro(RegionMargin, double, 0.0, 1000.0);
  vtkGetMacro(RegionMargin, double);
  ///@}

  ///@{
  /// The mouth region: vertices moving more than this fraction of the most
  /// active ones (default 0.2; see MouthRegion.h).
  vtkSetClampMacro(ActivityFraction, double, 0.0, 1.0);
  vtkGetMacro(ActivityFraction, double);
  ///@}

  ///@{
  /// The processes sharing the sequences (default nullptr: this one alone).
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  /// Training frames of the last run (of every rank).
  vtkIdType GetNumberOfTrainingFrames() const { return this->TrainingFrames; }

  /// "reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkWeightedPCA();
  ~vtkWeightedPCA() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfComponents = 50;
  int TrainEvery = 1;
  int Method = GRAM;
  double MemoryLimit = 8192.0;
  bool Streamed = false;
  int Oversampling = 10;
  int PowerIterations = 2;
  unsigned int Seed = 1;
  int Region = MOUTH;
  double RegionMargin = 10.0;
  double ActivityFraction = 0.2;
  vtkSmartPointer<vtkDataArray> RegionWeights;
  vtkSmartPointer<vtkMultiProcessController> Controller;
  vtkIdType TrainingFrames = 0;
  std::string ErrorMessage;

private:
  vtkWeightedPCA(const vtkWeightedPCA&) = delete;
  void operator=(const vtkWeightedPCA&) = delete;
};

#endif
