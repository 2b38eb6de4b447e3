#include "StarAnalysis.h"

#include "LocallyLinearEmbedding.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace star
{
namespace
{
constexpr double QuarterOfAxis = 0.25; // "beyond a quarter of its length"
/// The star's extent is this quantile of the samples' distances from the origin.
constexpr double ExtentQuantile = 0.99;

void Measure(const Eigen::MatrixXd& coordinates, Branches& branches)
{
  const std::size_t count = branches.Tips.size();
  branches.Directions.resize(static_cast<Eigen::Index>(count), coordinates.cols());
  branches.Lengths.resize(static_cast<Eigen::Index>(count));
  for (std::size_t b = 0; b < count; ++b)
  {
    const Eigen::RowVectorXd tip = coordinates.row(branches.Tips[b]);
    branches.Lengths(static_cast<Eigen::Index>(b)) = tip.norm();
    branches.Directions.row(static_cast<Eigen::Index>(b)) = tip / tip.norm();
  }
  MeasureSupport(coordinates, branches);
}
} // namespace

void MeasureSupport(const Eigen::MatrixXd& samples, Branches& branches)
{
  branches.Support.assign(branches.Tips.size(), 0);
  for (Eigen::Index i = 0; i < samples.rows(); ++i)
  {
    int axis = -1;
    double position = 0.0;
    Project(branches, samples.row(i), axis, position);
    if (axis >= 0 && position > QuarterOfAxis)
    {
      ++branches.Support[static_cast<std::size_t>(axis)];
    }
  }
}

void Project(const Branches& branches, const Eigen::RowVectorXd& point, int& axis, double& position)
{
  axis = -1;
  position = 0.0;
  double closest = std::numeric_limits<double>::infinity();
  for (Eigen::Index b = 0; b < branches.Directions.rows(); ++b)
  {
    const double along = point.dot(branches.Directions.row(b));
    const double distance = along > 0.0 ? (point - along * branches.Directions.row(b)).norm() : point.norm();
    if (distance < closest)
    {
      closest = distance;
      axis = static_cast<int>(b);
      position = std::max(0.0, along) / branches.Lengths(b);
    }
  }
}

Branches BranchesOfTips(const Eigen::MatrixXd& coordinates, const std::vector<Eigen::Index>& tips)
{
  if (tips.empty())
  {
    throw std::invalid_argument("the star needs at least one branch tip");
  }
  for (const Eigen::Index tip : tips)
  {
    if (tip < 0 || tip >= coordinates.rows())
    {
      std::ostringstream message;
      message << "branch tip " << tip << " is not a sample (there are " << coordinates.rows() << ")";
      throw std::invalid_argument(message.str());
    }
    if (!(coordinates.row(tip).norm() > 0.0))
    {
      std::ostringstream message;
      message << "branch tip " << tip << " lies at the origin and gives no direction";
      throw std::invalid_argument(message.str());
    }
  }
  Branches branches;
  branches.Tips = tips;
  Measure(coordinates, branches);
  return branches;
}

Branches FindBranches(const Eigen::MatrixXd& coordinates, const Parameters& parameters)
{
  const Eigen::Index m = coordinates.rows();
  if (m == 0)
  {
    throw std::invalid_argument("there are no samples to find the star's branches in");
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  const Eigen::VectorXd radius = coordinates.rowwise().norm();
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return radius(a) > radius(b); });
  if (!(radius(order[0]) > 0.0))
  {
    throw std::invalid_argument("every sample lies at the origin: there is no star");
  }
  // The star's extent: a high quantile of the distances, so that a few
  // stray samples far out do not set it.
  const double extent = radius(order[static_cast<std::size_t>(std::floor((1.0 - ExtentQuantile) * static_cast<double>(m - 1)))]);
  const double cosine = std::cos(parameters.MinimumTipAngle * M_PI / 180.0);
  // Peaks: samples farther from the origin than every sample within
  // PeakHops steps on the graph of their PeakNeighbors nearest neighbours, so
  // that a tip ends an arm of the manifold, not a bump on its side.
  std::vector<char> peak(static_cast<std::size_t>(m), 1);
  if (parameters.PeakHops > 0 && m > parameters.PeakNeighbors)
  {
    const lle::RowMatrix rows = coordinates;
    const Eigen::MatrixXi neighbours = lle::NearestNeighbors(rows, rows, parameters.PeakNeighbors, true);
    std::vector<int> seen(static_cast<std::size_t>(m), -1);
    for (Eigen::Index i = 0; i < m; ++i)
    {
      std::vector<Eigen::Index> frontier{ i };
      seen[static_cast<std::size_t>(i)] = static_cast<int>(i);
      for (int hop = 0; hop < parameters.PeakHops && peak[static_cast<std::size_t>(i)]; ++hop)
      {
        std::vector<Eigen::Index> next;
        for (const Eigen::Index j : frontier)
        {
          for (Eigen::Index c = 0; c < neighbours.cols(); ++c)
          {
            const Eigen::Index n = neighbours(j, c);
            if (seen[static_cast<std::size_t>(n)] == static_cast<int>(i))
            {
              continue;
            }
            seen[static_cast<std::size_t>(n)] = static_cast<int>(i);
            if (radius(n) > radius(i))
            {
              peak[static_cast<std::size_t>(i)] = 0;
            }
            next.push_back(n);
          }
        }
        frontier.swap(next);
      }
    }
  }
  std::vector<Eigen::Index> candidates{ order[0] };
  for (const Eigen::Index i : order)
  {
    if (radius(i) < parameters.MinimumTipRadius * extent)
    {
      break;
    }
    if (!peak[static_cast<std::size_t>(i)])
    {
      continue;
    }
    const Eigen::RowVectorXd direction = coordinates.row(i) / radius(i);
    bool separate = true;
    for (const Eigen::Index tip : candidates)
    {
      if (direction.dot(coordinates.row(tip) / radius(tip)) > cosine)
      {
        separate = false;
        break;
      }
    }
    if (separate)
    {
      candidates.push_back(i);
    }
  }
  // Drop the weakest branch until every one is supported (its samples then
  // go to the others), and keep at most MaximumBranches.
  const auto needed = static_cast<Eigen::Index>(std::ceil(parameters.MinimumBranchSamples * static_cast<double>(m)));
  Branches branches = BranchesOfTips(coordinates, candidates);
  while (branches.Tips.size() > 1)
  {
    const auto weakest = std::min_element(branches.Support.begin(), branches.Support.end());
    if (*weakest >= needed && static_cast<int>(branches.Tips.size()) <= parameters.MaximumBranches)
    {
      break;
    }
    candidates.erase(candidates.begin() + (weakest - branches.Support.begin()));
    branches = BranchesOfTips(coordinates, candidates);
  }
  return branches;
}

