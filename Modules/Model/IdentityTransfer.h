/**
 * @file IdentityTransfer.h
 * @brief Another person's face on the viseme model: Eqs 9.1-9.6, and articulation in proportion to it.
 *
 * Plain C++ kernel of the Model module. With the viseme model's neutral
 * face fitted into the identity model (IdentityFit.h: S_viseme and the
 * mapping of each of its vertices onto the identity model's surface) and a
 * novel person's head S_novel in the identity model, the morph
 * Delta S_morph = S_novel - S_viseme (Eqs 9.3-9.5) is read at every mapped
 * vertex and turned back into the face's frame: Delta V_morph, and the novel
 * neutral face V_novel = V_viseme + Delta V_morph (Eq. 9.6).
 *
 * The thesis stops there, and notes that "speech cannot be transferred to a
 * novel face directly; the shape of the mouth differs from one person to the
 * other": the recorded actor's displacements are added to the new face
 * unchanged (Method Naive). Method LocalFrames carries each displacement
 * through the local linear map between the two neutral faces at its vertex:
 * the tangent plane's directions to where the neighbourhood's offsets go on
 * the new face (a Gaussian-weighted least-squares fit over FrameRadius), the
 * normal to the new tangent plane's normal, so that a mouth a fifth wider
 * spreads a fifth further and a longer jaw drops the chin further for the
 * same opening, as in deformation transfer (Sumner & Popovic 2004) on
 * displacements. The change of relief (fuller lips) is low-passed first
 * (MorphSmoothing): its slopes are shape, and fuller lips open as others do.
 */
#ifndef IdentityTransfer_h
#define IdentityTransfer_h

#include "ArticulateModelModule.h" // For export macro
#include "IdentityFit.h"

#include <vector> // For std::vector

namespace articulate
{
/**
 * Delta V_morph (3 x m, the face's frame) of Eq. 9.6 for a face fitted as
 * `fit` (its mapping onto the identity model), from the fitted head
 * `visemeHead` (S_viseme) to `novelHead` (S_novel), both shape vectors of the
 * identity model. Vertices the fit left unmapped (a scan's edge beyond
 * OutlierDistance) take the Gaussian-weighted mean morph of the mapped ones
 * around them (`fillRadius` mm), or the nearest's.
 */
ARTICULATEMODEL_EXPORT Eigen::Matrix3Xd MorphOnFace(const IdentityFitResult& fit, const Eigen::Matrix3Xd& face,
  const Eigen::Ref<const Eigen::VectorXd>& visemeHead, const Eigen::Ref<const Eigen::VectorXd>& novelHead,
  double fillRadius = 15.0);

/**
 * The local linear maps J_i (one 3 x 3 per vertex) from the face `from` to
 * the face `to` (3 x m each, the same vertices): on the tangent plane T_i of
 * `from` (the neighbourhood's two main directions), J_i T_i = M_i minimising
 * sum_j w_ij |(to_j - to_i) - M_i T_i^T (from_j - from_i)|^2 over the
 * vertices within `radius` mm (w Gaussian, sigma radius / 2); the normal of
 * `from` goes to the unit normal of M_i's plane. The morph's part along the
 * normal (the relief's change: fuller lips) is first low-passed (Gaussian,
 * `smoothing` mm; 0: not), so that its slopes do not count as a stretch.
 */
ARTICULATEMODEL_EXPORT std::vector<Eigen::Matrix3d> LocalLinearMaps(
  const Eigen::Matrix3Xd& from, const Eigen::Matrix3Xd& to, double radius, double smoothing);
} // namespace articulate

#endif
