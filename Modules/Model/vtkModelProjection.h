/**
 * @class   vtkModelProjection
 * @brief   Projects registered sequences onto a morphable model: the coefficient table (thesis 8.4.3, Eq. 8.14).
 *
 * Input 0 is the model (the polydata of vtkWeightedPCA or
 * vtkMorphableModelReader); every connection of input 1 a sequence of
 * registered meshes, each time step of which is pulled in turn (one mesh in
 * memory); input 2, optional, the frame labels of each sequence in the same
 * order (vtkTable with Frame, Phoneme, IsViseme, Kept: ReadFrameLabels of
 * Core). Each frame's coefficients are a_k = u~_k . x~ over the model's
 * region (Eq. 8.14, the region's components being orthonormal there although
 * the whole-face ones are not).
 *
 * The output is the coefficient table of DESIGN.md section 3, one row per
 * frame: `Sequence`, `Frame`, `Time`, `Phoneme`, `IsViseme`, `Kept`,
 * `Residual` (RMS in mm over the region's vertices between the frame and
 * its reconstruction by Eq. 8.15: what the model misses), then `a1`...`aN`.
 * Without labels the phoneme is empty and IsViseme and Kept are 0.
 */
#ifndef vtkModelProjection_h
#define vtkModelProjection_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkModelProjection : public vtkTableAlgorithm
{
public:
  static vtkModelProjection* New();
  vtkTypeMacro(vtkModelProjection, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The model (port 0), a sequence to project (port 1, repeatable), its labels (port 2).
  void SetModelConnection(vtkAlgorithmOutput* model) { this->SetInputConnection(0, model); }
  void AddSequenceConnection(vtkAlgorithmOutput* sequence) { this->AddInputConnection(1, sequence); }
  void AddLabelsConnection(vtkAlgorithmOutput* labels) { this->AddInputConnection(2, labels); }
  void AddLabelsData(vtkDataObject* labels) { this->AddInputDataObject(2, labels); }

  ///@{
  /// Coefficients per frame: the model's first N (default 0: all of them).
  vtkSetClampMacro(NumberOfCoefficients, int, 0, 10000);
  vtkGetMacro(NumberOfCoefficients, int);
  ///@}

  /// After an update: the RMS over all projected frames of Residual (mm).
  vtkGetMacro(MeanResidual, double);

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkModelProjection();
  ~vtkModelProjection() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfCoefficients = 0;
  double MeanResidual = 0.0;
  std::string ErrorMessage;

private:
  vtkModelProjection(const vtkModelProjection&) = delete;
  void operator=(const vtkModelProjection&) = delete;
};

#endif
