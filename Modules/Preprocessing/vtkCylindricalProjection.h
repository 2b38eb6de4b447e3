/**
 * @class   vtkCylindricalProjection
 * @brief   An aligned scan frame as a map over (phi, h) around the head's vertical axis (thesis 4.1, 8.2).
 *
 * The projection axis traverses the head vertically in the middle. Each
 * point d = p - AxisOrigin has its height h = d . AxisDirection, its
 * `Radius` r = |d - h AxisDirection| (Eq. 8.1: the radius relative to the
 * vertical axis, which varies little along the cheeks) and its angle phi
 * around the axis, 0 towards the camera (-z), growing to the camera's right.
 * The scan's grid (two
 * triangles per 2 x 2 block of valid pixels) is rasterized into the map
 * (MapSize cells over PhiRange x HeightRange), r and `Texture` interpolated
 * linearly, the outermost surface kept where two overlap; `Valid` marks the
 * cells covered and `ScanPixel` (2 components) the scan pixel each cell
 * samples, for resampling through flows later. Row 0 of the map is the
 * lowest height.
 *
 * The axis: AxisDirection (default (0, -1, 0): up in the camera frame) and
 * AxisOrigin; with AutomaticAxis (default on) the origin is fitted to the
 * frame (least-squares circle through the points seen along the axis, Kasa's
 * fit) and HeightRange, when its two values are equal, is centred on the
 * points' median height. The axis used is kept in field data `AxisOrigin`,
 * `AxisDirection`, `PhiRange`, `HeightRange`.
 */
#ifndef vtkCylindricalProjection_h
#define vtkCylindricalProjection_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEPREPROCESSING_EXPORT vtkCylindricalProjection : public vtkImageAlgorithm
{
public:
  static vtkCylindricalProjection* New();
  vtkTypeMacro(vtkCylindricalProjection, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Map cells (default 320 x 320).
  vtkSetVector2Macro(MapSize, int);
  vtkGetVector2Macro(MapSize, int);
  ///@}

  ///@{
  /// Angles covered, radians (default -pi/2 to pi/2: the face's half of the head).
  vtkSetVector2Macro(PhiRange, double);
  vtkGetVector2Macro(PhiRange, double);
  ///@}

  ///@{
  /// Heights covered, mm; equal values (default 0, 0): 240 mm around the median height.
  vtkSetVector2Macro(HeightRange, double);
  vtkGetVector2Macro(HeightRange, double);
  ///@}

  ///@{
  /// The axis (origin in mm, direction normalized here).
  vtkSetVector3Macro(AxisOrigin, double);
  vtkGetVector3Macro(AxisOrigin, double);
  vtkSetVector3Macro(AxisDirection, double);
  vtkGetVector3Macro(AxisDirection, double);
  ///@}

  ///@{
  /// Fit the axis origin to each frame (default on); off: AxisOrigin as given.
  vtkSetMacro(AutomaticAxis, bool);
  vtkGetMacro(AutomaticAxis, bool);
  vtkBooleanMacro(AutomaticAxis, bool);
  ///@}

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCylindricalProjection() = default;
  ~vtkCylindricalProjection() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MapSize[2] = { 320, 320 };
  double PhiRange[2] = { -1.5707963267948966, 1.5707963267948966 };
  double HeightRange[2] = { 0.0, 0.0 };
  double AxisOrigin[3] = { 0.0, 0.0, 480.0 };
  double AxisDirection[3] = { 0.0, -1.0, 0.0 };
  bool AutomaticAxis = true;
  std::string ErrorMessage;

private:
  vtkCylindricalProjection(const vtkCylindricalProjection&) = delete;
  void operator=(const vtkCylindricalProjection&) = delete;
};

#endif
