/**
 * @class   vtkScannerCalibration
 * @brief   Geometry of a structured-light scanner: `calibration.json`.
 *
 * The camera is a pinhole camera with OpenCV's distortion model; the
 * projector is treated as an inverse camera of which only the coordinate
 * along the coded axis is known for each camera pixel (thesis section 3.1;
 * Eq. 3.1 is the special case of parallel axes and a pure baseline). The pose
 * maps camera coordinates to projector coordinates: X_p = R X_c + t, in the
 * corpus's length unit (mm).
 *
 * File layout (JSON):
 * @code
 * {
 *   "format": "articulate-calibration", "version": 1, "units": "mm",
 *   "camera":    { "width": 640, "height": 480, "fx": 800, "fy": 800,
 *                  "cx": 319.5, "cy": 239.5, "distortion": [k1, k2, p1, p2, k3] },
 *   "projector": { "width": 1024, "height": 768, "fx": 1400, "fy": 1400,
 *                  "cx": 511.5, "cy": 383.5, "coded_axis": "x" },
 *   "projector_pose": { "rotation": [r00, r01, ..., r22], "translation": [tx, ty, tz] }
 * }
 * @endcode
 */
#ifndef vtkScannerCalibration_h
#define vtkScannerCalibration_h

#include "ArticulateCoreModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class ARTICULATECORE_EXPORT vtkScannerCalibration : public vtkObject
{
public:
  static vtkScannerCalibration* New();
  vtkTypeMacro(vtkScannerCalibration, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Reads/writes `calibration.json`. Read returns false with ErrorMessage on a
   * bad file (syntax with line number, or the key that is wrong) and leaves the
   * calibration unchanged; Write is atomic.
   */
  bool Read(const std::string& fileName);
  bool Write(const std::string& fileName);
  ///@}

  /**
   * Checks the geometry: positive sizes and focal lengths, a proper rotation
   * (orthonormal, determinant +1, within 1e-6). Sets ErrorMessage when not.
   */
  bool Validate();

  vtkGetCharFromStdStringMacro(ErrorMessage);

  enum CodedAxes
  {
    CODED_X = 0, ///< projector columns are coded (vertical stripes)
    CODED_Y = 1  ///< projector rows are coded (horizontal stripes)
  };

  ///@{
  /// Camera size in pixels (default 640 x 480).
  vtkSetVector2Macro(CameraSize, int);
  vtkGetVector2Macro(CameraSize, int);
  ///@}
  ///@{
  /// Camera focal lengths fx, fy in pixels (default 800, 800).
  vtkSetVector2Macro(CameraFocalLength, double);
  vtkGetVector2Macro(CameraFocalLength, double);
  ///@}
  ///@{
  /// Camera principal point cx, cy in pixels (default image centre).
  vtkSetVector2Macro(CameraPrincipalPoint, double);
  vtkGetVector2Macro(CameraPrincipalPoint, double);
  ///@}
  ///@{
  /// Camera distortion k1, k2, p1, p2, k3 (OpenCV order; default 0).
  vtkSetVectorMacro(CameraDistortion, double, 5);
  vtkGetVectorMacro(CameraDistortion, double, 5);
  ///@}
  ///@{
  /// Projector size in pixels (default 1024 x 768).
  vtkSetVector2Macro(ProjectorSize, int);
  vtkGetVector2Macro(ProjectorSize, int);
  ///@}
  ///@{
  /// Projector focal lengths in pixels (default 1400, 1400).
  vtkSetVector2Macro(ProjectorFocalLength, double);
  vtkGetVector2Macro(ProjectorFocalLength, double);
  ///@}
  ///@{
  /// Projector principal point in pixels (default image centre).
  vtkSetVector2Macro(ProjectorPrincipalPoint, double);
  vtkGetVector2Macro(ProjectorPrincipalPoint, double);
  ///@}
  ///@{
  /// Which projector axis the patterns code (default CODED_X).
  vtkSetClampMacro(CodedAxis, int, CODED_X, CODED_Y);
  vtkGetMacro(CodedAxis, int);
  ///@}
  ///@{
  /// Rotation R (row major) of X_p = R X_c + t (default identity).
  vtkSetVectorMacro(ProjectorRotation, double, 9);
  vtkGetVectorMacro(ProjectorRotation, double, 9);
  ///@}
  ///@{
  /// Translation t of X_p = R X_c + t in mm (default (-200, 0, 0): a 200 mm baseline).
  vtkSetVector3Macro(ProjectorTranslation, double);
  vtkGetVector3Macro(ProjectorTranslation, double);
  ///@}
  ///@{
  /// Length unit (default "mm").
  vtkSetStdStringFromCharMacro(Units);
  vtkGetCharFromStdStringMacro(Units);
  ///@}

protected:
  vtkScannerCalibration() = default;
  ~vtkScannerCalibration() override = default;

  std::string ErrorMessage;
  int CameraSize[2] = { 640, 480 };
  double CameraFocalLength[2] = { 800.0, 800.0 };
  double CameraPrincipalPoint[2] = { 319.5, 239.5 };
  double CameraDistortion[5] = { 0, 0, 0, 0, 0 };
  int ProjectorSize[2] = { 1024, 768 };
  double ProjectorFocalLength[2] = { 1400.0, 1400.0 };
  double ProjectorPrincipalPoint[2] = { 511.5, 383.5 };
  int CodedAxis = CODED_X;
  double ProjectorRotation[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double ProjectorTranslation[3] = { -200.0, 0.0, 0.0 };
  std::string Units = "mm";

private:
  vtkScannerCalibration(const vtkScannerCalibration&) = delete;
  void operator=(const vtkScannerCalibration&) = delete;
};

#endif
