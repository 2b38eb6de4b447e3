// The fringe order of every pixel confirmed: stacks of other scanners' kinds
// (Gray code with 4 steps, Gray code with 3 steps at 0/90/180 degrees, 2x3
// multi-period of 1024 and 64 columns) of the virtual actor, rendered by the
// virtual scanner with camera noise at two sizes and two mouth positions,
// decode with no face pixel at a wrong fringe order against the simulator's
// truth at 640x480, and at most 0.02 % of the face at 320x240 (measured:
// 0-4 pixels of 27,000-28,000 in the Gray stacks, at the face's outline and
// the lips over the teeth). The pixels at risk are those at a Gray cell's
// edge, where the camera's blur mixes two surfaces (the lips' rim over the
// brighter teeth, the nose's side, the outline), and the dim ones whose
// coarse set's noise reaches the fine set's next order. Before the orders
// were confirmed, 0.03-0.11 % of these faces came out a period off, and
// 0.04-0.16 % of the multi-period stack's. Arguments VISEME WIDTH SEED
// decode one scene (with the 320x240 bound).
#include "ArticulateTestCheck.h"
#include "ParametricHead.h"
#include "StructuredLightDecoding.h"
#include "VirtualScanner.h"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using namespace articulate;
constexpr double Pi = 3.14159265358979323846;

// The face pixels the truth can judge: lit skin and lips, not grazing (the
// lips' rim included: it is where two surfaces mix).
bool IsFace(const SurfaceView& view, std::size_t k)
{
  const int r = view.Region[k];
  return view.Triangle[k] >= 0 && view.Lit[k] && view.Incidence[k] >= 0.15f && r != RegionTeeth &&
    r != RegionTongue && r != RegionMouthCavity;
}

struct Scene
{
  const char* Viseme;
  int Width;
  unsigned Seed;
  double Wrong; ///< the largest share of the face allowed at a wrong fringe order
};

// Decodes the three stacks of one scene; returns the failed checks.
int DecodeScene(const Scene& scene)
{
  int failures = 0;
  const int width = scene.Width, height = scene.Width * 3 / 4;
  const ParametricHead head;
  const auto scanner = MakeScannerGeometry(width, height);
  const auto moved = head.Articulate(GetArticulationTarget(scene.Viseme).Target, 0.0);
  std::vector<Vector3> camera(moved.size());
  for (std::size_t i = 0; i < moved.size(); ++i)
  {
    camera[i] = { moved[i][0], -moved[i][1], 400.0 - moved[i][2] };
  }
  const SurfaceView view = ViewSurface(camera, Triangulate(head.GetCells()), head.GetRegions(), head.Albedo(0.0), scanner);

  struct Kind
  {
    const char* Name;
    PatternDescription Description;
    double Period;  ///< the finest: an error beyond half of it is a wrong fringe order
    double Decoded; ///< the least share of the face decoded
  };
  std::vector<Kind> kinds(3);
  kinds[0].Name = "Gray code (5 bits of 32) and 4 steps";
  AppendGrayCode(kinds[0].Description, 0, 5, 32.0, true);
  AppendFringeSet(kinds[0].Description, 0, 32.0, 4);
  kinds[1].Name = "Gray code (5 bits of 32) and 3 steps at 0/90/180 degrees";
  AppendGrayCode(kinds[1].Description, 0, 5, 32.0, true);
  AppendFringeSet(kinds[1].Description, 0, 32.0, std::vector<double>{ 0.0, 0.5 * Pi, Pi });
  for (int g = 0; g < 2; ++g)
  {
    kinds[g].Period = 32.0;
    kinds[g].Decoded = 0.99;
  }
  kinds[2].Name = "2x3 multi-period (3 steps of 1024 and of 64 columns)";
  AppendFringeSet(kinds[2].Description, 0, 1024.0, 3);
  AppendFringeSet(kinds[2].Description, 0, 64.0, 3);
  kinds[2].Period = 64.0;
  kinds[2].Decoded = 0.97;
  for (auto& kind : kinds)
  {
    auto& d = kind.Description;
    d.ProjectorSize[0] = 1024;
    d.ProjectorSize[1] = 768;
    std::vector<std::vector<float>> images;
    for (std::size_t i = 0; i < d.Images.size(); ++i)
    {
      CameraOptions o;
      o.Noise = 1.5;
      o.Seed = scene.Seed + static_cast<unsigned>(i);
      const auto pixels = RenderCameraImage(view, RenderPattern(d, d.Images[i]), d.ProjectorSize[0], d.ProjectorSize[1], o);
      images.emplace_back(pixels.begin(), pixels.end());
    }
    const DecodedStack decoded = DecodeStack(d, images, width, height);
    long face = 0, valid = 0, wrong = 0;
    for (std::size_t k = 0; k < view.Triangle.size(); ++k)
    {
      if (!IsFace(view, k))
      {
        continue;
      }
      ++face;
      if (decoded.Valid[0][k])
      {
        ++valid;
        wrong += std::abs(decoded.Coordinate[0][k] - view.ProjectorU[k]) > 0.5 * kind.Period ? 1 : 0;
      }
    }
    std::printf("%s at %dx%d (%s, seed %u): %ld of %ld face pixels decoded (%.2f %%), %ld at a wrong fringe order\n",
      kind.Name, width, height, scene.Viseme, scene.Seed, valid, face, 100.0 * valid / std::max(1L, face), wrong);
    ARTICULATE_CHECK(failures, wrong <= scene.Wrong * face,
      kind.Name << " at " << width << "x" << height << ": " << wrong << " face pixels at a wrong fringe order");
    ARTICULATE_CHECK(failures, valid >= kind.Decoded * face,
      kind.Name << " at " << width << "x" << height << ": " << valid << " of " << face << " face pixels decoded");
  }
  return failures;
}
} // namespace

int TestFringeOrderConfirmation(int argc, char* argv[])
{
  if (argc > 3)
  {
    return DecodeScene({ argv[1], std::atoi(argv[2]), static_cast<unsigned>(std::atoi(argv[3])), 2e-4 }) == 0 ? 0 : 1;
  }
  int failures = 0;
  for (const Scene& scene :
    { Scene{ "AA", 640, 83, 0.0 }, Scene{ "AA", 640, 7, 0.0 }, Scene{ "SIL", 320, 9, 2e-4 }, Scene{ "AA", 320, 83, 2e-4 } })
  {
    failures += DecodeScene(scene);
  }
  return failures == 0 ? 0 : 1;
}
