/**
 * @file CylindricalCorrespondence.h
 * @brief The viseme face's vertices on the identity model's head by optical flow in the cylindrical representation (thesis 8.2, 9.1).
 *
 * Plain C++ kernel of the Model module. Closest points (IdentityFit.h) put
 * each vertex of the face where the fitted head's surface is nearest, which
 * slides along the surface where the fitted head's features (nose, lips,
 * chin) lie elsewhere than the face's. Thesis 9.1 relates the viseme model
 * to the identity model as the registration relates two scans: both surfaces
 * are projected around the head's vertical axis into maps of the radius
 * (the cylindrical representation of Eq. 8.1), the registration's optical
 * flow (OpticalFlowEstimation.h) finds where each cell of the face's map
 * lies in the head's, and a vertex's point on the head is the surface the
 * head's map shows where the flow lands.
 */
#ifndef CylindricalCorrespondence_h
#define CylindricalCorrespondence_h

#include "ArticulateModelModule.h" // For export macro
#include "IdentityFit.h"

#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATEMODEL_EXPORT CylindricalCorrespondenceOptions
{
  /// The maps' cell size on the surface (mm).
  double CellSize = 1.0;
  /// The flow's pyramid levels (0: as many as keep 32 cells).
  int Levels = 0;
  /// Laplacian pyramid: the features lead rather than the head's overall
  /// shape, which differs between the two surfaces (thesis 8.2).
  bool Laplacian = true;
};

/**
 * Where each vertex of `face` (3 x m, in the identity model's frame, with its
 * triangles) lies on the surface of `head` (a shape vector of the identity
 * model, its triangles `headSurface`): by the flow between their cylindrical
 * radius maps about the vertical axis through `axis` (x, z). Vertices whose
 * flow lands outside the head's map are invalid.
 */
ARTICULATEMODEL_EXPORT std::vector<SurfacePoint> CylindricalCorrespondence(const Eigen::Matrix3Xd& face,
  const Triangles& faceSurface, const Eigen::Ref<const Eigen::VectorXd>& head, const Triangles& headSurface,
  const Eigen::Vector2d& axis, const CylindricalCorrespondenceOptions& options = {});
} // namespace articulate

#endif
