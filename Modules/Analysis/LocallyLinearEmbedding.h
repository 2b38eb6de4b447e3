/**
 * @file LocallyLinearEmbedding.h
 * @brief Locally Linear Embedding (thesis 6.3, Eqs 6.3-6.4; Roweis and Saul 2000) as a plain Eigen kernel.
 *
 * The m input points x_i (rows of an m x n matrix) are each approximated by
 * their k nearest neighbours (FLANN's exact kd-tree, the point itself left
 * out): the weights w_ij minimise |x_i - sum_j w_ij x_j|^2 (Eq. 6.3) with
 * sum_j w_ij = 1. The local Gram matrix G = (x_j - x_i)(x_l - x_i) is
 * singular whenever k exceeds the input dimension or neighbours coincide, so
 * G + r I with r = reg * trace(G) (reg itself where the trace is 0: the
 * neighbours all coincide with the point) is solved instead, as
 * scikit-learn's `LocallyLinearEmbedding(method="standard")` does.
 *
 * The embedding minimises sum_i |y_i - sum_j w_ij y_j|^2 (Eq. 6.4): the
 * bottom d + 1 eigenvectors of the sparse M = (I - W)^T (I - W), of which
 * the first, the constant vector of eigenvalue 0 (every row of I - W sums to
 * 0), is dropped. Each kept eigenvector has unit length (scikit-learn's
 * normalization). Two eigensolvers:
 *  - dense: Eigen's symmetric eigendecomposition of M as a dense matrix,
 *    O(m^3) time and 8 m^2 bytes, for small m;
 *  - shift-invert: Spectra's Lanczos on (M - sigma I)^-1 with a small
 *    negative sigma (M is singular, M - sigma I is positive definite and
 *    factorises by CHOLMOD's supernodal sparse Cholesky), for whole corpora.
 *
 * M's null space has one vector per closed class of the neighbour graph
 * (a set of points whose neighbours all lie inside it: y = the chance that a
 * walk along the weights ends there solves Eq. 6.4 exactly), and one per
 * connected part, so the bottom eigenvectors tell the classes apart instead
 * of unfolding the manifold, and Lanczos does not converge on the cluster of
 * zeros. Speech holds such classes: the frames of a held pose are each
 * other's k nearest (the 116 sentences of the thesis corpus gave 56 closed
 * classes of 7-49 frames, M then had more than 8 eigenvalues at rounding).
 * So:
 *  - separate parts are joined: each gets its closest pair of points to the
 *    rest as neighbours of each other;
 *  - where the neighbours then form more than one closed class, the
 *    neighbourhoods are made symmetric (j neighbours i when either is among
 *    the other's k nearest), a connected graph of one closed class
 *    (Parameters::Neighborhood).
 * In one part of one closed class nothing changes: that is the standard LLE
 * of Roweis and Saul, and scikit-learn's.
 *
 * Points that were left out of the embedding (the homogeneous subsampling of
 * thesis 10.1.2 removes most) are placed afterwards: the weights of each
 * over its k nearest embedded points (Eq. 6.3 again) applied to those
 * points' coordinates.
 */
#ifndef LocallyLinearEmbedding_h
#define LocallyLinearEmbedding_h

#include "ArticulateAnalysisModule.h" // For export macro

#include <Eigen/Dense> // For the matrices

#include <functional> // For std::function
#include <string>     // For std::string

