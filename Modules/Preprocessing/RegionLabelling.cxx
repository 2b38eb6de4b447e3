#include "RegionLabelling.h"

#include <algorithm>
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
} // namespace articulate
