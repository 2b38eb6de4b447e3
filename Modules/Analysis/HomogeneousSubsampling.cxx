#include "HomogeneousSubsampling.h"

#include "LocallyLinearEmbedding.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace articulate
{
namespace subsampling
{
namespace
{
void Check(const Eigen::MatrixXd& points, double threshold)
{
  if (!(threshold >= 0.0) || !std::isfinite(threshold))
  {
    throw std::invalid_argument("the subsampling threshold must be a finite number >= 0");
  }
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    if (!points.row(i).allFinite())
    {
      std::ostringstream message;
      message << "sample " << i + 1 << " holds a value that is not a finite number";
      throw std::invalid_argument(message.str());
    }
  }
}

/// The greedy pass; `kept` filled, returns the count.
Eigen::Index Select(const Eigen::MatrixXd& points, double threshold, std::vector<char>& kept)
{
  const Eigen::Index m = points.rows();
  kept.assign(static_cast<std::size_t>(m), 0);
  if (m == 0)
  {
    return 0;
  }
  if (threshold <= 0.0)
  {
    std::fill(kept.begin(), kept.end(), 1);
    return m;
  }
  // Kept samples by the grid cell of their first two coordinates: a kept
  // sample within the threshold lies in one of the 3 x 3 cells around.
  const Eigen::Index axes = std::min<Eigen::Index>(2, points.cols());
  auto cellOf = [&](Eigen::Index i, Eigen::Index axis) {
    return axis < axes ? static_cast<long long>(std::floor(points(i, axis) / threshold)) : 0LL;
  };
  std::map<std::pair<long long, long long>, std::vector<Eigen::Index>> grid;
  const double squared = threshold * threshold;
  Eigen::Index count = 0;
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const long long cx = cellOf(i, 0);
    const long long cy = cellOf(i, 1);
    bool near = false;
    for (long long dx = -1; dx <= 1 && !near; ++dx)
    {
      for (long long dy = -1; dy <= 1 && !near; ++dy)
      {
        const auto cell = grid.find({ cx + dx, cy + dy });
        if (cell == grid.end())
        {
          continue;
        }
        for (const Eigen::Index j : cell->second)
        {
          if ((points.row(i) - points.row(j)).squaredNorm() < squared)
          {
            near = true;
            break;
          }
        }
      }
    }
    if (!near)
    {
      kept[static_cast<std::size_t>(i)] = 1;
      grid[{ cx, cy }].push_back(i);
      ++count;
    }
  }
  return count;
}
} // namespace

Result Subsample(const Eigen::MatrixXd& points, double threshold)
{
  Check(points, threshold);
  Result result;
  result.KeptCount = Select(points, threshold, result.Kept);
  const Eigen::Index m = points.rows();
  result.Representative.resize(static_cast<std::size_t>(m));
  std::vector<Eigen::Index> keptRows;
  std::vector<Eigen::Index> removedRows;
  for (Eigen::Index i = 0; i < m; ++i)
  {
    (result.Kept[static_cast<std::size_t>(i)] ? keptRows : removedRows).push_back(i);
    result.Representative[static_cast<std::size_t>(i)] = i;
  }
  if (removedRows.empty())
  {
    return result;
  }
  lle::RowMatrix kept(static_cast<Eigen::Index>(keptRows.size()), points.cols());
  for (std::size_t j = 0; j < keptRows.size(); ++j)
  {
    kept.row(static_cast<Eigen::Index>(j)) = points.row(keptRows[j]);
  }
  lle::RowMatrix removed(static_cast<Eigen::Index>(removedRows.size()), points.cols());
  for (std::size_t j = 0; j < removedRows.size(); ++j)
  {
    removed.row(static_cast<Eigen::Index>(j)) = points.row(removedRows[j]);
  }
  const Eigen::MatrixXi closest = lle::NearestNeighbors(kept, removed, 1, false);
  for (std::size_t j = 0; j < removedRows.size(); ++j)
  {
    result.Representative[static_cast<std::size_t>(removedRows[j])] =
      keptRows[static_cast<std::size_t>(closest(static_cast<Eigen::Index>(j), 0))];
  }
  return result;
}

Eigen::Index CountKept(const Eigen::MatrixXd& points, double threshold)
{
  Check(points, threshold);
  std::vector<char> kept;
  return Select(points, threshold, kept);
}

std::size_t KneeOf(const std::vector<double>& thresholds, const std::vector<Eigen::Index>& remaining)
{
  const std::size_t n = std::min(thresholds.size(), remaining.size());
  if (n < 3)
  {
    return n > 1 ? 1 : 0;
  }
  // The curve from its first threshold above 0: samples that coincide fall
  // at any threshold, so their drop is no knee; and they are always thinned
  // (they would leave LLE's neighbour graph in pieces).
  const std::size_t first = thresholds[0] > 0.0 ? 0 : 1;
  // The steepest step ends the part of the curve the knee is sought on.
  std::size_t steepest = first + 1;
  double steepestSlope = -1.0;
  for (std::size_t i = first + 1; i < n; ++i)
  {
    const double slope = static_cast<double>(remaining[i - 1] - remaining[i]) / (thresholds[i] - thresholds[i - 1]);
    if (slope > steepestSlope)
    {
      steepestSlope = slope;
      steepest = i;
    }
  }
  const double x0 = thresholds[first], x1 = thresholds[steepest];
  const double y0 = static_cast<double>(remaining[first]), y1 = static_cast<double>(remaining[steepest]);
  if (!(x1 > x0) || !(y0 > y1))
  {
    return first;
  }
  std::size_t knee = first;
  double best = 0.0;
  for (std::size_t i = first; i <= steepest; ++i)
  {
    const double u = (thresholds[i] - x0) / (x1 - x0);
    const double v = (static_cast<double>(remaining[i]) - y1) / (y0 - y1);
    const double above = v - (1.0 - u); // the curve above the chord
    if (above > best)
    {
      best = above;
      knee = i;
    }
  }
  return knee;
}

ReductionCurve MeasureReductionCurve(const Eigen::MatrixXd& points, int steps, double finalShare)
{
  Check(points, 0.0);
  ReductionCurve curve;
  const Eigen::Index m = points.rows();
  if (m < 2 || steps < 2)
  {
    return curve;
  }
  // The scale: the median distance to the nearest other sample.
  const lle::RowMatrix rows = points;
  const Eigen::MatrixXi nearest = lle::NearestNeighbors(rows, rows, 1, true);
  std::vector<double> gaps(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i)
  {
    gaps[static_cast<std::size_t>(i)] = (points.row(i) - points.row(nearest(i, 0))).norm();
  }
  std::nth_element(gaps.begin(), gaps.begin() + m / 2, gaps.end());
  double last = std::max(gaps[static_cast<std::size_t>(m / 2)], 1e-12);
  const Eigen::Index target = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(finalShare * static_cast<double>(m)));
  const double extent = (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
  while (CountKept(points, last) > target && last < 2.0 * extent + 1e-12)
  {
    last *= 2.0;
  }
  for (int s = 0; s < steps; ++s)
  {
    const double threshold = last * static_cast<double>(s) / static_cast<double>(steps - 1);
    curve.Thresholds.push_back(threshold);
    curve.Remaining.push_back(CountKept(points, threshold));
  }
  curve.KneeIndex = KneeOf(curve.Thresholds, curve.Remaining);
  curve.Knee = curve.Thresholds[curve.KneeIndex];
  return curve;
}
} // namespace subsampling
} // namespace articulate
