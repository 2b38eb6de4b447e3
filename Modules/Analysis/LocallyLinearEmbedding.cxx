#include "LocallyLinearEmbedding.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <Spectra/SymEigsShiftSolver.h>
#include <flann/flann.hpp>

#include <vtkSMPTools.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace articulate
{
namespace lle
{
namespace
{
using SparseMatrix = Eigen::SparseMatrix<double>;

/// (M - sigma I)^-1 x for Spectra, by CHOLMOD's supernodal sparse Cholesky
/// factorization: M - sigma I is symmetric positive definite for sigma < 0
/// (M is positive semidefinite). Supernodal against Eigen's simplicial
/// LDL^T: 0.55 s against 1.5 s at 17,142 points, 14 s against 146 s at
/// 100,000 (BENCHMARKS.md, Analysis).
class CholeskyShiftSolve
{
public:
  using Scalar = double;
  explicit CholeskyShiftSolve(const SparseMatrix& m)
    : M(m)
  {
  }
  Eigen::Index rows() const { return this->M.rows(); }
  Eigen::Index cols() const { return this->M.cols(); }
  void set_shift(double sigma)
  {
    SparseMatrix identity(this->M.rows(), this->M.cols());
    identity.setIdentity();
    this->Solver.compute(this->M - sigma * identity);
    if (this->Solver.info() != Eigen::Success)
    {
      throw std::runtime_error("the sparse factorization of M - sigma I failed");
    }
  }
  void perform_op(const double* in, double* out) const
  {
    Eigen::Map<const Eigen::VectorXd> x(in, this->M.rows());
    Eigen::Map<Eigen::VectorXd> y(out, this->M.rows());
    y.noalias() = this->Solver.solve(x);
  }

private:
  const SparseMatrix& M;
  Eigen::CholmodSupernodalLLT<SparseMatrix> Solver;
};

void Report(const Progress& progress, double value, const char* stage)
{
  if (progress && !progress(value, stage))
  {
    throw std::runtime_error("cancelled");
  }
}

void CheckFinite(const Eigen::MatrixXd& points, const char* what)
{
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    if (!points.row(i).allFinite())
    {
      std::ostringstream message;
      message << what << " row " << i + 1 << " holds a value that is not a finite number";
      throw std::invalid_argument(message.str());
    }
  }
}

/// Every point's neighbourhood, of any size (the k nearest, possibly made
/// symmetric and joined across parts).
using Neighborhoods = std::vector<std::vector<int>>;

Neighborhoods NearestOnly(const Eigen::MatrixXi& neighbours)
{
  Neighborhoods hoods(static_cast<std::size_t>(neighbours.rows()));
  for (Eigen::Index i = 0; i < neighbours.rows(); ++i)
  {
    for (Eigen::Index j = 0; j < neighbours.cols(); ++j)
    {
      hoods[static_cast<std::size_t>(i)].push_back(neighbours(i, j));
    }
  }
  return hoods;
}

/// j in i's neighbourhood when j is in i's or i in j's.
void Symmetrize(Neighborhoods& hoods)
{
  const Neighborhoods directed = hoods;
  for (std::size_t i = 0; i < directed.size(); ++i)
  {
    for (const int j : directed[i])
    {
      hoods[static_cast<std::size_t>(j)].push_back(static_cast<int>(i));
    }
  }
  for (std::vector<int>& hood : hoods)
  {
    std::sort(hood.begin(), hood.end());
    hood.erase(std::unique(hood.begin(), hood.end()), hood.end());
  }
}

/// Each point's connected part of the (undirected) neighbour graph, by
/// union-find; `parts` is their number. Labels are 0 .. parts - 1.
std::vector<int> PartLabels(const Neighborhoods& hoods, int& parts)
{
  std::vector<int> parent(hoods.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int i) {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  for (std::size_t i = 0; i < hoods.size(); ++i)
  {
    for (const int j : hoods[i])
    {
      const int a = find(static_cast<int>(i));
      const int b = find(j);
      if (a != b)
      {
        parent[a] = b;
      }
    }
  }
  std::vector<int> label(parent.size(), -1), labels(parent.size());
  parts = 0;
  for (std::size_t i = 0; i < parent.size(); ++i)
  {
    int& root = label[static_cast<std::size_t>(find(static_cast<int>(i)))];
    if (root < 0)
    {
      root = parts++;
    }
    labels[i] = root;
  }
  return labels;
}

/// Joins the graph's parts: each part but the largest is given an edge, both
/// ways, between its point and the point outside it that are closest to
/// each other (FLANN), until one part is left. Returns the edges added.
int JoinParts(const Eigen::MatrixXd& points, Neighborhoods& hoods)
{
  int edges = 0;
  for (;;)
  {
    int parts = 0;
    const std::vector<int> part = PartLabels(hoods, parts);
    if (parts < 2)
    {
      return edges;
    }
    std::vector<Eigen::Index> size(static_cast<std::size_t>(parts), 0);
    for (const int p : part)
    {
      ++size[static_cast<std::size_t>(p)];
    }
    const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<std::pair<int, int>> joins;
    for (int p = 0; p < parts; ++p)
    {
      if (p == largest)
      {
        continue;
      }
      std::vector<int> inside, outside;
      for (std::size_t i = 0; i < part.size(); ++i)
      {
        (part[i] == p ? inside : outside).push_back(static_cast<int>(i));
      }
      RowMatrix in(static_cast<Eigen::Index>(inside.size()), points.cols());
      RowMatrix out(static_cast<Eigen::Index>(outside.size()), points.cols());
      for (std::size_t i = 0; i < inside.size(); ++i)
      {
        in.row(static_cast<Eigen::Index>(i)) = points.row(inside[i]);
      }
      for (std::size_t i = 0; i < outside.size(); ++i)
      {
        out.row(static_cast<Eigen::Index>(i)) = points.row(outside[i]);
      }
      const Eigen::MatrixXi nearest = NearestNeighbors(out, in, 1, false);
      Eigen::Index best = 0;
      double bestDistance = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < in.rows(); ++i)
      {
        const double distance = (in.row(i) - out.row(nearest(i, 0))).squaredNorm();
        if (distance < bestDistance)
        {
          bestDistance = distance;
          best = i;
        }
      }
      joins.emplace_back(inside[static_cast<std::size_t>(best)], outside[static_cast<std::size_t>(nearest(best, 0))]);
    }
    for (const auto& [a, b] : joins)
    {
      hoods[static_cast<std::size_t>(a)].push_back(b);
      hoods[static_cast<std::size_t>(b)].push_back(a);
      ++edges;
    }
  }
}

/// The closed classes of the directed graph i -> each of its neighbours:
/// strongly connected components (Tarjan's algorithm, without recursion: a
/// corpus has 10^4-10^5 points) with no edge leaving them.
int CountClosedClasses(const Neighborhoods& hoods)
{
  const std::size_t m = hoods.size();
  std::vector<int> order(m, -1), low(m), component(m, -1);
  std::vector<int> stack;
  std::vector<std::pair<int, std::size_t>> calls; // (point, its next edge)
  int visited = 0, components = 0;
  auto open = [&](int v) {
    order[v] = low[v] = visited++;
    stack.push_back(v);
    calls.emplace_back(v, 0);
  };
  for (std::size_t start = 0; start < m; ++start)
  {
    if (order[start] >= 0)
    {
      continue;
    }
    open(static_cast<int>(start));
    while (!calls.empty())
    {
      const int v = calls.back().first;
      if (calls.back().second < hoods[static_cast<std::size_t>(v)].size())
      {
        const int w = hoods[static_cast<std::size_t>(v)][calls.back().second++];
        if (order[w] < 0)
        {
          open(w);
        }
        else if (component[w] < 0) // still on the stack
        {
          low[v] = std::min(low[v], order[w]);
        }
        continue;
      }
      calls.pop_back();
      if (low[v] == order[v])
      {
        int w = -1;
        do
        {
          w = stack.back();
          stack.pop_back();
          component[w] = components;
        } while (w != v);
        ++components;
      }
      if (!calls.empty())
      {
        low[calls.back().first] = std::min(low[calls.back().first], low[v]);
      }
    }
  }
  std::vector<char> leaves(static_cast<std::size_t>(components), 0);
  for (std::size_t i = 0; i < m; ++i)
  {
    for (const int j : hoods[i])
    {
      if (component[i] != component[j])
      {
        leaves[static_cast<std::size_t>(component[i])] = 1;
      }
    }
  }
  return static_cast<int>(std::count(leaves.begin(), leaves.end(), 0));
}

/// Rows of W (Eq. 6.3) for every point over its neighbourhood, as I - W.
SparseMatrix ImageMinusWeights(
  const Eigen::MatrixXd& points, const Neighborhoods& hoods, double regularization, long& coincident)
{
  const Eigen::Index m = points.rows();
  std::vector<Eigen::VectorXd> weights(static_cast<std::size_t>(m));
  std::vector<char> allCoincide(static_cast<std::size_t>(m), 0);
  vtkSMPTools::For(0, m, [&](Eigen::Index begin, Eigen::Index end) {
    for (Eigen::Index i = begin; i < end; ++i)
    {
      const std::vector<int>& hood = hoods[static_cast<std::size_t>(i)];
      Eigen::MatrixXd local(static_cast<Eigen::Index>(hood.size()), points.cols());
      for (std::size_t j = 0; j < hood.size(); ++j)
      {
        local.row(static_cast<Eigen::Index>(j)) = points.row(hood[j]);
      }
      allCoincide[static_cast<std::size_t>(i)] = ((local.rowwise() - points.row(i)).squaredNorm() == 0.0);
      weights[static_cast<std::size_t>(i)] = ReconstructionWeights(points.row(i), local, regularization);
    }
  });
  coincident = std::count(allCoincide.begin(), allCoincide.end(), 1);
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const std::vector<int>& hood = hoods[static_cast<std::size_t>(i)];
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
    for (std::size_t j = 0; j < hood.size(); ++j)
    {
      entries.emplace_back(static_cast<int>(i), hood[j], -weights[static_cast<std::size_t>(i)](static_cast<Eigen::Index>(j)));
    }
  }
  SparseMatrix imw(m, m);
  imw.setFromTriplets(entries.begin(), entries.end());
  return imw;
}

void SolveDense(const SparseMatrix& M, int d, Embedding& result)
{
  const Eigen::MatrixXd dense(M);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dense);
  if (eigen.info() != Eigen::Success)
  {
    throw std::runtime_error("the dense eigendecomposition of M did not converge");
  }
  // Ascending: column 0 is the constant vector.
  result.DroppedEigenvalue = eigen.eigenvalues()(0);
  result.Eigenvalues = eigen.eigenvalues().segment(1, d);
  result.Coordinates = eigen.eigenvectors().middleCols(1, d);
  result.Solver = "dense";
}

