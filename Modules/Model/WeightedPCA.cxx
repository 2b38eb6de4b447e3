#include "WeightedPCA.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace articulate
{
namespace
{
// Vectors read and multiplied together in the second pass (Eq. 8.13): one
// product of a block instead of a rank-1 update of the whole basis per frame.
constexpr Eigen::Index ReadBlock = 256;

// C = A B with the rows of A (and C) shared among vtkSMPTools threads: Eigen
// alone multiplies on one core.
void ParallelProduct(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c)
{
  c.resize(a.rows(), b.cols());
  vtkSMPTools::For(0, a.rows(), 512, [&](Eigen::Index begin, Eigen::Index end) {
    c.middleRows(begin, end - begin).noalias() = a.middleRows(begin, end - begin) * b;
  });
}

// C = A^T B with the columns of A shared among threads (the rows of C).
void ParallelTransposeProduct(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd& c)
{
  c.resize(a.cols(), b.cols());
  vtkSMPTools::For(0, a.cols(), 64, [&](Eigen::Index begin, Eigen::Index end) {
    c.middleRows(begin, end - begin).noalias() = a.middleCols(begin, end - begin).transpose() * b;
  });
}

Eigen::MatrixXd Orthonormalized(const Eigen::MatrixXd& y)
{
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(y);
  return qr.householderQ() * Eigen::MatrixXd::Identity(y.rows(), y.cols());
}

void Report(const WeightedPCAOptions& options, double fraction)
{
  if (options.Progress)
  {
    options.Progress(std::min(1.0, std::max(0.0, fraction)));
  }
}

// The top `l` singular triplets of the centred reduced matrix.
struct ReducedSVD
{
  Eigen::MatrixXd U; // d~ x l
  Eigen::VectorXd W; // l
  Eigen::MatrixXd V; // m x l
};

// The rows of a (rows x columns) matrix that this rank holds, gathered in
// rank order into the whole (all rows x columns) matrix on every rank.
Eigen::MatrixXd GatherRows(RankCommunicator& ranks, const Eigen::MatrixXd& local)
{
  const Eigen::MatrixXd transposed = local.transpose(); // columns x rows: each row contiguous
  const std::vector<double> all =
    ranks.GatherAll(std::vector<double>(transposed.data(), transposed.data() + transposed.size()));
  const Eigen::Index rows = static_cast<Eigen::Index>(all.size()) / std::max<Eigen::Index>(1, local.cols());
  return Eigen::Map<const Eigen::MatrixXd>(all.data(), local.cols(), rows).transpose();
}

// The top `l` singular triplets of the centred reduced matrix, `x` holding
// this rank's columns from column `offset` of the whole (m columns in all);
// V comes back with this rank's rows only.
ReducedSVD GramSVD(RankCommunicator& ranks, const Eigen::MatrixXd& x, Eigen::Index l, Eigen::Index offset)
{
  // The Gram matrix needs every pair of columns: the reduced vectors are
  // gathered (the exact path is for corpora of at most a few thousand frames).
  const Eigen::MatrixXd whole = ranks.GetSize() > 1 ? GatherRows(ranks, x.transpose()).transpose() : Eigen::MatrixXd();
  const Eigen::MatrixXd& all = ranks.GetSize() > 1 ? whole : x;
  Eigen::MatrixXd gram;
  ParallelTransposeProduct(all, all, gram);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  if (eigen.info() != Eigen::Success)
  {
    throw std::runtime_error("the eigendecomposition of the Gram matrix did not converge");
  }
  const Eigen::Index m = all.cols();
  ReducedSVD r;
  r.W.resize(l);
  Eigen::MatrixXd v(m, l);
  for (Eigen::Index k = 0; k < l; ++k)
  {
    // Eigenvalues come in increasing order; the largest first here.
    r.W(k) = std::sqrt(std::max(0.0, eigen.eigenvalues()(m - 1 - k)));
    v.col(k) = eigen.eigenvectors().col(m - 1 - k);
  }
  ParallelProduct(all, v, r.U);
  for (Eigen::Index k = 0; k < l; ++k)
  {
    r.U.col(k) /= r.W(k) > 0 ? r.W(k) : 1.0;
  }
  r.V = v.middleRows(offset, x.cols());
  return r;
}

// The centred reduced matrix X~ (this rank's columns) held in memory: its
// products with a sketch, shared among threads.
class HeldReducedMatrix
{
public:
  explicit HeldReducedMatrix(const Eigen::MatrixXd& x)
    : X(x)
  {
  }
  Eigen::Index GetNumberOfRows() const { return this->X.rows(); }
  Eigen::Index GetNumberOfColumns() const { return this->X.cols(); }
  /// y = X~ b, b holding one row per column of X~.
  void Times(const Eigen::MatrixXd& b, Eigen::MatrixXd& y) { ParallelProduct(this->X, b, y); }
  /// z = X~^T q.
  void TransposeTimes(const Eigen::MatrixXd& q, Eigen::MatrixXd& z) { ParallelTransposeProduct(this->X, q, z); }

private:
  const Eigen::MatrixXd& X;
};

// X~ read again from the source on every product, ReadBlock vectors at a
// time: memory of one block whatever the number of frames. It also sums the
// squares of X~'s entries over each pass (the region's variance).
class StreamedReducedMatrix
{
public:
  StreamedReducedMatrix(ShapeVectorSource& source, const WeightedPCABasis& basis, const WeightedPCAOptions& options)
    : Source(source)
    , Basis(basis)
    , Options(options)
    , CentredMean(basis.Reduce(basis.Mean))
  {
  }
  Eigen::Index GetNumberOfRows() const { return this->CentredMean.size(); }
  Eigen::Index GetNumberOfColumns() { return this->Source.GetNumberOfVectors(); }
  void Times(const Eigen::MatrixXd& b, Eigen::MatrixXd& y)
  {
    y = Eigen::MatrixXd::Zero(this->GetNumberOfRows(), b.cols());
    Eigen::MatrixXd product;
    this->ForEachBlock([&](Eigen::Index first, const Eigen::MatrixXd& block) {
      ParallelProduct(block, b.middleRows(first, block.cols()), product);
      y += product;
    });
  }
  void TransposeTimes(const Eigen::MatrixXd& q, Eigen::MatrixXd& z)
  {
    z.resize(this->GetNumberOfColumns(), q.cols());
    Eigen::MatrixXd product;
    this->ForEachBlock([&](Eigen::Index first, const Eigen::MatrixXd& block) {
      ParallelTransposeProduct(block, q, product);
      z.middleRows(first, block.cols()) = product;
    });
  }
  /// The sum of squares of X~'s entries, over the last pass.
  double GetSquaredNorm() const { return this->SquaredNorm; }

private:
  template <typename Visit>
  void ForEachBlock(Visit visit)
  {
    const Eigen::Index columns = this->GetNumberOfColumns();
    const Eigen::Index dimension = this->Source.GetDimension();
    Eigen::VectorXd shape(dimension);
    Eigen::MatrixXd block;
    this->SquaredNorm = 0.0;
    for (Eigen::Index first = 0; first < columns; first += ReadBlock)
    {
      const Eigen::Index count = std::min(ReadBlock, columns - first);
      block.resize(this->GetNumberOfRows(), count);
      for (Eigen::Index j = 0; j < count; ++j)
      {
        this->Source.Read(first + j, shape);
        block.col(j) = this->Basis.Reduce(shape - this->Basis.Mean);
      }
      this->SquaredNorm += block.squaredNorm();
      visit(first, block);
      ++this->Blocks;
      const double passes = 2.0 * this->Options.PowerIterations + 2.0;
      const double blocksPerPass = std::ceil(static_cast<double>(columns) / ReadBlock);
      Report(this->Options, 0.1 + 0.45 * this->Blocks / (passes * std::max(1.0, blocksPerPass)));
    }
  }

  ShapeVectorSource& Source;
  const WeightedPCABasis& Basis;
  const WeightedPCAOptions& Options;
  Eigen::VectorXd CentredMean;
  double SquaredNorm = 0.0;
  long Blocks = 0;
};

// Halko, Martinsson and Tropp's Algorithm 4.4 on X~ (m columns in all, this
// rank's from column `offset`), through its products alone.
template <typename ReducedMatrix>
ReducedSVD RandomizedSVD(
  RankCommunicator& ranks, ReducedMatrix& x, Eigen::Index l, Eigen::Index m, Eigen::Index offset,
  const WeightedPCAOptions& options)
{
  const Eigen::Index k = std::min<Eigen::Index>(std::min(m, x.GetNumberOfRows()), l + std::max(0, options.Oversampling));
  const Eigen::Index columns = x.GetNumberOfColumns();
  // The whole sketch from the seed on every rank, each taking its own rows:
  // the same sketch as one process's.
  std::mt19937_64 random(options.Seed);
  std::normal_distribution<double> gaussian;
  Eigen::MatrixXd omega(m, k);
  for (Eigen::Index j = 0; j < omega.size(); ++j)
  {
    omega.data()[j] = gaussian(random);
  }
  Eigen::MatrixXd y, z;
  x.Times(omega.middleRows(offset, columns), y);
  ranks.SumAll(y.data(), static_cast<std::size_t>(y.size()));
  Eigen::MatrixXd q = Orthonormalized(y);
  for (int i = 0; i < options.PowerIterations; ++i)
  {
    // Re-orthonormalized at each half step (Halko et al. Algorithm 4.4): the
    // powers of X~ X~^T would otherwise lose the smaller directions to rounding.
    x.TransposeTimes(q, z);
    z = Orthonormalized(ranks.GetSize() > 1 ? GatherRows(ranks, z) : z);
    x.Times(z.middleRows(offset, columns), y);
    ranks.SumAll(y.data(), static_cast<std::size_t>(y.size()));
    q = Orthonormalized(y);
  }
  Eigen::MatrixXd bt; // B^T = X~^T Q, m x k
  x.TransposeTimes(q, bt);
  if (ranks.GetSize() > 1)
  {
    bt = GatherRows(ranks, bt);
  }
  Eigen::BDCSVD<Eigen::MatrixXd> svd(bt, Eigen::ComputeThinU | Eigen::ComputeThinV);
  ReducedSVD r;
  r.W = svd.singularValues().head(l);
  r.V = svd.matrixU().leftCols(l).middleRows(offset, columns);
  r.U = q * svd.matrixV().leftCols(l);
  return r;
}
} // namespace

RankShare ShareOf(RankCommunicator& ranks, Eigen::Index local)
{
  const std::vector<double> counts = ranks.GatherAll({ static_cast<double>(local) });
  RankShare share;
  for (int r = 0; r < static_cast<int>(counts.size()); ++r)
  {
    share.Offset += r < ranks.GetRank() ? static_cast<Eigen::Index>(counts[static_cast<std::size_t>(r)]) : 0;
    share.Total += static_cast<Eigen::Index>(counts[static_cast<std::size_t>(r)]);
  }
  return share;
}

Eigen::VectorXd WeightedPCABasis::Reduce(const Eigen::Ref<const Eigen::VectorXd>& centred) const
{
  Eigen::VectorXd reduced(this->RegionCoordinates.size());
  for (Eigen::Index i = 0; i < reduced.size(); ++i)
  {
    reduced(i) = centred(this->RegionCoordinates(i)) * this->RegionWeights(i);
  }
  return reduced;
}

Eigen::VectorXd WeightedPCABasis::Project(const Eigen::Ref<const Eigen::VectorXd>& shape) const
{
  Eigen::VectorXd reduced(this->RegionCoordinates.size());
  for (Eigen::Index i = 0; i < reduced.size(); ++i)
  {
    const Eigen::Index c = this->RegionCoordinates(i);
    reduced(i) = (shape(c) - this->Mean(c)) * this->RegionWeights(i);
  }
  return this->ReducedComponents.transpose() * reduced;
}

Eigen::VectorXd WeightedPCABasis::Reconstruct(const Eigen::Ref<const Eigen::VectorXd>& coefficients) const
{
  const Eigen::Index k = std::min(coefficients.size(), this->Components.cols());
  return this->Mean + this->Components.leftCols(k) * coefficients.head(k);
}

Eigen::VectorXd WeightedPCABasis::CumulativeVariance() const
{
  Eigen::VectorXd cumulative(this->Variances.size());
  double sum = 0.0;
  for (Eigen::Index k = 0; k < this->Variances.size(); ++k)
  {
    sum += this->Variances(k);
    cumulative(k) = this->TotalVariance > 0 ? sum / this->TotalVariance : 0.0;
  }
  return cumulative;
}

void WeightedPCABasis::UpdateReducedComponents()
{
  std::vector<int> coordinates;
  std::vector<double> weights;
  for (Eigen::Index v = 0; v < this->VertexWeights.size(); ++v)
  {
    if (this->VertexWeights(v) > 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        coordinates.push_back(static_cast<int>(3 * v + c));
        weights.push_back(this->VertexWeights(v));
      }
    }
  }
  this->RegionCoordinates = Eigen::Map<Eigen::VectorXi>(coordinates.data(), static_cast<Eigen::Index>(coordinates.size()));
  this->RegionWeights = Eigen::Map<Eigen::VectorXd>(weights.data(), static_cast<Eigen::Index>(weights.size()));
  this->ReducedComponents.resize(this->RegionCoordinates.size(), this->Components.cols());
  for (Eigen::Index i = 0; i < this->RegionCoordinates.size(); ++i)
  {
    this->ReducedComponents.row(i) = this->Components.row(this->RegionCoordinates(i)) * this->RegionWeights(i);
  }
}

