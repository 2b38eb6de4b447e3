// articulate calibrate: the scanner's calibration.json from captures of a
// flat chessboard or ChArUco board under its patterns (vtkScannerCalibrator).
#include "ArticulateAcquisitionCommands.h"

#include "ArticulateProgress.h"

#include "vtkNew.h"
#include "vtkScannerCalibration.h"
#include "vtkScannerCalibrator.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
struct CalibrateOptions
{
  std::vector<std::string> Captures;
  std::string Spec;
  std::string Board; // the calibrator's defaults (AddCalibrateCommand)
  double Square = 0.0;
  std::string BoardType = "chessboard";
  double Marker = 0.0;
  std::string Dictionary;
  std::string CodedAxis = "x";
  std::string Out;
  std::string DrawBoard;
  double PixelsPerMillimetre = 300.0 / 25.4;
};

void RunCalibrate(const CalibrateOptions& o)
{
  int columns = 0, rows = 0;
  ParseSize(o.Board, columns, rows, "--board");
  if (o.CodedAxis != "x" && o.CodedAxis != "y")
  {
    throw CommandError("--coded-axis '" + o.CodedAxis + "' is not x or y");
  }
  if (o.BoardType != "chessboard" && o.BoardType != "charuco")
  {
    throw CommandError("--board-type '" + o.BoardType + "' is not chessboard or charuco");
  }
  vtkNew<vtkScannerCalibrator> calibrator;
  ObserveErrors(calibrator);
  calibrator->SetBoardSize(columns, rows);
  calibrator->SetSquareSize(o.Square);
  calibrator->SetBoardType(o.BoardType == "charuco" ? vtkScannerCalibrator::CHARUCO : vtkScannerCalibrator::CHESSBOARD);
  calibrator->SetMarkerSize(o.Marker);
  calibrator->SetDictionary(o.Dictionary.c_str());
  if (!o.DrawBoard.empty())
  {
    if (!calibrator->WriteBoardImage(o.DrawBoard.c_str(), o.PixelsPerMillimetre))
    {
      throw CommandError(calibrator->GetErrorMessage());
    }
    Say("[calibrate] the " + o.BoardType + " of " + o.Board + " inner corners, " + Fixed(o.Square, 2) + " mm squares, to " +
      o.DrawBoard + " at " + Fixed(o.PixelsPerMillimetre * 25.4, 0) + " dpi: print it at that size, flat");
    return;
  }
  if (o.Captures.empty() || o.Spec.empty() || o.Out.empty())
  {
    throw CommandError("calibrate needs captures, --spec and -o (or --draw-board FILE.png)");
  }
  for (const std::string& capture : o.Captures)
  {
    calibrator->AddCapture(capture.c_str());
  }
  calibrator->SetDescriptionFileName(o.Spec.c_str());
  calibrator->SetCodedAxis(o.CodedAxis == "y" ? vtkScannerCalibration::CODED_Y : vtkScannerCalibration::CODED_X);
  calibrator->SetOutputFileName(o.Out.c_str());
  ProgressReporter progress("calibrating from " + std::to_string(o.Captures.size()) + " captures");
  progress.Observe(calibrator);
  const bool ok = calibrator->Run();
  progress.Finish();
  for (int i = 0; i < calibrator->GetNumberOfSkippedCaptures(); ++i)
  {
    Say("[calibrate] left out " + calibrator->GetSkippedCapture(i) + ": " + calibrator->GetSkippedReason(i));
  }
  if (!ok)
  {
    throw CommandError(calibrator->GetErrorMessage());
  }
  for (int i = 0; i < calibrator->GetNumberOfUsedCaptures(); ++i)
  {
    Say("[calibrate] " + calibrator->GetUsedCapture(i) + ": reprojection RMS camera " +
      Fixed(calibrator->GetCameraRMS(i), 3) + " px, projector " + Fixed(calibrator->GetProjectorRMS(i), 3) + " px");
  }
  vtkScannerCalibration* c = calibrator->GetCalibration();
  const double* t = c->GetProjectorTranslation();
  Say("[calibrate] camera f " + Fixed(c->GetCameraFocalLength()[0], 2) + ", " + Fixed(c->GetCameraFocalLength()[1], 2) +
    " px; projector f " + Fixed(c->GetProjectorFocalLength()[0], 2) + ", " + Fixed(c->GetProjectorFocalLength()[1], 2) +
    " px, at " + Fixed(t[0], 2) + ", " + Fixed(t[1], 2) + ", " + Fixed(t[2], 2) + " mm; reprojection RMS camera " +
    Fixed(calibrator->GetOverallCameraRMS(), 3) + " px, projector " + Fixed(calibrator->GetOverallProjectorRMS(), 3) +
    " px, to " + o.Out);
}
} // namespace

void AddCalibrateCommand(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<CalibrateOptions>();
  vtkNew<vtkScannerCalibrator> defaults;
  o->Board = std::to_string(defaults->GetBoardSize()[0]) + "x" + std::to_string(defaults->GetBoardSize()[1]);
  o->Square = defaults->GetSquareSize();
  o->Dictionary = defaults->GetDictionary();
  auto* c = app.add_subcommand("calibrate",
    "The scanner's calibration.json from captures of a flat chessboard or ChArUco board under its structured-light patterns: camera "
    "intrinsics and distortion, the projector as an inverse camera and its pose (OpenCV)");
  c->add_option("captures", o->Captures, "Folders of camera images, one board pose each, named as SPEC lists them");
  c->add_option("--spec", o->Spec, "Pattern description (JSON) coding both projector axes");
  c->add_option("--board", o->Board, "Inner corners of the board, COLUMNSxROWS")->capture_default_str();
  c->add_option("--square", o->Square, "Side of a square (mm)")->capture_default_str()->check(CLI::Range(1e-3, 1e4));
  c->add_option("--board-type", o->BoardType,
    "chessboard (every corner must be seen) or charuco (ArUco markers in the white squares, OpenCV's layout: a board "
    "seen in part still counts)")->capture_default_str();
  c->add_option("--marker", o->Marker, "A ChArUco marker's side (mm; default three quarters of the square)")
    ->check(CLI::Range(0.0, 1e4));
  c->add_option("--dictionary", o->Dictionary, "A ChArUco board's ArUco dictionary: 4X4_50 ... 7X7_1000, ARUCO_ORIGINAL")
    ->capture_default_str();
  c->add_option("--draw-board", o->DrawBoard, "Write the board to print as a PNG (no captures needed)");
  c->add_option("--dpi", [o](const std::vector<std::string>& v) {
    o->PixelsPerMillimetre = std::stod(v.at(0)) / 25.4;
    return o->PixelsPerMillimetre > 0;
  }, "Resolution of --draw-board (default 300 dots per inch)");
  c->add_option("--coded-axis", o->CodedAxis, "The axis decode triangulates: x (columns) or y (rows)")
    ->capture_default_str();
  c->add_option("-o,--out", o->Out, "calibration.json to write");
  commands.push_back({ c, [o] { RunCalibrate(*o); } });
}
} // namespace cli
} // namespace articulate
