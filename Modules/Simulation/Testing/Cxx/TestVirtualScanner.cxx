// The virtual scanner's truth is self-consistent: true coordinates reproject
// into their pixel; the face point a pixel sees (its correspondence) is where
// the truth of another frame, with another articulation, finds it; depth
// noise is what was asked on skin, garbage inside the mouth; the projector
// leaves a shadow beside the nose, on the side away from it.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "MeshRasterizer.h"
#include "ParametricHead.h"
#include "VirtualScanner.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVirtualScanFrameSource.h"

#include <cmath>
#include <vector>

namespace
{
struct Frame
{
  vtkNew<vtkParametricHeadSource> Head;
  vtkNew<vtkVirtualScanFrameSource> Scanner;
  vtkImageData* Image = nullptr;
  std::vector<articulate::Triangle> Triangles;

  Frame(const double articulation[8], int width, int height, unsigned seed)
  {
    this->Head->SetArticulation(articulation);
    this->Scanner->SetInputConnection(this->Head->GetOutputPort());
    this->Scanner->SetImageSize(width, height);
    this->Scanner->SetSeed(seed);
    this->Scanner->Update();
    this->Image = this->Scanner->GetOutput();
    std::vector<std::vector<long long>> cells;
    vtkCellArray* polys = this->Head->GetOutput()->GetPolys();
    polys->InitTraversal();
    vtkIdType n;
    const vtkIdType* ids;
    while (polys->GetNextCell(n, ids))
    {
      cells.emplace_back(ids, ids + n);
    }
    this->Triangles = articulate::Triangulate(cells);
  }
  vtkDataArray* Array(const char* name) { return this->Image->GetPointData()->GetArray(name); }
  // The face point (triangle, barycentrics) in this frame's camera coordinates.
  articulate::Vector3 Locate(int triangle, double b1, double b2)
  {
    const auto& t = this->Triangles[static_cast<std::size_t>(triangle)];
    vtkPoints* points = this->Head->GetOutput()->GetPoints();
    articulate::Vector3 p{};
    const double b[3] = { 1 - b1 - b2, b1, b2 };
    for (int k = 0; k < 3; ++k)
    {
      double x[3];
      points->GetPoint(t[k], x);
      // Head to camera: the default pose.
      p[0] += b[k] * x[0];
      p[1] += b[k] * -x[1];
      p[2] += b[k] * (400.0 - x[2]);
    }
    return p;
  }
};
} // namespace