void SolveShiftInvert(const SparseMatrix& M, const Parameters& parameters, Embedding& result)
{
  const int d = parameters.Dimensions;
  const Eigen::Index m = M.rows();
  const double sigma = -parameters.ShiftScale * M.diagonal().sum() / static_cast<double>(m);
  CholeskyShiftSolve op(M);
  const Eigen::Index nev = d + 1;
  const Eigen::Index ncv = std::min<Eigen::Index>(m, std::max<Eigen::Index>(2 * nev + 1, 20));
  Spectra::SymEigsShiftSolver<CholeskyShiftSolve> eigs(op, nev, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, parameters.MaximumIterations, parameters.Tolerance,
    Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful)
  {
    std::ostringstream message;
    message << "the shift-invert eigensolver did not converge in " << parameters.MaximumIterations
            << " iterations (try the dense solver)";
    throw std::runtime_error(message.str());
  }
  const Eigen::VectorXd values = eigs.eigenvalues();
  const Eigen::MatrixXd vectors = eigs.eigenvectors();
  result.DroppedEigenvalue = values(0);
  result.Eigenvalues = values.segment(1, d);
  result.Coordinates = vectors.middleCols(1, d);
  result.Solver = "shift-invert";
}
} // namespace

Eigen::MatrixXi NearestNeighbors(const RowMatrix& reference, const RowMatrix& queries, int k, bool excludeSelf)
{
  if (k < 1 || reference.rows() < k + (excludeSelf ? 1 : 0))
  {
    throw std::invalid_argument("too few points for the neighbours asked for");
  }
  const int asked = k + (excludeSelf ? 1 : 0);
  // FLANN's matrices take non-const pointers; the index only reads them.
  flann::Matrix<double> data(const_cast<double*>(reference.data()), static_cast<std::size_t>(reference.rows()),
    static_cast<std::size_t>(reference.cols()));
  flann::Matrix<double> query(const_cast<double*>(queries.data()), static_cast<std::size_t>(queries.rows()),
    static_cast<std::size_t>(queries.cols()));
  flann::Index<flann::L2<double>> index(data, flann::KDTreeSingleIndexParams());
  index.buildIndex();
  std::vector<int> found(static_cast<std::size_t>(queries.rows()) * static_cast<std::size_t>(asked));
  std::vector<double> distances(found.size());
  flann::Matrix<int> foundMatrix(found.data(), static_cast<std::size_t>(queries.rows()), asked);
  flann::Matrix<double> distanceMatrix(distances.data(), static_cast<std::size_t>(queries.rows()), asked);
  flann::SearchParams search(flann::FLANN_CHECKS_UNLIMITED); // exact
  search.sorted = true;
  index.knnSearch(query, foundMatrix, distanceMatrix, static_cast<std::size_t>(asked), search);

  Eigen::MatrixXi neighbours(queries.rows(), k);
  for (Eigen::Index i = 0; i < queries.rows(); ++i)
  {
    int column = 0;
    for (int j = 0; j < asked && column < k; ++j)
    {
      const int candidate = found[static_cast<std::size_t>(i * asked + j)];
      if (excludeSelf && candidate == static_cast<int>(i))
      {
        continue;
      }
      neighbours(i, column++) = candidate;
    }
  }
  return neighbours;
}