namespace articulate
{
namespace lle
{
enum class EigenSolver
{
  Automatic,  ///< dense up to Parameters::DenseLimit points, shift-invert beyond
  Dense,      ///< the dense symmetric eigendecomposition of M
  ShiftInvert ///< Spectra's shift-invert Lanczos on the sparse M
};

enum class NeighborhoodRule
{
  Automatic, ///< the k nearest, parts joined, made symmetric where they form several closed classes
  Nearest,   ///< the k nearest always, parts not joined (standard LLE, ill-posed with several parts or classes)
  Symmetric  ///< parts joined, and every point that has this one among its k nearest added
};

struct ARTICULATEANALYSIS_EXPORT Parameters
{
  /// k, neighbours per point (the thesis's large corpus: 6).
  int Neighbors = 6;
  /// d, dimensions of the embedding (the thesis's large corpus: 6).
  int Dimensions = 6;
  /// reg of the local Gram matrix's regularization (scikit-learn's default).
  double Regularization = 1e-3;
  EigenSolver Solver = EigenSolver::Automatic;
  NeighborhoodRule Neighborhood = NeighborhoodRule::Automatic;
  /// Automatic takes the dense solver up to this many points: Eigen's dense
  /// solver finds every eigenvector, O(m^3); at 2,000 points it took 7.8 s
  /// against 0.04 s for shift-invert, with the same embedding (BENCHMARKS.md).
  int DenseLimit = 200;
  /// sigma = -ShiftScale * trace(M) / m: below M's smallest eigenvalue 0 so
  /// that M - sigma I is positive definite (above the rounding of M's
  /// entries, about 1e-16 of them), and below the bottom nonzero eigenvalues
  /// so that they stay apart after the inversion: on trajectories whose
  /// neighbours reconstruct them almost exactly those are 1e-12 to 1e-11 of
  /// trace(M) / m, and a shift of 1e-6 did not converge (measured).
  double ShiftScale = 1e-10;
  /// Lanczos: iterations and relative tolerance of the Ritz values.
  int MaximumIterations = 1000;
  double Tolerance = 1e-10;
};

/// A row-major copy of the points, as FLANN wants them.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The k nearest rows of `reference` to every row of `queries` (m_q x k,
/// nearest first). With `excludeSelf`, queries are the reference's own rows
/// and row i never lists i (even when other rows coincide with it).
ARTICULATEANALYSIS_EXPORT Eigen::MatrixXi NearestNeighbors(
  const RowMatrix& reference, const RowMatrix& queries, int k, bool excludeSelf);

/// The weights of Eq. 6.3 of `x` over the rows of `neighbours` (k x n),
/// regularized as above; they sum to 1.
ARTICULATEANALYSIS_EXPORT Eigen::VectorXd ReconstructionWeights(
  const Eigen::RowVectorXd& x, const Eigen::MatrixXd& neighbours, double regularization);

struct ARTICULATEANALYSIS_EXPORT Embedding
{
  /// m x d: the coordinates y_i, one row a point.
  Eigen::MatrixXd Coordinates;
  /// The d eigenvalues of M kept (ascending), and the dropped bottom one.
  Eigen::VectorXd Eigenvalues;
  double DroppedEigenvalue = 0.0;
  /// Connected parts of the k-nearest graph, and the edges that joined them
  /// (see above).
  int NeighborGraphComponents = 1;
  int JoiningEdges = 0;
  /// Closed classes of the joined graph, and whether the neighbourhoods were
  /// therefore made symmetric.
  int ClosedNeighborClasses = 1;
  bool SymmetricNeighborhoods = false;
  /// Points whose k neighbours all coincide with them (duplicates).
  long CoincidentPoints = 0;
  /// "dense" or "shift-invert".
  std::string Solver;
  /// The k nearest neighbours of every point (m x k), for the caller's
  /// inspection (before any symmetrization).
  Eigen::MatrixXi Neighbors;
};

/// For the user, one sentence on an embedding whose neighbour graph was not
/// one closed, connected part: what was done about it. Empty otherwise.
ARTICULATEANALYSIS_EXPORT std::string DescribeNeighborGraph(const Embedding& embedding);

/// Progress in [0, 1] with a stage name; returning false cancels (the
/// kernel then throws std::runtime_error("cancelled")).
using Progress = std::function<bool(double, const char*)>;

/**
 * The embedding of the rows of `points` (m x n). Throws std::invalid_argument
 * with a one-line reason for input it cannot embed: fewer than k + 1 points,
 * d < 1, k < 1, d > k (the patches of k neighbours span at most k - 1
 * dimensions, footnote 3 of 6.3), d + 1 > m, a value that is not finite
 * (naming the row). std::runtime_error when the eigensolver fails.
 */
ARTICULATEANALYSIS_EXPORT Embedding Embed(
  const Eigen::MatrixXd& points, const Parameters& parameters, const Progress& progress = nullptr);

/// The checks of Embed's parameters alone (m < 0: the number of points is
/// not known yet): std::invalid_argument with the reason.
ARTICULATEANALYSIS_EXPORT void CheckParameters(const Parameters& parameters, Eigen::Index m = -1);

/**
 * Coordinates for the rows of `others` (not embedded): each point's weights
 * over its k nearest rows of `embedded` (k and reg as in `parameters`)
 * applied to those rows of `coordinates`.
 */
ARTICULATEANALYSIS_EXPORT Eigen::MatrixXd PlaceOutOfSample(const Eigen::MatrixXd& embedded,
  const Eigen::MatrixXd& coordinates, const Eigen::MatrixXd& others, const Parameters& parameters);
} // namespace lle
} // namespace articulate

#endif
