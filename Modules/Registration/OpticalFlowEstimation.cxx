#include "OpticalFlowEstimation.h"

#include "ArticulateAtomicFile.h"
#include "PhonemeSegmentFormats.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace articulate
{
namespace
{
// A 5-tap binomial blur over valid cells (normalized), then every other cell.
// The kernel is separable, so the valid cells' weights and weighted values
// are summed along rows at the kept columns, then along columns at the kept
// rows (a fifth of the 5 x 5 sums' work).
FlowMap Reduce(const FlowMap& m)
{
  const int w = m.Width, h = m.Height, nw = std::max(1, (w + 1) / 2), nh = std::max(1, (h + 1) / 2);
  static const float k[5] = { 1 / 16.f, 4 / 16.f, 6 / 16.f, 4 / 16.f, 1 / 16.f };
  constexpr float MinimumValidWeight = 0.2f; // of the kernel's 1: the cell's neighbourhood mostly valid
  const std::size_t channels = m.Channels.size(), rowCells = static_cast<std::size_t>(nw);
  // Row sums at the kept columns, for every row: the weight, then each channel.
  std::vector<float> rowWeight(static_cast<std::size_t>(h) * rowCells, 0.0f);
  std::vector<std::vector<float>> rowValue(channels, rowWeight);
  for (int y = 0; y < h; ++y)
  {
    const std::size_t in = static_cast<std::size_t>(y) * w, out = static_cast<std::size_t>(y) * rowCells;
    for (int i = 0; i < nw; ++i)
    {
      float weight = 0.0f;
      for (int di = -2; di <= 2; ++di)
      {
        const int x = 2 * i + di;
        if (x >= 0 && x < w && m.Valid[in + x])
        {
          weight += k[di + 2];
        }
      }
      rowWeight[out + i] = weight;
    }
    for (std::size_t ch = 0; ch < channels; ++ch)
    {
      const float* value = m.Channels[ch].data() + in;
      float* sum = rowValue[ch].data() + out;
      for (int i = 0; i < nw; ++i)
      {
        float total = 0.0f;
        for (int di = -2; di <= 2; ++di)
        {
          const int x = 2 * i + di;
          if (x >= 0 && x < w && m.Valid[in + x])
          {
            total += k[di + 2] * value[x];
          }
        }
        sum[i] = total;
      }
    }
  }
  FlowMap out;
  out.Width = nw;
  out.Height = nh;
  out.Valid.assign(static_cast<std::size_t>(nw) * nh, 0);
  out.Channels.assign(channels, std::vector<float>(static_cast<std::size_t>(nw) * nh, 0.0f));
  std::vector<float> weight(rowCells), sum(rowCells);
  for (int j = 0; j < nh; ++j)
  {
    const std::size_t o = static_cast<std::size_t>(j) * rowCells;
    std::fill(weight.begin(), weight.end(), 0.0f);
    for (int dj = -2; dj <= 2; ++dj)
    {
      const int y = 2 * j + dj;
      if (y < 0 || y >= h)
      {
        continue;
      }
      const float* row = rowWeight.data() + static_cast<std::size_t>(y) * rowCells;
      for (std::size_t i = 0; i < rowCells; ++i)
      {
        weight[i] += k[dj + 2] * row[i];
      }
    }
    for (std::size_t i = 0; i < rowCells; ++i)
    {
      out.Valid[o + i] = weight[i] > MinimumValidWeight;
    }
    for (std::size_t ch = 0; ch < channels; ++ch)
    {
      std::fill(sum.begin(), sum.end(), 0.0f);
      for (int dj = -2; dj <= 2; ++dj)
      {
        const int y = 2 * j + dj;
        if (y < 0 || y >= h)
        {
          continue;
        }
        const float* row = rowValue[ch].data() + static_cast<std::size_t>(y) * rowCells;
        for (std::size_t i = 0; i < rowCells; ++i)
        {
          sum[i] += k[dj + 2] * row[i];
        }
      }
      float* target = out.Channels[ch].data() + o;
      for (std::size_t i = 0; i < rowCells; ++i)
      {
        target[i] = out.Valid[o + i] ? sum[i] / weight[i] : 0.0f;
      }
    }
  }
  return out;
}

// The level minus its 5 x 5 binomial blur over valid cells: the Laplacian
// pyramid's band (thesis 8.2).
FlowMap HighPass(const FlowMap& m)
{
  static const float k[5] = { 1 / 16.f, 4 / 16.f, 6 / 16.f, 4 / 16.f, 1 / 16.f };
  FlowMap out = m;
  const int w = m.Width, h = m.Height;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      if (!m.Valid[c])
      {
        continue;
      }
      double weight = 0.0;
      std::vector<double> sum(m.Channels.size(), 0.0);
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di)
        {
          const int x = i + di, y = j + dj;
          if (x < 0 || y < 0 || x >= w || y >= h || !m.Valid[static_cast<std::size_t>(y) * w + x])
          {
            continue;
          }
          const double kk = k[di + 2] * k[dj + 2];
          weight += kk;
          for (std::size_t ch = 0; ch < sum.size(); ++ch)
          {
            sum[ch] += kk * m.Channels[ch][static_cast<std::size_t>(y) * w + x];
          }
        }
      for (std::size_t ch = 0; ch < sum.size(); ++ch)
      {
        out.Channels[ch][c] = static_cast<float>(m.Channels[ch][c] - sum[ch] / weight);
      }
    }
  return out;
}

FlowMap Normalized(const FlowMap& m)
{
  FlowMap out = m;
  if (out.Valid.empty())
  {
    out.Valid.assign(static_cast<std::size_t>(m.Width) * m.Height, 1);
  }
  return out;
}

// The maps are sampled bilinearly (WarpBackInto, UpsampledStart, the
// candidates' cost): at (x, y) from the cell (min(W - 2, floor x), min(H - 2,
// floor y)) and its three neighbours, so the last row and column from the
// cell before; a sample is invalid outside the map or where a corner with a
// weight over 1e-6 is invalid.