Eigen::VectorXd ReconstructionWeights(
  const Eigen::RowVectorXd& x, const Eigen::MatrixXd& neighbours, double regularization)
{
  const Eigen::Index k = neighbours.rows();
  const Eigen::MatrixXd z = neighbours.rowwise() - x;
  Eigen::MatrixXd gram = z * z.transpose();
  const double trace = gram.trace();
  gram.diagonal().array() += trace > 0.0 ? regularization * trace : regularization;
  Eigen::VectorXd w = gram.ldlt().solve(Eigen::VectorXd::Ones(k));
  const double sum = w.sum();
  if (!(std::abs(sum) > 0.0) || !w.allFinite())
  {
    return Eigen::VectorXd::Constant(k, 1.0 / static_cast<double>(k));
  }
  return w / sum;
}

void CheckParameters(const Parameters& parameters, Eigen::Index m)
{
  const int k = parameters.Neighbors;
  const int d = parameters.Dimensions;
  std::ostringstream reason;
  if (k < 1 || d < 1)
  {
    reason << "LLE needs at least 1 neighbour and 1 dimension (got k = " << k << ", d = " << d << ")";
  }
  else if (d > k)
  {
    reason << "d = " << d << " dimensions need at least as many neighbours (k = " << k
           << "): patches of k neighbours span at most k - 1 dimensions (thesis 6.3)";
  }
  else if (m >= 0 && m < k + 1)
  {
    reason << "LLE with k = " << k << " neighbours needs at least " << k + 1 << " points, got " << m;
  }
  else if (m >= 0 && m < d + 2)
  {
    reason << "an embedding of " << d << " dimensions needs at least " << d + 2 << " points, got " << m;
  }
  if (!reason.str().empty())
  {
    throw std::invalid_argument(reason.str());
  }
}

