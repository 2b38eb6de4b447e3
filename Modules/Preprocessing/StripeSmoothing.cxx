#include "StripeSmoothing.h"

#include "HoleFilling.h"
#include "RegionLabelling.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <stdexcept>
#include <utility>

namespace articulate
{
void SmoothRows(const std::vector<std::vector<float>*>& channels, const std::vector<std::uint8_t>& valid, int width,
  int height, int kernelSize, int passes)
{
  const auto kernel = BinomialKernel(kernelSize);
  const std::vector<float> taps(kernel.begin(), kernel.end());
  const int half = kernelSize / 2;
  const std::size_t padded = static_cast<std::size_t>(width) + 2 * static_cast<std::size_t>(half);
  // Each row alone (the passes of a row need no other row), by its runs of
  // valid pixels: copied into a row of zeros padded on both sides, so that
  // the taps run over the whole row without tests and vectorize. Invalid
  // neighbours count zero, and each pixel's sum is divided by the weight of
  // its valid taps: the runs and the weights found once for the row's
  // channels and passes.
  std::vector<float> masked(padded), weight(static_cast<std::size_t>(width)), sum(static_cast<std::size_t>(width));
  std::vector<std::pair<int, int>> runs;
  auto convolve = [&](std::vector<float>& out) {
    std::fill(out.begin(), out.end(), 0.0f);
    for (int q = 0; q < kernelSize; ++q)
    {
      const float tap = taps[static_cast<std::size_t>(q)];
      const float* m = masked.data() + q;
      float* o = out.data();
      for (int i = 0; i < width; ++i)
      {
        o[i] += tap * m[i];
      }
    }
  };
  for (int j = 0; j < height; ++j)
  {
    const std::size_t rowStart = static_cast<std::size_t>(j) * width;
    runs.clear();
    AppendRowRuns(valid.data() + rowStart, width, runs);
    if (runs.empty())
    {
      continue;
    }
    std::fill(masked.begin(), masked.end(), 0.0f);
    for (const auto& run : runs)
    {
      std::fill(masked.begin() + half + run.first, masked.begin() + half + run.second, 1.0f);
    }
    convolve(weight);
    for (const auto& run : runs)
    {
      for (int i = run.first; i < run.second; ++i)
      {
        weight[static_cast<std::size_t>(i)] = 1.0f / weight[static_cast<std::size_t>(i)]; // a valid pixel's own tap
      }
    }
    for (std::vector<float>* channel : channels)
    {
      float* v = channel->data() + rowStart;
      for (int pass = 0; pass < passes; ++pass)
      {
        // Only the runs are written: the gaps between them stay zero.
        for (const auto& run : runs)
        {
          std::copy(v + run.first, v + run.second, masked.begin() + half + run.first);
        }
        convolve(sum);
        for (const auto& run : runs)
        {
          for (int i = run.first; i < run.second; ++i)
          {
            v[i] = sum[static_cast<std::size_t>(i)] * weight[static_cast<std::size_t>(i)];
          }
        }
      }
    }
  }
}

void SmoothColumns(std::vector<std::vector<float>*> channels, int guide, const std::vector<std::uint8_t>& valid,
  int width, int height, int kernelSize, int passes, double edgeStop)
{
  if (guide < 0 || guide >= static_cast<int>(channels.size()))
  {
    throw std::runtime_error("the guide channel " + std::to_string(guide) + " is not among the " +
      std::to_string(channels.size()) + " channels");
  }
  const auto kernel = BinomialKernel(kernelSize);
  const int half = kernelSize / 2;
  std::vector<std::vector<float>> before(channels.size());
  for (int pass = 0; pass < passes; ++pass)
  {
    for (std::size_t c = 0; c < channels.size(); ++c)
    {
      before[c].assign(channels[c]->begin(), channels[c]->end());
    }
    const std::vector<float>& depth = before[static_cast<std::size_t>(guide)];
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * width + i;
        if (!valid[k])
        {
          continue;
        }
        double weights[99];
        double total = 0.0;
        for (int q = -half; q <= half; ++q)
        {
          const int r = j + q;
          const std::size_t t = k + static_cast<std::ptrdiff_t>(q) * width;
          const bool use = r >= 0 && r < height && valid[t] && std::abs(depth[t] - depth[k]) <= edgeStop;
          weights[q + half] = use ? kernel[static_cast<std::size_t>(q + half)] : 0.0;
          total += weights[q + half];
        }
        for (std::size_t c = 0; c < channels.size(); ++c)
        {
          double sum = 0.0;
          for (int q = -half; q <= half; ++q)
          {
            if (weights[q + half] > 0.0)
            {
              sum += weights[q + half] * before[c][k + static_cast<std::ptrdiff_t>(q) * width];
            }
          }
          (*channels[c])[k] = static_cast<float>(sum / total);
        }
      }
    }
  }
}
} // namespace articulate
