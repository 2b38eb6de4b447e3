// The cylindrical map (thesis 4.1, Eq. 8.1) of a scanned cylinder: a
// vertical cylinder of radius 90 mm whose axis passes 500 mm in front of the
// camera, textured by its angle; the fitted axis is the cylinder's, the
// map's Radius is 90 mm everywhere it is covered, its Texture the texture of
// the angle of its column, its ScanPixel the scan column of that angle; and
// the simulated actor's face maps with Radius between the cheek and the nose
// tip. A frame with no valid pixel is refused.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "vtkCylindricalProjection.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVirtualScanFrameSource.h"

#include <cmath>

int TestCylindricalProjection(int, char*[])
{
  int failures = 0;
  const int w = 200, h = 150;
  vtkNew<vtkImageData> scan;
  scan->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> xyz, texture;
  vtkNew<vtkUnsignedCharArray> valid;
  xyz->SetName(articulate::names::Coordinates);
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(w * h);
  texture->SetName(articulate::names::Texture);
  texture->SetNumberOfTuples(w * h);
  valid->SetName(articulate::names::Valid);
  valid->SetNumberOfTuples(w * h);
  auto phiOf = [](int i) { return -1.0 + 2.0 * i / 199.0; };
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double phi = phiOf(i), height = -60.0 + 120.0 * j / (h - 1);
      const vtkIdType k = static_cast<vtkIdType>(j) * w + i;
      xyz->SetTuple3(k, 10.0 + 90.0 * std::sin(phi), -height, 500.0 - 90.0 * std::cos(phi));
      texture->SetValue(k, static_cast<float>(100 + 50 * std::sin(3 * phi)));
      valid->SetValue(k, 1);
    }
  }
  scan->GetPointData()->AddArray(xyz);
  scan->GetPointData()->AddArray(texture);
  scan->GetPointData()->AddArray(valid);
  vtkNew<vtkCylindricalProjection> map;
  map->SetInputData(scan);
  map->SetMapSize(181, 100);
  map->SetPhiRange(-0.9, 0.9);
  map->Update();
  ARTICULATE_CHECK(failures, std::string(map->GetErrorMessage()).empty(), map->GetErrorMessage());
  vtkImageData* out = map->GetOutput();
  const double* origin = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("AxisOrigin"))->GetPointer(0);
  ARTICULATE_CHECK(failures, std::abs(origin[0] - 10) < 1e-3 && std::abs(origin[2] - 500) < 1e-3,
    "axis at " << origin[0] << ", " << origin[2]);
  vtkDataArray* r = out->GetPointData()->GetArray("Radius");
  vtkDataArray* g = out->GetPointData()->GetArray(articulate::names::Texture);
  vtkDataArray* ok = out->GetPointData()->GetArray(articulate::names::Valid);
  vtkDataArray* pixel = out->GetPointData()->GetArray("ScanPixel");
  long covered = 0;
  double worstR = 0, worstG = 0, worstPixel = 0;
  for (int row = 0; row < 100; ++row)
  {
    for (int col = 0; col < 181; ++col)
    {
      const vtkIdType c = static_cast<vtkIdType>(row) * 181 + col;
      if (!ok->GetTuple1(c))
      {
        continue;
      }
      ++covered;
      const double phi = -0.9 + 1.8 * col / 180.0;
      worstR = std::max(worstR, std::abs(r->GetTuple1(c) - 90.0));
      worstG = std::max(worstG, std::abs(g->GetTuple1(c) - (100 + 50 * std::sin(3 * phi))));
      worstPixel = std::max(worstPixel, std::abs(pixel->GetComponent(c, 0) - (phi + 1.0) * 199.0 / 2.0));
    }
  }
  std::printf("cylinder: %ld of %d cells covered; radius within %.4f mm, texture within %.3f, scan column within %.3f px\n",
    covered, 181 * 100, worstR, worstG, worstPixel);
  // The heights cover 240 mm, the cylinder 120: half the rows.
  ARTICULATE_CHECK(failures, covered > 0.45 * 181 * 100 && worstR < 0.005 && worstG < 0.2 && worstPixel < 0.01,
    covered << " covered, radius " << worstR << ", texture " << worstG << ", pixel " << worstPixel);

  // The actor's face: radii between the cheeks' and the nose tip's.
  vtkNew<vtkParametricHeadSource> head;
  vtkNew<vtkVirtualScanFrameSource> frame;
  frame->SetInputConnection(head->GetOutputPort());
  frame->SetImageSize(160, 120);
  map->SetInputConnection(frame->GetOutputPort());
  map->SetMapSize(160, 160);
  map->SetPhiRange(-1.5707963, 1.5707963);
  map->Update();
  r = map->GetOutput()->GetPointData()->GetArray("Radius");
  ok = map->GetOutput()->GetPointData()->GetArray(articulate::names::Valid);
  double lowest = 1e9, highest = 0;
  long faceCells = 0;
  for (vtkIdType c = 0; c < r->GetNumberOfTuples(); ++c)
  {
    if (ok->GetTuple1(c))
    {
      ++faceCells;
      lowest = std::min(lowest, r->GetTuple1(c));
      highest = std::max(highest, r->GetTuple1(c));
    }
  }
  std::printf("face: %ld cells, radius %.1f to %.1f mm\n", faceCells, lowest, highest);
  ARTICULATE_CHECK(failures, faceCells > 2000 && lowest > 20 && highest < 200 && highest - lowest > 15,
    faceCells << " cells, radius " << lowest << " to " << highest);

  vtkObject::GlobalWarningDisplayOff();
  valid->Fill(0);
  valid->Modified();
  map->SetInputData(scan);
  map->Update();
  ARTICULATE_CHECK(failures, std::string(map->GetErrorMessage()).find("0 valid pixels: nothing to project") != std::string::npos,
    map->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
