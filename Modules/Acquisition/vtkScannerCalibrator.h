/**
 * @class   vtkScannerCalibrator
 * @brief   Makes a scanner's calibration.json from captures of a flat chessboard or ChArUco board under its structured-light patterns.
 *
 * Each capture (AddCapture: a folder) holds the camera images that the
 * pattern description (DescriptionFileName) lists, of a flat board of
 * BoardSize inner corners (columns x rows) and SquareSize mm, at a pose of its
 * own: a chessboard (BoardType CHESSBOARD, every corner seen), or a ChArUco
 * board (CHARUCO: ArUco markers of MarkerSize mm from Dictionary in its white
 * squares, OpenCV's layout; its corners known by their markers, so that a
 * board seen in part still counts); the description must code both projector axes (Gray code and phase
 * shifting, or any code vtkPhaseShiftReader decodes absolutely). Each capture
 * is decoded (vtkPhaseShiftReader), the board's corners are found in its
 * texture and carried into the projector by the local homography of the
 * decoded pixels around them (the projector as an inverse camera, Moreno and
 * Taubin 2012), and OpenCV's calibrateCamera and stereoCalibrate give the
 * camera's intrinsics and distortion, the projector's intrinsics and its
 * pose (ScannerCalibrationFit.h). A capture without the board, or whose
 * corners do not decode, is named in the skipped list and left out; at least
 * three must remain. Run writes OutputFileName (calibration.json,
 * vtkScannerCalibration, atomically) with CodedAxis as the axis decode
 * triangulates; the reprojection errors per capture say how well each fits.
 */
#ifndef vtkScannerCalibrator_h
#define vtkScannerCalibrator_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkObject.h"
#include "vtkNew.h" // For vtkNew

#include <string>  // For std::string
#include <utility> // For std::pair
#include <vector>  // For std::vector

class vtkScannerCalibration;
namespace articulate
{
struct CalibrationFitOptions;
}

class ARTICULATEACQUISITION_EXPORT vtkScannerCalibrator : public vtkObject
{
public:
  static vtkScannerCalibrator* New();
  vtkTypeMacro(vtkScannerCalibrator, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The captures (folders of camera images) and the description their images follow.
  void AddCapture(const char* folder);
  void RemoveAllCaptures() { this->Captures.clear(); }
  int GetNumberOfCaptures() const { return static_cast<int>(this->Captures.size()); }
  vtkSetStdStringFromCharMacro(DescriptionFileName);
  vtkGetCharFromStdStringMacro(DescriptionFileName);
  ///@}

  ///@{
  /// The board: inner corners along a row and a column (default 9 x 6), the square's side (default 20 mm).
  vtkSetVector2Macro(BoardSize, int);
  vtkGetVector2Macro(BoardSize, int);
  vtkSetClampMacro(SquareSize, double, 1e-3, 1e4);
  vtkGetMacro(SquareSize, double);
  ///@}

  enum BoardTypes
  {
    CHESSBOARD = 0,
    CHARUCO = 1
  };

  ///@{
  /// The board's kind (default CHESSBOARD); a ChArUco board's marker side
  /// (default 0: three quarters of the square) and ArUco dictionary (default
  /// "4X4_250"; "4X4_50" ... "7X7_1000", "ARUCO_ORIGINAL").
  vtkSetClampMacro(BoardType, int, CHESSBOARD, CHARUCO);
  vtkGetMacro(BoardType, int);
  vtkSetClampMacro(MarkerSize, double, 0.0, 1e4);
  vtkGetMacro(MarkerSize, double);
  vtkSetStdStringFromCharMacro(Dictionary);
  vtkGetCharFromStdStringMacro(Dictionary);
  ///@}

  ///@{
  /// The projector axis decode triangulates (vtkScannerCalibration::CODED_X, default, or CODED_Y).
  vtkSetClampMacro(CodedAxis, int, 0, 1);
  vtkGetMacro(CodedAxis, int);
  ///@}

  ///@{
  /// calibration.json to write; it may not be a capture's image or the description.
  vtkSetStdStringFromCharMacro(OutputFileName);
  vtkGetCharFromStdStringMacro(OutputFileName);
  ///@}

  /// Decodes, finds the boards, calibrates and writes; false with ErrorMessage.
  bool Run();

  /// The board to print (BoardSize, SquareSize, BoardType and its markers) as
  /// a PNG of `pixelsPerMillimetre` (e.g. 11.81 for 300 dpi), written
  /// atomically; false with ErrorMessage.
  bool WriteBoardImage(const char* fileName, double pixelsPerMillimetre);
  vtkGetCharFromStdStringMacro(ErrorMessage);

  ///@{
  /// After Run: the calibration; the captures used with their camera and
  /// projector reprojection RMS (pixels); the captures left out and why.
  vtkScannerCalibration* GetCalibration();
  int GetNumberOfUsedCaptures() const { return static_cast<int>(this->Used.size()); }
  std::string GetUsedCapture(int i) const { return this->Used.at(static_cast<std::size_t>(i)); }
  double GetCameraRMS(int i) const { return this->CameraRMS.at(static_cast<std::size_t>(i)); }
  double GetProjectorRMS(int i) const { return this->ProjectorRMS.at(static_cast<std::size_t>(i)); }
  vtkGetMacro(OverallCameraRMS, double);
  vtkGetMacro(OverallProjectorRMS, double);
  vtkGetMacro(StereoRMS, double);
  int GetNumberOfSkippedCaptures() const { return static_cast<int>(this->Skipped.size()); }
  std::string GetSkippedCapture(int i) const { return this->Skipped.at(static_cast<std::size_t>(i)).first; }
  std::string GetSkippedReason(int i) const { return this->Skipped.at(static_cast<std::size_t>(i)).second; }
  ///@}

protected:
  vtkScannerCalibrator();
  ~vtkScannerCalibrator() override;

  /// The kernel's options from the settings.
  articulate::CalibrationFitOptions FitOptions() const;

  std::vector<std::string> Captures;
  std::string DescriptionFileName;
  std::string OutputFileName;
  // Set from CalibrationFitOptions' defaults in the constructor (written once).
  int BoardSize[2] = { 0, 0 };
  double SquareSize = 0.0;
  int BoardType = CHESSBOARD;
  double MarkerSize = 0.0;
  std::string Dictionary;
  int CodedAxis = 0;
  std::string ErrorMessage;
  vtkNew<vtkScannerCalibration> Calibration;
  std::vector<std::string> Used;
  std::vector<double> CameraRMS, ProjectorRMS;
  double OverallCameraRMS = 0.0, OverallProjectorRMS = 0.0, StereoRMS = 0.0;
  std::vector<std::pair<std::string, std::string>> Skipped;

private:
  vtkScannerCalibrator(const vtkScannerCalibrator&) = delete;
  void operator=(const vtkScannerCalibrator&) = delete;
};

#endif
