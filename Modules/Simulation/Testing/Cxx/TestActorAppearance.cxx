// The actor's appearance as the scanner's texture shows it: white markers
// brighter than the skin around them, white lipstick, dark pupils that the
// lids cover in a blink; blinks about 15 times a minute.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "CoarticulationModel.h"
#include "MeshRasterizer.h"
#include "ParametricHead.h"
#include "VirtualScanner.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkVirtualScanFrameSource.h"

#include <algorithm>
#include <cmath>
#include <vector>

int TestActorAppearance(int, char*[])
{
  int failures = 0;
  using namespace articulate;
  const ParametricHead head;
  ARTICULATE_CHECK(failures, head.GetNumberOfMarkers() >= 45 && head.GetNumberOfMarkers() <= 55, head.GetNumberOfMarkers());
  int rigid = 0;
  for (int m = 0; m < head.GetNumberOfMarkers(); ++m)
  {
    rigid += head.IsMarkerRigid(m);
    ARTICULATE_CHECK(failures, head.GetMarkerOf(head.GetMarkerVertex(m)) == m, head.GetMarkerName(m));
  }
  ARTICULATE_CHECK(failures, rigid >= 10, rigid << " rigid markers");

  // Markers in the texture: each visible marker's pixel outshines the
  // skin a few pixels away.
  const int width = 320, height = 240;
  const auto geometry = MakeScannerGeometry(width, height);
  vtkNew<vtkParametricHeadSource> source;
  vtkNew<vtkVirtualScanFrameSource> scanner;
  scanner->SetInputConnection(source->GetOutputPort());
  scanner->SetImageSize(width, height);
  scanner->SetTextureNoise(0.0);
  scanner->Update();
  vtkDataArray* texture = scanner->GetOutput()->GetPointData()->GetArray(names::Texture);
  vtkDataArray* shadow = scanner->GetOutput()->GetPointData()->GetArray("Shadow");
  vtkDataArray* seen = scanner->GetOutput()->GetPointData()->GetArray("TrueRegion");
  auto at = [&](int i, int j) { return static_cast<vtkIdType>(height - 1 - j) * width + i; };
  int visible = 0, brighter = 0;
  const auto rest = head.Articulate(GetArticulationTarget("SIL").Target);
  for (int m = 0; m < head.GetNumberOfMarkers(); ++m)
  {
    const auto& p = rest[static_cast<std::size_t>(head.GetMarkerVertex(m))];
    double u, v;
    geometry.Camera.Project({ p[0], -p[1], 400.0 - p[2] }, u, v);
    const int i = static_cast<int>(std::lround(u)), j = static_cast<int>(std::lround(v));
    if (i < 9 || j < 9 || i >= width - 9 || j >= height - 9 || shadow->GetTuple1(at(i, j)) ||
      seen->GetTuple1(at(i, j)) == 255)
    {
      continue;
    }
    ++visible;
    // 8 pixels (10 mm, past the marker's blurred rim) away, four sides: the
    // skin around, under about the same light.
    double around = 0.0;
    for (auto [di, dj] : { std::pair<int, int>{ 8, 0 }, { -8, 0 }, { 0, 8 }, { 0, -8 } })
    {
      around += texture->GetTuple1(at(i + di, j + dj)) / 4.0;
    }
    const bool standsOut = texture->GetTuple1(at(i, j)) > 1.2 * around;
    brighter += standsOut;
    if (!standsOut)
    {
      std::printf("marker %s: %g against %g around\n", head.GetMarkerName(m).c_str(), texture->GetTuple1(at(i, j)), around);
    }
  }
  ARTICULATE_CHECK(failures, visible >= 30 && brighter >= 0.9 * visible, brighter << " of " << visible << " markers stand out");

  // The pupil: dark when open, skin when shut.
  double u, v;
  geometry.Camera.Project({ 32.0, -28.0, 400.0 - 80.0 }, u, v);
  const vtkIdType pupil = at(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
  const double open = texture->GetTuple1(pupil);
  source->SetEyelidClosure(1.0);
  scanner->Update();
  const double shut = scanner->GetOutput()->GetPointData()->GetArray(names::Texture)->GetTuple1(pupil);
  ARTICULATE_CHECK(failures, shut > open + 40, "pupil open " << open << ", shut " << shut);

  // The lid's edge moves with the closure, not a mesh row (2.5 mm, a quarter
  // of the opening) at a time: at 640 x 480 (0.5 mm a pixel) the iris's
  // pixels within 4 mm of the eye's centre line, darker than 0.75 times the
  // shut lid there, fewer at every 5 % more closure from 30 to 70 %, and
  // about half of them left at 50 %. (The lids' edge went in steps before:
  // 40 to 60 % showed the same image.)
  {
    const int w = 640, h = 480;
    const auto big = MakeScannerGeometry(w, h);
    vtkNew<vtkVirtualScanFrameSource> camera;
    camera->SetInputConnection(source->GetOutputPort());
    camera->SetImageSize(w, h);
    camera->SetTextureNoise(0.0);
    auto image = [&](double closure) {
      source->SetEyelidClosure(closure);
      camera->Update();
      vtkDataArray* t = camera->GetOutput()->GetPointData()->GetArray(names::Texture);
      std::vector<double> values(static_cast<std::size_t>(t->GetNumberOfTuples()));
      for (vtkIdType k = 0; k < t->GetNumberOfTuples(); ++k)
      {
        values[static_cast<std::size_t>(k)] = t->GetTuple1(k);
      }
      return values;
    };
    const std::vector<double> shutTexture = image(1.0);
    double left, top, right, bottom;
    big.Camera.Project({ 28.0, -34.0, 400.0 - 80.0 }, left, top);
    big.Camera.Project({ 36.0, -22.0, 400.0 - 80.0 }, right, bottom);
    auto irisPixels = [&](double closure) {
      const std::vector<double> t = image(closure);
      int dark = 0;
      for (int j = static_cast<int>(std::floor(std::min(top, bottom))); j <= static_cast<int>(std::ceil(std::max(top, bottom))); ++j)
      {
        for (int i = static_cast<int>(std::floor(left)); i <= static_cast<int>(std::ceil(right)); ++i)
        {
          const std::size_t k = static_cast<std::size_t>(h - 1 - j) * w + static_cast<std::size_t>(i);
          dark += t[k] < 0.75 * shutTexture[k];
        }
      }
      return dark;
    };
    const int open = irisPixels(0.0);
    int before = irisPixels(0.3);
    for (int step = 7; step <= 14; ++step)
    {
      const int now = irisPixels(0.05 * step);
      ARTICULATE_CHECK(failures, now < before, "lids " << 5 * step << " % down: " << now << " iris pixels, " << before << " at 5 % less");
      before = now;
    }
    const double half = static_cast<double>(irisPixels(0.5)) / open;
    ARTICULATE_CHECK(failures, open > 100 && half > 0.4 && half < 0.6, half << " of " << open << " iris pixels left with the lids half down");
    source->SetEyelidClosure(0.0);
  }

  // White lipstick: the lip border brighter than plain lips would be.
  const auto albedo = head.Albedo();
  int lipstick = 0;
  for (std::size_t i = 0; i < albedo.size(); ++i)
  {
    const int r = head.GetRegions()[i];
    lipstick += (r == RegionUpperLip || r == RegionLowerLip) && albedo[i] > 0.9;
  }
  ARTICULATE_CHECK(failures, lipstick > 20, lipstick << " lipstick vertices");

  // Blinks: about 15 a minute, each shutting the eyes for a moment.
  const auto blinks = DrawBlinks(600.0, 15.0, 3);
  ARTICULATE_CHECK(failures, blinks.size() >= 120 && blinks.size() <= 180, blinks.size() << " blinks in 10 minutes");
  ARTICULATE_CHECK(failures, EyelidClosureAt(blinks[0] + 0.1, blinks) == 1.0 && EyelidClosureAt(blinks[0] - 0.01, blinks) == 0.0 &&
      EyelidClosureAt(blinks[0] + 0.04, blinks) > 0.4 && EyelidClosureAt(blinks[0] + 0.3, blinks) == 0.0, "blink profile");
  ARTICULATE_CHECK(failures, DrawBlinks(600.0, 15.0, 3) == blinks && DrawBlinks(600.0, 15.0, 4) != blinks, "seeded");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
