/**
 * @file ScannerCalibrationFit.h
 * @brief Camera and projector calibration from captures of a flat chessboard under the structured-light patterns.
 *
 * Plain C++ kernel of the Acquisition module, over OpenCV's calib3d. The
 * projector is calibrated as an inverse camera (Moreno and Taubin 2012): each
 * capture of the board is decoded into the projector coordinates every camera
 * pixel sees; the board's inner corners are found in the capture's texture
 * (cv::findChessboardCorners, refined to a tenth of a pixel by
 * cv::cornerSubPix); each corner's projector point is the local homography
 * of the decoded pixels around it (a window of WindowRadius pixels, robust to
 * single wrong pixels) applied to the corner. The camera's intrinsics and
 * lens distortion (k1 k2 p1 p2 k3) come from cv::calibrateCamera on the
 * camera corners, the projector's (pinhole: calibration.json holds no
 * projector distortion) from the projector points, and the projector's pose
 * (X_p = R X_c + t) from cv::stereoCalibrate with both fixed. Per capture the
 * reprojection RMS of camera and projector is reported; a capture where the
 * board is not found, or too few corners decode, is named and left out.
 */
#ifndef ScannerCalibrationFit_h
#define ScannerCalibrationFit_h

#include "ArticulateAcquisitionModule.h" // For export macro

#include <array>  // For std::array
#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct DecodedStack;

struct ARTICULATEACQUISITION_EXPORT BoardView
{
  std::string Name;
  /// The inner corners in the camera image (pixels, row 0 at the top), row
  /// by row as the board's points.
  std::vector<std::array<double, 2>> Camera;
  /// Their projector points (pixels, row 0 at the top).
  std::vector<std::array<double, 2>> Projector;
};

struct ARTICULATEACQUISITION_EXPORT CalibrationFitOptions
{
  int BoardColumns = 9; ///< inner corners along a row
  int BoardRows = 6;    ///< inner corners along a column
  double Square = 20.0; ///< mm
  /// Half the side of the window of decoded pixels whose homography maps a
  /// corner into the projector (pixels).
  int WindowRadius = 12;
};

struct ARTICULATEACQUISITION_EXPORT CalibrationFitResult
{
  double CameraF[2] = { 0, 0 }, CameraC[2] = { 0, 0 };
  double CameraDistortion[5] = { 0, 0, 0, 0, 0 };
  double ProjectorF[2] = { 0, 0 }, ProjectorC[2] = { 0, 0 };
  double R[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double T[3] = { 0, 0, 0 };
  /// Reprojection RMS (pixels) over all captures, camera and projector, and
  /// per capture in the order of the views used.
  double CameraRMS = 0, ProjectorRMS = 0, StereoRMS = 0;
  std::vector<double> ViewCameraRMS, ViewProjectorRMS;
};

/**
 * The board's view in one capture: its corners in `texture` (width x height
 * grey values, VTK order: row 0 at the bottom) and their projector points
 * from `decoded` (both axes). Throws std::runtime_error "no board of C x R
 * inner corners in the texture" or "only N of the corners decode".
 */
ARTICULATEACQUISITION_EXPORT BoardView FindBoard(const std::vector<float>& texture, int width, int height,
  const DecodedStack& decoded, const CalibrationFitOptions& options = {});

/**
 * Camera intrinsics and distortion, projector intrinsics and pose from the
 * views (at least 3). Throws std::invalid_argument for fewer.
 */
ARTICULATEACQUISITION_EXPORT CalibrationFitResult FitScannerCalibration(const std::vector<BoardView>& views,
  int cameraWidth, int cameraHeight, int projectorWidth, int projectorHeight, const CalibrationFitOptions& options = {});
} // namespace articulate

#endif
