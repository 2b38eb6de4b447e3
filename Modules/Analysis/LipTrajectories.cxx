#include "LipTrajectories.h"

#include "WeightedPCA.h"

#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace lips
{
namespace
{
/// A vertex belongs to the region where its weight is at least this share of
/// the largest weight (the region's falloff is left out).
constexpr double RegionShare = 0.5;
} // namespace

std::vector<Eigen::Index> SelectLipVertices(const WeightedPCABasis& basis, int count)
{
  const Eigen::Index n = basis.VertexWeights.size();
  const double largest = n ? basis.VertexWeights.maxCoeff() : 0.0;
  std::vector<Eigen::Index> region;
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (largest > 0.0 && basis.VertexWeights(v) >= RegionShare * largest)
    {
      region.push_back(v);
    }
  }
  if (count < 1 || static_cast<int>(region.size()) < count)
  {
    std::ostringstream message;
    message << "the model's region has " << region.size() << " vertices, " << count << " lip vertices were asked for";
    throw std::invalid_argument(message.str());
  }
  const Eigen::Index K = basis.GetNumberOfComponents();
  // Motion of every region vertex: its three rows of the components, each
  // component scaled by its standard deviation.
  Eigen::MatrixXd motion(3 * static_cast<Eigen::Index>(region.size()), K);
  const Eigen::RowVectorXd deviation = basis.Variances.head(K).cwiseMax(0.0).cwiseSqrt().transpose();
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      motion.row(3 * static_cast<Eigen::Index>(r) + c) =
        basis.Components.row(3 * region[r] + c).cwiseProduct(deviation);
    }
  }
  std::vector<Eigen::Index> chosen;
  std::vector<char> taken(region.size(), 0);
  for (int pick = 0; pick < count; ++pick)
  {
    std::size_t best = 0;
    double bestEnergy = -1.0;
    for (std::size_t r = 0; r < region.size(); ++r)
    {
      const double energy = motion.middleRows(3 * static_cast<Eigen::Index>(r), 3).squaredNorm();
      if (!taken[r] && energy > bestEnergy)
      {
        bestEnergy = energy;
        best = r;
      }
    }
    taken[best] = 1;
    chosen.push_back(region[best]);
    // Project the chosen vertex's motion out of every vertex's.
    const Eigen::MatrixXd block = motion.middleRows(3 * static_cast<Eigen::Index>(best), 3).transpose(); // K x 3
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(block);
    const Eigen::Index rank = std::min<Eigen::Index>(3, K);
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(K, rank);
    motion -= (motion * q) * q.transpose();
  }
  return chosen;
}

Eigen::MatrixXd LipVectors(
  const WeightedPCABasis& basis, const std::vector<Eigen::Index>& vertices, const Eigen::MatrixXd& coefficients)
{
  const Eigen::Index K = coefficients.cols();
  if (K > basis.GetNumberOfComponents())
  {
    throw std::invalid_argument("the coefficient table has more coefficients than the model has components");
  }
  const Eigen::Index V = static_cast<Eigen::Index>(vertices.size());
  Eigen::MatrixXd rows(3 * V, K);
  Eigen::VectorXd mean(3 * V);
  for (Eigen::Index v = 0; v < V; ++v)
  {
    const Eigen::Index vertex = vertices[static_cast<std::size_t>(v)];
    if (vertex < 0 || 3 * vertex + 2 >= basis.Mean.size())
    {
      std::ostringstream message;
      message << "lip vertex " << vertex << " is not a vertex of the model (" << basis.Mean.size() / 3 << ")";
      throw std::invalid_argument(message.str());
    }
    for (int c = 0; c < 3; ++c)
    {
      rows.row(3 * v + c) = basis.Components.block(3 * vertex + c, 0, 1, K);
      mean(3 * v + c) = basis.Mean(3 * vertex + c);
    }
  }
  // Eq. 8.15 at the lip vertices: s = mean + sum_k a_k u_k.
  Eigen::MatrixXd vectors = coefficients * rows.transpose();
  vectors.rowwise() += mean.transpose();
  return vectors;
}

DenoisedLips Denoise(const Eigen::MatrixXd& vectors, int dimensions)
{
  if (vectors.rows() < 2)
  {
    throw std::invalid_argument("denoising the lip trajectories needs at least 2 frames");
  }
  if (dimensions < 1 || dimensions > vectors.cols())
  {
    std::ostringstream message;
    message << "the lip vectors have " << vectors.cols() << " coordinates, " << dimensions << " dimensions were asked for";
    throw std::invalid_argument(message.str());
  }
  const Eigen::MatrixXd centred = vectors.rowwise() - vectors.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
    centred.transpose() * centred / static_cast<double>(vectors.rows()));
  DenoisedLips result;
  result.Variances = eigen.eigenvalues().reverse().cwiseMax(0.0);
  const Eigen::MatrixXd leading = eigen.eigenvectors().rightCols(dimensions).rowwise().reverse();
  result.Scores = centred * leading;
  const double total = result.Variances.sum();
  result.KeptShare = total > 0.0 ? result.Variances.head(dimensions).sum() / total : 1.0;
  return result;
}
} // namespace lips
} // namespace articulate
