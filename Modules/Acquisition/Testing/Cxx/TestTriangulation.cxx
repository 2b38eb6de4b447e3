// Triangulation against the virtual scanner's truth: for every pixel that
// sees the virtual actor, the projector column its true point lies in gives
// that point back (the geometry is exact); and a whole stack rendered from the
// actor's projector coordinates, decoded and triangulated with the
// simulator's calibration.json, gives the actor's surface to a few hundredths
// of a millimetre. A calibration that cannot triangulate is refused.
#include "ArticulateAcquisitionTestStack.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "StructuredLightDecoding.h"
#include "VirtualScanner.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkScannerCalibration.h"
#include "vtkVirtualScanFrameSource.h"

#include <cmath>

using namespace articulate_test;

int TestTriangulation(int, char*[])
{
  int failures = 0;
  const int width = 160, height = 120;
  const auto scanner = articulate::MakeScannerGeometry(width, height);
  vtkNew<vtkScannerCalibration> calibration;
  articulate::WriteCalibration(scanner, calibration);
  const std::string calibrationFile = articulate_test::Output("triangulation-calibration.json");
  ARTICULATE_CHECK(failures, calibration->Write(calibrationFile), calibration->GetErrorMessage());
  articulate::TriangulationGeometry g;
  g.CameraF[0] = scanner.Camera.Fx;
  g.CameraF[1] = scanner.Camera.Fy;
  g.CameraC[0] = scanner.Camera.Cx;
  g.CameraC[1] = scanner.Camera.Cy;
  g.ProjectorF[0] = scanner.Projector.Fx;
  g.ProjectorF[1] = scanner.Projector.Fy;
  g.ProjectorC[0] = scanner.Projector.Cx;
  g.ProjectorC[1] = scanner.Projector.Cy;
  std::copy(scanner.Projector.R.begin(), scanner.Projector.R.end(), g.R);
  std::copy(scanner.Projector.T.begin(), scanner.Projector.T.end(), g.T);

  vtkNew<vtkParametricHeadSource> head;
  vtkNew<vtkVirtualScanFrameSource> frame;
  frame->SetInputConnection(head->GetOutputPort());
  frame->SetImageSize(width, height);
  frame->Update();
  vtkDataArray* truth = frame->GetOutput()->GetPointData()->GetArray(articulate::names::TrueCoordinates);
  vtkDataArray* region = frame->GetOutput()->GetPointData()->GetArray("TrueRegion");
  std::vector<double> projectorX(static_cast<std::size_t>(width) * height, -1.0), projectorY(projectorX.size(), -1.0);
  double worst = 0.0;
  int seen = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const vtkIdType k = static_cast<vtkIdType>(j) * width + i;
      if (region->GetTuple1(k) == 255)
      {
        continue;
      }
      double p[3];
      truth->GetTuple(k, p);
      double pu, pv;
      scanner.Projector.Project(scanner.Projector.ToView({ p[0], p[1], p[2] }), pu, pv);
      projectorX[static_cast<std::size_t>(k)] = pu;
      projectorY[static_cast<std::size_t>(k)] = pv;
      double q[3];
      ARTICULATE_CHECK(failures, articulate::TriangulatePixel(g, i, height - 1 - j, pu, q), "pixel " << i << "," << j);
      worst = std::max(worst, std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]));
      ++seen;
    }
  }
  std::printf("%d pixels: exact geometry triangulates to within %.2g mm\n", seen, worst);
  // The truth is stored as float: 400 mm carries about 3e-5 mm of rounding.
  ARTICULATE_CHECK(failures, seen > 2000 && worst < 1e-4, worst);

  // The whole chain: patterns of the actor's projector coordinates, decoded
  // and triangulated by vtkPhaseShiftReader with calibration.json.
  const Stack s = Render(projectorX, projectorY, 1.0, 3);
  const std::string folder = articulate_test::Output("triangulation-stack");
  WriteStack(s, folder, width, height);
  // The stack's description, with this projector's size.
  {
    std::ifstream in(folder + "/patterns.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("[1024, 512]"), 11, "[1024, 768]");
    std::ofstream(folder + "/patterns.json") << text;
  }
  vtkNew<vtkPhaseShiftReader> reader;
  reader->SetDescriptionFileName((folder + "/patterns.json").c_str());
  reader->SetCalibrationFileName(calibrationFile.c_str());
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).empty(), reader->GetErrorMessage());
  vtkDataArray* coordinates = reader->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
  vtkDataArray* valid = reader->GetOutput()->GetPointData()->GetArray(articulate::names::Valid);
  int decoded = 0, close = 0;
  double squares = 0.0;
  for (vtkIdType k = 0; coordinates && valid && k < coordinates->GetNumberOfTuples(); ++k)
  {
    // The images were written from VTK order and read back in it.
    if (!valid->GetTuple1(k) || region->GetTuple1(k) == 255)
    {
      continue;
    }
    ++decoded;
    double p[3], q[3];
    truth->GetTuple(k, p);
    coordinates->GetTuple(k, q);
    const double e = std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
    if (e < 0.1)
    {
      ++close;
      squares += e * e;
    }
  }
  std::printf("decoded %d of %d face pixels; %.2f %% within 0.1 mm, rms %.4f mm\n", decoded, seen,
    100.0 * close / std::max(1, decoded), std::sqrt(squares / std::max(1, close)));
  ARTICULATE_CHECK(failures, decoded > 0.9 * seen && close > 0.99 * decoded, close << " of " << decoded);

  // A calibration without a baseline along the coded axis.
  const double rotation[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  calibration->SetProjectorRotation(rotation);
  calibration->SetProjectorTranslation(0, -100, 0);
  const std::string flat = articulate_test::Output("triangulation-no-baseline.json");
  calibration->Write(flat);
  vtkObject::GlobalWarningDisplayOff();
  reader->SetCalibrationFileName(flat.c_str());
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("no baseline to triangulate with") != std::string::npos,
    reader->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
