#include "StripeSmoothing.h"

#include "HoleFilling.h"

#include <algorithm>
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
} // namespace articulate
