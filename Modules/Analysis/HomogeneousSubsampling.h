/**
 * @file HomogeneousSubsampling.h
 * @brief The homogeneous subsampling of thesis 10.1.2 (Fig. 10.4) as a plain Eigen kernel.
 *
 * Recorded frames follow articulation curves, so a frame's nearest neighbours
 * lie on its own curve and LLE would unfold the curves instead of the
 * manifold. The samples are run through in order: one closer than the
 * threshold k to a sample kept before it is removed, the others are kept.
 * Each removed sample's label goes to its closest kept sample, which so
 * becomes multi-labelled.
 *
 * The reduction curve (samples left against k) falls slowly while k is below
 * the distance between neighbouring curves and steeply beyond it; the
 * automatic threshold is the curve's knee before the steep fall: on the part
 * of the curve from its first threshold above 0 to its steepest step, the
 * point farthest above the straight line joining the two ends (the
 * "Kneedle" criterion of Satopaa et al. 2011), both axes normalized; the
 * first threshold above 0 where the curve has no such point. Coincident
 * samples (a still face) fall at any threshold above 0: their drop is no
 * knee, and they are always thinned, since they would leave LLE's neighbour
 * graph in pieces.
 */
#ifndef HomogeneousSubsampling_h
#define HomogeneousSubsampling_h

#include "ArticulateAnalysisModule.h" // For export macro

#include <Eigen/Dense> // For the points

#include <vector> // For std::vector

namespace articulate
{
namespace subsampling
{
struct ARTICULATEANALYSIS_EXPORT Result
{
  /// 1 where the sample is kept.
  std::vector<char> Kept;
  /// For every sample the kept sample its label goes to (itself when kept).
  std::vector<Eigen::Index> Representative;
  Eigen::Index KeptCount = 0;
};

/// Samples kept at `threshold` (rows of `points`, in order). Exact: a grid of
/// cells of the threshold's size over the two leading coordinates limits the
/// kept samples each one is compared with. Throws std::invalid_argument on a
/// negative threshold or a value that is not finite.
ARTICULATEANALYSIS_EXPORT Result Subsample(const Eigen::MatrixXd& points, double threshold);

/// How many samples are kept at `threshold` (Subsample without the labels).
ARTICULATEANALYSIS_EXPORT Eigen::Index CountKept(const Eigen::MatrixXd& points, double threshold);

struct ARTICULATEANALYSIS_EXPORT ReductionCurve
{
  std::vector<double> Thresholds;
  std::vector<Eigen::Index> Remaining;
  /// The knee (see above), and the index of its point.
  double Knee = 0.0;
  std::size_t KneeIndex = 0;
};

/**
 * The reduction curve at `steps` thresholds evenly from 0 to the one that
 * leaves at most `finalShare` of the samples (found by doubling from the
 * median nearest-neighbour distance), with its knee.
 */
ARTICULATEANALYSIS_EXPORT ReductionCurve MeasureReductionCurve(
  const Eigen::MatrixXd& points, int steps = 40, double finalShare = 0.5);

/// The knee of a decreasing curve by the criterion above.
ARTICULATEANALYSIS_EXPORT std::size_t KneeOf(
  const std::vector<double>& thresholds, const std::vector<Eigen::Index>& remaining);
} // namespace subsampling
} // namespace articulate

#endif
