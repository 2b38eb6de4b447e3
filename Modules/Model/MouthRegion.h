/**
 * @file MouthRegion.h
 * @brief The mouth region of the weighted PCA (thesis 8.4.1), found from how the face moves.
 *
 * The mouth is what moves when the actor speaks and rests when he is
 * silent. Each vertex's rest position is its median over the silent frames
 * (labelled SIL); its speech activity is the median distance from there
 * over the speaking frames, less the same over the silent frames. Blinks,
 * and the registration's errors around the eyes (BENCHMARKS.md:
 * Registration), come in both kinds of frames and cancel. The region is the
 * largest patch of vertices (joined along the mesh's edges) whose activity
 * is above ActivityFraction of the 99th percentile, and every vertex within
 * Margin mm of it: lips, mouth corners and jaw, without eyes and brows, so
 * that their motion does not pull the components, which still reach them
 * through the correlations of Eq. 8.13.
 *
 * Tried first and dropped (measured on simulated registered corpora against
 * the truth): the white lipstick of the thesis's actor (the forehead's and
 * the nose's shading is as bright, and the lipstick's patch breaks into
 * pieces on a 64 x 64 grid: the largest bright patch was never the lips, even
 * against the local median), and the motion over all frames (the eyes'
 * registration errors moved more than the lips). Not wrapped: a plain C++
 * helper of Model.
 */
#ifndef MouthRegion_h
#define MouthRegion_h

#include "ArticulateModelModule.h" // For export macro
#include "WeightedPCA.h"

#include <functional> // For std::function

class vtkPolyData;

namespace articulate
{
struct ARTICULATEMODEL_EXPORT MouthRegionOptions
{
  /// About this many frames of each kind (speaking, silent) are looked at,
  /// evenly spread over the corpus.
  int SampleFrames = 200;
  /// Active vertices: above this fraction of the 99th percentile of activity.
  double ActivityFraction = 0.2;
  /// The region reaches this far (mm) around the active patch.
  double Margin = 10.0;
  /// The ranks sharing the frames (nullptr: this process alone): the frames
  /// looked at are those one process would look at, gathered on every rank.
  RankCommunicator* Communicator = nullptr;
};

/**
 * Weights (one per vertex; 1 in the region, 0 elsewhere) from the source's
 * vectors; `speaking(j)`, called after vector j was read, says whether it is
 * a speaking frame (1), a silent one (0) or unlabelled (-1, not used).
 * `reference` gives the mesh's polygons (their edges join active vertices).
 * Throws std::runtime_error when there are fewer than 3 frames of either
 * kind, or nothing moves.
 */
ARTICULATEMODEL_EXPORT Eigen::VectorXd FindMouthRegion(ShapeVectorSource& source,
  const std::function<int(Eigen::Index)>& speaking, vtkPolyData* reference, const MouthRegionOptions& options);
} // namespace articulate

#endif
