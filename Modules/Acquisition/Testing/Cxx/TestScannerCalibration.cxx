// Scanner calibration from simulated captures of a flat board: the virtual
// scanner (its geometry known) renders a 9 x 6 board of 20 mm squares at
// seven poses under Gray code and phase shifting of both projector axes;
// vtkScannerCalibrator recovers the camera's and the projector's focal
// lengths (goal within 0.5 %) and the projector's pose (translation within 1
// mm) with reprojection RMS <= 0.3 px; a capture without the board is named
// and left out; the calibration it writes triangulates the board within a
// fraction of a millimetre. The same for a ChArUco board (the image
// DrawCalibrationBoard draws), with two more poses where the board is partly
// out of the camera's view: a chessboard there is not found, a ChArUco
// board gives the corners it shows.
#include "ArticulateAcquisitionTestStack.h"
#include "ArticulateTestCheck.h"
#include "ScannerCalibrationFit.h"
#include "StructuredLightDecoding.h"
#include "VirtualScanner.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkScannerCalibration.h"
#include "vtkScannerCalibrator.h"

#include <cmath>
#include <cstdio>

namespace
{
using namespace articulate;
const int Width = 640, Height = 480;
const int Columns = 9, Rows = 6;
const double Square = 20.0, Margin = 20.0, Spacing = 1.0;

// Gray code (5 bits of 32 px, with inverses) and 4 steps of 32 px on both
// axes, and a white image for the texture.
PatternDescription BoardPatterns()
{
  PatternDescription d;
  d.ProjectorSize[0] = 1024;
  d.ProjectorSize[1] = 768;
  d.GrayCell[0] = d.GrayCell[1] = 32.0;
  for (int axis = 0; axis < 2; ++axis)
  {
    for (int b = 0; b < 5; ++b)
    {
      for (bool inverse : { false, true })
      {
        PatternImage p;
        p.Kind = PatternImage::Gray;
        p.Axis = axis;
        p.Bit = b;
        p.Inverse = inverse;
        d.Images.push_back(p);
      }
    }
    for (int k = 0; k < 4; ++k)
    {
      PatternImage p;
      p.Kind = PatternImage::Sinusoid;
      p.Axis = axis;
      p.Period = 32.0;
      p.Shift = k * articulate_test::Pi / 2;
      d.Images.push_back(p);
    }
  }
  PatternImage white;
  white.Kind = PatternImage::White;
  d.Images.push_back(white);
  for (std::size_t i = 0; i < d.Images.size(); ++i)
  {
    d.Images[i].File = "image_" + std::to_string(i) + ".png";
  }
  return d;
}

// The printed board (DrawCalibrationBoard), sampled at the mesh's vertices.
struct PrintedBoard
{
  std::vector<unsigned char> Pixels;
  int Width = 0, Height = 0;
  double PixelsPerMillimetre = 1.0;
  double Spacing = 1.0; ///< mm between the mesh's vertices
};

// The board as a mesh in camera coordinates: vertices at cell centres (so a
// square's edge lies half-way between two of them), albedo 0.1 to 0.9 from
// the printed board within its margin of white, rotated by (ax, ay) degrees
// about x and y around its centre, moved to `centre`.
void Board(double ax, double ay, const Vector3& centre, const PrintedBoard& print, std::vector<Vector3>& points,
  std::vector<Triangle>& triangles, std::vector<double>& albedo, std::vector<Vector3>& corners)
{
  const double Spacing = print.Spacing;
  const double w = Square * (Columns + 1) + 2 * Margin, h = Square * (Rows + 1) + 2 * Margin;
  const int nx = static_cast<int>(w / Spacing), ny = static_cast<int>(h / Spacing);
  const double cx = std::cos(ax * articulate_test::Pi / 180), sx = std::sin(ax * articulate_test::Pi / 180);
  const double cy = std::cos(ay * articulate_test::Pi / 180), sy = std::sin(ay * articulate_test::Pi / 180);
  auto place = [&](double x, double y) {
    // Board coordinates from its centre; rotation about x, then y.
    const double y1 = cx * y, z1 = sx * y;
    const double x2 = cy * x + sy * z1, z2 = -sy * x + cy * z1;
    return Vector3{ { x2 + centre[0], y1 + centre[1], z2 + centre[2] } };
  };
  points.clear();
  albedo.clear();
  triangles.clear();
  corners.clear();
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const double x = (i + 0.5) * Spacing, y = (j + 0.5) * Spacing; // from the board's top left
      const int px = static_cast<int>(std::floor((x - Margin) * print.PixelsPerMillimetre)),
                py = static_cast<int>(std::floor((y - Margin) * print.PixelsPerMillimetre));
      const bool onBoard = px >= 0 && px < print.Width && py >= 0 && py < print.Height;
      albedo.push_back(onBoard ? 0.1 + 0.8 * print.Pixels[static_cast<std::size_t>(py) * print.Width + px] / 255.0 : 0.9);
      points.push_back(place(x - w / 2, y - h / 2));
    }
  }
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const long long a = static_cast<long long>(j) * nx + i;
      triangles.push_back({ a, a + 1, a + nx });
      triangles.push_back({ a + 1, a + nx + 1, a + nx });
    }
  }
  for (int r = 0; r < Rows; ++r)
  {
    for (int c = 0; c < Columns; ++c)
    {
      corners.push_back(place(Margin + (c + 1) * Square - w / 2, Margin + (r + 1) * Square - h / 2));
    }
  }
}

