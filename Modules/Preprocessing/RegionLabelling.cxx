#include "RegionLabelling.h"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <stdexcept>

namespace articulate
{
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

void AppendRowRuns(const std::uint8_t* row, int width, std::vector<std::pair<int, int>>& runs)
{
  for (int i = 0; i < width;)
  {
    if (!row[i])
    {
      ++i;
      continue;
    }
    const int first = i;
    while (i < width && row[i])
    {
      ++i;
    }
    runs.emplace_back(first, i);
  }
}

std::vector<int> LabelRegions(
  const std::vector<std::uint8_t>& inside, int width, int height, std::vector<long>* areas)
{
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (inside.size() != n)
  {
    throw std::runtime_error("a mask of " + std::to_string(inside.size()) + " pixels for an image of " +
      std::to_string(width) + "x" + std::to_string(height));
  }
  // Pass 1 (Algorithm 1, by runs rather than pixels: a run of a row's inside
  // pixels is one provisional label): each run is linked in the union-find
  // (Algorithm 2's colour table) to the runs of the row before that share a
  // column with it, the 4-connected ones.
  std::vector<std::pair<int, int>> runs; // [first, last) of a row
  std::vector<int> runRow, parent;
  std::size_t previousFirst = 0, previousEnd = 0;
  for (int j = 0; j < height; ++j)
  {
    const std::size_t rowFirst = runs.size();
    AppendRowRuns(inside.data() + static_cast<std::size_t>(j) * width, width, runs);
    runRow.resize(runs.size(), j);
    for (std::size_t r = rowFirst; r < runs.size(); ++r)
    {
      parent.push_back(static_cast<int>(r));
    }
    std::size_t p = previousFirst;
    for (std::size_t r = rowFirst; r < runs.size(); ++r)
    {
      while (p < previousEnd && runs[p].second <= runs[r].first)
      {
        ++p;
      }
      for (std::size_t q = p; q < previousEnd && runs[q].first < runs[r].second; ++q)
      {
        const int a = Find(parent, static_cast<int>(r)), b = Find(parent, static_cast<int>(q));
        if (a != b)
        {
          parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
        }
      }
    }
    previousFirst = rowFirst;
    previousEnd = runs.size();
  }
  // Pass 2: final labels 1, 2, ... in order of first appearance (the runs
  // are in raster order); areas (Algorithm 3's sums).
  std::vector<int> label(n, 0);
  std::vector<int> final(runs.size(), 0);
  int next = 0;
  if (areas)
  {
    areas->assign(1, 0);
  }
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    const int root = Find(parent, static_cast<int>(r));
    if (!final[static_cast<std::size_t>(root)])
    {
      final[static_cast<std::size_t>(root)] = ++next;
      if (areas)
      {
        areas->push_back(0);
      }
    }
    const int value = final[static_cast<std::size_t>(root)];
    const auto row = label.begin() + static_cast<std::ptrdiff_t>(runRow[r]) * width;
    std::fill(row + runs[r].first, row + runs[r].second, value);
    if (areas)
    {
      (*areas)[static_cast<std::size_t>(value)] += runs[r].second - runs[r].first;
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
} // namespace articulate
