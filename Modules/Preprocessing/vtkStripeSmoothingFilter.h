/**
 * @class   vtkStripeSmoothingFilter
 * @brief   Smooths away the residue of the projected fringes (thesis 7.2).
 *
 * The fringes leave thin undulations on the skin that run along the image
 * rows (the coded axis is x). A horizontal binomial filter of KernelSize taps
 * (default 5), Passes times (default 2), over the valid pixels of
 * `Coordinates` (invalid neighbours left out, weights renormalized) removes
 * them and leaves the eyes and eyebrows, whose details are larger.
 *
 * Beyond the thesis, the same filter can then run ColumnPasses times along
 * the columns, leaving out neighbours more than EdgeStop mm deeper or
 * shallower: the decoder's per-pixel phase noise is not along rows only.
 * With 2 passes, on the Preprocessing benchmark (640x480), the
 * high-frequency residue falls 65 % (rows only: 51 %) and the eye regions'
 * error 0.48 -> 0.23 mm (rows only: 0.29). It is off by default: on the
 * demo's 160x120 corpus every figure downstream came out a little worse
 * with it (registration 3.45 against 3.40 mm RMS, the synthesis's
 * leave-one-out 8.46 against 8.30 mm; BENCHMARKS.md, 2026-12-18). The
 * kernels are in StripeSmoothing.h.
 */
#ifndef vtkStripeSmoothingFilter_h
#define vtkStripeSmoothingFilter_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEPREPROCESSING_EXPORT vtkStripeSmoothingFilter : public vtkImageAlgorithm
{
public:
  static vtkStripeSmoothingFilter* New();
  vtkTypeMacro(vtkStripeSmoothingFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Binomial taps along rows, odd (default 5, the thesis's).
  vtkSetClampMacro(KernelSize, int, 1, 99);
  vtkGetMacro(KernelSize, int);
  ///@}

  ///@{
  /// Passes of the filter (default 2, the thesis's).
  vtkSetClampMacro(Passes, int, 0, 100);
  vtkGetMacro(Passes, int);
  ///@}

  ///@{
  /// Passes of the same filter along columns, respecting edges (beyond the
  /// thesis, against the decoder's per-pixel noise; default 0, the thesis's
  /// rows only; 2 measured best for its cost).
  vtkSetClampMacro(ColumnPasses, int, 0, 100);
  vtkGetMacro(ColumnPasses, int);
  ///@}

  ///@{
  /// The depth step (mm) between neighbours in a column that the column
  /// filter does not smooth across (default 3: of 0.5 to 5 and none, 3 and
  /// 5 smoothed the eye regions most on the Preprocessing benchmark).
  vtkSetClampMacro(EdgeStop, double, 0.0, 1e6);
  vtkGetMacro(EdgeStop, double);
  ///@}

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkStripeSmoothingFilter() = default;
  ~vtkStripeSmoothingFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int KernelSize = 5;
  int Passes = 2;
  int ColumnPasses = 0;
  double EdgeStop = 3.0;
  std::string ErrorMessage;

private:
  vtkStripeSmoothingFilter(const vtkStripeSmoothingFilter&) = delete;
  void operator=(const vtkStripeSmoothingFilter&) = delete;
};

#endif
