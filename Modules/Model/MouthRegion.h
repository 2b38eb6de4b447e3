/**
 * @file MouthRegion.h
 * @brief The mouth region of the weighted PCA (thesis 8.4.1), found from the white lipstick.
 *
 * The actor's lips carry white lipstick (thesis 7.1), the brightest large
 * patch of a registered face: the vertices brighter than Contrast times the
 * median texture, joined along the mesh's edges; the largest such patch and
 * the bright patches within Margin mm of it are the lips (the white make-up
 * markers elsewhere are small patches, and the teeth are gone after
 * preprocessing). The region is every vertex within Margin mm of the lips: the mouth, its corners and the chin's top, without eyes and
 * brows, whose blinks would otherwise pull the components. Not wrapped: a
 * plain C++ helper of Model.
 */
#ifndef MouthRegion_h
#define MouthRegion_h

#include "ArticulateModelModule.h" // For export macro

#include <Eigen/Dense> // For Eigen::VectorXd

class vtkPolyData;

namespace articulate
{
struct ARTICULATEMODEL_EXPORT LipstickRegionOptions
{
  /// Lipstick is brighter than this many times the median texture (the same
  /// factor as vtkMouthCavityFilter's lipstick search).
  double Contrast = 1.3;
  /// The region reaches this far (mm) from the lips.
  double Margin = 15.0;
  /// Fewer lipstick vertices than this: no lips found (a marker is ~10).
  int MinimumVertices = 20;
};

/**
 * Weights (one per vertex of `face`, which needs a `Texture` point array and
 * polygons): 1 within Margin of the lips, 0 elsewhere. Throws
 * std::runtime_error when the face has no texture or no patch of lipstick
 * (suggesting `--region face` or a region file).
 */
ARTICULATEMODEL_EXPORT Eigen::VectorXd FindLipstickRegion(vtkPolyData* face, const LipstickRegionOptions& options);
} // namespace articulate

#endif
