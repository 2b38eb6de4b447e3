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
  const std::vector<int>& freeOf, const std::vector<std::vector<float>*>& channels, double tensionWeight, int width,
  int height)
{
  auto available = [&](std::size_t k) { return freeOf[k] >= 0 || known[k]; };
  EnergyRows rows;
  rows.Entries.reserve(free.size() * 12);
  const double tension = std::sqrt(tensionWeight);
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
      const double weights[5] = { 4, -1, -1, -1, -1 };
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
} // namespace

bool FillHoleBiharmonic(const std::vector<std::size_t>& hole, std::vector<std::vector<float>*>& channels,
  const std::vector<std::uint8_t>& known, int width, int height, const BiharmonicFillOptions& options,
  std::vector<int>& freeOf)
{
  const std::vector<std::size_t> free = FreePixels(hole, known, width, height, options.SoftBorderWidth, freeOf);
  const int m = static_cast<int>(free.size());
  const EnergyRows rows = BuildEnergyRows(free, known, freeOf, channels, options.Tension, width, height);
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
} // namespace articulate
