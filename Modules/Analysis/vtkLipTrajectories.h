/**
 * @class   vtkLipTrajectories
 * @brief   The lip vertices' trajectories of every frame, denoised by a PCA (thesis 10.1.1, Fig. 10.3).
 *
 * Input 0 is a coefficient table (vtkModelProjection, vtkCoefficientTableReader:
 * `Sequence`, `Frame`, `Time`, `Phoneme`, `IsViseme`, `Kept`, `a1`...`aN`),
 * input 1 the morphable model (vtkMorphableModelReader). Each frame is
 * reconstructed at the lip vertices only (Eq. 8.15): 3 V coordinates; a PCA
 * over all frames keeps NumberOfDimensions of them (default 8, the
 * thesis's), which removes the flicker of vertices sliding on the lips.
 *
 * The lip vertices are given (SetLipVertex) or, by default, NumberOfVertices
 * of them (default 9) picked from the model's region: greedily the vertex
 * whose motion over the model is least explained by those chosen before
 * (LipTrajectories.h states the criterion).
 *
 * The output has the input's identifying columns and `Lip1`...`LipD`; with
 * SpeechOnly (default on) only the rows whose `Kept` is nonzero (the frames
 * inside the speech span, between the beeps) are kept.
 */
#ifndef vtkLipTrajectories_h
#define vtkLipTrajectories_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEANALYSIS_EXPORT vtkLipTrajectories : public vtkTableAlgorithm
{
public:
  static vtkLipTrajectories* New();
  vtkTypeMacro(vtkLipTrajectories, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The model (port 1), a vtkPolyData of vtkMorphableModelReader.
  void SetModelConnection(vtkAlgorithmOutput* model) { this->SetInputConnection(1, model); }

  ///@{
  /// Lip vertices picked automatically (default 9, the thesis's).
  vtkSetClampMacro(NumberOfVertices, int, 1, 1000);
  vtkGetMacro(NumberOfVertices, int);
  ///@}

  ///@{
  /// Lip vertices given by their ids in the model; none (default): picked.
  void AddLipVertex(vtkIdType vertex);
  void RemoveAllLipVertices();
  ///@}

  ///@{
  /// Dimensions kept by the denoising PCA (default 8).
  vtkSetClampMacro(NumberOfDimensions, int, 1, 3000);
  vtkGetMacro(NumberOfDimensions, int);
  ///@}

  ///@{
  /// Only the frames of the speech span (`Kept` nonzero; default on).
  vtkSetMacro(SpeechOnly, bool);
  vtkGetMacro(SpeechOnly, bool);
  vtkBooleanMacro(SpeechOnly, bool);
  ///@}

  ///@{
  /// After an update: the lip vertices used and the share of their motion's
  /// variance the kept dimensions hold.
  int GetNumberOfUsedVertices() const { return static_cast<int>(this->UsedVertices.size()); }
  vtkIdType GetUsedVertex(int i) const { return this->UsedVertices[static_cast<std::size_t>(i)]; }
  vtkGetMacro(KeptVarianceShare, double);
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkLipTrajectories();
  ~vtkLipTrajectories() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfVertices = 9;
  std::vector<vtkIdType> LipVertices;
  int NumberOfDimensions = 8;
  bool SpeechOnly = true;
  std::vector<vtkIdType> UsedVertices;
  double KeptVarianceShare = 0.0;
  std::string ErrorMessage;

private:
  vtkLipTrajectories(const vtkLipTrajectories&) = delete;
  void operator=(const vtkLipTrajectories&) = delete;
};

#endif