Embedding Embed(const Eigen::MatrixXd& points, const Parameters& parameters, const Progress& progress)
{
  const int k = parameters.Neighbors;
  const int d = parameters.Dimensions;
  const Eigen::Index m = points.rows();
  CheckParameters(parameters, m);
  if (points.cols() < 1)
  {
    throw std::invalid_argument("the points have no coordinates");
  }
  CheckFinite(points, "point");

  Embedding result;
  Report(progress, 0.0, "neighbours");
  const RowMatrix rows = points;
  result.Neighbors = NearestNeighbors(rows, rows, k, true);

  // One connected part with one closed class (see the header): the parts
  // joined at their closest points, then made symmetric where the k
  // nearest (and the joins) leave several closed classes. The Nearest rule
  // is standard LLE, neither joined nor symmetric.
  Neighborhoods hoods = NearestOnly(result.Neighbors);
  PartLabels(hoods, result.NeighborGraphComponents);
  if (parameters.Neighborhood != NeighborhoodRule::Nearest)
  {
    result.JoiningEdges = JoinParts(points, hoods);
  }
  result.ClosedNeighborClasses = CountClosedClasses(hoods);
  result.SymmetricNeighborhoods = parameters.Neighborhood == NeighborhoodRule::Symmetric ||
    (parameters.Neighborhood == NeighborhoodRule::Automatic && result.ClosedNeighborClasses > 1);
  if (result.SymmetricNeighborhoods)
  {
    Symmetrize(hoods);
  }
  Report(progress, 0.2, "weights");
  const SparseMatrix imw = ImageMinusWeights(points, hoods, parameters.Regularization, result.CoincidentPoints);
  const SparseMatrix M = SparseMatrix(imw.transpose()) * imw;
  Report(progress, 0.3, "eigenvectors");
  const bool dense = parameters.Solver == EigenSolver::Dense ||
    (parameters.Solver == EigenSolver::Automatic && m <= parameters.DenseLimit);
  if (dense)
  {
    SolveDense(M, d, result);
  }
  else
  {
    SolveShiftInvert(M, parameters, result);
  }
  Report(progress, 1.0, "done");
  return result;
}