struct Pose
{
  double Ax, Ay;
  Vector3 Centre;
};

// Renders the captures of `poses` (and one of the board edge on, which has
// none to find), calibrates from them and checks the goals; `found` poses
// must be used.
int CalibrateFrom(const std::string& name, CalibrationBoard kind, const std::vector<Pose>& poses, int found)
{
  int failures = 0;
  const ScannerGeometry scanner = MakeScannerGeometry(Width, Height);
  vtkNew<vtkScannerCalibration> truth;
  WriteCalibration(scanner, truth);
  const PatternDescription d = BoardPatterns();
  std::vector<std::vector<float>> patterns;
  for (const auto& p : d.Images)
  {
    patterns.push_back(RenderPattern(d, p));
  }
  const std::string root = std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/calibration-" + name;
  ::mkdir(root.c_str(), 0755);
  WritePatternDescription(d, root + "/patterns.json");
  CalibrationFitOptions fit;
  fit.BoardColumns = Columns;
  fit.BoardRows = Rows;
  fit.Square = Square;
  fit.Board = kind;
  PrintedBoard print;
  print.PixelsPerMillimetre = 4.0;
  // A ChArUco board's markers have cells of 2.5 mm: the mesh samples them finer.
  print.Spacing = kind == CalibrationBoard::Charuco ? 0.5 : 1.0;
  print.Pixels = DrawCalibrationBoard(fit, print.PixelsPerMillimetre, print.Width, print.Height);
  vtkNew<vtkScannerCalibrator> calibrator;
  calibrator->SetDescriptionFileName((root + "/patterns.json").c_str());
  calibrator->SetBoardSize(Columns, Rows);
  calibrator->SetSquareSize(Square);
  calibrator->SetBoardType(kind == CalibrationBoard::Charuco ? vtkScannerCalibrator::CHARUCO : vtkScannerCalibrator::CHESSBOARD);
  std::vector<Vector3> points, corners;
  std::vector<Triangle> triangles;
  std::vector<double> albedo;
  for (std::size_t v = 0; v <= poses.size(); ++v)
  {
    const std::string folder = root + "/capture-" + std::to_string(v);
    ::mkdir(folder.c_str(), 0755);
    // The last capture shows the board turned away (edge on): no board to find.
    const Pose pose = v < poses.size() ? poses[v] : Pose{ 0, 85, { { 0, 0, 420 } } };
    Board(pose.Ax, pose.Ay, pose.Centre, print, points, triangles, albedo, corners);
    const SurfaceView view = ViewSurface(points, triangles, std::vector<int>(points.size(), 0), albedo, scanner);
    for (std::size_t i = 0; i < d.Images.size(); ++i)
    {
      CameraOptions o;
      o.Seed = static_cast<unsigned>(100 * v + i);
      const auto pixels = RenderCameraImage(view, patterns[i], d.ProjectorSize[0], d.ProjectorSize[1], o);
      articulate_test::WritePNG(folder + "/" + d.Images[i].File, std::vector<float>(pixels.begin(), pixels.end()), Width, Height);
    }
    calibrator->AddCapture(folder.c_str());
  }
  calibrator->SetOutputFileName((root + "/calibration.json").c_str());
  const bool ok = calibrator->Run();
  ARTICULATE_CHECK(failures, ok, name << ": " << calibrator->GetErrorMessage());
  if (!ok)
  {
    return failures;
  }
  vtkScannerCalibration* c = calibrator->GetCalibration();
  auto relative = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  std::printf("%s: camera f %.2f %.2f (truth %.2f %.2f), c %.2f %.2f (%.2f %.2f); projector f %.2f %.2f (%.2f %.2f), "
              "c %.2f %.2f (%.2f %.2f)\n", name.c_str(),
    c->GetCameraFocalLength()[0], c->GetCameraFocalLength()[1], truth->GetCameraFocalLength()[0],
    truth->GetCameraFocalLength()[1], c->GetCameraPrincipalPoint()[0], c->GetCameraPrincipalPoint()[1],
    truth->GetCameraPrincipalPoint()[0], truth->GetCameraPrincipalPoint()[1], c->GetProjectorFocalLength()[0],
    c->GetProjectorFocalLength()[1], truth->GetProjectorFocalLength()[0], truth->GetProjectorFocalLength()[1],
    c->GetProjectorPrincipalPoint()[0], c->GetProjectorPrincipalPoint()[1], truth->GetProjectorPrincipalPoint()[0],
    truth->GetProjectorPrincipalPoint()[1]);
  const double* t = c->GetProjectorTranslation();
  const double* tt = truth->GetProjectorTranslation();
  const double translationError = std::hypot(t[0] - tt[0], t[1] - tt[1], t[2] - tt[2]);
  std::printf("%s: projector translation %.2f %.2f %.2f (truth %.2f %.2f %.2f): %.3f mm off; reprojection RMS camera "
              "%.3f px, projector %.3f px, stereo %.3f px; %d of %d captures used\n", name.c_str(),
    t[0], t[1], t[2], tt[0], tt[1], tt[2], translationError, calibrator->GetOverallCameraRMS(),
    calibrator->GetOverallProjectorRMS(), calibrator->GetStereoRMS(), calibrator->GetNumberOfUsedCaptures(),
    calibrator->GetNumberOfCaptures());
  for (int i = 0; i < calibrator->GetNumberOfSkippedCaptures(); ++i)
  {
    std::printf("%s: left out %s: %s\n", name.c_str(), calibrator->GetSkippedCapture(i).c_str(), calibrator->GetSkippedReason(i).c_str());
  }
  for (int axis = 0; axis < 2; ++axis)
  {
    ARTICULATE_CHECK(failures, relative(c->GetCameraFocalLength()[axis], truth->GetCameraFocalLength()[axis]) < 0.005 &&
        relative(c->GetProjectorFocalLength()[axis], truth->GetProjectorFocalLength()[axis]) < 0.005,
      name << ": focal lengths within 0.5 % along axis " << axis);
  }
  ARTICULATE_CHECK(failures, translationError < 1.0, name << ": projector translation " << translationError << " mm off");
  ARTICULATE_CHECK(failures, calibrator->GetOverallCameraRMS() <= 0.3 && calibrator->GetOverallProjectorRMS() <= 0.3,
    name << ": reprojection RMS " << calibrator->GetOverallCameraRMS() << " and " << calibrator->GetOverallProjectorRMS());
  ARTICULATE_CHECK(failures, calibrator->GetNumberOfUsedCaptures() == found &&
      calibrator->GetNumberOfSkippedCaptures() == static_cast<int>(poses.size()) + 1 - found &&
      calibrator->GetSkippedCapture(calibrator->GetNumberOfSkippedCaptures() - 1).find("capture-" + std::to_string(poses.size())) != std::string::npos,
    name << ": " << calibrator->GetNumberOfUsedCaptures() << " captures used, " << found << " expected; the one without a board named and left out: "
      << (calibrator->GetNumberOfSkippedCaptures() ? calibrator->GetSkippedReason(0) : std::string("none")));

  // The calibration decodes: capture 0's board corners triangulate onto the truth.
  {
    vtkNew<vtkPhaseShiftReader> reader;
    reader->SetDescriptionFileName((root + "/patterns.json").c_str());
    reader->SetDirectory((root + "/capture-0").c_str());
    reader->SetCalibrationFileName((root + "/calibration.json").c_str());
    reader->Update();
    Board(poses[0].Ax, poses[0].Ay, poses[0].Centre, print, points, triangles, albedo, corners);
    vtkDataArray* xyz = reader->GetOutput()->GetPointData()->GetArray("Coordinates");
    vtkDataArray* valid = reader->GetOutput()->GetPointData()->GetArray("Valid");
    double squares = 0.0;
    int compared = 0;
    for (const Vector3& corner : corners)
    {
      double u, v;
      scanner.Camera.Project(scanner.Camera.ToView(corner), u, v);
      const vtkIdType k = static_cast<vtkIdType>(Height - 1 - std::lround(v)) * Width + std::lround(u);
      if (xyz && valid && valid->GetTuple1(k) != 0)
      {
        double p[3];
        xyz->GetTuple(k, p);
        // The distance along the view: the corner's pixel sees the board near the corner.
        squares += (p[2] - corner[2]) * (p[2] - corner[2]);
        ++compared;
      }
    }
    const double rms = compared ? std::sqrt(squares / compared) : 1e9;
    std::printf("%s: capture 0 triangulated with the calibration: depth RMS %.3f mm at %d corners\n", name.c_str(), rms, compared);
    ARTICULATE_CHECK(failures, compared > 40 && rms < 0.5, name << ": depth at the corners " << rms << " mm RMS");
  }
  return failures;
}
} // namespace

int TestScannerCalibration(int, char*[])
{
  int failures = 0;
  const std::vector<Pose> poses{ { 0, 0, { { 0, 0, 420 } } }, { 25, 0, { { 0, 10, 430 } } },
    { -25, 10, { { 10, -10, 410 } } }, { 0, 28, { { -15, 0, 440 } } }, { 10, -28, { { 15, 5, 400 } } },
    { -15, -15, { { 0, 0, 460 } } }, { 20, 20, { { -10, 10, 390 } } } };
  failures += CalibrateFrom("chessboard", CalibrationBoard::Chessboard, poses, static_cast<int>(poses.size()));
  // Two poses with a third of the board out of the camera's view, left and down.
  std::vector<Pose> partly = poses;
  partly.push_back({ 10, 15, { { 110, 0, 420 } } });
  partly.push_back({ -15, 0, { { 0, 80, 430 } } });
  failures += CalibrateFrom("charuco", CalibrationBoard::Charuco, partly, static_cast<int>(partly.size()));
  // A chessboard seen in part is not found.
  failures += CalibrateFrom("chessboard-in-part", CalibrationBoard::Chessboard, partly, static_cast<int>(poses.size()));
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
