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
 * That is Method DERIVATIVE_SMOOTHING.
 *
 * The default, Method BIHARMONIC (beyond the thesis), starts from the same
 * linear filling and solves each hole for the surface of least curvature
 * and Tension (a membrane), its border's SoftBorderWidth valid pixels robust
 * data, holes of CoarseHoleSize pixels or more at half resolution
 * (BiharmonicFilling.h): 0.46x the depth error of OpenCV's Telea inpainting
 * on the Preprocessing benchmark's decoded frames, where the thesis's
 * filling was 1.0x (BENCHMARKS.md). The kernels are in
 * HoleFilling.h and BiharmonicFilling.h.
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

  enum Methods
  {
    DERIVATIVE_SMOOTHING = 0, ///< the thesis's (7.2)
    BIHARMONIC = 1            ///< least curvature and tension, robust border (default)
  };

  ///@{
  /// How a hole is filled (default BIHARMONIC).
  vtkSetClampMacro(Method, int, DERIVATIVE_SMOOTHING, BIHARMONIC);
  vtkGetMacro(Method, int);
  void SetMethodToDerivativeSmoothing() { this->SetMethod(DERIVATIVE_SMOOTHING); }
  void SetMethodToBiharmonic() { this->SetMethod(BIHARMONIC); }
  ///@}

  /// "derivative-smoothing", "biharmonic"; a method's name and its value back
  /// (-1 for no method's name).
  static const char* GetMethodName(int method);
  static int GetMethodFromName(const std::string& name);

  ///@{
  /// BIHARMONIC: the membrane's weight beside the curvature (default 1).
  vtkSetClampMacro(Tension, double, 0.0, 1e6);
  vtkGetMacro(Tension, double);
  ///@}

  ///@{
  /// BIHARMONIC: the valid pixels this close to a hole that are robust data
  /// rather than fixed (default 8).
  vtkSetClampMacro(SoftBorderWidth, int, 0, 100);
  vtkGetMacro(SoftBorderWidth, int);
  ///@}

  ///@{
  /// BIHARMONIC: the border's noise scale in mm (the Cauchy weights'; default 1).
  vtkSetClampMacro(BorderNoise, double, 1e-6, 1e6);
  vtkGetMacro(BorderNoise, double);
  ///@}

  ///@{
  /// BIHARMONIC: the border's reweighting iterations (default 1).
  vtkSetClampMacro(RobustIterations, int, 0, 100);
  vtkGetMacro(RobustIterations, int);
  ///@}

  ///@{
  /// BIHARMONIC: holes of at least this many pixels are solved at half
  /// resolution and interpolated back (BiharmonicFillOptions::CoarseHoleSize;
  /// 0: none).
  vtkSetClampMacro(CoarseHoleSize, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(CoarseHoleSize, vtkIdType);
  ///@}

  ///@{
  /// BIHARMONIC: only the depth z solved, x and y following it along each
  /// pixel's ray (HoleFillOptions::RayDepthChannel; off by default:
  /// BENCHMARKS.md, 2026-12-18).
  vtkSetMacro(AlongRays, bool);
  vtkGetMacro(AlongRays, bool);
  vtkBooleanMacro(AlongRays, bool);
  ///@}

  ///@{
  /// DERIVATIVE_SMOOTHING: binomial taps of the derivative smoothing, odd (default 9, the thesis's).
  vtkSetClampMacro(KernelSize, int, 1, 99);
  vtkGetMacro(KernelSize, int);
  ///@}

  ///@{
  /// DERIVATIVE_SMOOTHING: iterations, rows and columns alternately (default 10, the thesis's).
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
  /// (default 2; the thesis: 0): a decoder's shadow edges are its least
  /// reliable pixels.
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
  int Method;
  double Tension;
  int SoftBorderWidth;
  double BorderNoise;
  int RobustIterations;
  vtkIdType CoarseHoleSize;
  bool AlongRays = false;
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