// The relaxation of thesis 4.1: unreliable cells take their neighbours'
// mean flow (a mass-spring grid at rest: each free vector the mean of its
// four neighbours), reliable cells stay fixed.
constexpr float Overrelaxation = 1.9f;
void Relax(FlowField& f, const std::vector<std::uint8_t>& fixed, int sweeps)
{
  const int w = f.Width, h = f.Height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  if (w < 3 || h < 3)
  {
    return;
  }
  // Successive over-relaxation, red-black: the same fixed point as plain
  // averaging, reached in far fewer sweeps over large low-contrast areas,
  // and each half sweep free of dependencies (branch-free rows). The
  // over-relaxation factor is 0 for the fixed (reliable) cells.
  std::vector<float> step(n);
  for (std::size_t c = 0; c < n; ++c)
  {
    step[c] = fixed[c] ? 0.0f : Overrelaxation;
  }
  float* u = f.U.data();
  float* v = f.V.data();
  const float* omega = step.data();
  auto edge = [&](int i, int j) {
    const std::size_t c = static_cast<std::size_t>(j) * w + i;
    if (omega[c] == 0.0f)
    {
      return;
    }
    float su = 0.0f, sv = 0.0f;
    int count = 0;
    const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
    for (const auto& q : nb)
    {
      if (q[0] >= 0 && q[1] >= 0 && q[0] < w && q[1] < h)
      {
        const std::size_t t = static_cast<std::size_t>(q[1]) * w + q[0];
        su += u[t];
        sv += v[t];
        ++count;
      }
    }
    u[c] += omega[c] * (su / count - u[c]);
    v[c] += omega[c] * (sv / count - v[c]);
  };
  for (int s = 0; s < sweeps; ++s)
  {
    for (int color = 0; color < 2; ++color)
    {
      for (int j = 0; j < h; ++j)
      {
        const int first = (j + color) & 1;
        if (j == 0 || j == h - 1)
        {
          for (int i = first; i < w; i += 2)
          {
            edge(i, j);
          }
          continue;
        }
        if (first == 0)
        {
          edge(0, j);
        }
        const std::size_t row = static_cast<std::size_t>(j) * w;
        const int last = w - 2;
        for (int i = first == 0 ? 2 : 1; i <= last; i += 2)
        {
          const std::size_t c = row + static_cast<std::size_t>(i);
          const float au = 0.25f * (u[c - 1] + u[c + 1] + u[c - w] + u[c + w]);
          const float av = 0.25f * (v[c - 1] + v[c + 1] + v[c - w] + v[c + w]);
          u[c] += omega[c] * (au - u[c]);
          v[c] += omega[c] * (av - v[c]);
        }
        if (((w - 1 + j + color) & 1) == 0)
        {
          edge(w - 1, j);
        }
      }
    }
  }
}

// WarpBack into out, whose storage is reused: the flow's iterations warp a
// map of the same size each time, and fresh pages cost as much as the warp.
void WarpBackInto(const FlowMap& bIn, const FlowField& f, FlowMap& out)
{
  if (bIn.Width != f.Width || bIn.Height != f.Height)
  {
    throw std::runtime_error("the map is " + std::to_string(bIn.Width) + "x" + std::to_string(bIn.Height) +
      ", the flow " + std::to_string(f.Width) + "x" + std::to_string(f.Height) + ": they must be the same size");
  }
  // A copy only where the map has no validity of its own.
  FlowMap normalized;
  if (bIn.Valid.empty())
  {
    normalized = Normalized(bIn);
  }
  const FlowMap& b = bIn.Valid.empty() ? normalized : bIn;
  out.Width = f.Width;
  out.Height = f.Height;
  const std::size_t n = static_cast<std::size_t>(f.Width) * f.Height;
  out.Valid.assign(n, 0);
  out.Channels.resize(b.Channels.size());
  for (std::vector<float>& channel : out.Channels)
  {
    channel.assign(n, 0.0f);
  }
  // Bilinear (above), with the channels' pointers held and the rows on
  // vtkSMPTools threads.
  const int w = b.Width, h = b.Height;
  const std::size_t channels = b.Channels.size();
  std::vector<const float*> source(channels);
  std::vector<float*> target(channels);
  for (std::size_t ch = 0; ch < channels; ++ch)
  {
    source[ch] = b.Channels[ch].data();
    target[ch] = out.Channels[ch].data();
  }
  const std::uint8_t* valid = b.Valid.data();
  vtkSMPTools::For(0, f.Height, [&](vtkIdType j0, vtkIdType j1) {
    for (vtkIdType j = j0; j < j1; ++j)
    {
      for (int i = 0; i < f.Width; ++i)
      {
        const std::size_t c = static_cast<std::size_t>(j) * f.Width + i;
        const double x = i + f.U[c], y = j + f.V[c];
        if (!(x >= 0 && y >= 0 && x <= w - 1 && y <= h - 1))
        {
          continue;
        }
        const int xi = std::min(w - 2, static_cast<int>(x)), yi = std::min(h - 2, static_cast<int>(y));
        const float fx = static_cast<float>(x - xi), fy = static_cast<float>(y - yi);
        const std::size_t q = static_cast<std::size_t>(yi) * w + xi;
        const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
        if ((w00 > 1e-6f && !valid[q]) || (w10 > 1e-6f && !valid[q + 1]) || (w01 > 1e-6f && !valid[q + w]) ||
          (w11 > 1e-6f && !valid[q + w + 1]))
        {
          continue;
        }
        out.Valid[c] = 1;
        for (std::size_t ch = 0; ch < channels; ++ch)
        {
          const float* v = source[ch];
          target[ch][c] = w00 * v[q] + w10 * v[q + 1] + w01 * v[q + w] + w11 * v[q + w + 1];
        }
      }
    }
  });
}
} // namespace

FlowMap WarpBack(const FlowMap& b, const FlowField& f)
{
  FlowMap out;
  WarpBackInto(b, f, out);
  return out;
}

FlowField ComposeFlows(const FlowField& ab, const FlowField& bc, std::vector<std::uint8_t>* inside)
{
  FlowMap m;
  m.Width = bc.Width;
  m.Height = bc.Height;
  m.Channels = { bc.U, bc.V };
  m.Valid.assign(bc.U.size(), 1);
  const FlowMap warped = WarpBack(m, ab);
  FlowField out = ab;
  for (std::size_t c = 0; c < out.U.size(); ++c)
  {
    out.U[c] += warped.Valid[c] ? warped.Channels[0][c] : 0.0f;
    out.V[c] += warped.Valid[c] ? warped.Channels[1][c] : 0.0f;
  }
  if (inside)
  {
    *inside = warped.Valid;
  }
  return out;
}

