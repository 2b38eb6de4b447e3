#include "ScanPreprocessing.h"

#include <Eigen/Geometry>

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
int Find(std::vector<int>& parent, int x)
{
  while (parent[static_cast<std::size_t>(x)] != x)
  {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}
} // namespace

std::vector<int> LabelRegions(
  const std::vector<std::uint8_t>& inside, int width, int height, std::vector<long>* areas)
{
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (inside.size() != n)
  {
    throw std::runtime_error("a mask of " + std::to_string(inside.size()) + " pixels for an image of " +
      std::to_string(width) + "x" + std::to_string(height));
  }
  // Pass 1 (Algorithm 1): provisional labels along rows, links to the row
  // before in a union-find (Algorithm 2's colour table).
  std::vector<int> label(n, 0);
  std::vector<int> parent(1, 0);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * width + i;
      if (!inside[k])
      {
        continue;
      }
      const int left = i > 0 ? label[k - 1] : 0;
      const int up = j > 0 ? label[k - width] : 0;
      if (!left && !up)
      {
        label[k] = static_cast<int>(parent.size());
        parent.push_back(label[k]);
      }
      else if (left && up)
      {
        label[k] = left;
        const int a = Find(parent, left), b = Find(parent, up);
        if (a != b)
        {
          parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
        }
      }
      else
      {
        label[k] = left ? left : up;
      }
    }
  }
  // Pass 2: final labels 1, 2, ... in order of first appearance; areas
  // (Algorithm 3's sums).
  std::vector<int> final(parent.size(), 0);
  int next = 0;
  if (areas)
  {
    areas->assign(1, 0);
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!label[k])
    {
      continue;
    }
    const int root = Find(parent, label[k]);
    if (!final[static_cast<std::size_t>(root)])
    {
      final[static_cast<std::size_t>(root)] = ++next;
      if (areas)
      {
        areas->push_back(0);
      }
    }
    label[k] = final[static_cast<std::size_t>(root)];
    if (areas)
    {
      ++(*areas)[static_cast<std::size_t>(label[k])];
    }
  }
  return label;
}

