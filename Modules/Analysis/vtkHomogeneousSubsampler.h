/**
 * @class   vtkHomogeneousSubsampler
 * @brief   Thins recorded frames to an even distribution before LLE (thesis 10.1.2, Fig. 10.4).
 *
 * The input is a vtkTable, one row a frame, with its coordinates in the
 * columns PREFIX1, PREFIX2, ... (InputColumnPrefix, default `Lip`: the
 * output of vtkLipTrajectories) and a label column (LabelColumn, default
 * `Phoneme`). The rows are run through in order: one closer than the
 * Threshold k to a row kept before it is removed, and its label goes to its
 * closest kept row (articulate::subsampling, HomogeneousSubsampling.h).
 *
 * Output 0 is the input with `Retained` (1 kept, 0 removed),
 * `Representative` (the kept row a row's label went to; itself when kept)
 * and `Labels` (of a kept row: its own label and those of the rows it
 * represents, in row order, space-separated; empty for a removed row).
 * Output 1 is the reduction curve (`Threshold`, `Remaining`: the rows left
 * at each threshold, thesis Fig. 10.4).
 *
 * A negative Threshold (the default) takes the curve's knee: where the
 * steep fall begins, found by the Kneedle criterion on the curve up to its
 * steepest step (HomogeneousSubsampling.h).
 */
#ifndef vtkHomogeneousSubsampler_h
#define vtkHomogeneousSubsampler_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEANALYSIS_EXPORT vtkHomogeneousSubsampler : public vtkTableAlgorithm
{
public:
  static vtkHomogeneousSubsampler* New();
  vtkTypeMacro(vtkHomogeneousSubsampler, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// k, in the units of the coordinates; negative (default -1): the knee of
  /// the reduction curve.
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// Thresholds the reduction curve is measured at (default 40), evenly from
  /// 0 to the one that leaves CurveEndShare of the rows (default 0.5: the
  /// knee lies where most rows are still kept, thesis Fig. 10.4).
  vtkSetClampMacro(CurveSteps, int, 3, 10000);
  vtkGetMacro(CurveSteps, int);
  vtkSetClampMacro(CurveEndShare, double, 0.001, 0.999);
  vtkGetMacro(CurveEndShare, double);
  ///@}

  ///@{
  /// The coordinates' columns (default `Lip`) and the label column (default
  /// `Phoneme`; empty: no labels are moved).
  vtkSetStdStringFromCharMacro(InputColumnPrefix);
  vtkGetCharFromStdStringMacro(InputColumnPrefix);
  vtkSetStdStringFromCharMacro(LabelColumn);
  vtkGetCharFromStdStringMacro(LabelColumn);
  ///@}

  ///@{
  /// After an update: the threshold used and the rows kept.
  vtkGetMacro(UsedThreshold, double);
  vtkGetMacro(NumberOfRetainedRows, vtkIdType);
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkHomogeneousSubsampler();
  ~vtkHomogeneousSubsampler() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Threshold = -1.0;
  int CurveSteps = 40;
  double CurveEndShare = 0.5;
  std::string InputColumnPrefix = "Lip";
  std::string LabelColumn = "Phoneme";
  double UsedThreshold = 0.0;
  vtkIdType NumberOfRetainedRows = 0;
  std::string ErrorMessage;

private:
  vtkHomogeneousSubsampler(const vtkHomogeneousSubsampler&) = delete;
  void operator=(const vtkHomogeneousSubsampler&) = delete;
};

#endif