namespace
{
// The steps of EstimateFlow, in its order.

// Channel weights: equal relative to the typical variation (amplitude) of
// each channel over the map (thesis 8.2), 1 / its standard deviation, times
// the relative weight asked for.
std::vector<double> ChannelWeights(const FlowMap& a, const std::vector<double>& relative)
{
  const std::size_t channels = a.Channels.size();
  std::vector<double> weight(channels, 1.0);
  for (std::size_t ch = 0; ch < channels; ++ch)
  {
    double sum = 0.0, sum2 = 0.0;
    long count = 0;
    for (std::size_t c = 0; c < a.Valid.size(); ++c)
    {
      if (a.Valid[c])
      {
        sum += a.Channels[ch][c];
        sum2 += static_cast<double>(a.Channels[ch][c]) * a.Channels[ch][c];
        ++count;
      }
    }
    const double variance = count > 1 ? (sum2 - sum * sum / count) / (count - 1) : 0.0;
    weight[ch] = (ch < relative.size() ? relative[ch] : 1.0) / (variance > 0 ? std::sqrt(variance) : 1.0);
  }
  return weight;
}

// The number of pyramid levels: the option's, or (0) as many as keep the
// coarsest side at 32 cells or more, at most 8; refining an initial flow uses
// only its finest levels.
int PyramidLevels(const FlowMap& a, const FlowOptions& o, bool refining)
{
  int levels = o.Levels;
  if (levels == 0)
  {
    levels = 1;
    for (int side = std::min(a.Width, a.Height); (side + 1) / 2 >= 32 && levels < 8; side = (side + 1) / 2)
    {
      ++levels;
    }
  }
  return refining ? std::min(levels, std::max(1, o.RefinementLevels)) : levels;
}

// A map's pyramid, finest first (Gaussian, or Laplacian: each level high-passed).
std::vector<FlowMap> Pyramid(const FlowMap& finest, int levels, bool laplacian)
{
  std::vector<FlowMap> pyramid{ finest };
  for (int l = 1; l < levels && pyramid.back().Width > 8 && pyramid.back().Height > 8; ++l)
  {
    pyramid.push_back(Reduce(pyramid.back()));
  }
  if (laplacian)
  {
    for (FlowMap& level : pyramid)
    {
      level = HighPass(level);
    }
  }
  return pyramid;
}

// An initial flow as a pyramid too (each level halves it), so that every
// level refines it: the coarse levels correct large errors of it, the fine
// ones small ones.
std::vector<FlowField> FlowPyramid(const FlowField& initial, std::size_t levels)
{
  std::vector<FlowField> initials{ initial };
  for (std::size_t l = 1; l < levels; ++l)
  {
    FlowMap m;
    m.Width = initials.back().Width;
    m.Height = initials.back().Height;
    m.Channels = { initials.back().U, initials.back().V };
    m.Valid.assign(initials.back().U.size(), 1);
    const FlowMap reduced = Reduce(m);
    FlowField next;
    next.Width = reduced.Width;
    next.Height = reduced.Height;
    next.U = reduced.Channels[0];
    next.V = reduced.Channels[1];
    for (std::size_t c = 0; c < next.U.size(); ++c)
    {
      next.U[c] *= 0.5f;
      next.V[c] *= 0.5f;
    }
    initials.push_back(std::move(next));
  }
  return initials;
}

// A level's starting flow: the coarser level's (less its initial flow, when
// refining one: what goes up the pyramid is the refinement), doubled and
// sampled bilinearly (coarse cell i sits at fine cell 2i), plus this level's
// initial flow.
FlowField UpsampledStart(const FlowField& coarserFlow, const FlowField* coarserInitial, const FlowField* levelInitial,
  int w, int h)
{
  const std::size_t n = static_cast<std::size_t>(w) * h;
  FlowField start;
  start.Width = w;
  start.Height = h;
  start.U.assign(n, 0.0f);
  start.V.assign(n, 0.0f);
  if (!coarserFlow.U.empty())
  {
    FlowField up = coarserFlow;
    if (coarserInitial)
    {
      for (std::size_t c = 0; c < up.U.size(); ++c)
      {
        up.U[c] -= coarserInitial->U[c];
        up.V[c] -= coarserInitial->V[c];
      }
    }
    // Bilinear (above; the coarse flow is valid everywhere).
    const int coarseWidth = up.Width, coarseHeight = up.Height;
    for (int j = 0; j < h; ++j)
    {
      const double y = std::min(coarseHeight - 1.0, j / 2.0);
      const int yi = std::max(0, std::min(coarseHeight - 2, static_cast<int>(y)));
      const float fy = static_cast<float>(y - yi);
      for (int i = 0; i < w; ++i)
      {
        const double x = std::min(coarseWidth - 1.0, i / 2.0);
        const int xi = std::max(0, std::min(coarseWidth - 2, static_cast<int>(x)));
        const float fx = static_cast<float>(x - xi);
        const std::size_t q = static_cast<std::size_t>(yi) * coarseWidth + xi;
        const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
        const std::size_t c = static_cast<std::size_t>(j) * w + i;
        start.U[c] = 2 * (w00 * up.U[q] + w10 * up.U[q + 1] + w01 * up.U[q + coarseWidth] + w11 * up.U[q + coarseWidth + 1]);
        start.V[c] = 2 * (w00 * up.V[q] + w10 * up.V[q + 1] + w01 * up.V[q + coarseWidth] + w11 * up.V[q + coarseWidth + 1]);
      }
    }
  }
  if (levelInitial)
  {
    for (std::size_t c = 0; c < n; ++c)
    {
      start.U[c] += levelInitial->U[c];
      start.V[c] += levelInitial->V[c];
    }
  }
  start.Reliable.assign(n, 0);
  return start;
}

// A's weighted gradients (central differences), once a level, and where all
// four neighbours are valid.
struct Gradients
{
  std::vector<std::vector<float>> X, Y;
  std::vector<std::uint8_t> Ok;
};

Gradients WeightedGradients(const FlowMap& A, const std::vector<double>& weight)
{
  const int w = A.Width, h = A.Height;
  const std::size_t n = static_cast<std::size_t>(w) * h, channels = A.Channels.size();
  Gradients g;
  g.X.assign(channels, std::vector<float>(n, 0.0f));
  g.Y = g.X;
  g.Ok.assign(n, 0);
  for (int j = 1; j + 1 < h; ++j)
    for (int i = 1; i + 1 < w; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      if (!(A.Valid[c] && A.Valid[c - 1] && A.Valid[c + 1] && A.Valid[c - w] && A.Valid[c + w]))
      {
        continue;
      }
      g.Ok[c] = 1;
      for (std::size_t ch = 0; ch < channels; ++ch)
      {
        g.X[ch][c] = static_cast<float>(weight[ch] * 0.5 * (A.Channels[ch][c + 1] - A.Channels[ch][c - 1]));
        g.Y[ch][c] = static_cast<float>(weight[ch] * 0.5 * (A.Channels[ch][c + w] - A.Channels[ch][c - w]));
      }
    }
  return g;
}

// B with its gradients as extra channels (x then y after each channel's
// block), so that warping gives the gradient at p + F(p) itself (differences
// of the warped image would mix in how the flow varies).
FlowMap WithGradients(const FlowMap& B)
{
  const int w = B.Width, h = B.Height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  FlowMap withGradients = B;
  for (std::size_t ch = 0; ch < B.Channels.size(); ++ch)
  {
    std::vector<float> bx(n, 0.0f), by(n, 0.0f);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        const std::size_t c = static_cast<std::size_t>(j) * w + i;
        const std::size_t l0 = i > 0 && B.Valid[c - 1] ? c - 1 : c, r0 = i + 1 < w && B.Valid[c + 1] ? c + 1 : c;
        const std::size_t d0 = j > 0 && B.Valid[c - w] ? c - w : c, u0 = j + 1 < h && B.Valid[c + w] ? c + w : c;
        const auto& v = B.Channels[ch];
        bx[c] = r0 != l0 ? static_cast<float>((v[r0] - v[l0]) / (r0 == c || l0 == c ? 1.0 : 2.0)) : 0.0f;
        by[c] = u0 != d0 ? static_cast<float>((v[u0] - v[d0]) / (u0 == c || d0 == c ? 1.0 : 2.0)) : 0.0f;
      }
    withGradients.Channels.push_back(std::move(bx));
    withGradients.Channels.push_back(std::move(by));
  }
  return withGradients;
}

