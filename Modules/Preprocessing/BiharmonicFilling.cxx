#include "BiharmonicFilling.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <utility>

namespace articulate
{
namespace
{
// The pull of every free pixel towards its first guess: small enough to
// leave the solution alone (the other rows weigh about 1), large enough that
// a pixel no curvature or membrane row reaches still has a unique value.
constexpr double AnchorWeight = 1e-6;
// The reweighted systems' conjugate gradients: relative residual and a cap
// (each step costs one solve with the first factorization).
constexpr double ConjugateGradientTolerance = 1e-4;
constexpr int ConjugateGradientSteps = 30;

// A pixel's four neighbours, where inside the image.
int Neighbours(std::size_t k, int width, int height, std::size_t out[4])
{
  const int i = static_cast<int>(k % static_cast<std::size_t>(width));
  const int j = static_cast<int>(k / static_cast<std::size_t>(width));
  int count = 0;
  if (i > 0) out[count++] = k - 1;
  if (i + 1 < width) out[count++] = k + 1;
  if (j > 0) out[count++] = k - static_cast<std::size_t>(width);
  if (j + 1 < height) out[count++] = k + static_cast<std::size_t>(width);
  return count;
}

// The least-squares rows of the curvature and the membrane over the free
// pixels, their fixed pixels' part moved to the right-hand side (one column
// per channel).
struct EnergyRows
{
  std::vector<Eigen::Triplet<double>> Entries;
  std::vector<double> Fixed; // row-major: rows x channels
  int Rows = 0;

