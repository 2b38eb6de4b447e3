#include "HoleFilling.h"

#include "RegionLabelling.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace articulate
{
std::vector<double> BinomialKernel(int size)
{
  if (size < 1 || size % 2 == 0)
  {
    throw std::runtime_error("binomial kernel size " + std::to_string(size) + " is not an odd number >= 1");
  }
  std::vector<double> k(static_cast<std::size_t>(size), 0.0);
  k[0] = 1.0;
  for (int n = 1; n < size; ++n)
  {
    for (int i = n; i > 0; --i)
    {
      k[static_cast<std::size_t>(i)] += k[static_cast<std::size_t>(i - 1)];
    }
  }
  const double sum = std::accumulate(k.begin(), k.end(), 0.0);
  for (auto& x : k)
  {
    x /= sum;
  }
  return k;
}


namespace
{
// One line of an image: pixel m of the line is at offset + m * stride.
struct Line
{
  std::size_t Offset, Stride;
  int Length;
};

// Linear interpolation over the runs of `todo` pixels of a line between two
// `known` pixels; marks them known. Returns the pixels filled.
long InterpolateLine(const Line& line, std::vector<std::vector<float>*>& channels, std::vector<std::uint8_t>& todo,
  std::vector<std::uint8_t>& known)
{
  long filled = 0;
  int m = 0;
  while (m < line.Length)
  {
    const std::size_t k = line.Offset + static_cast<std::size_t>(m) * line.Stride;
    if (!todo[k])
    {
      ++m;
      continue;
    }
    int end = m;
    while (end < line.Length && todo[line.Offset + static_cast<std::size_t>(end) * line.Stride])
    {
      ++end;
    }
    const int left = m - 1, right = end;
    if (left >= 0 && right < line.Length)
    {
      const std::size_t a = line.Offset + static_cast<std::size_t>(left) * line.Stride;
      const std::size_t b = line.Offset + static_cast<std::size_t>(right) * line.Stride;
      if (known[a] && known[b])
      {
        for (int q = m; q < end; ++q)
        {
          const std::size_t c = line.Offset + static_cast<std::size_t>(q) * line.Stride;
          const double t = static_cast<double>(q - left) / (right - left);
          for (auto* channel : channels)
          {
            (*channel)[c] = static_cast<float>((1 - t) * (*channel)[a] + t * (*channel)[b]);
          }
          todo[c] = 0;
          known[c] = 1;
          ++filled;
        }
      }
    }
    m = end;
  }
  return filled;
}

// One smoothing step along a line (7.2): across each run of hole pixels
// between two known pixels, the first derivative smoothed with the kernel
// (known pixels around the run give the context), integrated again from the
// left anchor, the closure error spread so that the right anchor holds.
void SmoothLine(const Line& line, std::vector<std::vector<float>*>& channels, const std::vector<std::uint8_t>& hole,
  const std::vector<std::uint8_t>& known, const std::vector<double>& kernel, std::vector<double>& derivative,
  std::vector<double>& smoothed)
{
  const int half = static_cast<int>(kernel.size() / 2);
  auto at = [&line](int m) { return line.Offset + static_cast<std::size_t>(m) * line.Stride; };
  int m = 0;
  while (m < line.Length)
  {
    if (!hole[at(m)])
    {
      ++m;
      continue;
    }
    int end = m;
    while (end < line.Length && hole[at(end)])
    {
      ++end;
    }
    const int left = m - 1, right = end;
    if (left < 0 || right >= line.Length || !known[at(left)] || !known[at(right)])
    {
      m = end;
      continue;
    }
    for (auto* channel : channels)
    {
      auto& v = *channel;
      // Derivative steps s = left-half .. right+half-1 where both pixels are known.
      const int first = std::max(0, left - half), last = std::min(line.Length - 1, right + half);
      derivative.assign(static_cast<std::size_t>(last - first), 0.0);
      thread_local std::vector<std::uint8_t> has;
      has.assign(static_cast<std::size_t>(last - first), 0);
      for (int s = first; s < last; ++s)
      {
        if (known[at(s)] && known[at(s + 1)])
        {
          derivative[static_cast<std::size_t>(s - first)] = v[at(s + 1)] - v[at(s)];
          has[static_cast<std::size_t>(s - first)] = 1;
        }
      }
      smoothed.assign(static_cast<std::size_t>(right - left), 0.0);
      for (int s = left; s < right; ++s)
      {
        double sum = 0.0, weight = 0.0;
        for (int q = -half; q <= half; ++q)
        {
          const int t = s + q;
          if (t >= first && t < last && has[static_cast<std::size_t>(t - first)])
          {
            sum += kernel[static_cast<std::size_t>(q + half)] * derivative[static_cast<std::size_t>(t - first)];
            weight += kernel[static_cast<std::size_t>(q + half)];
          }
        }
        smoothed[static_cast<std::size_t>(s - left)] = weight > 0 ? sum / weight : 0.0;
      }
      // Integrate from the left anchor; spread the miss at the right one.
      double value = v[at(left)];
      thread_local std::vector<double> run;
      run.resize(static_cast<std::size_t>(right - left + 1));
      run[0] = value;
      for (int s = left; s < right; ++s)
      {
        value += smoothed[static_cast<std::size_t>(s - left)];
        run[static_cast<std::size_t>(s - left + 1)] = value;
      }
      const double miss = v[at(right)] - value;
      for (int q = m; q < end; ++q)
      {
        v[at(q)] = static_cast<float>(run[static_cast<std::size_t>(q - left)] +
          miss * (q - left) / static_cast<double>(right - left));
      }
    }
    m = end;
  }
}

void CheckSizes(const std::vector<std::vector<float>*>& channels, const std::vector<std::uint8_t>& valid,
  const std::vector<std::uint8_t>& region, int width, int height)
{
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (width < 1 || height < 1 || valid.size() != n || region.size() != n)
  {
    throw std::runtime_error("a mask of " + std::to_string(valid.size()) + " pixels for an image of " +
      std::to_string(width) + "x" + std::to_string(height));
  }
  for (const auto* c : channels)
  {
    if (c->size() != n)
    {
      throw std::runtime_error("an array of " + std::to_string(c->size()) + " values for an image of " +
        std::to_string(width) + "x" + std::to_string(height));
    }
  }
}
} // namespace

long FillHoles(std::vector<std::vector<float>*> channels, const std::vector<std::uint8_t>& valid,
  const std::vector<std::uint8_t>& hole, int width, int height, const HoleFillOptions& options,
  std::vector<std::uint8_t>* filledMask)
{
  CheckSizes(channels, valid, hole, width, height);
  const auto kernel = BinomialKernel(options.KernelSize);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  // Along the rays (biharmonic): the other channels are filled as their
  // ratios to the depth (x / z, y / z: the pixel's ray), written back at the
  // end as ratio x depth.
  const bool alongRays = options.Method == HoleFillMethod::Biharmonic && options.RayDepthChannel >= 0 &&
    static_cast<std::size_t>(options.RayDepthChannel) < channels.size();
  const std::vector<std::vector<float>*> original = channels;
  std::vector<std::vector<float>> ratio(alongRays ? channels.size() : 0);
  if (alongRays)
  {
    const std::vector<float>& depth = *channels[static_cast<std::size_t>(options.RayDepthChannel)];
    for (std::size_t c = 0; c < channels.size(); ++c)
    {
      if (c != static_cast<std::size_t>(options.RayDepthChannel))
      {
        ratio[c].assign(n, 0.0f);
        for (std::size_t k = 0; k < n; ++k)
        {
          ratio[c][k] = valid[k] && std::abs(depth[k]) > 1e-6f ? (*channels[c])[k] / depth[k] : 0.0f;
        }
        channels[c] = &ratio[c];
      }
    }
  }
  // The holes, grown into their valid border.
  std::vector<std::uint8_t> grown = hole;
  for (int step = 0; step < options.BorderWidth; ++step)
  {
    const std::vector<std::uint8_t> before = grown;
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * width + i;
        if (!before[k] && valid[k] &&
          ((i > 0 && before[k - 1]) || (i + 1 < width && before[k + 1]) || (j > 0 && before[k - width]) ||
            (j + 1 < height && before[k + width])))
        {
          grown[k] = 1;
        }
      }
    }
  }
  std::vector<std::uint8_t> todo(n), known(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    todo[k] = grown[k] ? 1 : 0;
    known[k] = valid[k] && !grown[k] ? 1 : 0;
  }
  // Each row's and column's span of hole pixels: lines are visited there
  // only (with a margin for the kernel), not along the whole image.
  const int margin = static_cast<int>(kernel.size() / 2) + 1;
  std::vector<int> rowFirst(static_cast<std::size_t>(height), width), rowLast(static_cast<std::size_t>(height), -1);
  std::vector<int> colFirst(static_cast<std::size_t>(width), height), colLast(static_cast<std::size_t>(width), -1);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      if (todo[static_cast<std::size_t>(j) * width + i])
      {
        rowFirst[static_cast<std::size_t>(j)] = std::min(rowFirst[static_cast<std::size_t>(j)], i);
        rowLast[static_cast<std::size_t>(j)] = std::max(rowLast[static_cast<std::size_t>(j)], i);
        colFirst[static_cast<std::size_t>(i)] = std::min(colFirst[static_cast<std::size_t>(i)], j);
        colLast[static_cast<std::size_t>(i)] = std::max(colLast[static_cast<std::size_t>(i)], j);
      }
    }
  }
  auto lineOf = [&](bool rows, int l, Line& line) {
    const int first = rows ? rowFirst[static_cast<std::size_t>(l)] : colFirst[static_cast<std::size_t>(l)];
    const int last = rows ? rowLast[static_cast<std::size_t>(l)] : colLast[static_cast<std::size_t>(l)];
    if (last < 0)
    {
      return false;
    }
    const int extent = rows ? width : height;
    const int a = std::max(0, first - margin), b = std::min(extent - 1, last + margin);
    line = rows ? Line{ static_cast<std::size_t>(l) * width + a, 1, b - a + 1 }
                : Line{ static_cast<std::size_t>(a) * width + l, static_cast<std::size_t>(width), b - a + 1 };
    return true;
  };
  // Linear filling: rows first, then columns for what rows could not reach,
  // then rows again (a pixel may now have filled neighbours on its row).
  long filled = 0;
  for (int pass = 0; pass < 3; ++pass)
  {
    const bool rows = pass != 1;
    const int lines = rows ? height : width;
    for (int l = 0; l < lines; ++l)
    {
      Line line;
      if (lineOf(rows, l, line))
      {
        filled += InterpolateLine(line, channels, todo, known);
      }
    }
  }
  // The filled pixels, and only they, are smoothed.
  std::vector<std::uint8_t> smooth(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    smooth[k] = grown[k] && known[k];
  }
  if (filledMask)
  {
    *filledMask = smooth;
  }
  if (options.Method == HoleFillMethod::Biharmonic)
  {
    std::vector<std::uint8_t> fixed(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      fixed[k] = valid[k] && !grown[k];
    }
    std::vector<long> areas;
    const auto labels = LabelRegions(smooth, width, height, &areas);
    std::vector<std::vector<std::size_t>> holes(areas.size());
    for (std::size_t k = 0; k < n; ++k)
    {
      if (labels[k] > 0)
      {
        holes[static_cast<std::size_t>(labels[k])].push_back(k);
      }
    }
    // The holes are independent (each writes its own pixels and reads only
    // fixed ones): vtkSMPTools threads over them, the largest first.
    std::sort(holes.begin(), holes.end(),
      [](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) { return a.size() > b.size(); });
    while (!holes.empty() && holes.back().empty())
    {
      holes.pop_back();
    }
    // Along the rays: the depth alone is solved (the ratios were filled
    // linearly above, exactly where they are affine, as a pinhole's are).
    std::vector<std::vector<float>*> solved = channels;
    if (alongRays)
    {
      solved = { channels[static_cast<std::size_t>(options.RayDepthChannel)] };
    }
    vtkSMPThreadLocal<std::vector<int>> scratch;
    vtkSMPTools::For(0, static_cast<vtkIdType>(holes.size()), 1, [&](vtkIdType first, vtkIdType last) {
      std::vector<int>& unknownOf = scratch.Local();
      if (unknownOf.size() != n)
      {
        unknownOf.assign(n, -1);
      }
      for (vtkIdType h = first; h < last; ++h)
      {
        FillHoleBiharmonic(holes[static_cast<std::size_t>(h)], solved, fixed, width, height, options.Biharmonic,
          unknownOf);
      }
    });
    if (alongRays)
    {
      const std::vector<float>& depth = *channels[static_cast<std::size_t>(options.RayDepthChannel)];
      for (std::size_t c = 0; c < original.size(); ++c)
      {
        if (ratio[c].empty())
        {
          continue; // the depth itself
        }
        for (std::size_t k = 0; k < n; ++k)
        {
          if (smooth[k])
          {
            (*original[c])[k] = ratio[c][k] * depth[k];
          }
        }
      }
    }
    return filled;
  }
  std::vector<double> derivative, smoothed;
  for (int it = 0; it < options.Iterations; ++it)
  {
    const bool rows = it % 2 == 0;
    const int lines = rows ? height : width;
    for (int l = 0; l < lines; ++l)
    {
      Line line;
      if (lineOf(rows, l, line))
      {
        SmoothLine(line, channels, smooth, known, kernel, derivative, smoothed);
      }
    }
  }
  return filled;
}