std::vector<std::uint8_t> FindHoles(const std::vector<std::uint8_t>& valid, int width, int height, long maxArea)
{
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<std::uint8_t> invalid(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    invalid[k] = valid[k] ? 0 : 1;
  }
  std::vector<long> areas;
  const auto label = LabelRegions(invalid, width, height, &areas);
  // Regions touching the border are the background around the face.
  std::vector<std::uint8_t> outside(areas.size(), 0);
  for (int i = 0; i < width; ++i)
  {
    outside[static_cast<std::size_t>(label[static_cast<std::size_t>(i)])] = 1;
    outside[static_cast<std::size_t>(label[static_cast<std::size_t>(height - 1) * width + i])] = 1;
  }
  for (int j = 0; j < height; ++j)
  {
    outside[static_cast<std::size_t>(label[static_cast<std::size_t>(j) * width])] = 1;
    outside[static_cast<std::size_t>(label[static_cast<std::size_t>(j) * width + width - 1])] = 1;
  }
  std::vector<std::uint8_t> hole(n, 0);
  for (std::size_t k = 0; k < n; ++k)
  {
    const int l = label[k];
    hole[k] = l && !outside[static_cast<std::size_t>(l)] && (maxArea <= 0 || areas[static_cast<std::size_t>(l)] <= maxArea);
  }
  return hole;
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
  auto neighbours = [&](std::size_t k, std::size_t* out) {
    const int i = static_cast<int>(k % width), j = static_cast<int>(k / width);
    int count = 0;
    if (i > 0 && (region[k - 1] || boundary[k - 1])) out[count++] = k - 1;
    if (i + 1 < width && (region[k + 1] || boundary[k + 1])) out[count++] = k + 1;
    if (j > 0 && (region[k - width] || boundary[k - width])) out[count++] = k - width;
    if (j + 1 < height && (region[k + width] || boundary[k + width])) out[count++] = k + width;
    return count;
  };
  const double omega = 1.8;
  const int sweeps = 4 * static_cast<int>(std::sqrt(static_cast<double>(pixels.size()))) + 50;
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    for (std::size_t k : pixels)
    {
      std::size_t nb[4];
      const int count = neighbours(k, nb);
      if (!count)
      {
        continue;
      }
      for (auto* channel : channels)
      {
        auto& v = *channel;
        double sum = 0.0;
        for (int q = 0; q < count; ++q)
        {
          sum += v[nb[q]];
        }
        v[k] = static_cast<float>(v[k] + omega * (sum / count - v[k]));
      }
      double sum = 1.0; // the source
      int touching = 0;
      for (int q = 0; q < count; ++q)
      {
        sum += region[nb[q]] ? bend[nb[q]] : 0.0;
        touching += boundary[nb[q]];
      }
      (void)touching;
      bend[k] = static_cast<float>(bend[k] + omega * (sum / count - bend[k]));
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

void SmoothRows(std::vector<float>& values, const std::vector<std::uint8_t>& valid, int width, int height,
  int kernelSize, int passes)
{
  const auto kernel = BinomialKernel(kernelSize);
  const std::vector<float> taps(kernel.begin(), kernel.end());
  const int half = kernelSize / 2;
  std::vector<float> row(static_cast<std::size_t>(width));
  for (int pass = 0; pass < passes; ++pass)
  {
    for (int j = 0; j < height; ++j)
    {
      float* v = values.data() + static_cast<std::size_t>(j) * width;
      const std::uint8_t* ok = valid.data() + static_cast<std::size_t>(j) * width;
      std::copy(v, v + width, row.begin());
      for (int i = 0; i < width; ++i)
      {
        if (!ok[i])
        {
          continue;
        }
        // Inside a run of valid pixels the weights need no renormalizing.
        if (i >= half && i + half < width)
        {
          bool all = true;
          for (int q = -half; q <= half; ++q)
          {
            all = all && ok[i + q];
          }
          if (all)
          {
            float sum = 0.0f;
            for (int q = -half; q <= half; ++q)
            {
              sum += taps[static_cast<std::size_t>(q + half)] * row[static_cast<std::size_t>(i + q)];
            }
            v[i] = sum;
            continue;
          }
        }
        double sum = 0.0, weight = 0.0;
        for (int q = -half; q <= half; ++q)
        {
          const int t = i + q;
          if (t >= 0 && t < width && ok[t])
          {
            sum += kernel[static_cast<std::size_t>(q + half)] * row[static_cast<std::size_t>(t)];
            weight += kernel[static_cast<std::size_t>(q + half)];
          }
        }
        v[i] = static_cast<float>(sum / weight);
      }
    }
  }
}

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
  const std::vector<std::uint8_t>& valid, int width, int height, const MouthOptions& o)
{
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (z.size() != n || texture.size() != n || valid.size() != n)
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
  // Source edges: the mask, and depth jumps or lipstick.
  std::vector<std::uint8_t> source(static_cast<std::size_t>(w) * h, 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const std::size_t k = at(i, j);
      std::uint8_t& s = source[static_cast<std::size_t>(j) * w + i];
      if (!valid[k])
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
        if (!label[t] && valid[at(q[0], q[1])] &&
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
Similarity AbsoluteOrientation(const std::vector<std::array<double, 3>>& from,
  const std::vector<std::array<double, 3>>& to, bool withScale)
{
  if (from.size() != to.size() || from.size() < 3)
  {
    throw std::runtime_error("absolute orientation needs 3 or more pairs of points, not " +
      std::to_string(std::min(from.size(), to.size())));
  }
  Eigen::Matrix3Xd a(3, static_cast<Eigen::Index>(from.size())), b(3, static_cast<Eigen::Index>(to.size()));
  for (std::size_t i = 0; i < from.size(); ++i)
  {
    for (int r = 0; r < 3; ++r)
    {
      a(r, static_cast<Eigen::Index>(i)) = from[i][static_cast<std::size_t>(r)];
      b(r, static_cast<Eigen::Index>(i)) = to[i][static_cast<std::size_t>(r)];
    }
  }
  const Eigen::Matrix4d m = Eigen::umeyama(a, b, withScale);
  Similarity s;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      s.Matrix[4 * r + c] = m(r, c);
    }
  }
  s.Scale = std::cbrt(m.topLeftCorner<3, 3>().determinant());
  const Eigen::Matrix3Xd mapped = (m.topLeftCorner<3, 3>() * a).colwise() + m.topRightCorner<3, 1>();
  s.Residual = std::sqrt((mapped - b).colwise().squaredNorm().mean());
  return s;
}
} // namespace articulate
