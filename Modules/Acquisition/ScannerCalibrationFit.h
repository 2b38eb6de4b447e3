/**
 * @file ScannerCalibrationFit.h
 * @brief Camera and projector calibration from captures of a flat chessboard under the structured-light patterns.
 *
 * Plain C++ kernel of the Acquisition module, over OpenCV's calib3d and
 * aruco. The projector is calibrated as an inverse camera (Moreno and Taubin
 * 2012): each capture of the board is decoded into the projector coordinates
 * every camera pixel sees; the board's inner corners are found in the
 * capture's texture (a chessboard by cv::findChessboardCorners, refined to a
 * hundredth of a pixel by cv::cornerSubPix, all of its corners or none; a
 * ChArUco board, squares with ArUco markers in the white ones, by its
 * markers and cv::aruco::interpolateCornersCharuco, each corner known by its
 * id, so that a board partly out of the image, in a shadow or out of the
 * projector still gives the corners it shows); each corner's projector point is the local homography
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
  /// Which inner corner each point is (row by row from 0); empty: all of
  /// them in that order.
  std::vector<int> Corners;
};

/// The board printed: a chessboard, or a ChArUco board (its markers found, then its corners).
enum class CalibrationBoard
{
  Chessboard,
  Charuco
};

struct ARTICULATEACQUISITION_EXPORT CalibrationFitOptions
{
  int BoardColumns = 9; ///< inner corners along a row
  int BoardRows = 6;    ///< inner corners along a column
  double Square = 20.0; ///< mm
  CalibrationBoard Board = CalibrationBoard::Chessboard;
  /// A ChArUco board's markers: their side (mm; 0: three quarters of
  /// Square) and their ArUco dictionary ("4X4_50" ... "7X7_1000",
  /// "ARUCO_ORIGINAL"). Its squares are one more than the inner corners
  /// each way, the top left one black, as OpenCV draws it.
  double MarkerSize = 0.0;
  std::string Dictionary = "4X4_250";
  /// The least corners a ChArUco board's view gives for it to be used.
  int MinimumCharucoCorners = 12;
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
 * inner corners in the texture" or "only N of the corners decode" (a
 * ChArUco board: fewer than MinimumCharucoCorners corners found or decoded).
 */
ARTICULATEACQUISITION_EXPORT BoardView FindBoard(const std::vector<float>& texture, int width, int height,
  const DecodedStack& decoded, const CalibrationFitOptions& options = {});

/**
 * Throws std::invalid_argument where the board of `options` cannot be: no
 * inner corners, a ChArUco board's unknown dictionary, one with too few
 * markers for its squares, markers not smaller than the squares.
 */
ARTICULATEACQUISITION_EXPORT void CheckCalibrationBoard(const CalibrationFitOptions& options);

/**
 * The board of `options` as an image to print or render (grey levels 0 or
 * 255, row 0 at the top, `pixelsPerMillimetre`, no margin): width x height
 * pixels, the squares one more than the inner corners each way, the top left
 * one black; a ChArUco board's markers as OpenCV draws them. Throws
 * std::invalid_argument for an unknown dictionary or one too small for the
 * board's markers.
 */
ARTICULATEACQUISITION_EXPORT std::vector<unsigned char> DrawCalibrationBoard(
  const CalibrationFitOptions& options, double pixelsPerMillimetre, int& width, int& height);

/**
 * Camera intrinsics and distortion, projector intrinsics and pose from the
 * views (at least 3). Throws std::invalid_argument for fewer.
 */
ARTICULATEACQUISITION_EXPORT CalibrationFitResult FitScannerCalibration(const std::vector<BoardView>& views,
  int cameraWidth, int cameraHeight, int projectorWidth, int projectorHeight, const CalibrationFitOptions& options = {});
} // namespace articulate

#endif