// Per cell, the five moments of Eq. 8.3 that a window sums, and the cell's
// count: J = G G^T (three) and G (r - G^T F), where the residual r of a
// neighbour q was taken at q's own flow. Carrying it to the centre's flow to
// first order (r + G^T (F_p - F_q)) makes every window solve one
// translation, as Lucas-Kanade means; without it the cells' updates chase
// each other and more iterations make the flow worse.
enum Moment
{
  Jxx,
  Jxy,
  Jyy,
  Bx,
  By,
  Count,
  Moments
};
// Single precision: a window sums 25 of them, and half the bytes to move
// is most of what the sums cost.
using MomentImages = std::vector<std::vector<float>>;

void CellMoments(const FlowMap& A, const FlowMap& warped, const Gradients& g, const std::vector<double>& weight,
  const FlowField& f, double dataScale, MomentImages& moment)
{
  const std::size_t n = A.Valid.size(), channels = A.Channels.size();
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType id = first; id < last; ++id)
    {
      const std::size_t c = static_cast<std::size_t>(id);
      for (int k = 0; k < Moments; ++k)
      {
        moment[k][c] = 0.0f;
      }
      if (!(g.Ok[c] && warped.Valid[c]))
      {
        continue;
      }
      moment[Count][c] = 1.0f;
      // The Charbonnier penalty's weight (lagged: the residual at the
      // current flow), which lets occluded and mismatched cells count less.
      double robust = 1.0;
      if (dataScale > 0)
      {
        double e2 = 0.0;
        for (std::size_t ch = 0; ch < channels; ++ch)
        {
          const double e = weight[ch] * (warped.Channels[ch][c] - A.Channels[ch][c]);
          e2 += e * e;
        }
        robust = 1.0 / std::sqrt(1.0 + e2 / (dataScale * dataScale));
      }
      double jxx = 0.0, jxy = 0.0, jyy = 0.0, bx = 0.0, by = 0.0;
      for (std::size_t ch = 0; ch < channels; ++ch)
      {
        // The gradient: the mean of A's and warped B's (symmetric, less
        // biased than A's alone where the two differ).
        const double ix = 0.5 * (g.X[ch][c] + weight[ch] * warped.Channels[channels + 2 * ch][c]);
        const double iy = 0.5 * (g.Y[ch][c] + weight[ch] * warped.Channels[channels + 2 * ch + 1][c]);
        const double r = weight[ch] * (warped.Channels[ch][c] - A.Channels[ch][c]) - ix * f.U[c] - iy * f.V[c];
        jxx += ix * ix;
        jxy += ix * iy;
        jyy += iy * iy;
        bx += ix * r;
        by += iy * r;
      }
      moment[Jxx][c] = static_cast<float>(robust * jxx);
      moment[Jxy][c] = static_cast<float>(robust * jxy);
      moment[Jyy][c] = static_cast<float>(robust * jyy);
      moment[Bx][c] = static_cast<float>(robust * bx);
      moment[By][c] = static_cast<float>(robust * by);
    }
  });
}

// The moments summed over each cell's window (clipped at the map's border),
// separable: along rows, then along columns, each as whole shifted rows
// added at a time (contiguous, vectorized).
void WindowSums(const MomentImages& moment, int w, int h, int half, MomentImages& windowSum, std::vector<float>& rowSum)
{
  for (int k = 0; k < Moments; ++k)
  {
    const std::vector<float>& m = moment[k];
    std::vector<float>& out = windowSum[k];
    vtkSMPTools::For(0, h, [&](vtkIdType j0, vtkIdType j1) {
      for (vtkIdType j = j0; j < j1; ++j)
      {
        const float* source = m.data() + static_cast<std::size_t>(j) * w;
        float* target = rowSum.data() + static_cast<std::size_t>(j) * w;
        std::copy(source, source + w, target);
        for (int d = 1; d <= half; ++d)
        {
          for (int i = 0; i + d < w; ++i)
          {
            target[i] += source[i + d];
          }
          for (int i = d; i < w; ++i)
          {
            target[i] += source[i - d];
          }
        }
      }
    });
    vtkSMPTools::For(0, h, [&](vtkIdType j0, vtkIdType j1) {
      for (vtkIdType j = j0; j < j1; ++j)
      {
        float* target = out.data() + static_cast<std::size_t>(j) * w;
        std::fill(target, target + w, 0.0f);
        for (int dj = std::max<int>(0, j - half); dj <= std::min<int>(h - 1, j + half); ++dj)
        {
          const float* source = rowSum.data() + static_cast<std::size_t>(dj) * w;
          for (int i = 0; i < w; ++i)
          {
            target[i] += source[i];
          }
        }
      }
    });
  }
}

// The smaller eigenvalue of a window's structure tensor J.
double SmallerEigenvalue(const MomentImages& windowSum, std::size_t c)
{
  const double sxx = windowSum[Jxx][c], sxy = windowSum[Jxy][c], syy = windowSum[Jyy][c];
  const double trace = sxx + syy, det = sxx * syy - sxy * sxy;
  return 0.5 * (trace - std::sqrt(std::max(0.0, trace * trace - 4 * det)));
}

// A window with enough valid cells, whose smaller eigenvalue per cell
// reaches the minimum contrast, fixes its vector.
bool WindowIsReliable(const MomentImages& windowSum, std::size_t c, double minimumCount, double minimumContrast)
{
  const double count = windowSum[Count][c];
  return count >= minimumCount && SmallerEigenvalue(windowSum, c) / count >= minimumContrast;
}

// Eq. 8.3 solved in each window with enough valid cells and contrast (the
// smaller eigenvalue of J per cell at least MinimumContrast): the flow moves
// toward the window's one translation, a cell at most a step; those cells
// become the reliable ones.
void SolveWindows(const MomentImages& windowSum, const FlowOptions& o, FlowField& f)
{
  const std::size_t n = f.U.size();
  std::vector<std::uint8_t> reliable(n, 0);
  const double minimumCount = o.Window * o.Window / 2;
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType id = first; id < last; ++id)
    {
      const std::size_t c = static_cast<std::size_t>(id);
      if (!WindowIsReliable(windowSum, c, minimumCount, o.MinimumContrast))
      {
        continue;
      }
      // Eq. 8.3's minimum for the window's one flow F: J F = -G (r - G^T F_q).
      const double sxx = windowSum[Jxx][c], sxy = windowSum[Jxy][c], syy = windowSum[Jyy][c];
      const double det = sxx * syy - sxy * sxy;
      const double bx = windowSum[Bx][c], by = windowSum[By][c];
      const double u = -(syy * bx - sxy * by) / det, v = -(sxx * by - sxy * bx) / det;
      // A step of at most a cell a time keeps the linearization honest.
      f.U[c] += static_cast<float>(std::max(-o.MaximumStep, std::min(o.MaximumStep, u - f.U[c])));
      f.V[c] += static_cast<float>(std::max(-o.MaximumStep, std::min(o.MaximumStep, v - f.V[c])));
      reliable[c] = 1;
    }
  });
  f.Reliable = reliable;
}

