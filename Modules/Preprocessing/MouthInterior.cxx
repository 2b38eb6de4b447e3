#include "MouthInterior.h"

#include "RegionLabelling.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace articulate
{
std::vector<std::uint8_t> DilateEdges(
  const std::vector<std::uint8_t>& edges, int width, int height, int patch, int passes)
{
  const int half = patch / 2;
  std::vector<std::uint8_t> source = edges, result;
  for (int pass = 0; pass < passes; ++pass)
  {
    result = source;
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        if (!source[static_cast<std::size_t>(j) * width + i])
        {
          continue;
        }
        for (int dj = -half; dj <= half; ++dj)
        {
          for (int di = -half; di <= half; ++di)
          {
            const int a = i + di, b = j + dj;
            if (a >= 0 && b >= 0 && a < width && b < height)
            {
              result[static_cast<std::size_t>(b) * width + a] = 1;
            }
          }
        }
      }
    }
    source.swap(result);
  }
  return source;
}


namespace
{
// The 4-connected zones of the non-edge pixels of the patch around (i, j),
// the centre left out (it is the pixel in question); pixels outside the
// image count as non-edge.
int ZonesAround(const std::vector<std::uint8_t>& edges, int width, int height, int i, int j, int half)
{
  const int size = 2 * half + 1;
  std::uint8_t free[81] = {};
  std::uint8_t seen[81] = {};
  for (int dj = -half; dj <= half; ++dj)
  {
    for (int di = -half; di <= half; ++di)
    {
      const int a = i + di, b = j + dj;
      const bool edge = (di == 0 && dj == 0) ||
        (a >= 0 && b >= 0 && a < width && b < height && edges[static_cast<std::size_t>(b) * width + a]);
      free[(dj + half) * size + di + half] = edge ? 0 : 1;
    }
  }
  int zones = 0;
  int stack[81];
  for (int s = 0; s < size * size; ++s)
  {
    if (!free[s] || seen[s])
    {
      continue;
    }
    ++zones;
    int top = 0;
    stack[top++] = s;
    seen[s] = 1;
    while (top)
    {
      const int c = stack[--top];
      const int ci = c % size, cj = c / size;
      const int nb[4][2] = { { ci - 1, cj }, { ci + 1, cj }, { ci, cj - 1 }, { ci, cj + 1 } };
      for (const auto& q : nb)
      {
        if (q[0] >= 0 && q[1] >= 0 && q[0] < size && q[1] < size)
        {
          const int t = q[1] * size + q[0];
          if (free[t] && !seen[t])
          {
            seen[t] = 1;
            stack[top++] = t;
          }
        }
      }
    }
  }
  return zones;
}
} // namespace

std::vector<std::uint8_t> ErodeEdges(
  const std::vector<std::uint8_t>& edges, int width, int height, int patch, int passes)
{
  if (patch < 3 || patch > 9 || patch % 2 == 0)
  {
    throw std::runtime_error("erosion patch " + std::to_string(patch) + " is not odd between 3 and 9");
  }
  const int half = patch / 2;
  std::vector<std::uint8_t> e = edges;
  for (int pass = 0; pass < passes; ++pass)
  {
    // Pixels are taken off the border of the edges in place, one layer a
    // pass: a thick band thins from its sides, never from inside.
    const std::vector<std::uint8_t> before = e;
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * width + i;
        if (!e[k])
        {
          continue;
        }
        const bool border = (i > 0 && !before[k - 1]) || (i + 1 < width && !before[k + 1]) ||
          (j > 0 && !before[k - width]) || (j + 1 < height && !before[k + width]) || i == 0 || j == 0 ||
          i + 1 == width || j + 1 == height;
        if (!border)
        {
          continue;
        }
        // An end or a lone pixel (at most one 8-neighbour) is kept: lines
        // neither vanish nor lose their ends.
        int neighbours = 0;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di)
          {
            const int a = i + di, b = j + dj;
            neighbours += (di || dj) && a >= 0 && b >= 0 && a < width && b < height &&
              e[static_cast<std::size_t>(b) * width + a];
          }
        if (neighbours <= 1)
        {
          continue;
        }
        if (ZonesAround(e, width, height, i, j, half) < 2)
        {
          e[k] = 0;
        }
      }
    }
  }
  return e;
}


