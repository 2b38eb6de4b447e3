/**
 * @class   vtkModelReconstruction
 * @brief   Faces from coefficients: s = sum_k a_k u_k + mean (thesis Eq. 8.15), as a time series.
 *
 * Input 0 is the model polydata, input 1 a coefficient table (the rows of
 * vtkModelProjection, vtkCoefficientTableReader, or a synthesized
 * trajectory: any vtkTable with `Time` and `a1`...`aN`). With SequenceId set,
 * only that sequence's rows are used (the table's `Sequence` column);
 * otherwise all rows. The output publishes the rows' times as TIME_STEPS and
 * is, for the requested time, the model's mesh with the row's shape
 * (the row at that time, or the last before it) and the mean texture as
 * `Texture`: what Export writes and Views shows. Expression vectors of the
 * model (vtkExpressionVectors, thesis 8.5) are added on top with a weight
 * curve of keyframes per expression (AddExpressionKeyframe: linear between
 * keyframes, held beyond them): s + w(t) e. Where the model holds an
 * eyelid motion (vtkEyelidMotion, thesis 12.2), blinks (AddBlink: the lid
 * closes in 80 ms, stays shut 50 ms and opens in 150 ms,
 * ArticulateEyeSchedule.h) and gaze keyframes (AddGazeKeyframe, degrees)
 * move the lids and the eyes' texture (EyelidMotion.h); blinks or gaze
 * asked of a model without one are refused.
 */
#ifndef vtkModelReconstruction_h
#define vtkModelReconstruction_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include "ArticulateEyeSchedule.h" // For articulate::GazeKeyframe
#include "ExpressionVector.h"      // For articulate::ExpressionCurves

#include <map>    // For std::map
#include <memory> // For std::shared_ptr
#include <string> // For std::string
#include <utility> // For std::pair
#include <vector> // For std::vector

namespace articulate
{
class EyeAnimator;
}

class ARTICULATEMODEL_EXPORT vtkModelReconstruction : public vtkPolyDataAlgorithm
{
public:
  static vtkModelReconstruction* New();
  vtkTypeMacro(vtkModelReconstruction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetModelConnection(vtkAlgorithmOutput* model) { this->SetInputConnection(0, model); }
  void SetCoefficientsConnection(vtkAlgorithmOutput* table) { this->SetInputConnection(1, table); }

  ///@{
  /// The sequence whose rows are reconstructed (default empty: every row).
  vtkSetStdStringFromCharMacro(SequenceId);
  vtkGetCharFromStdStringMacro(SequenceId);
  ///@}

  ///@{
  /// The weight of an expression of the model at a time (keyframes of its
  /// weight curve; 1 is the recorded expression's peak).
  void AddExpressionKeyframe(const char* expression, double time, double weight);
  void RemoveAllExpressionKeyframes();
  ///@}

  ///@{
  /// Blinks starting at these times, s, and the gaze (degrees: x along the
  /// eyes' horizontal axis, y up; linear between keyframes, held beyond).
  void AddBlink(double start);
  void RemoveAllBlinks();
  void AddGazeKeyframe(double time, double x, double y);
  void RemoveAllGazeKeyframes();
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkModelReconstruction();
  ~vtkModelReconstruction() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string SequenceId;
  std::string ErrorMessage;
  std::vector<vtkIdType> Rows;
  articulate::ExpressionCurves Expressions;
  std::vector<double> Times;
  std::vector<double> Blinks;
  std::vector<articulate::GazeKeyframe> Gaze;
  // The eyes drawn from the model (the opening's geometry), kept while the model is unchanged.
  std::shared_ptr<const articulate::EyeAnimator> Eyes;
  vtkMTimeType EyesTime = 0;

private:
  vtkModelReconstruction(const vtkModelReconstruction&) = delete;
  void operator=(const vtkModelReconstruction&) = delete;
};

#endif
