/**
 * @class   vtkHoleFillFilter
 * @brief   Fills the holes a scan frame's face encloses (thesis 7.2).
 *
 * Holes are the invalid regions that do not touch the image border (the
 * background around the face does) and have at most MaximumHoleSize pixels:
 * the shadows and occlusions beside the nose, under the chin. Each is filled
 * row by row by linear interpolation between the valid pixels on either
 * side, then Iterations passes, along rows and columns alternately, smooth the
 * first derivative across the filling with a normalized binomial kernel of
 * KernelSize taps and integrate it again, so that the flat filling is pushed
 * out until it continues the surrounding surface (Fig. 7.4). Only filled
 * pixels change; they become valid and are marked in the `Filled` array.
 * The kernel is in HoleFilling.h.
 */
#ifndef vtkHoleFillFilter_h
#define vtkHoleFillFilter_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEPREPROCESSING_EXPORT vtkHoleFillFilter : public vtkImageAlgorithm
{
public:
  static vtkHoleFillFilter* New();
  vtkTypeMacro(vtkHoleFillFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Binomial taps of the derivative smoothing, odd (default 9, the thesis's).
  vtkSetClampMacro(KernelSize, int, 1, 99);
  vtkGetMacro(KernelSize, int);
  ///@}

  ///@{
  /// Smoothing iterations, rows and columns alternately (default 10, the thesis's).
  vtkSetClampMacro(Iterations, int, 0, 1000);
  vtkGetMacro(Iterations, int);
  ///@}

  ///@{
  /// The largest hole filled, in pixels (default 5000; 0: any enclosed hole).
  vtkSetClampMacro(MaximumHoleSize, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumHoleSize, vtkIdType);
  ///@}

  ///@{
  /// Valid pixels within this many steps of a hole are refilled with it
  /// (default 0: the thesis's filling; a decoder's shadow edges are its least
  /// reliable pixels).
  vtkSetClampMacro(BorderWidth, int, 0, 100);
  vtkGetMacro(BorderWidth, int);
  ///@}

  /// Pixels filled by the last update.
  vtkGetMacro(NumberOfFilledPixels, vtkIdType);

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkHoleFillFilter();
  ~vtkHoleFillFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The kernel's defaults (HoleFilling.h's HoleFillOptions), set in the
  // constructor: written once.
  int KernelSize;
  int Iterations;
  vtkIdType MaximumHoleSize = 5000;
  int BorderWidth;
  vtkIdType NumberOfFilledPixels = 0;
  std::string ErrorMessage;

private:
  vtkHoleFillFilter(const vtkHoleFillFilter&) = delete;
  void operator=(const vtkHoleFillFilter&) = delete;
};

#endif