std::vector<std::uint8_t> FindMouthInterior(const std::vector<float>& z, const std::vector<float>& texture,
  const std::vector<std::uint8_t>& valid, int width, int height, const MouthOptions& o,
  const MouthEvidence& evidence)
{
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const auto& modulation = evidence.Modulation;
  const auto& residual = evidence.FringeResidual;
  if (z.size() != n || texture.size() != n || valid.size() != n || (!modulation.empty() && modulation.size() != n) ||
    (!residual.empty() && residual.size() != n))
  {
    throw std::runtime_error("arrays of " + std::to_string(z.size()) + ", " + std::to_string(texture.size()) +
      " and " + std::to_string(valid.size()) + " values for an image of " + std::to_string(width) + "x" +
      std::to_string(height));
  }
  int i0 = std::max(0, o.Roi[0]), i1 = o.Roi[1] < 0 ? width - 1 : std::min(width - 1, o.Roi[1]);
  int j0 = std::max(0, o.Roi[2]), j1 = o.Roi[3] < 0 ? height - 1 : std::min(height - 1, o.Roi[3]);
  if (i1 < i0 || j1 < j0)
  {
    throw std::runtime_error("the region of interest " + std::to_string(o.Roi[0]) + "," + std::to_string(o.Roi[1]) +
      "," + std::to_string(o.Roi[2]) + "," + std::to_string(o.Roi[3]) + " is empty");
  }
  const int w = i1 - i0 + 1, h = j1 - j0 + 1;
  auto at = [&](int i, int j) { return static_cast<std::size_t>(j + j0) * width + (i + i0); };
  // The unreliable pixels: fringe residual over its maximum, modulation
  // under a share of the region's median.
  std::vector<std::uint8_t> unreliable(static_cast<std::size_t>(w) * h, 0);
  if (!residual.empty() && o.MaximumFringeResidual > 0.0)
  {
    const float most = static_cast<float>(o.MaximumFringeResidual);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        unreliable[static_cast<std::size_t>(j) * w + i] = valid[at(i, j)] && residual[at(i, j)] > most;
      }
    }
  }
  if (!modulation.empty() && o.MinimumRelativeModulation > 0.0)
  {
    std::vector<float> values;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        if (valid[at(i, j)])
        {
          values.push_back(modulation[at(i, j)]);
        }
      }
    }
    if (!values.empty())
    {
      std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
      const double threshold = o.MinimumRelativeModulation * values[values.size() / 2];
      for (int j = 0; j < h; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          unreliable[static_cast<std::size_t>(j) * w + i] |= valid[at(i, j)] && modulation[at(i, j)] < threshold;
        }
      }
    }
  }
  // Source edges: the mask, the unreliable pixels, and depth jumps or lipstick.
  std::vector<std::uint8_t> source(static_cast<std::size_t>(w) * h, 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const std::size_t k = at(i, j);
      std::uint8_t& s = source[static_cast<std::size_t>(j) * w + i];
      if (!valid[k] || unreliable[static_cast<std::size_t>(j) * w + i])
      {
        s = 1;
      }
      else if (o.TextureEdges)
      {
        s = texture[k] >= o.TextureThreshold;
      }
      else
      {
        const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
        for (const auto& q : nb)
        {
          if (q[0] >= 0 && q[1] >= 0 && q[0] < w && q[1] < h && valid[at(q[0], q[1])] &&
            std::abs(z[at(q[0], q[1])] - z[k]) > o.DepthJump)
          {
            s = 1;
          }
        }
      }
    }
  }
  auto edges = ErodeEdges(DilateEdges(source, w, h, o.DilatePatch, o.DilatePasses), w, h, o.ErodePatch, o.ErodePasses);
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    edges[k] = edges[k] || source[k];
  }
  // Regions between the edges; the largest is the skin and the lips.
  std::vector<std::uint8_t> inside(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    inside[k] = !edges[k];
  }
  std::vector<long> areas;
  std::vector<int> label = LabelRegions(inside, w, h, &areas);
  const long largest = areas.size() > 1 ? std::max_element(areas.begin() + 1, areas.end()) - areas.begin() : 0;
  // Valid edge pixels join a region they touch where their depth continues
  // it (breadth first from the regions): the lips' own rim does, the
  // chaotic teeth and tongue beside it do not.
  std::queue<std::size_t> queue;
  for (std::size_t k = 0; k < label.size(); ++k)
  {
    if (label[k])
    {
      queue.push(k);
    }
  }
  while (!queue.empty())
  {
    const std::size_t k = queue.front();
    queue.pop();
    const int i = static_cast<int>(k % w), j = static_cast<int>(k / w);
    const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
    for (const auto& q : nb)
    {
      if (q[0] >= 0 && q[1] >= 0 && q[0] < w && q[1] < h)
      {
        const std::size_t t = static_cast<std::size_t>(q[1]) * w + q[0];
        if (!label[t] && valid[at(q[0], q[1])] && !unreliable[t] &&
          (o.TextureEdges || std::abs(z[at(q[0], q[1])] - z[at(i, j)]) <= o.DepthJump))
        {
          label[t] = label[k];
          queue.push(t);
        }
      }
    }
  }
  // Regions that reach the region of interest's border belong to the face
  // around the mouth (the region encloses the mouth), whatever edges cut them.
  std::vector<std::uint8_t> border(areas.size(), 0);
  for (int i = 0; i < w; ++i)
  {
    border[static_cast<std::size_t>(label[static_cast<std::size_t>(i)])] = 1;
    border[static_cast<std::size_t>(label[static_cast<std::size_t>(h - 1) * w + i])] = 1;
  }
  for (int j = 0; j < h; ++j)
  {
    border[static_cast<std::size_t>(label[static_cast<std::size_t>(j) * w])] = 1;
    border[static_cast<std::size_t>(label[static_cast<std::size_t>(j) * w + w - 1])] = 1;
  }
  border[0] = 0;
  std::vector<std::uint8_t> remove(n, 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      // Not the largest region nor one at the border, or an edge pixel no
      // region took: removed.
      const int l = label[static_cast<std::size_t>(j) * w + i];
      if (l != largest && !border[static_cast<std::size_t>(l)] && valid[at(i, j)])
      {
        remove[at(i, j)] = 1;
      }
    }
  }
  return remove;
}

