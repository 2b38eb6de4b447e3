#include "TrajectorySubspace.h"

#include <Eigen/Dense>

#include <stdexcept>
#include <string>

namespace articulate
{
namespace
{
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The R leading eigenvectors (T x R) of M M^T, and the share of the trace they hold.
Eigen::MatrixXf LeadingBases(const RowMatrix& m, int rank, double& share)
{
  Eigen::MatrixXf gramFloat = Eigen::MatrixXf::Zero(m.rows(), m.rows());
  gramFloat.selfadjointView<Eigen::Lower>().rankUpdate(m);
  const Eigen::MatrixXd gram = gramFloat.selfadjointView<Eigen::Lower>().toDenseMatrix().cast<double>();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  const double trace = eigen.eigenvalues().sum();
  share = trace > 0 ? eigen.eigenvalues().tail(rank).sum() / trace : 1.0;
  return eigen.eigenvectors().rightCols(rank).cast<float>();
}
} // namespace

double ProjectOntoTrajectorySubspace(std::vector<FlowField>& flows, const TrajectorySubspaceOptions& options)
{
  const Eigen::Index frames = static_cast<Eigen::Index>(flows.size());
  if (options.Rank <= 0 || frames == 0)
  {
    return 1.0;
  }
  const std::size_t cells = flows[0].U.size();
  for (const FlowField& f : flows)
  {
    if (f.U.size() != cells || f.V.size() != cells)
    {
      throw std::runtime_error("trajectory subspace: the flows differ in size (" + std::to_string(f.U.size()) + " and " +
        std::to_string(cells) + " cells)");
    }
  }
  const int rank = static_cast<int>(std::min<Eigen::Index>(options.Rank, frames));
  // The flows as rows: U of every cell, then V.
  RowMatrix m(frames, static_cast<Eigen::Index>(2 * cells));
  for (Eigen::Index t = 0; t < frames; ++t)
  {
    const FlowField& f = flows[static_cast<std::size_t>(t)];
    std::copy(f.U.begin(), f.U.end(), m.row(t).data());
    std::copy(f.V.begin(), f.V.end(), m.row(t).data() + cells);
  }
  double share = 1.0;
  Eigen::MatrixXf q = LeadingBases(m, rank, share);
  // EM: the cells a frame found unreliable take the subspace's value, then the bases again.
  for (int round = 0; round < options.FillIterations; ++round)
  {
    const RowMatrix coefficients = q.transpose() * m; // R x 2N, L of Eq. 2
    for (Eigen::Index t = 0; t < frames; ++t)
    {
      const FlowField& f = flows[static_cast<std::size_t>(t)];
      if (f.Reliable.size() != cells)
      {
        continue;
      }
      const Eigen::RowVectorXf fitted = q.row(t) * coefficients;
      for (std::size_t c = 0; c < cells; ++c)
      {
        if (!f.Reliable[c])
        {
          m(t, static_cast<Eigen::Index>(c)) = fitted(static_cast<Eigen::Index>(c));
          m(t, static_cast<Eigen::Index>(c + cells)) = fitted(static_cast<Eigen::Index>(c + cells));
        }
      }
    }
    q = LeadingBases(m, rank, share);
  }
  const RowMatrix coefficients = q.transpose() * m;
  for (Eigen::Index t = 0; t < frames; ++t)
  {
    FlowField& f = flows[static_cast<std::size_t>(t)];
    const Eigen::RowVectorXf fitted = q.row(t) * coefficients;
    std::copy(fitted.data(), fitted.data() + cells, f.U.begin());
    std::copy(fitted.data() + cells, fitted.data() + 2 * cells, f.V.begin());
  }
  return share;
}
} // namespace articulate
