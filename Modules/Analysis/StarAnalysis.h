/**
 * @file StarAnalysis.h
 * @brief The viseme quadruplets of thesis 10.2 (Eqs 10.1-10.2, Figs 10.8-10.9, Table 10.1) as a plain Eigen kernel.
 *
 * The LLE embedding of speech is star-shaped: neutral mouths in the middle,
 * branches towards extreme articulations. An axis joins the origin of the
 * LLE space (the embedding is centred: its eigenvectors are orthogonal to
 * the constant vector) to each branch tip; each axis is normalized to length
 * 1, so a sample's position on an axis is its projection over the tip's.
 * Every viseme sample is projected on its closest axis (the smallest
 * distance to the ray from the origin through the tip). For phoneme p with N
 * viseme samples, q_p(i) = (1/N) sum of the squared positions of its samples
 * on axis i (Eq. 10.2: the mean square position on the axis, weighted by the
 * share of the samples there). The largest q over all phonemes and axes is
 * scaled to Q (the thesis: 6) and every q rounded: one digit per axis, the
 * phoneme's code (the quadruplet of Table 10.1 for a four-branched star).
 *
 * The tips are found by a stated criterion (the thesis picked them by hand
 * and ignored a fifth, spurious branch): the samples in order of decreasing
 * distance from the origin; the farthest is the first tip; a later sample
 * becomes a tip when its direction is at least MinimumTipAngle away from
 * every tip's and its distance at least MinimumTipRadius times the star's
 * extent (the 99th percentile of the distances: a few stray samples far out
 * do not set it). A branch is then kept only when at least MinimumBranchSamples of
 * all samples (a share) lie on it beyond a quarter of its length: the
 * spurious branch of thesis 10.1.2 was a short segment of a few badly
 * registered frames. Tips can also be given.
 */
#ifndef StarAnalysis_h
#define StarAnalysis_h

#include "ArticulateAnalysisModule.h" // For export macro

#include <Eigen/Dense> // For the coordinates

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
namespace star
{
struct ARTICULATEANALYSIS_EXPORT Parameters
{
  /// Degrees between two branches' directions (a half right angle).
  double MinimumTipAngle = 45.0;
  /// A tip's distance from the origin against the star's extent.
  double MinimumTipRadius = 0.25;
  /// Share of all samples a branch needs beyond a quarter of its length.
  double MinimumBranchSamples = 0.01;
  /// At most this many branches (the most supported kept).
  int MaximumBranches = 8;
  /// A tip is a peak: farther from the origin than every sample within
  /// PeakHops steps of the graph of PeakNeighbors nearest neighbours (0 hops:
  /// every sample may be a tip).
  int PeakNeighbors = 10;
  int PeakHops = 5;
};

/// The branches: tip sample, direction and length of each axis.
struct ARTICULATEANALYSIS_EXPORT Branches
{
  std::vector<Eigen::Index> Tips;
  /// One unit direction per branch (rows), and each tip's distance.
  Eigen::MatrixXd Directions;
  Eigen::VectorXd Lengths;
  /// Samples beyond a quarter of each axis.
  std::vector<Eigen::Index> Support;
};

/// Tips by the criterion above from the rows of `coordinates` (all samples).
ARTICULATEANALYSIS_EXPORT Branches FindBranches(const Eigen::MatrixXd& coordinates, const Parameters& parameters);

/// The branches of given tip rows. Throws std::invalid_argument for a row out
/// of range, a tip at the origin, or fewer than 1 tip.
ARTICULATEANALYSIS_EXPORT Branches BranchesOfTips(
  const Eigen::MatrixXd& coordinates, const std::vector<Eigen::Index>& tips);

/// Support: the rows of `samples` beyond a quarter of each axis.
ARTICULATEANALYSIS_EXPORT void MeasureSupport(const Eigen::MatrixXd& samples, Branches& branches);

/// The closest axis of a point and its position there (0 at the origin, 1 at
/// the tip; 0 on the far side of the origin).
ARTICULATEANALYSIS_EXPORT void Project(
  const Branches& branches, const Eigen::RowVectorXd& point, int& axis, double& position);

struct ARTICULATEANALYSIS_EXPORT PhonemeSpread
{
  std::string Phoneme;
  long Samples = 0;
  /// q_p(i) of Eq. 10.2, n_i of Eq. 10.1, and the rounded digits.
  std::vector<double> Spread;
  std::vector<long> OnAxis;
  std::vector<int> Code;
};

/**
 * Eqs 10.1-10.2 for every phoneme of `phonemes` (one per viseme sample, rows
 * of `visemes`), in the order of first appearance, scaled so that the
 * largest q is Q. Phonemes that never occur have no row.
 */
ARTICULATEANALYSIS_EXPORT std::vector<PhonemeSpread> MeasureSpreads(const Branches& branches,
  const Eigen::MatrixXd& visemes, const std::vector<std::string>& phonemes, int quantization);
} // namespace star
} // namespace articulate

#endif
