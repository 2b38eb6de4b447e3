/**
 * @file LipTrajectories.h
 * @brief The lip trajectories of thesis 10.1.1 (Fig. 10.3) as a plain Eigen kernel.
 *
 * The thesis reduces each frame to 9 hand-picked vertices along the lips (27
 * coordinates) and then, by a PCA over all frames, to 8 dimensions, which
 * removes the flicker of vertices sliding on the lips. Here the frames are
 * the model's reconstructions from the coefficient table (Eq. 8.15 at those
 * vertices only), and the vertices can be picked automatically: among the
 * region's vertices (weight at least half the largest), greedily the one
 * whose motion over the model (its rows of the components, each component
 * scaled by its standard deviation) holds the most of what the vertices
 * chosen before do not explain; the chosen vertex's motion is then projected
 * out of every other. Neighbours of a chosen vertex move with it and so fall
 * behind: the picks spread over the parts of the mouth that move
 * differently (corners, upper and lower lip), as the thesis's did.
 */
#ifndef LipTrajectories_h
#define LipTrajectories_h

#include "ArticulateAnalysisModule.h" // For export macro

#include <Eigen/Dense> // For the matrices

#include <vector> // For std::vector

namespace articulate
{
struct WeightedPCABasis;

namespace lips
{
/// The thesis's counts: 9 vertices, 8 dimensions after denoising.
constexpr int DefaultVertexCount = 9;
constexpr int DefaultDimensions = 8;

/// `count` vertices of the model's region by the criterion above. Throws
/// std::invalid_argument when the region has fewer vertices.
ARTICULATEANALYSIS_EXPORT std::vector<Eigen::Index> SelectLipVertices(
  const WeightedPCABasis& basis, int count = DefaultVertexCount);

/// frames x 3V: the vertices' coordinates (x, y, z of each in turn) in every
/// frame whose coefficients are a row of `coefficients` (frames x K, K at
/// most the model's components).
ARTICULATEANALYSIS_EXPORT Eigen::MatrixXd LipVectors(const WeightedPCABasis& basis,
  const std::vector<Eigen::Index>& vertices, const Eigen::MatrixXd& coefficients);

struct ARTICULATEANALYSIS_EXPORT DenoisedLips
{
  /// frames x dimensions: each frame's coordinates on the leading components.
  Eigen::MatrixXd Scores;
  /// The variance of every component of the lip vectors (descending).
  Eigen::VectorXd Variances;
  /// The share of the variance the kept dimensions hold.
  double KeptShare = 0.0;
};

/// The PCA of the rows of `vectors`, keeping `dimensions` (at most the
/// vectors' length); std::invalid_argument for fewer than 2 frames.
ARTICULATEANALYSIS_EXPORT DenoisedLips Denoise(const Eigen::MatrixXd& vectors, int dimensions = DefaultDimensions);
} // namespace lips
} // namespace articulate

#endif
