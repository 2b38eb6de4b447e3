#include "StripeSmoothing.h"

#include "HoleFilling.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <stdexcept>

namespace articulate
{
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