std::string DescribeNeighborGraph(const Embedding& embedding)
{
  std::ostringstream note;
  if (embedding.NeighborGraphComponents > 1)
  {
    note << "the neighbour graph has " << embedding.NeighborGraphComponents << " separate parts, joined at "
         << embedding.JoiningEdges << " pairs of closest points (more neighbours join them)";
  }
  if (embedding.SymmetricNeighborhoods && embedding.ClosedNeighborClasses > 1)
  {
    note << (note.tellp() > 0 ? "; " : "") << "the k nearest neighbours form " << embedding.ClosedNeighborClasses
         << " closed classes (groups of points each other's nearest, as held poses are), so the neighbourhoods were made symmetric";
  }
  return note.str();
}

Eigen::MatrixXd PlaceOutOfSample(const Eigen::MatrixXd& embedded, const Eigen::MatrixXd& coordinates,
  const Eigen::MatrixXd& others, const Parameters& parameters)
{
  if (others.rows() == 0)
  {
    return Eigen::MatrixXd(0, coordinates.cols());
  }
  if (others.cols() != embedded.cols() || coordinates.rows() != embedded.rows())
  {
    throw std::invalid_argument("the points to place do not match the embedded points");
  }
  CheckFinite(others, "point to place");
  const int k = std::min<int>(parameters.Neighbors, static_cast<int>(embedded.rows()));
  const RowMatrix reference = embedded;
  const RowMatrix queries = others;
  const Eigen::MatrixXi neighbours = NearestNeighbors(reference, queries, k, false);
  Eigen::MatrixXd placed(others.rows(), coordinates.cols());
  vtkSMPTools::For(0, others.rows(), [&](Eigen::Index begin, Eigen::Index end) {
    Eigen::MatrixXd local(k, embedded.cols());
    for (Eigen::Index i = begin; i < end; ++i)
    {
      for (int j = 0; j < k; ++j)
      {
        local.row(j) = embedded.row(neighbours(i, j));
      }
      const Eigen::VectorXd w = ReconstructionWeights(others.row(i), local, parameters.Regularization);
      placed.row(i).setZero();
      for (int j = 0; j < k; ++j)
      {
        placed.row(i) += w(j) * coordinates.row(neighbours(i, j));
      }
    }
  });
  return placed;
}
} // namespace lle
} // namespace articulate
