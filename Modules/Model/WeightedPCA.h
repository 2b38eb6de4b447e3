/**
 * @file WeightedPCA.h
 * @brief The weighted PCA of thesis 8.4.1 (Eqs 8.11-8.15) as a plain Eigen kernel.
 *
 * The training shape vectors s_j (j = 1..m, each 3n coordinates of the n
 * vertices of the reference grid) are centred, x_j = s_j - mean. Each x_j is
 * reduced to x~_j: the coordinates of the region's vertices (weight > 0),
 * each multiplied by its vertex's weight. The SVD of the reduced data matrix
 * X~ = U~ W~ V~^T (Eq. 8.11) gives orthonormal components u~_k over the
 * region; with the same linear weights, u_k = sum_j v~_jk / w~_k x_j (Eqs
 * 8.12-8.13) are the components over the whole face: they span the data
 * subspace, keep the correlation between the mouth and the rest of the face,
 * and are not orthogonal. Projection is a_k = u~_k . x~ (Eq. 8.14),
 * reconstruction x = sum_k a_k u_k + mean (Eq. 8.15). A region of every
 * vertex with weight 1 is plain PCA (u_k = u~_k).
 *
 * Variances follow the thesis's 1/m convention (Eq. 8.11, footnote of 5.3):
 * sigma_k^2 = w~_k^2 / m, over the region.
 *
 * Two ways to the SVD of X~ (d~ x m, the reduced vectors held in memory):
 *  - Gram: the m x m matrix X~^T X~ and its symmetric eigendecomposition,
 *    exact; O(m^2 d~ + m^3), the thesis's ~200 frames in milliseconds.
 *  - Randomized (Halko, Martinsson and Tropp 2011, Algorithm 4.4 with power
 *    iterations): a Gaussian sketch of l + p columns, q power iterations,
 *    then the small SVD; O(m d~ (l + p)(2q + 2)), for whole corpora.
 *  - Streamed: the randomized SVD with X~ never held, its products formed a
 *    block of vectors at a time as they are read again from the source:
 *    2q + 4 passes over the source instead of 2, memory independent of m
 *    but for the m x (l + p) sketch (a corpus of any length).
 * Gram and Randomized read the full vectors twice from the source (the mean
 * and the reduced vectors; then Eq. 8.13), never holding them: memory is
 * 8 m d~ bytes plus the components. Across ranks (WeightedPCAOptions::Communicator) each rank holds
 * its own vectors' reduced part; the sums of both passes and the sketches of
 * the randomized SVD are reduced over the ranks, and the Gram path gathers
 * the reduced vectors: every rank ends with the model one process would find.
 */
#ifndef WeightedPCA_h
#define WeightedPCA_h

#include "ArticulateModelModule.h" // For export macro

#include <Eigen/Dense> // For the vectors and matrices

#include <functional> // For std::function
#include <string>     // For std::string
#include <vector>     // For std::vector

namespace articulate
{
/// The training vectors, read again on every pass (a corpus streams them
/// from its registered meshes; a test or benchmark makes them).
class ARTICULATEMODEL_EXPORT ShapeVectorSource
{
public:
  virtual ~ShapeVectorSource() = default;
  /// m, the number of training vectors.
  virtual Eigen::Index GetNumberOfVectors() = 0;
  /// 3n, the length of each vector (x, y, z of every vertex in turn).
  virtual Eigen::Index GetDimension() = 0;
  /// Vector j into `shape` (already of length GetDimension()); throws
  /// std::runtime_error "SOURCE: reason" when it cannot be read.
  virtual void Read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> shape) = 0;
};

/// The source of an in-memory matrix, one vector per column.
class ARTICULATEMODEL_EXPORT MatrixShapeSource : public ShapeVectorSource
{
public:
  explicit MatrixShapeSource(const Eigen::MatrixXd& columns)
    : Columns(columns)
  {
  }
  Eigen::Index GetNumberOfVectors() override { return this->Columns.cols(); }
  Eigen::Index GetDimension() override { return this->Columns.rows(); }
  void Read(Eigen::Index j, Eigen::Ref<Eigen::VectorXd> shape) override { shape = this->Columns.col(j); }

private:
  const Eigen::MatrixXd& Columns;
};

/**
 * How the ranks of a distributed computation combine their parts: each rank
 * holds some of the training vectors (its sequences), and the kernel sums
 * and gathers through this. The base class is one process; vtkWeightedPCA
 * gives one over a vtkMultiProcessController (MPI).
 */
class ARTICULATEMODEL_EXPORT RankCommunicator
{
public:
  virtual ~RankCommunicator() = default;
  virtual int GetRank() { return 0; }
  virtual int GetSize() { return 1; }
  /// Sums `data` over the ranks, in place, on every rank.
  virtual void SumAll(double*, std::size_t) {}
  /// Every rank's `local` values concatenated in rank order, on every rank.
  virtual std::vector<double> GatherAll(const std::vector<double>& local) { return local; }
};