WeightedPCABasis ComputeWeightedPCA(
  ShapeVectorSource& source, const Eigen::VectorXd& vertexWeights, const WeightedPCAOptions& options)
{
  RankCommunicator alone;
  RankCommunicator& ranks = options.Communicator ? *options.Communicator : alone;
  const Eigen::Index local = source.GetNumberOfVectors();
  const Eigen::Index dimension = source.GetDimension();
  const RankShare share = ShareOf(ranks, local);
  const Eigen::Index m = share.Total, offset = share.Offset;
  if (m < 2)
  {
    throw std::runtime_error(std::to_string(m) + " training frame(s): a model needs at least 2");
  }
  if (dimension % 3 != 0 || vertexWeights.size() * 3 != dimension)
  {
    throw std::runtime_error("the region has " + std::to_string(vertexWeights.size()) + " vertex weights for shape vectors of " +
      std::to_string(dimension / 3) + " vertices");
  }
  if (options.Components < 1 || options.Components > m - 1)
  {
    throw std::runtime_error(std::to_string(m) + " training frames give at most " + std::to_string(m - 1) +
      " components; " + std::to_string(options.Components) + " asked for");
  }
  if ((vertexWeights.array() < 0).any() || !vertexWeights.allFinite())
  {
    throw std::runtime_error("the region's vertex weights must be finite and not negative");
  }
  WeightedPCABasis basis;
  basis.VertexWeights = vertexWeights;
  basis.Components.resize(dimension, 0);
  basis.UpdateReducedComponents();
  const Eigen::Index reducedSize = basis.RegionCoordinates.size();
  if (reducedSize == 0)
  {
    throw std::runtime_error("the region holds no vertex (every weight is 0)");
  }
  if (options.Components > reducedSize)
  {
    throw std::runtime_error("the region's " + std::to_string(reducedSize / 3) + " vertices give at most " +
      std::to_string(reducedSize) + " components; " + std::to_string(options.Components) + " asked for");
  }

  // Pass 1: the mean, and the reduced vectors (Eq. 8.11's X~ before centring)
  // unless they are streamed. A rank that fails here says so before the
  // others wait for it.
  // Decided alike on every rank (their collective calls must match): on the
  // mean share of the m vectors.
  const double heldBytes = 8.0 * static_cast<double>(reducedSize) * static_cast<double>(m) / ranks.GetSize();
  const bool streamed = options.Method == WeightedPCAOptions::SVDMethod::Streamed ||
    (options.Method == WeightedPCAOptions::SVDMethod::Randomized && options.HeldMemoryLimit > 0 &&
      heldBytes > options.HeldMemoryLimit);
  basis.Streamed = streamed;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(dimension + 1);
  Eigen::MatrixXd reduced(reducedSize, streamed ? 0 : local);
  Eigen::VectorXd shape(dimension);
  std::string failure;
  try
  {
    for (Eigen::Index j = 0; j < local; ++j)
    {
      source.Read(j, shape);
      if (!shape.allFinite())
      {
        throw std::runtime_error("training frame " + std::to_string(offset + j) + " has NaN or infinite coordinates");
      }
      sum.head(dimension) += shape;
      for (Eigen::Index i = 0; i < reduced.rows() && !streamed; ++i)
      {
        reduced(i, j) = shape(basis.RegionCoordinates(i)) * basis.RegionWeights(i);
      }
      Report(options, (streamed ? 0.1 : 0.45) * (j + 1.0) / local);
    }
  }
  catch (const std::exception& e)
  {
    failure = e.what();
    sum(dimension) = 1.0;
  }
  ranks.SumAll(sum.data(), static_cast<std::size_t>(sum.size()));
  if (!failure.empty())
  {
    throw std::runtime_error(failure);
  }
  if (sum(dimension) > 0)
  {
    throw std::runtime_error("another rank could not read its training frames (its message is above)");
  }
  basis.Mean = sum.head(dimension) / static_cast<double>(m);
  basis.NumberOfSamples = m;
  const Eigen::Index l = options.Components;
  ReducedSVD svd;
  // The region's variance (trace of C~): of the held vectors now, of the
  // streamed ones from the sketch's passes.
  auto setVariance = [&](double squares) {
    ranks.SumAll(&squares, 1);
    basis.TotalVariance = squares / static_cast<double>(m);
    if (!(basis.TotalVariance > 0))
    {
      throw std::runtime_error("the training frames do not vary over the region: no component to find");
    }
  };
  if (streamed)
  {
    StreamedReducedMatrix x(source, basis, options);
    svd = RandomizedSVD(ranks, x, l, m, offset, options);
    setVariance(x.GetSquaredNorm());
  }
  else
  {
    reduced.colwise() -= basis.Reduce(basis.Mean);
    setVariance(reduced.squaredNorm());
    HeldReducedMatrix x(reduced);
    svd = options.Method == WeightedPCAOptions::SVDMethod::Gram ? GramSVD(ranks, reduced, l, offset)
                                                                : RandomizedSVD(ranks, x, l, m, offset, options);
  }
  Report(options, 0.55);
  // A component whose singular value is at rounding level has no direction:
  // the data span fewer dimensions than asked for. The Gram matrix squares
  // the condition: its rounding reaches sqrt(machine epsilon) ~ 1.5e-8 of the
  // first singular value, so 1e-6 of it (a variance 1e-12 of the first) is
  // taken as none.
  const double negligible = 1e-6 * svd.W(0);
  for (Eigen::Index k = 0; k < l; ++k)
  {
    if (!(svd.W(k) > negligible))
    {
      throw std::runtime_error("the training frames span only " + std::to_string(k) +
        " dimensions over the region; ask for at most " + std::to_string(k) + " components");
    }
  }
  basis.SingularValues = svd.W;
  basis.Variances = svd.W.array().square() / static_cast<double>(m);
  basis.ReducedComponents = svd.U;

  // Pass 2: u_k = sum_j v~_jk / w~_k x_j (Eq. 8.13), a block of frames at a
  // time, summed over the ranks.
  Eigen::MatrixXd scaledV = svd.V;
  for (Eigen::Index k = 0; k < l; ++k)
  {
    scaledV.col(k) /= svd.W(k);
  }
  basis.Components = Eigen::MatrixXd::Zero(dimension, l);
  Eigen::MatrixXd block, product;
  for (Eigen::Index first = 0; first < local; first += ReadBlock)
  {
    const Eigen::Index count = std::min(ReadBlock, local - first);
    block.resize(dimension, count);
    for (Eigen::Index j = 0; j < count; ++j)
    {
      source.Read(first + j, shape);
      block.col(j) = shape - basis.Mean;
    }
    ParallelProduct(block, scaledV.middleRows(first, count), product);
    basis.Components += product;
    Report(options, 0.55 + 0.45 * (first + count) / static_cast<double>(local));
  }
  ranks.SumAll(basis.Components.data(), static_cast<std::size_t>(basis.Components.size()));
  return basis;
}

double SmallestPrincipalCosine(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  const Eigen::MatrixXd qa = Orthonormalized(a);
  const Eigen::MatrixXd qb = Orthonormalized(b);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(qa.transpose() * qb);
  return svd.singularValues().minCoeff();
}
} // namespace articulate