std::vector<std::uint8_t> MouthCavityRegion(const std::vector<std::uint8_t>& removed,
  const std::vector<std::uint8_t>& valid, const int r[4], int w, int h)
{
  std::vector<std::uint8_t> open(valid.size(), 0);
  for (int j = r[2]; j <= r[3]; ++j)
    for (int i = r[0]; i <= r[1]; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      open[k] = removed[k] || !valid[k];
    }
  std::vector<long> areas;
  const auto label = LabelRegions(open, w, h, &areas);
  std::vector<std::uint8_t> hasRemoved(areas.size(), 0), leaks(areas.size(), 0);
  for (int j = r[2]; j <= r[3]; ++j)
    for (int i = r[0]; i <= r[1]; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      const auto l = static_cast<std::size_t>(label[k]);
      hasRemoved[l] = hasRemoved[l] || removed[k];
      leaks[l] = leaks[l] || i == r[0] || i == r[1] || j == r[2] || j == r[3];
    }
  std::vector<std::uint8_t> cavity(valid.size(), 0);
  for (std::size_t k = 0; k < cavity.size(); ++k)
  {
    const auto l = static_cast<std::size_t>(label[k]);
    cavity[k] = removed[k] || (label[k] && hasRemoved[l] && !leaks[l]);
  }
  return cavity;
}
} // namespace articulate
