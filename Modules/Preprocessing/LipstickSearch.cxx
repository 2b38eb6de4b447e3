#include "LipstickSearch.h"

#include "RegionLabelling.h"

#include <algorithm>
#include <stdexcept>

namespace articulate
{
std::array<int, 4> FindLipstickRegion(const std::vector<float>& texture, const std::vector<std::uint8_t>& valid,
  int w, int h, const LipstickSearchOptions& o, bool* found)
{
  // The face's box.
  int box[4] = { w, -1, h, -1 };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      if (valid[static_cast<std::size_t>(j) * w + i])
      {
        box[0] = std::min(box[0], i);
        box[1] = std::max(box[1], i);
        box[2] = std::min(box[2], j);
        box[3] = std::max(box[3], j);
      }
  if (box[1] < 0)
  {
    throw std::runtime_error("the scan frame has no valid pixel: no face to find the mouth in");
  }
  const int fw = box[1] - box[0] + 1, fh = box[3] - box[2] + 1;
  const std::array<int, 4> search = { box[0] + fw / o.SideMarginDivisor, box[1] - fw / o.SideMarginDivisor, box[2],
    box[2] + (o.SearchHeightNumerator * fh) / o.SearchHeightDenominator };
  const int half = std::max(o.MinimumHalfWindow, fw / o.HalfWindowDivisor);
  // All within the search box and its margin: a sub-image of (sw x sh) from
  // (x0, y0), its integral images one larger.
  const int x0 = std::max(0, search[0] - half), x1 = std::min(w - 1, search[1] + half);
  const int y0 = std::max(0, search[2] - half), y1 = std::min(h - 1, search[3] + half);
  const int sw = x1 - x0 + 1, sh = y1 - y0 + 1;
  std::vector<double> sum(static_cast<std::size_t>(sw + 1) * (sh + 1), 0.0), count(sum.size(), 0.0);
  for (int j = 0; j < sh; ++j)
    for (int i = 0; i < sw; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j + y0) * w + i + x0;
      const std::size_t t = static_cast<std::size_t>(j + 1) * (sw + 1) + i + 1;
      sum[t] = sum[t - 1] + sum[t - sw - 1] - sum[t - sw - 2] + (valid[k] ? texture[k] : 0.0);
      count[t] = count[t - 1] + count[t - sw - 1] - count[t - sw - 2] + (valid[k] ? 1.0 : 0.0);
    }
  auto boxMean = [&](int i, int j) { // sub-image coordinates
    const int a0 = std::max(0, i - half), a1 = std::min(sw, i + half + 1);
    const int b0 = std::max(0, j - half), b1 = std::min(sh, j + half + 1);
    auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * (sw + 1) + x; };
    const double c = count[at(a1, b1)] - count[at(a0, b1)] - count[at(a1, b0)] + count[at(a0, b0)];
    const double t = sum[at(a1, b1)] - sum[at(a0, b1)] - sum[at(a1, b0)] + sum[at(a0, b0)];
    return c > 0 ? t / c : 0.0;
  };
  std::vector<std::uint8_t> bright(static_cast<std::size_t>(sw) * sh, 0);
  for (int j = search[2]; j <= search[3]; ++j)
    for (int i = search[0]; i <= search[1]; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      bright[static_cast<std::size_t>(j - y0) * sw + (i - x0)] = valid[k] &&
        (o.BrightRatio > 0 ? texture[k] >= o.BrightRatio * boxMean(i - x0, j - y0) : texture[k] >= o.AbsoluteThreshold);
    }
  // The lipstick: the bright blobs wider than the markers; the upper and
  // lower lip's when the mouth is open.
  std::vector<long> areas;
  const auto label = LabelRegions(bright, sw, sh, &areas);
  std::vector<std::array<int, 4>> boxes(areas.size(), std::array<int, 4>{ { w, -1, h, -1 } });
  for (int j = 0; j < sh; ++j)
    for (int i = 0; i < sw; ++i)
    {
      const int l = label[static_cast<std::size_t>(j) * sw + i];
      if (l)
      {
        auto& bb = boxes[static_cast<std::size_t>(l)];
        bb[0] = std::min(bb[0], i + x0);
        bb[1] = std::max(bb[1], i + x0);
        bb[2] = std::min(bb[2], j + y0);
        bb[3] = std::max(bb[3], j + y0);
      }
    }
  std::vector<std::uint8_t> isLip(boxes.size(), 0);
  for (std::size_t l = 1; l < boxes.size(); ++l)
  {
    isLip[l] = boxes[l][1] - boxes[l][0] + 1 >= fw / o.BlobWidthDivisor;
  }
  int weakSides[2] = { w, -1 }; // the columns the lips' weak blobs span
  if (o.BrightRatio > 0 && o.WeakBrightRatio > 0 && o.WeakBrightRatio < o.BrightRatio)
  {
    // Hysteresis: the weak blobs that hold a lip blob's pixels.
    std::vector<std::uint8_t> weak(bright.size(), 0);
    for (int j = search[2]; j <= search[3]; ++j)
      for (int i = search[0]; i <= search[1]; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        weak[static_cast<std::size_t>(j - y0) * sw + (i - x0)] =
          valid[k] && texture[k] >= o.WeakBrightRatio * boxMean(i - x0, j - y0);
      }
    std::vector<long> weakAreas;
    const auto weakLabel = LabelRegions(weak, sw, sh, &weakAreas);
    std::vector<std::uint8_t> holdsLip(weakAreas.size(), 0);
    for (std::size_t k = 0; k < label.size(); ++k)
    {
      if (label[k] && isLip[static_cast<std::size_t>(label[k])])
      {
        holdsLip[static_cast<std::size_t>(weakLabel[k])] = 1;
      }
    }
    // Sideways only: the dim corner is beside the lips, while the chin
    // below an open mouth can be as bright against its neighbourhood.
    for (int j = 0; j < sh; ++j)
      for (int i = 0; i < sw; ++i)
      {
        const int l = weakLabel[static_cast<std::size_t>(j) * sw + i];
        if (l && holdsLip[static_cast<std::size_t>(l)])
        {
          weakSides[0] = std::min(weakSides[0], i + x0);
          weakSides[1] = std::max(weakSides[1], i + x0);
        }
      }
  }
  int blob[4] = { w, -1, h, -1 };
  for (std::size_t l = 1; l < boxes.size(); ++l)
  {
    const auto& bb = boxes[l];
    if (isLip[l])
    {
      blob[0] = std::min(blob[0], bb[0]);
      blob[1] = std::max(blob[1], bb[1]);
      blob[2] = std::min(blob[2], bb[2]);
      blob[3] = std::max(blob[3], bb[3]);
    }
  }
  if (blob[1] >= 0 && weakSides[1] >= 0)
  {
    blob[0] = std::min(blob[0], weakSides[0]);
    blob[1] = std::max(blob[1], weakSides[1]);
  }
  if (found)
  {
    *found = blob[1] >= 0;
  }
  if (blob[1] < 0)
  {
    return search;
  }
  const int gw = (blob[1] - blob[0] + 1) / o.GrowthDivisor + 1;
  const int gh = (blob[1] - blob[0] + 1) / o.VerticalGrowthDivisor + 1;
  return { std::max(0, blob[0] - gw), std::min(w - 1, blob[1] + gw), std::max(0, blob[2] - gh),
    std::min(h - 1, blob[3] + gh) };
}
} // namespace articulate