// The unreliable cells relaxed from the reliable ones. What relaxes, when
// refining an initial flow, is the refinement: where the contrast cannot say,
// the initial flow stands, corrected as its neighbours are.
void RelaxLevel(FlowField& f, const FlowField* levelInitial, int sweeps)
{
  if (!levelInitial)
  {
    Relax(f, f.Reliable, sweeps);
    return;
  }
  const std::size_t n = f.U.size();
  FlowField change = f;
  for (std::size_t c = 0; c < n; ++c)
  {
    change.U[c] -= levelInitial->U[c];
    change.V[c] -= levelInitial->V[c];
  }
  Relax(change, f.Reliable, sweeps);
  for (std::size_t c = 0; c < n; ++c)
  {
    f.U[c] = levelInitial->U[c] + change.U[c];
    f.V[c] = levelInitial->V[c] + change.V[c];
  }
}

// The global solve's sweeps on a red-black grid packed by colour: cell (i,
// j) is entry j * HalfWidth + i / 2 of its colour ((i + j) mod 2), the width
// padded to even (the padding's weights and over-relaxation 0: it does not
// move and counts for nothing). The flow has a row of zeros before and after
// (a missing neighbour's weight is 0, its read must only be in range). Kept
// over a level's iterations: fresh pages cost more than filling them.
struct ColourGrid
{
  struct Coefficients
  {
    // The cell's 2 x 2 system's inverse and over-relaxation (0: the cell does
    // not move), the data's right-hand side, the iteration's start (the
    // step's limit) and the four neighbours' weights.
    std::vector<float> I00, I01, I11, Omega, Rx, Ry, StartU, StartV, West, East, South, North;
    std::array<std::vector<float>*, 12> Images()
    {
      return { &I00, &I01, &I11, &Omega, &Rx, &Ry, &StartU, &StartV, &West, &East, &South, &North };
    }
  };
  std::size_t HalfWidth = 0;
  Coefficients Coefficient[2];
  std::vector<float> U[2], V[2];

  // Sized for a w x h level; every cell's entries are then written by the
  // caller, the padding column's and the flow's first and last rows are 0.
  void Pack(int w, int h)
  {
    HalfWidth = static_cast<std::size_t>(w + 1) / 2;
    const std::size_t cells = HalfWidth * h, flows = HalfWidth * (h + 2);
    for (Coefficients& q : Coefficient)
    {
      for (std::vector<float>* image : q.Images())
      {
        image->resize(cells);
      }
    }
    for (int col = 0; col < 2; ++col)
    {
      U[col].resize(flows);
      V[col].resize(flows);
      std::fill(U[col].begin(), U[col].begin() + HalfWidth, 0.0f);
      std::fill(V[col].begin(), V[col].begin() + HalfWidth, 0.0f);
      std::fill(U[col].end() - HalfWidth, U[col].end(), 0.0f);
      std::fill(V[col].end() - HalfWidth, V[col].end(), 0.0f);
    }
    if (w % 2 == 1)
    {
      // The padding cell ends every other row of each colour.
      for (int j = 0; j < h; ++j)
      {
        const int col = (w + j) & 1;
        const std::size_t k = Cell(w, j);
        for (std::vector<float>* image : Coefficient[col].Images())
        {
          (*image)[k] = 0.0f;
        }
        U[col][k + HalfWidth] = 0.0f;
        V[col][k + HalfWidth] = 0.0f;
      }
    }
  }
  std::size_t Cell(int i, int j) const { return static_cast<std::size_t>(j) * HalfWidth + static_cast<std::size_t>(i / 2); }
  std::size_t Flow(int i, int j) const { return Cell(i, j) + HalfWidth; }
};

// One row of one colour of a red-black sweep (ColourGrid's layout): each
// cell's flow over-relaxed towards the solution of its 2 x 2 system given
// its neighbours' flows (the other colour: west and east at k - 1 + first
// and k + first, south and north a row down and up), within `step` of the
// iteration's start. A plain loop over pointers so that it vectorizes.
void SweepRow(int cells, int first, std::size_t row, const ColourGrid::Coefficients& q, const float* ou, const float* ov,
  float* __restrict u, float* __restrict v, float step)
{
  const std::ptrdiff_t up = cells;
  const float* __restrict westU = ou + first - 1;
  const float* __restrict westV = ov + first - 1;
  const float* __restrict eastU = ou + first;
  const float* __restrict eastV = ov + first;
  const float* __restrict southU = ou - up;
  const float* __restrict southV = ov - up;
  const float* __restrict northU = ou + up;
  const float* __restrict northV = ov + up;
  const float* __restrict west = q.West.data() + row;
  const float* __restrict east = q.East.data() + row;
  const float* __restrict south = q.South.data() + row;
  const float* __restrict north = q.North.data() + row;
  const float* __restrict rx = q.Rx.data() + row;
  const float* __restrict ry = q.Ry.data() + row;
  const float* __restrict i00 = q.I00.data() + row;
  const float* __restrict i01 = q.I01.data() + row;
  const float* __restrict i11 = q.I11.data() + row;
  const float* __restrict omega = q.Omega.data() + row;
  const float* __restrict u0 = q.StartU.data() + row;
  const float* __restrict v0 = q.StartV.data() + row;
  for (int k = 0; k < cells; ++k)
  {
    const float su = west[k] * westU[k] + east[k] * eastU[k] + south[k] * southU[k] + north[k] * northU[k];
    const float sv = west[k] * westV[k] + east[k] * eastV[k] + south[k] * southV[k] + north[k] * northV[k];
    const float bu = rx[k] + su, bv = ry[k] + sv;
    const float nu = i00[k] * bu + i01[k] * bv, nv = i01[k] * bu + i11[k] * bv;
    u[k] = std::max(u0[k] - step, std::min(u0[k] + step, u[k] + omega[k] * (nu - u[k])));
    v[k] = std::max(v0[k] - step, std::min(v0[k] + step, v[k] + omega[k] * (nv - v[k])));
  }
}

