/**
 * @class   vtkExpressionVectors
 * @brief   Adds expression vectors (thesis 8.5) to a morphable model.
 *
 * Input 0 is the model polydata; every connection of input 1 a registered
 * expression sequence (neutral first, then the expression's onset and hold,
 * on the model's reference grid), named in the same order with
 * AddExpressionName. For each, the displacement of its peak frame from its
 * neutral first frame (ExpressionVector.h) becomes the point array
 * `Expression_<name>` of the output (a copy of the model), which
 * vtkMorphableModelWriter stores with it and vtkModelReconstruction adds on
 * top of any face with a weight curve. Field data `ExpressionNames`,
 * `ExpressionPeakFrames` (the peak's frame in its sequence) and
 * `ExpressionRMS` (mm) describe them.
 */
#ifndef vtkExpressionVectors_h
#define vtkExpressionVectors_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEMODEL_EXPORT vtkExpressionVectors : public vtkPolyDataAlgorithm
{
public:
  static vtkExpressionVectors* New();
  vtkTypeMacro(vtkExpressionVectors, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetModelConnection(vtkAlgorithmOutput* model) { this->SetInputConnection(0, model); }
  /// An expression sequence and its name (happiness, sadness, ...).
  void AddExpression(vtkAlgorithmOutput* sequence, const char* name);
  void RemoveAllExpressions();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkExpressionVectors();
  ~vtkExpressionVectors() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<std::string> Names;
  std::string ErrorMessage;

private:
  vtkExpressionVectors(const vtkExpressionVectors&) = delete;
  void operator=(const vtkExpressionVectors&) = delete;
};

#endif
