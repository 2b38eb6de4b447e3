// The multistage flow (thesis 8.3, Algorithm 4) on a sequence of the virtual
// actor opening the jaw and lips from almost closed to open and closing them
// again over 24 frames, registered to its first frame, against the
// simulator's true flow (RegistrationTruth.h): over the sequence it is at
// least as good as one absolute flow from the first frame, and does not
// drift as the chain of relative flows does (the thesis's two baselines). Phase
// correlation finds a known shift of a map; a sequence whose local reference
// is outside it, or a frame of another size, is refused.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "FlowMapArrays.h"
#include "MultistageFlowEstimation.h"
#include "RegistrationTruth.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace
{
double MeanEpe(const registration_truth::TrueFlow& truth, const articulate::FlowField& f, long& n)
{
  double sum = 0;
  n = 0;
  for (std::size_t c = 0; c < truth.Known.size(); ++c)
  {
    if (truth.Known[c])
    {
      sum += std::hypot(f.U[c] - truth.U[c], f.V[c] - truth.V[c]);
      ++n;
    }
  }
  return sum / std::max(1L, n);
}
} // namespace

int TestMultistageFlow(int, char*[])
{
  int failures = 0;
  const int frames = 24;
  const double still[3] = { 0, 0, 0 };
  std::vector<std::unique_ptr<registration_truth::Shot>> shots;
  std::vector<articulate::FlowMap> maps;
  const double* axis = nullptr;
  for (int i = 0; i < frames; ++i)
  {
    // Open to the middle frame, closed again at the end, as in speech.
    const double s = std::sin(3.14159265358979 * i / (frames - 1));
    const double articulation[8] = { 0.05 + 0.45 * s, 0.05 + 0.45 * s, 0.1 + 0.1 * s, 0, 0.1 * s, 0, 0, 0 };
    shots.emplace_back(new registration_truth::Shot(articulation, still, 0, axis, 10 + i, 320, 240, 200, 160));
    if (!axis)
    {
      axis = vtkDoubleArray::SafeDownCast(shots[0]->Output()->GetFieldData()->GetArray("AxisOrigin"))->GetPointer(0);
    }
    maps.push_back(articulate::ReadFlowMap(shots.back()->Output(), { articulate::names::Radius, articulate::names::Texture }, "map"));
  }
  const char* names[3] = { "multistage", "absolute only", "relative only" };
  double last[3] = { 0, 0, 0 }, middle[3] = { 0, 0, 0 }, mean[3] = { 0, 0, 0 };
  for (int mode = 0; mode < 3; ++mode)
  {
    articulate::MultistageOptions options;
    options.Mode = mode;
    int calls = 0;
    std::vector<articulate::FlowField> flows(frames);
    articulate::RegisterSequence(0, frames - 1, 0, [&](int i) { ++calls; return maps[static_cast<std::size_t>(i)]; },
      [&](int i, const articulate::FlowField& f) { flows[static_cast<std::size_t>(i)] = f; }, options);
    std::printf("%s (%d maps asked for):", names[mode], calls);
    for (int i = 1; i < frames; ++i)
    {
      const registration_truth::TrueFlow truth = registration_truth::FlowBetween(shots[0]->Rest, shots[static_cast<std::size_t>(i)]->Rest);
      long n = 0;
      const double epe = MeanEpe(truth, flows[static_cast<std::size_t>(i)], n);
      mean[mode] += epe / (frames - 1);
      if (i == frames - 1)
      {
        last[mode] = epe;
      }
      if (i == frames / 2)
      {
        middle[mode] = epe;
      }
      if (i % 4 == 3)
      {
        std::printf(" frame %d %.3f", i, epe);
      }
    }
    std::printf("; the most open (frame %d) %.3f, the last %.3f, mean %.3f cells\n", frames / 2, middle[mode], last[mode], mean[mode]);
  }
  // The relative chain drifts (the mouth closed again, it is further off
  // than at the start); the multistage flow does not, and over the sequence
  // is at least as good as the better baseline (issue #19's goal). With the
  // thesis's local flow under it, absolute matching failed on the open mouth
  // (1.79 cells mean) and the multistage flow's mean was 1.01; the combined
  // local-global flow brings both under 0.9.
  ARTICULATE_CHECK(failures, last[0] < 0.8 * last[2] && mean[0] <= std::min(mean[1], mean[2]) && mean[0] < 0.95,
    "multistage: most open " << middle[0] << ", last " << last[0] << ", mean " << mean[0] << "; absolute only " << middle[1]
      << ", " << last[1] << ", " << mean[1] << "; relative only " << middle[2] << ", " << last[2] << ", " << mean[2]);

  // Phase correlation: a map and the same map moved by (7.4, -3.2) cells.
  const articulate::FlowMap& a = maps[0];
  const articulate::FlowMap moved = articulate::WarpBack(a, articulate::ConstantFlow(a.Width, a.Height, -7.4, 3.2));
  double du = 0, dv = 0;
  articulate::PhaseCorrelation(a, moved, 1, du, dv);
  std::printf("phase correlation of a map moved by (7.4, -3.2): (%.2f, %.2f)\n", du, dv);
  ARTICULATE_CHECK(failures, std::abs(du - 7.4) < 0.3 && std::abs(dv + 3.2) < 0.3, "phase correlation " << du << ", " << dv);

  // Refusals.
  bool refused = false;
  try
  {
    articulate::RegisterSequence(0, 3, 5, [&](int i) { return maps[static_cast<std::size_t>(i)]; }, [](int, const articulate::FlowField&) {});
  }
  catch (const std::exception& e)
  {
    refused = std::string(e.what()) == "the local reference 5 is not a frame of 0..3";
  }
  ARTICULATE_CHECK(failures, refused, "a local reference outside the sequence");
  refused = false;
  try
  {
    articulate::FlowMap small;
    small.Width = 20;
    small.Height = 10;
    small.Channels.assign(2, std::vector<float>(200, 1.0f));
    articulate::RegisterSequence(0, 1, 0, [&](int i) { return i == 0 ? maps[0] : small; }, [](int, const articulate::FlowField&) {});
  }
  catch (const std::exception& e)
  {
    refused = std::string(e.what()).find("frame 1 is a 20x10 map, the local reference 200x160") != std::string::npos;
  }
  ARTICULATE_CHECK(failures, refused, "a frame of another size");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