// The combined local-global solve (Bruhn et al. 2005): every cell's flow
// minimizes its window's data term (Eq. 8.3: F^T J F + 2 B^T F, J and B
// weighted by the window's contrast) plus Smoothness x the sum over its four
// neighbours of s_cn |F_c - F_n|^2, all at once, by red-black successive
// over-relaxation: (J + a sum s) F_c = -B + a sum s F_n. Cells without a data
// term take their neighbours' mean; s_cn is the Charbonnier weight of the
// pair at the iteration's start (1 when quadratic). When refining an initial
// flow, the smoothness is still on the flow itself, not on the refinement:
// a face's motion is smooth, the errors a chained prediction accumulated are
// not (TestMultistageFlow: mean 0.87 cells against 1.07). The reliable cells
// are flagged as the local solve would flag them.
void SolveGlobal(const MomentImages& windowSum, const FlowMap& A, const std::vector<double>& weight, const FlowOptions& o,
  FlowField& f, ColourGrid& grid)
{
  const int w = f.Width, h = f.Height;
  const std::size_t n = f.U.size();
  const double minimumCount = o.Window * o.Window / 2;
  // The smoothness relative to the level's mean contrast (the structure
  // tensor's trace per cell over the windows with data): the same weight
  // then means the same on a 64 x 64 map as on a 640 x 480 one, on a
  // photograph as on a face map (a cell's gradients grow as the map shrinks).
  double traceSum = 0.0;
  long windows = 0;
  for (std::size_t c = 0; c < n; ++c)
  {
    if (windowSum[Count][c] >= minimumCount)
    {
      traceSum += (windowSum[Jxx][c] + windowSum[Jyy][c]) / windowSum[Count][c];
      ++windows;
    }
  }
  const double meanTrace = windows > 0 ? traceSum / windows : 1.0;
  const float alpha = static_cast<float>(o.Smoothness * o.Window * o.Window * meanTrace);
  std::vector<float>& du = f.U;
  std::vector<float>& dv = f.V;
  const float step = static_cast<float>(o.MaximumStep);
  // The neighbour pairs' weights (c, d): the smoothness, lowered by the
  // robust options (none by default: every pair alpha).
  const double scale2 = o.SmoothnessScale * o.SmoothnessScale;
  const double edge2 = o.EdgeScale * o.EdgeScale;
  auto pairWeight = [&](std::size_t c, std::size_t d) {
    double s = alpha;
    if (scale2 > 0)
    {
      const double x = du[c] - du[d], y = dv[c] - dv[d];
      s /= std::sqrt(1.0 + (x * x + y * y) / scale2);
    }
    if (edge2 > 0)
    {
      double e2 = 0.0;
      for (std::size_t ch = 0; ch < A.Channels.size(); ++ch)
      {
        const double e = weight[ch] * (A.Channels[ch][c] - A.Channels[ch][d]);
        e2 += e * e;
      }
      s /= 1.0 + e2 / edge2;
    }
    return static_cast<float>(s);
  };
  // Per cell, packed by colour for the sweeps: the window's data weighted by
  // its contrast (J and the right-hand side's data part, -B), the neighbours'
  // weights, and the 2 x 2 system (J + s I, s the weights' sum) inverted once:
  // they hold over the iteration's sweeps. A cell without a system (no data,
  // no neighbours) does not move.
  grid.Pack(w, h);
  f.Reliable.assign(n, 0);
  vtkSMPTools::For(0, h, [&](vtkIdType j0, vtkIdType j1) {
    for (int j = static_cast<int>(j0); j < static_cast<int>(j1); ++j)
      for (int i = 0; i < w; ++i)
      {
        const std::size_t c = static_cast<std::size_t>(j) * w + i;
        const int col = (i + j) & 1;
        const std::size_t k = grid.Cell(i, j);
        ColourGrid::Coefficients& q = grid.Coefficient[col];
        float jxx = 0.0f, jxy = 0.0f, jyy = 0.0f, rx = 0.0f, ry = 0.0f;
        if (windowSum[Count][c] >= minimumCount)
        {
          // The window's data counts by its contrast: where the face's shading
          // rather than its texture decides the window (chin, cheeks), its
          // neighbours decide (the thesis's relaxation, made soft).
          const double contrast = SmallerEigenvalue(windowSum, c) / windowSum[Count][c];
          f.Reliable[c] = contrast >= o.MinimumContrast; // as WindowIsReliable
          const double confidence = contrast / (contrast + o.MinimumContrast);
          jxx = static_cast<float>(confidence * windowSum[Jxx][c]);
          jxy = static_cast<float>(confidence * windowSum[Jxy][c]);
          jyy = static_cast<float>(confidence * windowSum[Jyy][c]);
          rx = static_cast<float>(-confidence * windowSum[Bx][c]);
          ry = static_cast<float>(-confidence * windowSum[By][c]);
        }
        q.West[k] = i > 0 ? pairWeight(c - 1, c) : 0.0f;
        q.East[k] = i + 1 < w ? pairWeight(c, c + 1) : 0.0f;
        q.South[k] = j > 0 ? pairWeight(c - w, c) : 0.0f;
        q.North[k] = j + 1 < h ? pairWeight(c, c + w) : 0.0f;
        q.Rx[k] = rx;
        q.Ry[k] = ry;
        q.StartU[k] = du[c];
        q.StartV[k] = dv[c];
        grid.U[col][grid.Flow(i, j)] = du[c];
        grid.V[col][grid.Flow(i, j)] = dv[c];
        const float sum = q.West[k] + q.East[k] + q.South[k] + q.North[k];
        const float a = jxx + sum, b = jxy, d = jyy + sum;
        const float det = a * d - b * b;
        const bool solvable = det > 1e-20f;
        q.I00[k] = solvable ? d / det : 0.0f;
        q.I01[k] = solvable ? -b / det : 0.0f;
        q.I11[k] = solvable ? a / det : 0.0f;
        q.Omega[k] = solvable ? Overrelaxation : 0.0f;
      }
  });
  // Red-black over-relaxed Gauss-Seidel: a colour's cells depend only on the
  // other colour's, so each row of a colour is one contiguous loop.
  const std::size_t half = grid.HalfWidth;
  for (int sweep = 0; sweep < o.SmoothingSweeps; ++sweep)
  {
    for (int col = 0; col < 2; ++col)
    {
      vtkSMPTools::For(0, h, [&](vtkIdType j0, vtkIdType j1) {
        const ColourGrid::Coefficients& q = grid.Coefficient[col];
        for (vtkIdType j = j0; j < j1; ++j)
        {
          const int first = static_cast<int>((j + col) & 1);
          const std::size_t row = static_cast<std::size_t>(j) * half, flowRow = row + half;
          SweepRow(static_cast<int>(half), first, row, q, grid.U[1 - col].data() + flowRow,
            grid.V[1 - col].data() + flowRow, grid.U[col].data() + flowRow, grid.V[col].data() + flowRow, step);
        }
      });
    }
  }
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      du[c] = grid.U[(i + j) & 1][grid.Flow(i, j)];
      dv[c] = grid.V[(i + j) & 1][grid.Flow(i, j)];
    }
}

