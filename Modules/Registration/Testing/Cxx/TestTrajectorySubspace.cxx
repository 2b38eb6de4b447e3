// The trajectory subspace (TrajectorySubspace.h) against flows whose truth
// has rank 3: each frame's flow the truth plus noise, and in some frames a
// patch gone wrong (a lid, a shadow) that the frame marks unreliable. The
// projection takes the noise down, the EM fill takes the wrong patches
// down further, rank 0 changes nothing, and flows of two sizes are an error.
#include "ArticulateTestCheck.h"
#include "TrajectorySubspace.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace
{
const int Width = 30, Height = 20, Frames = 60;

// Rank 3: three smooth spatial fields, each with its own rhythm over the frames.
std::vector<articulate::FlowField> TrueFlows()
{
  std::vector<articulate::FlowField> flows(Frames);
  for (int t = 0; t < Frames; ++t)
  {
    articulate::FlowField& f = flows[static_cast<std::size_t>(t)];
    f.Width = Width;
    f.Height = Height;
    const double jaw = std::sin(0.37 * t), lips = std::cos(0.13 * t + 0.4), head = 0.02 * t;
    for (int j = 0; j < Height; ++j)
    {
      for (int i = 0; i < Width; ++i)
      {
        const double x = i / double(Width), y = j / double(Height);
        f.U.push_back(static_cast<float>(jaw * 4 * (x - 0.5) * (1 - y) + lips * std::sin(3 * x) + head));
        f.V.push_back(static_cast<float>(-jaw * 5 * (1 - y) + lips * 0.5 * y + 2 * head));
      }
    }
    f.Reliable.assign(f.U.size(), 1);
  }
  return flows;
}

// Mean end-point error of `flows` against `truth`, over the cells `which` selects (all when empty).
double Error(const std::vector<articulate::FlowField>& flows, const std::vector<articulate::FlowField>& truth,
  const std::vector<std::vector<std::uint8_t>>& which = {})
{
  double sum = 0;
  long n = 0;
  for (std::size_t t = 0; t < flows.size(); ++t)
  {
    for (std::size_t c = 0; c < flows[t].U.size(); ++c)
    {
      if (which.empty() || which[t][c])
      {
        sum += std::hypot(flows[t].U[c] - truth[t].U[c], flows[t].V[c] - truth[t].V[c]);
        ++n;
      }
    }
  }
  return n ? sum / n : 0.0;
}
} // namespace

int TestTrajectorySubspace(int, char*[])
{
  int failures = 0;
  const std::vector<articulate::FlowField> truth = TrueFlows();
  std::vector<articulate::FlowField> estimated = truth;
  std::vector<std::vector<std::uint8_t>> wrong(Frames, std::vector<std::uint8_t>(Width * Height, 0));
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (int t = 0; t < Frames; ++t)
  {
    articulate::FlowField& f = estimated[static_cast<std::size_t>(t)];
    for (std::size_t c = 0; c < f.U.size(); ++c)
    {
      f.U[c] += static_cast<float>(noise(random));
      f.V[c] += static_cast<float>(noise(random));
    }
    if (t % 5 == 2)
    {
      // A 6x5 patch held at zero flow (a lid that stayed), marked unreliable.
      for (int j = 12; j < 17; ++j)
      {
        for (int i = 4 + t % 20; i < 10 + t % 20; ++i)
        {
          const std::size_t c = static_cast<std::size_t>(j) * Width + i;
          f.U[c] = f.V[c] = 0.0f;
          f.Reliable[c] = 0;
          wrong[static_cast<std::size_t>(t)][c] = 1;
        }
      }
    }
  }
  const double before = Error(estimated, truth), beforePatches = Error(estimated, truth, wrong);

  std::vector<articulate::FlowField> unchanged = estimated;
  ARTICULATE_CHECK(failures, articulate::ProjectOntoTrajectorySubspace(unchanged, {}) == 1.0, "rank 0 projects nothing");
  ARTICULATE_CHECK(failures, Error(unchanged, estimated) == 0.0, "rank 0 leaves the flows as they are");

  articulate::TrajectorySubspaceOptions options;
  options.Rank = 3;
  std::vector<articulate::FlowField> projected = estimated;
  const double share = articulate::ProjectOntoTrajectorySubspace(projected, options);
  const double after = Error(projected, truth), afterPatches = Error(projected, truth, wrong);
  std::printf("noise and patches: mean error %.3f -> %.3f with rank 3 (patches %.3f -> %.3f), %.4f of the energy\n", before,
    after, beforePatches, afterPatches, share);
  ARTICULATE_CHECK(failures, after < 0.5 * before, "the projection takes the frames' own noise down: " << after << " vs " << before);
  ARTICULATE_CHECK(failures, share > 0.9 && share < 1.0, "three bases hold most but not all of the energy: " << share);

  options.FillIterations = 10;
  std::vector<articulate::FlowField> filled = estimated;
  articulate::ProjectOntoTrajectorySubspace(filled, options);
  const double filledPatches = Error(filled, truth, wrong);
  std::printf("with 10 rounds of filling the unreliable cells: patches %.3f, all %.3f\n", filledPatches, Error(filled, truth));
  ARTICULATE_CHECK(failures, filledPatches < 0.5 * afterPatches,
    "filling the unreliable cells from the subspace repairs the wrong patches: " << filledPatches << " vs " << afterPatches);

  std::vector<articulate::FlowField> mixed = estimated;
  mixed[5].U.pop_back();
  ARTICULATE_CHECK(failures, articulate_test::ErrorOf([&] { articulate::ProjectOntoTrajectorySubspace(mixed, options); }).find("differ in size") !=
      std::string::npos, "flows of two sizes are an error");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
