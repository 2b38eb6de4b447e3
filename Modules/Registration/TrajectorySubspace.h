/**
 * @file TrajectorySubspace.h
 * @brief A sequence's flows held to a low-rank trajectory subspace, as a plain kernel.
 *
 * A face speaking moves with few degrees of freedom, so the trajectories
 * of its cells over a sequence, t -> F_t(p) for every reference cell p,
 * are combinations of a few temporal bases shared by all cells:
 *
 *   F_t(p) ~ sum_r Q_r(t) L_r(p),  r = 1..R
 *
 * (Garg, Roussos and Agapito, "A variational approach to video
 * registration with subspace constraints", IJCV 2013, Eq. 2). Each frame's
 * flow is estimated alone (thesis 8.3), so its errors are the frame's own:
 * noise where the contrast is low, a lid or a shadow in one frame. The
 * projection onto the R leading bases keeps what the frames agree on.
 * Garg et al. solve for L with the images in a variational energy; here the
 * estimated flows are the data: Q are the R leading eigenvectors of the
 * frames' Gram matrix (the flows as rows), L their least-squares
 * coefficients per cell. With reliability weights, cells a frame could not
 * see (FlowField::Reliable 0) are filled from the subspace and the basis
 * found again (an EM for a low-rank matrix with missing entries).
 */
#ifndef TrajectorySubspace_h
#define TrajectorySubspace_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "OpticalFlowEstimation.h"     // For FlowField

#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATEREGISTRATION_EXPORT TrajectorySubspaceOptions
{
  /// R, the number of temporal bases; 0 leaves the flows as estimated.
  int Rank = 0;
  /// EM rounds that replace the flow at cells the frame found unreliable
  /// by the subspace's value (0: every cell counts as reliable).
  int FillIterations = 0;
};

/**
 * Replaces every frame's flow by its projection onto the R leading
 * trajectory bases of the sequence (all flows the same size, else
 * std::runtime_error). Frames are the rows of a T x 2N matrix, so the cost
 * is one T x T Gram matrix (T^2 N) and its eigenvectors (T^3). Returns the
 * share of the flows' energy (sum of squares) the R bases hold.
 */
ARTICULATEREGISTRATION_EXPORT double ProjectOntoTrajectorySubspace(
  std::vector<FlowField>& flows, const TrajectorySubspaceOptions& options);
} // namespace articulate

#endif