// Each cell's flow replaced by the best of its neighbours' flows at a few
// distances, by the photometric cost (the weighted channels' absolute
// differences over a 3 x 3 patch): a cell that the coarser level gave its
// neighbour's motion across an object's edge (the window saw both) finds
// the motion of its own side again, which no linearized step could reach.
constexpr float CandidateDifference = 0.5f; // cells: a flow this close is no other candidate
void SelectNeighbourFlows(const FlowMap& A, const FlowMap& B, const std::vector<double>& weight, const FlowOptions& o, FlowField& f)
{
  std::vector<int> distances;
  for (int k = 0, d = o.CandidateDistance; k < o.CandidateSteps; ++k, d *= 2)
  {
    distances.push_back(d);
  }
  const int w = A.Width, h = A.Height;
  const std::size_t channels = A.Channels.size();
  const FlowField in = f;
  // B's 2 x 2 blocks all valid (most of a map): a sample there needs no test
  // of its corners' weights.
  std::vector<std::uint8_t> blockValid(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x)
    {
      const std::size_t q = static_cast<std::size_t>(y) * w + x;
      blockValid[q] = B.Valid[q] && B.Valid[q + 1] && B.Valid[q + w] && B.Valid[q + w + 1];
    }
  vtkSMPTools::For(0, h, [&](vtkIdType j0, vtkIdType j1) {
    // The weighted channels' absolute difference between A's cell p and B
    // sampled bilinearly in the block at q.
    auto Difference = [&](std::size_t p, std::size_t q, float a00, float a10, float a01, float a11) {
      double sum = 0.0;
      for (std::size_t ch = 0; ch < channels; ++ch)
      {
        const float* b = B.Channels[ch].data();
        const float value = a00 * b[q] + a10 * b[q + 1] + a01 * b[q + w] + a11 * b[q + w + 1];
        sum += weight[ch] * std::abs(value - A.Channels[ch][p]);
      }
      return sum;
    };
    // The bilinear sample inlined (it was most of the search's time): the
    // patch moves as one, so its cells share one offset and one weighting.
    auto cost = [&](int i, int j, float u, float v) {
      const int xi = static_cast<int>(std::floor(u)), yi = static_cast<int>(std::floor(v));
      const float fx = u - xi, fy = v - yi;
      double sum = 0.0;
      int count = 0;
      if (i >= 1 && i + 1 < w && j >= 1 && j + 1 < h && i - 1 + xi >= 0 && i + 1 + xi <= w - 2 && j - 1 + yi >= 0 &&
        j + 1 + yi <= h - 2)
      {
        // The patch and its samples inside both maps (most cells): one
        // weighting, no border cases; the same sums in the same order.
        const float a00 = (1 - fx) * (1 - fy), a10 = fx * (1 - fy), a01 = (1 - fx) * fy, a11 = fx * fy;
        const bool n00 = a00 > 1e-6f, n10 = a10 > 1e-6f, n01 = a01 > 1e-6f, n11 = a11 > 1e-6f;
        const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(yi) * w + xi;
        for (int y = j - 1; y <= j + 1; ++y)
          for (int x = i - 1; x <= i + 1; ++x)
          {
            const std::size_t p = static_cast<std::size_t>(y) * w + x;
            const std::size_t q = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + offset);
            if (!A.Valid[p] ||
              (!blockValid[q] && ((n00 && !B.Valid[q]) || (n10 && !B.Valid[q + 1]) || (n01 && !B.Valid[q + w]) ||
                                   (n11 && !B.Valid[q + w + 1]))))
            {
              continue;
            }
            sum += Difference(p, q, a00, a10, a01, a11);
            ++count;
          }
        return count >= 3 ? sum / count : 1e30;
      }
      for (int y = std::max(0, j - 1); y <= std::min(h - 1, j + 1); ++y)
        for (int x = std::max(0, i - 1); x <= std::min(w - 1, i + 1); ++x)
        {
          const std::size_t p = static_cast<std::size_t>(y) * w + x;
          int bx = x + xi, by = y + yi;
          float gx = fx, gy = fy;
          // The last row and column sample from the cell before.
          if (bx == w - 1 && gx == 0.0f)
          {
            bx = w - 2;
            gx = 1.0f;
          }
          if (by == h - 1 && gy == 0.0f)
          {
            by = h - 2;
            gy = 1.0f;
          }
          if (!A.Valid[p] || bx < 0 || by < 0 || bx > w - 2 || by > h - 2)
          {
            continue;
          }
          const float a00 = (1 - gx) * (1 - gy), a10 = gx * (1 - gy), a01 = (1 - gx) * gy, a11 = gx * gy;
          const std::size_t q = static_cast<std::size_t>(by) * w + bx;
          if ((a00 > 1e-6f && !B.Valid[q]) || (a10 > 1e-6f && !B.Valid[q + 1]) || (a01 > 1e-6f && !B.Valid[q + w]) ||
            (a11 > 1e-6f && !B.Valid[q + w + 1]))
          {
            continue;
          }
          sum += Difference(p, q, a00, a10, a01, a11);
          ++count;
        }
      return count >= 3 ? sum / count : 1e30;
    };
    for (vtkIdType jj = j0; jj < j1; ++jj)
    {
      const int j = static_cast<int>(jj);
      for (int i = 0; i < w; ++i)
      {
        const std::size_t c = static_cast<std::size_t>(j) * w + i;
        if (!A.Valid[c])
        {
          continue;
        }
        double best = -1.0;
        for (const int d : distances)
        {
          for (int dy = -d; dy <= d; dy += d)
            for (int dx = -d; dx <= d; dx += d)
            {
              const int x = i + dx, y = j + dy;
              if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= w || y >= h)
              {
                continue;
              }
              const std::size_t q = static_cast<std::size_t>(y) * w + x;
              // Where the neighbours move alike (most of a map) there is nothing to choose.
              if (std::abs(in.U[q] - in.U[c]) + std::abs(in.V[q] - in.V[c]) < CandidateDifference)
              {
                continue;
              }
              if (best < 0)
              {
                best = o.CandidateMargin * cost(i, j, in.U[c], in.V[c]);
              }
              const double candidate = cost(i, j, in.U[q], in.V[q]);
              if (candidate < best)
              {
                best = candidate;
                f.U[c] = in.U[q];
                f.V[c] = in.V[q];
              }
            }
        }
      }
    }
  });
}

// The flow's components each replaced by their median over a size x size
// neighbourhood (clipped at the border): removes outliers the linearized
// solve leaves at motion boundaries, keeps the boundaries.
void MedianFilter(FlowField& f, int size)
{
  if (size < 3)
  {
    return;
  }
  const int w = f.Width, h = f.Height, half = size / 2;
  for (std::vector<float>* component : { &f.U, &f.V })
  {
    const std::vector<float> in = *component;
    std::vector<float>& out = *component;
    vtkSMPTools::For(0, h, [&](vtkIdType j0, vtkIdType j1) {
      std::vector<float> window;
      for (vtkIdType j = j0; j < j1; ++j)
        for (int i = 0; i < w; ++i)
        {
          window.clear();
          for (int y = std::max<int>(0, j - half); y <= std::min<int>(h - 1, j + half); ++y)
            for (int x = std::max(0, i - half); x <= std::min(w - 1, i + half); ++x)
            {
              window.push_back(in[static_cast<std::size_t>(y) * w + x]);
            }
          std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
          out[static_cast<std::size_t>(j) * w + i] = window[window.size() / 2];
        }
    });
  }
}
} // namespace

FlowOptions ThesisFlowOptions()
{
  FlowOptions o;
  o.Iterations = 3;
  o.FinestIterations = 0; // every level alike, as the thesis
  o.Smoothness = 0.0;
  o.CandidateSteps = 0;
  return o;
}

FlowOptions PhotographFlowOptions()
{
  FlowOptions o;
  o.Smoothness = 0.03;
  o.GradientConstancy = 2.0;
  o.MinimumContrast = 0.001;
  o.CandidateMargin = 0.7;
  return o;
}