/// This rank's share of the training vectors: the whole count m and where
/// this rank's `local` vectors start in the training order (rank order).
struct ARTICULATEMODEL_EXPORT RankShare
{
  Eigen::Index Total = 0;
  Eigen::Index Offset = 0;
};
ARTICULATEMODEL_EXPORT RankShare ShareOf(RankCommunicator& ranks, Eigen::Index local);

struct ARTICULATEMODEL_EXPORT WeightedPCAOptions
{
  enum class SVDMethod
  {
    Gram,      ///< exact: eigendecomposition of X~^T X~
    Randomized, ///< Halko-Martinsson-Tropp sketch with power iterations
    Streamed    ///< the same, X~ read again from the source on every pass
  };
  /// Components kept (thesis 8.4: the first 50). At most m - 1.
  int Components = 50;
  SVDMethod Method = SVDMethod::Gram;
  /// Extra sketch columns p of the randomized SVD (Halko et al. suggest 5-10).
  int Oversampling = 10;
  /// Power iterations q of the randomized SVD (each sharpens the spectrum's
  /// decay; 2 suffice for the face data measured in BENCHMARKS.md).
  int PowerIterations = 2;
  /// Seed of the randomized sketch: the same seed gives the same model.
  unsigned Seed = 1;
  /// Randomized: the most bytes the held reduced vectors may take on a rank
  /// (8 m d~); above it they are streamed (SVDMethod::Streamed). 0: no limit.
  double HeldMemoryLimit = 0.0;
  /// Called with the fraction done (0..1) during the long passes.
  std::function<void(double)> Progress;
  /// The ranks sharing the work (nullptr: this process alone). The source
  /// then holds this rank's vectors; rank r's come after rank r - 1's in the
  /// training order, and every rank gets the whole model.
  RankCommunicator* Communicator = nullptr;
};

/// The weighted PCA's result: everything Eqs 8.14-8.15 need.
struct ARTICULATEMODEL_EXPORT WeightedPCABasis
{
  Eigen::VectorXd Mean;           ///< 3n: the mean shape
  Eigen::VectorXd VertexWeights;  ///< n: the region (0 outside)
  Eigen::MatrixXd Components;     ///< 3n x l: u_k over the whole face (Eq. 8.13)
  Eigen::MatrixXd ReducedComponents; ///< d~ x l: u~_k, orthonormal (Eq. 8.12)
  Eigen::VectorXi RegionCoordinates; ///< d~: which of the 3n coordinates x~ holds
  Eigen::VectorXd RegionWeights;     ///< d~: the weight of each of them
  Eigen::VectorXd SingularValues; ///< w~_k
  Eigen::VectorXd Variances;      ///< w~_k^2 / m (Eq. 8.11)
  double TotalVariance = 0.0;     ///< trace of C~: all the region's variance
  Eigen::Index NumberOfSamples = 0; ///< m
  bool Streamed = false;            ///< whether X~ was streamed, not held

  Eigen::Index GetNumberOfComponents() const { return this->Components.cols(); }
  /// The reduced, weighted vector x~ of a centred vector x.
  Eigen::VectorXd Reduce(const Eigen::Ref<const Eigen::VectorXd>& centred) const;
  /// a_k = u~_k . x~ (Eq. 8.14) of a shape s (not centred).
  Eigen::VectorXd Project(const Eigen::Ref<const Eigen::VectorXd>& shape) const;
  /// s = sum_k a_k u_k + mean (Eq. 8.15); fewer coefficients than components
  /// use the first ones.
  Eigen::VectorXd Reconstruct(const Eigen::Ref<const Eigen::VectorXd>& coefficients) const;
  /// Cumulative share of the region's variance of the first k components
  /// (Eq. 5.5 on variances), k = 1..l.
  Eigen::VectorXd CumulativeVariance() const;
  /// Recomputes ReducedComponents and RegionCoordinates from Components and
  /// VertexWeights (a model read from disk stores only those: u~_k is the
  /// weighted restriction of u_k to the region, Eq. 8.12 against 8.13).
  void UpdateReducedComponents();
};

/**
 * The weighted PCA of the source's vectors over the region given by
 * `vertexWeights` (n = GetDimension() / 3 entries, >= 0; all 1 for plain
 * PCA). Throws std::runtime_error with one line when the input cannot give
 * a model: fewer than 2 vectors, more components than m - 1, a region with
 * no vertex, NaN or infinite coordinates (naming the vector), or data with
 * no variance over the region.
 */
ARTICULATEMODEL_EXPORT WeightedPCABasis ComputeWeightedPCA(
  ShapeVectorSource& source, const Eigen::VectorXd& vertexWeights, const WeightedPCAOptions& options);

/// The smallest cosine of the principal angles between the column spans of
/// A and B (same number of rows): 1 when the spans agree.
ARTICULATEMODEL_EXPORT double SmallestPrincipalCosine(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
} // namespace articulate

#endif
