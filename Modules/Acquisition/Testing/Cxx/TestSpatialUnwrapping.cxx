// A stack of fringes without code, as many scanners record it (any N >= 3
// steps of one period that does not span the projector), of the virtual
// actor's face rendered by the virtual scanner, through vtkPhaseShiftReader:
// it decodes (it used to be refused) by reliability-guided spatial
// unwrapping, relative, the face in one region at one fringe offset against
// the simulator's truth; a known point makes that region absolute.
#include "ArticulateAcquisitionTestStack.h"
#include "ArticulateTestCheck.h"
#include "ParametricHead.h"
#include "StructuredLightDecoding.h"
#include "VirtualScanner.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <map>

namespace
{
using namespace articulate;
const int Width = 320, Height = 240;
constexpr double Period = 32.0; // 32 fringes across the projector's 1024 columns

// The face pixels the truth can judge: lit skin and lips, not grazing.
bool IsFace(const SurfaceView& view, std::size_t k)
{
  const int r = view.Region[k];
  return view.Triangle[k] >= 0 && view.Lit[k] && view.Incidence[k] >= 0.15f && r != RegionTeeth &&
    r != RegionTongue && r != RegionMouthCavity;
}
} // namespace

int TestSpatialUnwrapping(int, char*[])
{
  int failures = 0;
  const ParametricHead head;
  const auto scanner = MakeScannerGeometry(Width, Height);
  const auto moved = head.Articulate(GetArticulationTarget("AA").Target, 0.0);
  std::vector<Vector3> camera(moved.size());
  for (std::size_t i = 0; i < moved.size(); ++i)
  {
    camera[i] = { moved[i][0], -moved[i][1], 400.0 - moved[i][2] };
  }
  const SurfaceView view = ViewSurface(camera, Triangulate(head.GetCells()), head.GetRegions(), head.Albedo(0.0), scanner);

  for (int steps : { 3, 4, 6 })
  {
    PatternDescription d;
    d.ProjectorSize[0] = 1024;
    d.ProjectorSize[1] = 768;
    const std::string folder = std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/spatial-" + std::to_string(steps);
    ::mkdir(folder.c_str(), 0755);
    for (int k = 0; k < steps; ++k)
    {
      PatternImage p;
      p.Kind = PatternImage::Sinusoid;
      p.Axis = 0;
      p.Period = Period;
      p.Shift = 2.0 * articulate_test::Pi * k / steps;
      p.File = "fringe_" + std::to_string(k) + ".png";
      d.Images.push_back(p);
      CameraOptions o;
      o.Seed = 40u + static_cast<unsigned>(k);
      const auto pixels = RenderCameraImage(view, RenderPattern(d, p), d.ProjectorSize[0], d.ProjectorSize[1], o);
      articulate_test::WritePNG(folder + "/" + p.File, std::vector<float>(pixels.begin(), pixels.end()), Width, Height);
    }
    WritePatternDescription(d, folder + "/patterns.json");

    // Relative: one region at one offset.
    vtkNew<vtkPhaseShiftReader> reader;
    reader->SetDescriptionFileName((folder + "/patterns.json").c_str());
    reader->Update();
    vtkImageData* out = reader->GetOutput();
    vtkDataArray* x = out->GetPointData()->GetArray("ProjectorX");
    vtkDataArray* valid = out->GetPointData()->GetArray("ValidX");
    vtkDataArray* region = out->GetPointData()->GetArray("RegionX");
    auto* axes = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("RelativeAxes"));
    ARTICULATE_CHECK(failures, *reader->GetErrorMessage() == '\0' && x && valid && region && axes &&
        axes->GetValue(0) == "x" && reader->GetRelative(0),
      steps << " steps without code: " << reader->GetErrorMessage());
    // The warning a user reads (the command prints the reader's own).
    const std::string warning = reader->GetNumberOfWarnings() == 1 ? reader->GetWarning(0) : std::string();
    ARTICULATE_CHECK(failures, warning.find("the x coordinates are relative") != std::string::npos &&
        warning.find("RegionX") != std::string::npos,
      steps << " steps without code: " << reader->GetNumberOfWarnings() << " warnings, the first '" << warning << "'");
    if (!x || !valid || !region)
    {
      continue;
    }
    long face = 0, decoded = 0;
    std::map<long, long> offsets; // region 1's fringe offsets against the truth (whole periods)
    for (std::size_t k = 0; k < view.Triangle.size(); ++k)
    {
      if (!IsFace(view, k))
      {
        continue;
      }
      ++face;
      if (valid->GetTuple1(static_cast<vtkIdType>(k)) == 0)
      {
        continue;
      }
      ++decoded;
      const double difference = x->GetTuple1(static_cast<vtkIdType>(k)) - view.ProjectorU[k];
      if (region->GetTuple1(static_cast<vtkIdType>(k)) == 1)
      {
        ++offsets[std::lround(difference / Period)]; // its fringe order against the truth's
      }
    }
    long atMode = 0, mode = 0;
    for (const auto& o : offsets)
    {
      if (o.second > atMode)
      {
        atMode = o.second;
        mode = o.first;
      }
    }
    const double share = decoded > 0 ? static_cast<double>(atMode) / decoded : 0.0;
    std::printf("%d steps: %ld face pixels, %ld decoded, %.3f %% in the largest region at one offset (%ld periods), "
                "largest region %.3f %% of all valid pixels\n",
      steps, face, decoded, 100.0 * share, mode, 100.0 * reader->GetLargestRegionShare(0));
    ARTICULATE_CHECK(failures, decoded > 0.9 * face && share >= 0.99,
      steps << " steps: " << 100.0 * share << " % of the decoded face in one region at one offset (goal >= 99 %)");

    // A known point: a decoded face pixel near the image's centre, with its true column.
    std::size_t known = 0;
    double nearest = 1e30;
    for (std::size_t k = 0; k < view.Triangle.size(); ++k)
    {
      const double i = static_cast<double>(k % Width), j = static_cast<double>(k / Width);
      const double distance = std::hypot(i - Width / 2.0, j - Height / 2.0);
      if (IsFace(view, k) && region->GetTuple1(static_cast<vtkIdType>(k)) == 1 && distance < nearest)
      {
        nearest = distance;
        known = k;
      }
    }
    vtkNew<vtkPhaseShiftReader> absolute;
    absolute->SetDescriptionFileName((folder + "/patterns.json").c_str());
    // (column, row from the image's top); VTK row j is image row height - 1 - j.
    absolute->SetKnownPointPixel(static_cast<double>(known % Width), static_cast<double>(Height - 1 - known / Width));
    absolute->SetKnownPointProjector(view.ProjectorU[known], view.ProjectorV[known]);
    absolute->Update();
    vtkDataArray* ax = absolute->GetOutput()->GetPointData()->GetArray("ProjectorX");
    vtkDataArray* av = absolute->GetOutput()->GetPointData()->GetArray("ValidX");
    long close = 0, compared = 0;
    for (std::size_t k = 0; ax && av && k < view.Triangle.size(); ++k)
    {
      if (IsFace(view, k) && av->GetTuple1(static_cast<vtkIdType>(k)) != 0)
      {
        ++compared;
        close += std::abs(ax->GetTuple1(static_cast<vtkIdType>(k)) - view.ProjectorU[k]) < 0.5 * Period ? 1 : 0;
      }
    }
    ARTICULATE_CHECK(failures, ax && !absolute->GetRelative(0) && compared > 0.9 * decoded && close >= 0.99 * compared &&
        !absolute->GetOutput()->GetPointData()->GetArray("RegionX") &&
        !absolute->GetOutput()->GetFieldData()->GetAbstractArray("RelativeAxes") &&
        (absolute->GetNumberOfWarnings() == 0 ||
          std::string(absolute->GetWarning(0)).find("the known point makes") != std::string::npos),
      steps << " steps with a known point: " << close << " of " << compared << " face pixels at the right fringe order");
  }

  // A known point where nothing decoded is an error naming the pixel.
  {
    vtkNew<vtkPhaseShiftReader> reader;
    reader->GlobalWarningDisplayOff();
    reader->SetDescriptionFileName((std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/spatial-3/patterns.json").c_str());
    reader->SetKnownPointPixel(0, 0); // a corner: the background
    reader->SetKnownPointProjector(10, 10);
    reader->Update();
    ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).find("pixel 0, 0") != std::string::npos,
      "a known point on the background: " << reader->GetErrorMessage());
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