std::vector<PhonemeSpread> MeasureSpreads(const Branches& branches, const Eigen::MatrixXd& visemes,
  const std::vector<std::string>& phonemes, int quantization)
{
  if (static_cast<std::size_t>(visemes.rows()) != phonemes.size())
  {
    throw std::invalid_argument("one phoneme per viseme sample is needed");
  }
  const std::size_t axes = branches.Tips.size();
  std::vector<PhonemeSpread> spreads;
  std::map<std::string, std::size_t> index;
  for (Eigen::Index i = 0; i < visemes.rows(); ++i)
  {
    const std::string& name = phonemes[static_cast<std::size_t>(i)];
    auto found = index.find(name);
    if (found == index.end())
    {
      found = index.emplace(name, spreads.size()).first;
      PhonemeSpread spread;
      spread.Phoneme = name;
      spread.Spread.assign(axes, 0.0);
      spread.OnAxis.assign(axes, 0);
      spreads.push_back(spread);
    }
    PhonemeSpread& spread = spreads[found->second];
    int axis = -1;
    double position = 0.0;
    Project(branches, visemes.row(i), axis, position);
    ++spread.Samples;
    if (axis >= 0)
    {
      ++spread.OnAxis[static_cast<std::size_t>(axis)];
      spread.Spread[static_cast<std::size_t>(axis)] += position * position; // Eq. 10.1's sum
    }
  }
  double largest = 0.0;
  for (PhonemeSpread& spread : spreads)
  {
    for (double& q : spread.Spread)
    {
      q /= static_cast<double>(spread.Samples); // Eq. 10.2: (n_i / N) d_Xi
      largest = std::max(largest, q);
    }
  }
  const double scale = largest > 0.0 ? quantization / largest : 0.0;
  for (PhonemeSpread& spread : spreads)
  {
    spread.Code.clear();
    for (const double q : spread.Spread)
    {
      spread.Code.push_back(static_cast<int>(std::lround(q * scale)));
    }
  }
  return spreads;
}
} // namespace star
} // namespace articulate
