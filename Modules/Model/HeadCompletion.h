/**
 * @file HeadCompletion.h
 * @brief The viseme model's partial face completed into a whole head (thesis 9.1).
 *
 * Plain C++ kernel of the Model module. The scanner sees only the front of
 * the face; the identity model knows whole heads. With the viseme model's
 * neutral face fitted into the identity model (IdentityFit.h), every vertex
 * of the identity model's head is projected onto the face: where it lands on
 * the face (within ProjectionTolerance mm) it takes the face's point, blended
 * into the fitted head over BorderWidth mm from the face's outer border
 * (smoothstep), so that the seam is continuous in position and slope;
 * elsewhere it is the fitted head. The thesis paste is done once, on the
 * neutral face, so every frame shares one head; only the face's region moves
 * with the components (which fade to zero across the border). As the thesis
 * does against the head changing from sample to sample, the head can also
 * be drawn towards the identity model's mean with the distance from the face
 * (BackBlendDistance; off by default, since one fit serves all frames).
 * The mouth's holes and the eyes' are not the border: only the longest
 * boundary loop of the face is.
 */
#ifndef HeadCompletion_h
#define HeadCompletion_h

#include "ArticulateModelModule.h" // For export macro
#include "IdentityFit.h"

#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATEMODEL_EXPORT HeadCompletionOptions
{
  /// Width of the blend from the face's border inwards (mm).
  double BorderWidth = 10.0;
  /// A head vertex belongs to the face when the face passes this close (mm).
  double ProjectionTolerance = 4.0;
  /// Beyond the blend, the head goes to the identity model's mean over this
  /// distance from the face (mm); 0 keeps the fitted head.
  double BackBlendDistance = 0.0;
};

/// Per vertex of the identity model's head: the share of the face (1 inside
/// it, 0 off it) and the face's point it takes (the face's vertices and weights).
struct ARTICULATEMODEL_EXPORT HeadCompletionWeights
{
  std::vector<double> FaceShare;
  std::vector<SurfacePoint> OnFace;
  /// Per vertex: the share of the identity model's mean (BackBlendDistance).
  std::vector<double> MeanShare;
};

/**
 * The weights for the identity model's head `head` (a shape vector of the
 * model, the model's frame) and the face (3 x m points already in the
 * model's frame, and its triangles).
 */
ARTICULATEMODEL_EXPORT HeadCompletionWeights CompletionWeights(const Eigen::Ref<const Eigen::VectorXd>& head,
  const Eigen::Matrix3Xd& face, const Triangles& faceTriangles, const HeadCompletionOptions& options = {});

/// The vertices on the longest boundary loop of a triangle mesh.
ARTICULATEMODEL_EXPORT std::vector<Eigen::Index> OuterBoundary(const Triangles& triangles);
} // namespace articulate

#endif