  void Add(const std::size_t* pixels, const double* weights, int count, const std::vector<int>& freeOf,
    const std::vector<std::vector<float>*>& channels)
  {
    const std::size_t base = this->Fixed.size();
    this->Fixed.resize(base + channels.size(), 0.0);
    for (int s = 0; s < count; ++s)
    {
      if (freeOf[pixels[s]] >= 0)
      {
        this->Entries.emplace_back(this->Rows, freeOf[pixels[s]], weights[s]);
      }
      else
      {
        for (std::size_t c = 0; c < channels.size(); ++c)
        {
          this->Fixed[base + c] -= weights[s] * (*channels[c])[pixels[s]];
        }
      }
    }
    ++this->Rows;
  }
};

// The free pixels: the hole, then `bandWidth` rings of known pixels around
// it; `freeOf` gets each one's index.
std::vector<std::size_t> FreePixels(const std::vector<std::size_t>& hole, const std::vector<std::uint8_t>& known,
  int width, int height, int bandWidth, std::vector<int>& freeOf)
{
  std::vector<std::size_t> free(hole);
  for (std::size_t u = 0; u < free.size(); ++u)
  {
    freeOf[free[u]] = static_cast<int>(u);
  }
  std::size_t ringStart = 0;
  for (int step = 0; step < bandWidth; ++step)
  {
    const std::size_t ringEnd = free.size();
    for (std::size_t u = ringStart; u < ringEnd; ++u)
    {
      std::size_t nb[4];
      const int count = Neighbours(free[u], width, height, nb);
      for (int d = 0; d < count; ++d)
      {
        if (known[nb[d]] && freeOf[nb[d]] < 0)
        {
          freeOf[nb[d]] = static_cast<int>(free.size());
          free.push_back(nb[d]);
        }
      }
    }
    ringStart = ringEnd;
  }
  return free;
}

// Curvature rows at the free pixels and the fixed ones beside them (a row
// needs its whole stencil); membrane rows, weighted sqrt(tension), on each
// step from a free pixel.
EnergyRows BuildEnergyRows(const std::vector<std::size_t>& free, const std::vector<std::uint8_t>& known,
  const std::vector<int>& freeOf, const std::vector<std::vector<float>*>& channels, double tensionWeight,
  double rowScale, int width,
  int height)
{
  auto available = [&](std::size_t k) { return freeOf[k] >= 0 || known[k]; };
  EnergyRows rows;
  rows.Entries.reserve(free.size() * 12);
  const double tension = rowScale * std::sqrt(tensionWeight);
  std::vector<std::size_t> centres(free);
  std::vector<std::size_t> fixedCentres;
  for (std::size_t k : free)
  {
    std::size_t nb[4];
    const int count = Neighbours(k, width, height, nb);
    for (int d = 0; d < count; ++d)
    {
      const std::size_t t = nb[d];
      if (freeOf[t] < 0 && known[t])
      {
        fixedCentres.push_back(t);
      }
      if (available(t) && !(freeOf[t] >= 0 && t < k))
      {
        const std::size_t step[2] = { k, t };
        const double weights[2] = { tension, -tension };
        rows.Add(step, weights, 2, freeOf, channels);
      }
    }
  }
  std::sort(fixedCentres.begin(), fixedCentres.end());
  fixedCentres.erase(std::unique(fixedCentres.begin(), fixedCentres.end()), fixedCentres.end());
  centres.insert(centres.end(), fixedCentres.begin(), fixedCentres.end());
  for (std::size_t k : centres)
  {
    std::size_t stencil[5] = { k, 0, 0, 0, 0 };
    if (Neighbours(k, width, height, stencil + 1) < 4)
    {
      continue;
    }
    bool usable = true;
    for (std::size_t t : stencil)
    {
      usable = usable && available(t);
    }
    if (usable)
    {
      const double weights[5] = { 4 * rowScale, -rowScale, -rowScale, -rowScale, -rowScale };
      rows.Add(stencil, weights, 5, freeOf, channels);
    }
  }

  return rows;
}

using Factorization = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

// Conjugate gradients on the reweighted system (`system`, whose band weighs
// 1, less diag(1 - w) on the band, applied without forming it) from `x`,
// preconditioned by the factorization of `system`.
void ReweightedSolve(const Eigen::SparseMatrix<double>& system, const Factorization& factorized,
  const Eigen::VectorXd& dataWeight, int holeCount, const Eigen::VectorXd& rhs, Eigen::VectorXd& x)
{
  const Eigen::Index band = system.rows() - holeCount;
  auto apply = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd y = system * v;
    y.tail(band).array() -= (1.0 - dataWeight.tail(band).array()) * v.tail(band).array();
    return y;
  };
  Eigen::VectorXd r = rhs - apply(x);
  Eigen::VectorXd z = factorized.solve(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  const double stop = ConjugateGradientTolerance * ConjugateGradientTolerance * rhs.squaredNorm();
  for (int step = 0; step < ConjugateGradientSteps && r.squaredNorm() > stop; ++step)
  {
    const Eigen::VectorXd q = apply(p);
    const double alpha = rz / p.dot(q);
    x += alpha * p;
    r -= alpha * q;
    z = factorized.solve(r);
    const double next = r.dot(z);
    p = z + (next / rz) * p;
    rz = next;
  }
}

// The robust solve over the free pixels (the hole's first): the band's data
// weights reweighted from the residuals. False where it cannot be solved.
bool SolveRobust(Eigen::SparseMatrix<double> normal, const std::vector<Eigen::VectorXd>& energyRhs,
  const std::vector<Eigen::VectorXd>& observed, int holeCount, const BiharmonicFillOptions& options,
  std::vector<Eigen::VectorXd>& solution)
{
  const int m = static_cast<int>(normal.rows());
  const std::size_t channelCount = energyRhs.size();
  // The band's data weights, reweighted from the residuals.
  Eigen::VectorXd dataWeight = Eigen::VectorXd::Zero(m);
  dataWeight.tail(m - holeCount).setOnes();
  for (int u = 0; u < m; ++u)
  {
    normal.coeffRef(u, u) += AnchorWeight;
  }
  // The first solve weighs the whole band 1 and is factorized; the
  // reweighted systems differ from it only on the band's diagonal (by the
  // few pixels whose weights fall), so conjugate gradients preconditioned by
  // that factorization solve them in a few steps.
  Eigen::SparseMatrix<double> system = normal;
  for (int u = holeCount; u < m; ++u)
  {
    system.coeffRef(u, u) += dataWeight[u];
  }
  Factorization factorized(system);
  if (factorized.info() != Eigen::Success)
  {
    return false;
  }
  solution.assign(channelCount, Eigen::VectorXd());
  for (int iteration = 0; iteration <= options.RobustIterations; ++iteration)
  {
    for (std::size_t c = 0; c < channelCount; ++c)
    {
      const Eigen::VectorXd rhs =
        energyRhs[c] + (dataWeight.array() + AnchorWeight).matrix().cwiseProduct(observed[c]);
      if (iteration == 0)
      {
        solution[c] = factorized.solve(rhs);
      }
      else
      {
        ReweightedSolve(system, factorized, dataWeight, holeCount, rhs, solution[c]);
      }
      if (!solution[c].allFinite())
      {
        return false;
      }
    }
    for (int u = holeCount; u < m; ++u)
    {
      double squared = 0.0;
      for (std::size_t c = 0; c < channelCount; ++c)
      {
        const double r = solution[c][u] - observed[c][u];
        squared += r * r;
      }
      dataWeight[u] = 1.0 / (1.0 + squared / (options.BorderNoise * options.BorderNoise));
    }
  }
  return true;
}

bool FillAtFullResolution(const std::vector<std::size_t>& hole, std::vector<std::vector<float>*>& channels,
  const std::vector<std::uint8_t>& known, int width, int height, const BiharmonicFillOptions& options,
  std::vector<int>& freeOf, double rowScale = 1.0)
{
  const std::vector<std::size_t> free = FreePixels(hole, known, width, height, options.SoftBorderWidth, freeOf);
  const int m = static_cast<int>(free.size());
  const EnergyRows rows = BuildEnergyRows(free, known, freeOf, channels, options.Tension, rowScale, width, height);
  Eigen::SparseMatrix<double> energy(rows.Rows, m);
  energy.setFromTriplets(rows.Entries.begin(), rows.Entries.end());
  const Eigen::SparseMatrix<double> energyT = energy.transpose();
  Eigen::SparseMatrix<double> normal = energyT * energy;
  const std::size_t channelCount = channels.size();
  std::vector<Eigen::VectorXd> energyRhs(channelCount), observed(channelCount);
  for (std::size_t c = 0; c < channelCount; ++c)
  {
    Eigen::VectorXd fixed(rows.Rows);
    for (int r = 0; r < rows.Rows; ++r)
    {
      fixed[r] = rows.Fixed[static_cast<std::size_t>(r) * channelCount + c];
    }
    energyRhs[c] = energyT * fixed;
    observed[c].resize(m);
    for (int u = 0; u < m; ++u)
    {
      observed[c][u] = (*channels[c])[free[static_cast<std::size_t>(u)]];
    }
  }
  for (std::size_t k : free)
  {
    freeOf[k] = -1;
  }

  std::vector<Eigen::VectorXd> solution;
  if (!SolveRobust(std::move(normal), energyRhs, observed, static_cast<int>(hole.size()), options, solution))
  {
    return false;
  }
  const int holeCount = static_cast<int>(hole.size());
  for (std::size_t c = 0; c < channelCount; ++c)
  {
    for (int u = 0; u < holeCount; ++u)
    {
      (*channels[c])[hole[static_cast<std::size_t>(u)]] = static_cast<float>(solution[c][u]);
    }
  }
  return true;
}

// Each hole pixel's channels, bilinearly from the cells around it that have
// a value (cell (I, J)'s centre is pixel (x0 + 2I + 0.5, y0 + 2J + 0.5));
// its own cell, in the hole, always has one.
void InterpolateFromCells(const std::vector<std::size_t>& hole, int width, int x0, int y0, int cellWidth,
  int cellHeight, const std::vector<std::vector<float>>& cellValues, const std::vector<std::uint8_t>& hasValue,
  std::vector<std::vector<float>*>& channels)
{
  std::vector<double> sum(channels.size());
  for (std::size_t k : hole)
  {
    const int i = static_cast<int>(k % static_cast<std::size_t>(width)), j = static_cast<int>(k / static_cast<std::size_t>(width));
    const double cx = (i - x0 - 0.5) / 2.0, cy = (j - y0 - 0.5) / 2.0;
    const int I = static_cast<int>(std::floor(cx)), J = static_cast<int>(std::floor(cy));
    const double fx = cx - I, fy = cy - J;
    std::fill(sum.begin(), sum.end(), 0.0);
    double total = 0.0;
    for (int b = 0; b < 2; ++b)
    {
      for (int a = 0; a < 2; ++a)
      {
        const int ci = I + a, cj = J + b;
        const std::size_t c = static_cast<std::size_t>(cj) * cellWidth + ci;
        if (ci < 0 || cj < 0 || ci >= cellWidth || cj >= cellHeight || !hasValue[c])
        {
          continue;
        }
        const double weight = (a ? fx : 1.0 - fx) * (b ? fy : 1.0 - fy);
        total += weight;
        for (std::size_t channel = 0; channel < channels.size(); ++channel)
        {
          sum[channel] += weight * cellValues[channel][c];
        }
      }
    }
    for (std::size_t channel = 0; channel < channels.size() && total > 0.0; ++channel)
    {
      (*channels[channel])[k] = static_cast<float>(sum[channel] / total);
    }
  }
}

// The hole at half resolution: over the hole's bounding box, grown by the
// soft border and a block, each 2 x 2 block is a cell, in the hole where
// any of its pixels is, known (the mean of its pixels) where all of them
// are. The cells are filled for the surface of the same energy: with cells
// of h = 2 pixels a curvature row weighs h^2 = 4 times a pixel's against a
// membrane row (the tension x 4), and the cells are a quarter of the data
// (the energy rows x 1 / 4, their squares 1 / 16, against the data's 1 / 4).
// Each hole pixel takes the bilinear interpolation of the cells around it
// that have a value.
constexpr double HalfResolutionRowScale = 0.25;

bool FillAtHalfResolution(const std::vector<std::size_t>& hole, std::vector<std::vector<float>*>& channels,
  const std::vector<std::uint8_t>& known, int width, int height, const BiharmonicFillOptions& options)
{
  int lo[2] = { width, height }, hi[2] = { -1, -1 };
  for (std::size_t k : hole)
  {
    const int i = static_cast<int>(k % static_cast<std::size_t>(width)), j = static_cast<int>(k / static_cast<std::size_t>(width));
    lo[0] = std::min(lo[0], i);
    lo[1] = std::min(lo[1], j);
    hi[0] = std::max(hi[0], i);
    hi[1] = std::max(hi[1], j);
  }
  const int margin = options.SoftBorderWidth + 4;
  const int x0 = std::max(0, lo[0] - margin), y0 = std::max(0, lo[1] - margin);
  const int x1 = std::min(width - 1, hi[0] + margin), y1 = std::min(height - 1, hi[1] + margin);
  const int cellWidth = (x1 - x0) / 2 + 1, cellHeight = (y1 - y0) / 2 + 1;
  const std::size_t cells = static_cast<std::size_t>(cellWidth) * cellHeight;
  auto cellOf = [&](std::size_t k) {
    const int i = static_cast<int>(k % static_cast<std::size_t>(width)), j = static_cast<int>(k / static_cast<std::size_t>(width));
    return static_cast<std::size_t>((j - y0) / 2) * cellWidth + static_cast<std::size_t>((i - x0) / 2);
  };
  const std::size_t channelCount = channels.size();
  std::vector<std::vector<float>> coarse(channelCount, std::vector<float>(cells, 0.0f));
  std::vector<float> knownCount(cells, 0.0f), holeCount(cells, 0.0f);
  std::vector<std::uint8_t> inHole(cells, 0);
  // Hole cells start from the mean of their pixels' first guess.
  for (std::size_t k : hole)
  {
    const std::size_t c = cellOf(k);
    inHole[c] = 1;
    holeCount[c] += 1.0f;
    for (std::size_t channel = 0; channel < channelCount; ++channel)
    {
      coarse[channel][c] += (*channels[channel])[k];
    }
  }
  for (int j = y0; j <= y1; ++j)
  {
    for (int i = x0; i <= x1; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * width + i, c = cellOf(k);
      if (known[k] && !inHole[c])
      {
        knownCount[c] += 1.0f;
        for (std::size_t channel = 0; channel < channelCount; ++channel)
        {
          coarse[channel][c] += (*channels[channel])[k];
        }
      }
    }
  }
  // A cell is known only where all of its pixels are: the mean of a part
  // of a block lies off the block's centre (half a pixel is 0.4 mm of x at
  // 600 mm on a 640 x 480 camera).
  auto blockPixels = [&](std::size_t c) {
    const int I = static_cast<int>(c % static_cast<std::size_t>(cellWidth)), J = static_cast<int>(c / static_cast<std::size_t>(cellWidth));
    return (std::min(x1, x0 + 2 * I + 1) - (x0 + 2 * I) + 1) * (std::min(y1, y0 + 2 * J + 1) - (y0 + 2 * J) + 1);
  };
  std::vector<std::uint8_t> coarseKnown(cells, 0);
  std::vector<std::size_t> coarseHole;
  for (std::size_t c = 0; c < cells; ++c)
  {
    const float count = inHole[c] ? holeCount[c] : knownCount[c];
    if (count > 0.0f)
    {
      for (std::size_t channel = 0; channel < channelCount; ++channel)
      {
        coarse[channel][c] /= count;
      }
    }
    coarseKnown[c] = !inHole[c] && knownCount[c] >= static_cast<float>(blockPixels(c));
    if (inHole[c])
    {
      coarseHole.push_back(c);
    }
  }
  std::vector<std::vector<float>*> coarseChannels;
  for (auto& channel : coarse)
  {
    coarseChannels.push_back(&channel);
  }
  BiharmonicFillOptions half = options;
  half.Tension = 4.0 * options.Tension;
  half.SoftBorderWidth = (options.SoftBorderWidth + 1) / 2;
  std::vector<int> freeOf(cells, -1);
  if (!FillAtFullResolution(coarseHole, coarseChannels, coarseKnown, cellWidth, cellHeight, half, freeOf, HalfResolutionRowScale))
  {
    return false;
  }
  std::vector<std::uint8_t> hasValue(cells);
  for (std::size_t c = 0; c < cells; ++c)
  {
    hasValue[c] = inHole[c] || coarseKnown[c];
  }
  InterpolateFromCells(hole, width, x0, y0, cellWidth, cellHeight, coarse, hasValue, channels);
  return true;
}
} // namespace

bool FillHoleBiharmonic(const std::vector<std::size_t>& hole, std::vector<std::vector<float>*>& channels,
  const std::vector<std::uint8_t>& known, int width, int height, const BiharmonicFillOptions& options,
  std::vector<int>& freeOf)
{
  if (options.CoarseHoleSize > 0 && static_cast<long>(hole.size()) >= options.CoarseHoleSize)
  {
    return FillAtHalfResolution(hole, channels, known, width, height, options);
  }
  return FillAtFullResolution(hole, channels, known, width, height, options, freeOf);
}
} // namespace articulate
