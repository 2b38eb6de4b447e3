// The combined local-global flow (FlowOptions::Smoothness) against the
// thesis's local flow, on maps with known flows: two regions moving apart
// (a motion boundary, where a coarse level's windows see both sides and the
// neighbours' candidates restore each side's motion), and a pair whose
// brightness changes between the two (an additive ramp, as light does),
// which gradient constancy (PhotographFlowOptions) follows. A translation
// at even and odd widths; the finest level's iterations; the presets are
// what their headers say.
#include "ArticulateTestCheck.h"
#include "OpticalFlowEstimation.h"

#include <cmath>
#include <cstdio>

using namespace articulate;

namespace
{
double Pattern(double x, double y)
{
  return 110 + 35 * std::sin(x / 2.7 + 0.8 * std::sin(y / 6.0)) * std::cos(y / 3.3) + 25 * std::sin((2 * x - y) / 8.0) +
    15 * std::cos((x + 3 * y) / 5.3);
}

// A one-channel map of the pattern.
FlowMap PatternMap(int w, int h)
{
  FlowMap m;
  m.Width = w;
  m.Height = h;
  m.Channels.assign(1, std::vector<float>(static_cast<std::size_t>(w) * h));
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      m.Channels[0][static_cast<std::size_t>(j) * w + i] = static_cast<float>(Pattern(i, j));
    }
  return m;
}

// Mean end-point error over the cells inside the margin (the flows leave the
// map near its sides) that `counted` keeps, and over those of them within
// `band` cells of column x0 (a boundary), against the flow (u(i), v) of A's
// cell i.
template <typename TrueU, typename Counted>
void Errors(const FlowField& f, TrueU trueU, double trueV, Counted counted, int margin, int x0, int band, double& all,
  double& near)
{
  double sum = 0, sumNear = 0;
  long n = 0, nNear = 0;
  for (int j = margin; j < f.Height - margin; ++j)
    for (int i = margin; i < f.Width - margin; ++i)
    {
      if (!counted(i))
      {
        continue;
      }
      const std::size_t c = static_cast<std::size_t>(j) * f.Width + i;
      const double e = std::hypot(f.U[c] - trueU(i), f.V[c] - trueV);
      sum += e;
      ++n;
      if (std::abs(i - x0) <= band)
      {
        sumNear += e;
        ++nNear;
      }
    }
  all = sum / std::max(1L, n);
  near = sumNear / std::max(1L, nNear);
}
} // namespace