long FillCavity(std::vector<std::vector<float>*> channels, int depthChannel, const std::vector<std::uint8_t>& valid,
  const std::vector<std::uint8_t>& region, int width, int height, double depth)
{
  CheckSizes(channels, valid, region, width, height);
  if (depthChannel < 0 || depthChannel >= static_cast<int>(channels.size()))
  {
    throw std::runtime_error("the depth channel " + std::to_string(depthChannel) + " is not among the " +
      std::to_string(channels.size()) + " channels");
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  // Start from the linear filling (which also tells which pixels are reached).
  HoleFillOptions linear;
  linear.Method = HoleFillMethod::DerivativeSmoothing;
  linear.BorderWidth = 0;
  linear.Iterations = 0;
  std::vector<std::uint8_t> boundary(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    boundary[k] = valid[k] && !region[k];
  }
  FillHoles(channels, boundary, region, width, height, linear);
  std::vector<std::size_t> pixels;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (region[k])
    {
      pixels.push_back(k);
    }
  }
  if (pixels.empty())
  {
    return 0;
  }
  // The membrane (Laplace) and the bend (Poisson, -1 source), both zero-flux
  // where the region meets no valid pixel, by over-relaxed Gauss-Seidel.
  std::vector<float> bend(n, 0.0f);
  // Each pixel's neighbours in the region or on its boundary, found once
  // for all the sweeps.
  struct Stencil
  {
    std::size_t Neighbour[4];
    int Count = 0;
  };
  std::vector<Stencil> stencils(pixels.size());
  for (std::size_t u = 0; u < pixels.size(); ++u)
  {
    const std::size_t k = pixels[u];
    const int i = static_cast<int>(k % width), j = static_cast<int>(k / width);
    Stencil& s = stencils[u];
    auto add = [&](std::size_t t) {
      if (region[t] || boundary[t])
      {
        s.Neighbour[s.Count++] = t;
      }
    };
    if (i > 0) add(k - 1);
    if (i + 1 < width) add(k + 1);
    if (j > 0) add(k - width);
    if (j + 1 < height) add(k + width);
  }
  const double omega = 1.8;
  const int sweeps = 4 * static_cast<int>(std::sqrt(static_cast<double>(pixels.size()))) + 50;
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    for (std::size_t u = 0; u < pixels.size(); ++u)
    {
      const std::size_t k = pixels[u];
      const Stencil& s = stencils[u];
      if (!s.Count)
      {
        continue;
      }
      for (auto* channel : channels)
      {
        auto& v = *channel;
        double sum = 0.0;
        for (int q = 0; q < s.Count; ++q)
        {
          sum += v[s.Neighbour[q]];
        }
        v[k] = static_cast<float>(v[k] + omega * (sum / s.Count - v[k]));
      }
      double sum = 1.0; // the source
      for (int q = 0; q < s.Count; ++q)
      {
        sum += region[s.Neighbour[q]] ? bend[s.Neighbour[q]] : 0.0;
      }
      bend[k] = static_cast<float>(bend[k] + omega * (sum / s.Count - bend[k]));
    }
  }
  float top = 0.0f;
  for (std::size_t k : pixels)
  {
    top = std::max(top, bend[k]);
  }
  auto& z = *channels[static_cast<std::size_t>(depthChannel)];
  for (std::size_t k : pixels)
  {
    z[k] += static_cast<float>(depth * (top > 0 ? bend[k] / top : 0.0));
  }
  return static_cast<long>(pixels.size());
}
} // namespace articulate