int TestVirtualScanner(int, char*[])
{
  int failures = 0;
  const int width = 160, height = 120;
  const auto geometry = articulate::MakeScannerGeometry(width, height);
  const double rest[8] = { 0.05, 0, 0.1, 0, 0, 0, 0, 0 };
  const double open[8] = { 0.85, 0.8, 0.2, 0, 0.1, 0, 0, 0 };
  Frame a(rest, width, height, 1), b(open, width, height, 2);

  vtkDataArray* truth = a.Array(articulate::names::TrueCoordinates);
  vtkDataArray* measured = a.Array(articulate::names::Coordinates);
  vtkDataArray* valid = a.Array(articulate::names::Valid);
  vtkDataArray* region = a.Array("TrueRegion");
  vtkDataArray* correspondence = a.Array(articulate::names::TrueCorrespondence);
  double worstReprojection = 0.0, worstLocate = 0.0, skinError = 0.0;
  int seen = 0, skin = 0, agree = 0, compared = 0;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const vtkIdType k = static_cast<vtkIdType>(j) * width + i;
      if (region->GetTuple1(k) == 255)
      {
        continue;
      }
      ++seen;
      double p[3];
      truth->GetTuple(k, p);
      double u, v;
      geometry.Camera.Project({ p[0], p[1], p[2] }, u, v);
      // Upright storage: VTK row j is camera row height - 1 - j.
      worstReprojection = std::max(worstReprojection, std::max(std::abs(u - i), std::abs(v - (height - 1 - j))));
      // The correspondence gives back the same point on this frame's mesh.
      double c[3];
      correspondence->GetTuple(k, c);
      const auto located = a.Locate(static_cast<int>(c[0]), c[1], c[2]);
      worstLocate = std::max(worstLocate, std::hypot(located[0] - p[0], located[1] - p[1], located[2] - p[2]));
      if (valid->GetTuple1(k) && region->GetTuple1(k) == articulate::RegionSkin)
      {
        double q[3];
        measured->GetTuple(k, q);
        skinError += (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
        ++skin;
      }
      // In the other frame, the same face point projects to a pixel; where
      // the skin there is that point (not occluded), its truth agrees.
      if (region->GetTuple1(k) == articulate::RegionRigid)
      {
        const auto moved = b.Locate(static_cast<int>(c[0]), c[1], c[2]);
        geometry.Camera.Project(moved, u, v);
        const int bi = static_cast<int>(std::lround(u)), bj = height - 1 - static_cast<int>(std::lround(v));
        if (bi >= 0 && bj >= 0 && bi < width && bj < height)
        {
          double q[3];
          b.Array(articulate::names::TrueCoordinates)->GetTuple(static_cast<vtkIdType>(bj) * width + bi, q);
          ++compared;
          // Within a pixel's footprint at 40 cm (2.5 mm at 160 px wide).
          agree += std::hypot(q[0] - moved[0], q[1] - moved[1], q[2] - moved[2]) < 3.0;
        }
      }
    }
  }
  std::printf("seen %d pixels, reprojection %.2g px, correspondence %.2g mm, skin noise %.3f mm, "
              "%d/%d rigid points found again\n",
    seen, worstReprojection, worstLocate, std::sqrt(skinError / skin), agree, compared);
  ARTICULATE_CHECK(failures, seen > width * height / 4, "the face fills the image");
  ARTICULATE_CHECK(failures, worstReprojection < 0.01, "reprojection " << worstReprojection);
  ARTICULATE_CHECK(failures, worstLocate < 1e-3, "correspondence " << worstLocate);
  ARTICULATE_CHECK(failures, std::abs(std::sqrt(skinError / skin) - 0.1) < 0.02, "depth noise");
  ARTICULATE_CHECK(failures, compared > 100 && agree > 0.98 * compared, agree << " of " << compared);

  // Inside the open mouth: teeth, tongue, cavity seen, decoded as garbage.
  vtkDataArray* openRegion = b.Array("TrueRegion");
  int mouth = 0, garbage = 0;
  for (vtkIdType k = 0; k < b.Image->GetNumberOfPoints(); ++k)
  {
    const int r = static_cast<int>(openRegion->GetTuple1(k));
    if ((r == articulate::RegionTeeth || r == articulate::RegionTongue || r == articulate::RegionMouthCavity) &&
      b.Array(articulate::names::Valid)->GetTuple1(k))
    {
      double p[3], q[3];
      b.Array(articulate::names::TrueCoordinates)->GetTuple(k, p);
      b.Array(articulate::names::Coordinates)->GetTuple(k, q);
      ++mouth;
      garbage += std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]) >= 5.0 - 1e-3;
    }
  }
  ARTICULATE_CHECK(failures, mouth > 20 && garbage == mouth, garbage << " of " << mouth << " mouth pixels");

  // The projector is on the camera's right: the nose shadows the image's left.
  vtkDataArray* shadow = a.Array("Shadow");
  int left = 0, right = 0;
  const int nose = width / 2;
  for (int j = height / 3; j < 2 * height / 3; ++j)
  {
    for (int d = 1; d < width / 10; ++d)
    {
      left += static_cast<int>(shadow->GetTuple1(static_cast<vtkIdType>(j) * width + nose - d));
      right += static_cast<int>(shadow->GetTuple1(static_cast<vtkIdType>(j) * width + nose + d));
    }
  }
  ARTICULATE_CHECK(failures, left > 20 && right < left / 4, "nose shadow left " << left << ", right " << right);

  // Same seed, same frame; bad sizes refused.
  Frame again(rest, width, height, 1);
  double different = 0.0;
  for (vtkIdType k = 0; k < again.Image->GetNumberOfPoints(); ++k)
  {
    different += std::abs(again.Array(articulate::names::Coordinates)->GetComponent(k, 2) - measured->GetComponent(k, 2));
    different += std::abs(again.Array(articulate::names::Texture)->GetTuple1(k) - a.Array(articulate::names::Texture)->GetTuple1(k));
  }
  ARTICULATE_CHECK(failures, different == 0.0, "seeded frames differ");
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkParametricHeadSource> head;
  vtkNew<vtkVirtualScanFrameSource> odd;
  odd->SetInputConnection(head->GetOutputPort());
  odd->SetImageSize(161, 120);
  odd->Update();
  ARTICULATE_CHECK(failures, odd->GetOutput()->GetNumberOfPoints() == 0, "odd size accepted");
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