FlowOptions MapFlowOptions()
{
  FlowOptions o;
  o.Weights = { MapRadiusWeight, 1.0 };
  return o;
}

FlowField EstimateFlow(const FlowMap& aIn, const FlowMap& bIn, const FlowOptions& o, const FlowField* initial)
{
  FlowMap a = Normalized(aIn), b = Normalized(bIn);
  if (a.Width != b.Width || a.Height != b.Height || a.Channels.size() != b.Channels.size() || a.Channels.empty())
  {
    throw std::runtime_error("maps of " + std::to_string(a.Width) + "x" + std::to_string(a.Height) + " (" +
      std::to_string(a.Channels.size()) + " channels) and " + std::to_string(b.Width) + "x" + std::to_string(b.Height) +
      " (" + std::to_string(b.Channels.size()) + " channels) cannot be matched");
  }
  if (o.Window < 3 || o.Window % 2 == 0 || o.Levels < 0)
  {
    throw std::runtime_error("the window must be odd and at least 3, the levels at least 1");
  }
  if (initial && (initial->Width != a.Width || initial->Height != a.Height))
  {
    throw std::runtime_error("the initial flow is " + std::to_string(initial->Width) + "x" +
      std::to_string(initial->Height) + ", the maps " + std::to_string(a.Width) + "x" + std::to_string(a.Height));
  }
  std::vector<double> relative = o.Weights;
  if (o.GradientConstancy > 0)
  {
    // Gradient constancy (Brox et al., ECCV 2004): each channel's gradient
    // as two more channels, GradientConstancy times their channel's weight;
    // it holds where the light changes and brightness constancy fails.
    const std::size_t channels = a.Channels.size();
    relative.resize(channels, 1.0);
    for (std::size_t ch = 0; ch < channels; ++ch)
    {
      relative.insert(relative.end(), 2, o.GradientConstancy * relative[ch]);
    }
    a = WithGradients(a);
    b = WithGradients(b);
  }
  const std::vector<double> weight = ChannelWeights(a, relative);
  const int levels = PyramidLevels(a, o, initial != nullptr);
  const std::vector<FlowMap> pa = Pyramid(a, levels, o.Laplacian), pb = Pyramid(b, levels, o.Laplacian);
  const std::vector<FlowField> initials = initial ? FlowPyramid(*initial, pa.size()) : std::vector<FlowField>();
  // Coarse to fine: each level starts from the coarser one's flow and
  // iterates Lucas-Kanade on B warped back by the current flow (Eq. 8.3-8.4).
  FlowField f;
  for (int l = static_cast<int>(pa.size()) - 1; l >= 0; --l)
  {
    const std::size_t level = static_cast<std::size_t>(l);
    const FlowField* levelInitial = initial ? &initials[level] : nullptr;
    const FlowField* coarserInitial = initial && !f.U.empty() ? &initials[level + 1] : nullptr;
    const FlowMap& A = pa[level];
    const int w = A.Width, h = A.Height;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    f = UpsampledStart(f, coarserInitial, levelInitial, w, h);
    const Gradients gradients = WeightedGradients(A, weight);
    const FlowMap withGradients = WithGradients(pb[level]);
    MomentImages moment(Moments, std::vector<float>(n, 0.0f)), windowSum = moment;
    std::vector<float> rowSum(n);
    const bool global = o.Smoothness > 0;
    // Not on the finest level: there the edges' halo is a cell or two, and
    // the search would cost as much as the solve.
    const bool select = o.CandidateSteps > 0 && o.CandidateDistance > 0 && l > 0;
    FlowMap warped;
    ColourGrid solveGrid;
    const bool refinesCoarser = l == 0 && pa.size() > 1;
    const int iterations = refinesCoarser && o.FinestIterations > 0 ? o.FinestIterations : o.Iterations;
    for (int it = 0; it < iterations; ++it)
    {
      WarpBackInto(withGradients, f, warped);
      CellMoments(A, warped, gradients, weight, f, o.DataScale, moment);
      WindowSums(moment, w, h, o.Window / 2, windowSum, rowSum);
      if (global)
      {
        SolveGlobal(windowSum, A, weight, o, f, solveGrid);
      }
      else
      {
        SolveWindows(windowSum, o, f);
      }
      if (select && (it == 0 || it + 1 == iterations))
      {
        SelectNeighbourFlows(A, pb[level], weight, o, f);
      }
      MedianFilter(f, o.MedianSize);
    }
    if (!global)
    {
      RelaxLevel(f, levelInitial, o.RelaxationSweeps);
    }
  }
  return f;
}

void WriteFlo(const std::string& fileName, const FlowField& f)
{
  std::string bytes(12 + 8 * f.U.size(), '\0');
  const float tag = 202021.25f;
  const std::int32_t w = f.Width, h = f.Height;
  std::memcpy(&bytes[0], &tag, 4);
  std::memcpy(&bytes[4], &w, 4);
  std::memcpy(&bytes[8], &h, 4);
  std::size_t at = 12;
  for (int r = 0; r < f.Height; ++r)
  {
    const int j = f.Height - 1 - r; // .flo rows from the top
    for (int i = 0; i < f.Width; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * f.Width + i;
      const float u = f.U[c], v = -f.V[c]; // v downwards in .flo
      std::memcpy(&bytes[at], &u, 4);
      std::memcpy(&bytes[at + 4], &v, 4);
      at += 8;
    }
  }
  WriteFileAtomically(fileName, bytes);
}

FlowField ReadFlo(const std::string& fileName)
{
  const std::string bytes = ReadFileBytes(fileName);
  float tag = 0;
  std::int32_t w = 0, h = 0;
  if (bytes.size() < 12)
  {
    throw std::runtime_error(fileName + ": too short for a .flo header");
  }
  std::memcpy(&tag, &bytes[0], 4);
  std::memcpy(&w, &bytes[4], 4);
  std::memcpy(&h, &bytes[8], 4);
  if (tag != 202021.25f)
  {
    throw std::runtime_error(fileName + ": not a Middlebury .flo file (no PIEH tag)");
  }
  if (w < 1 || h < 1 || bytes.size() != 12 + 8 * static_cast<std::size_t>(w) * h)
  {
    throw std::runtime_error(fileName + ": " + std::to_string(bytes.size()) + " bytes for a " + std::to_string(w) + "x" +
      std::to_string(h) + " flow");
  }
  FlowField f;
  f.Width = w;
  f.Height = h;
  f.U.resize(static_cast<std::size_t>(w) * h);
  f.V.resize(f.U.size());
  std::size_t at = 12;
  for (int r = 0; r < h; ++r)
  {
    const int j = h - 1 - r;
    for (int i = 0; i < w; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      float u, v;
      std::memcpy(&u, &bytes[at], 4);
      std::memcpy(&v, &bytes[at + 4], 4);
      f.U[c] = u;
      f.V[c] = -v;
      at += 8;
    }
  }
  return f;
}
} // namespace articulate