int TestCombinedFlow(int, char*[])
{
  int failures = 0;
  const int w = 160, h = 120;
  const FlowMap a = PatternMap(w, h);

  // Two regions: a textured left half in front, moving by +7 cells, over a
  // faint right half (a tenth of the contrast: a wall behind) moving by -2.
  // The right half's first 9 cells are covered in B and left out.
  {
    const int half = w / 2;
    const double left = 7.0, right = -2.0;
    auto scene = [&](double x, double y) { return x < half ? Pattern(x, y) : 110 + 0.1 * (Pattern(x, y) - 110); };
    FlowMap a2 = a, b = a;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        a2.Channels[0][static_cast<std::size_t>(j) * w + i] = static_cast<float>(scene(i, j));
        // The left half is in front: where it lands, B shows it.
        const double fromLeft = i - left, fromRight = i - right;
        const double x = fromLeft < half ? fromLeft : fromRight;
        b.Channels[0][static_cast<std::size_t>(j) * w + i] = static_cast<float>(scene(x, j));
      }
    auto truth = [&](int i) { return i < half ? left : right; };
    auto visible = [&](int i) { return i < half || i >= half + static_cast<int>(left - right); };
    FlowOptions noCandidates;
    noCandidates.CandidateSteps = 0;
    const struct
    {
      const char* Name;
      FlowOptions Options;
    } forms[] = { { "thesis's local flow", ThesisFlowOptions() }, { "combined, no candidates", noCandidates },
      { "combined (default)", FlowOptions() } };
    double all[3], near[3];
    for (int k = 0; k < 3; ++k)
    {
      const FlowField f = EstimateFlow(a2, b, forms[k].Options);
      Errors(f, truth, 0.0, visible, 10, half, 24, all[k], near[k]);
      std::printf("two regions, %-24s mean EPE %.3f cells, within 24 cells of the boundary %.3f\n", forms[k].Name, all[k], near[k]);
    }
    ARTICULATE_CHECK(failures, all[2] < 0.7 * all[0] && near[2] < 0.8 * near[0] && near[2] < near[1],
      "the default flow at a motion boundary: " << all[2] << " / " << near[2] << " cells (thesis " << all[0] << " / "
        << near[0] << ", without candidates " << all[1] << " / " << near[1] << ")");
  }

  // The light changes: B is A moved by (3.4, -2.1) plus a brightness ramp of
  // up to 40 grey levels across the map.
  {
    const double tx = 3.4, ty = -2.1;
    FlowMap b = a;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        b.Channels[0][static_cast<std::size_t>(j) * w + i] =
          static_cast<float>(Pattern(i - tx, j - ty) + 40.0 * (i + 0.5 * j) / (w + 0.5 * h));
      }
    auto truth = [&](int) { return tx; };
    double plain, withGradients, unused;
    auto every = [](int) { return true; };
    Errors(EstimateFlow(a, b, FlowOptions()), truth, ty, every, 10, -1000, 0, plain, unused);
    Errors(EstimateFlow(a, b, PhotographFlowOptions()), truth, ty, every, 10, -1000, 0, withGradients, unused);
    std::printf("brightness ramp: mean EPE %.3f cells with the defaults, %.3f with gradient constancy\n", plain, withGradients);
    ARTICULATE_CHECK(failures, withGradients < 0.5 && withGradients < 0.3 * plain,
      "gradient constancy under a brightness ramp: " << withGradients << " cells (defaults " << plain << ")");
  }

  // A translation on maps of even and odd width: the global solve's sweeps
  // run on a grid packed by colour, padded where the width is odd.
  {
    const double tx = 2.6, ty = 1.3;
    auto translated = [&](int mw, int mh) {
      FlowMap ma = PatternMap(mw, mh), mb = ma;
      for (int j = 0; j < mh; ++j)
        for (int i = 0; i < mw; ++i)
        {
          mb.Channels[0][static_cast<std::size_t>(j) * mw + i] = static_cast<float>(Pattern(i - tx, j - ty));
        }
      double epe, unused;
      Errors(EstimateFlow(ma, mb), [&](int) { return tx; }, ty, [](int) { return true; }, 10, -1000, 0, epe, unused);
      return epe;
    };
    const double even = translated(w, h), odd = translated(w + 1, h + 1), narrow = translated(33, 48);
    std::printf("translation: mean EPE %.4f cells at %dx%d, %.4f at %dx%d, %.4f at 33x48\n", even, w, h, odd, w + 1, h + 1,
      narrow);
    ARTICULATE_CHECK(failures, even < 0.1 && odd < 0.1 && narrow < 0.2 && std::abs(odd - even) < 0.02,
      "a translation at even and odd widths: " << even << " / " << odd << " / " << narrow << " cells");
  }

  // The finest level's warping iterations (FinestIterations): after coarser
  // levels, 0 means Iterations; a refinement on the finest level alone
  // (RefinementLevels 1) takes Iterations whatever FinestIterations says.
  {
    FlowMap b = a;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        b.Channels[0][static_cast<std::size_t>(j) * w + i] =
          static_cast<float>(Pattern(i - 3.0 - 0.02 * j, j + 1.5 + 0.01 * i));
      }
    auto withFinest = [](int finest, int iterations) {
      FlowOptions o;
      o.FinestIterations = finest;
      o.Iterations = iterations;
      return o;
    };
    auto same = [](const FlowField& f, const FlowField& g) { return f.U == g.U && f.V == g.V; };
    const FlowField five = EstimateFlow(a, b, withFinest(5, 5)), zero = EstimateFlow(a, b, withFinest(0, 5)),
                    one = EstimateFlow(a, b, withFinest(1, 5)), byDefault = EstimateFlow(a, b);
    const FlowField three = EstimateFlow(a, b, withFinest(3, 5));
    ARTICULATE_CHECK(failures, same(five, zero) && !same(five, one) && !same(three, one) && same(byDefault, three),
      "FinestIterations: 0 is Iterations, 1 and 3 differ, the default is " << FlowOptions().FinestIterations);
    FlowOptions refine = withFinest(1, 5);
    refine.RefinementLevels = 1;
    FlowOptions refineFive = withFinest(5, 5);
    refineFive.RefinementLevels = 1;
    FlowOptions refineFewer = withFinest(5, 2);
    refineFewer.RefinementLevels = 1;
    const FlowField start = EstimateFlow(a, b, ThesisFlowOptions());
    ARTICULATE_CHECK(failures,
      same(EstimateFlow(a, b, refine, &start), EstimateFlow(a, b, refineFive, &start)) &&
        !same(EstimateFlow(a, b, refineFive, &start), EstimateFlow(a, b, refineFewer, &start)),
      "a refinement on the finest level alone takes Iterations, not FinestIterations");
  }

  // The presets.
  const FlowOptions thesis = ThesisFlowOptions(), map = MapFlowOptions(), photograph = PhotographFlowOptions();
  ARTICULATE_CHECK(failures,
    thesis.Smoothness == 0 && thesis.Iterations == 3 && thesis.FinestIterations == 0 && thesis.CandidateSteps == 0,
    "the thesis's form: smoothness " << thesis.Smoothness << ", " << thesis.Iterations << " iterations, the finest "
                                     << thesis.FinestIterations);
  ARTICULATE_CHECK(failures, map.Weights.size() == 2 && map.Weights[0] == MapRadiusWeight && map.Weights[1] == 1.0,
    "the maps' weights");
  ARTICULATE_CHECK(failures, photograph.GradientConstancy > 0 && photograph.Smoothness < FlowOptions().Smoothness,
    "the photographs' settings");
  return failures ? 1 : 0;
}
