/**
 * @file HoleFilling.h
 * @brief Hole filling (thesis 7.2) and the mouth cavity's concave membrane.
 *
 * Plain C++ kernel of the Preprocessing module (images of W x H pixels, row 0
 * first). Each hole is filled row by row by linear interpolation between the
 * valid pixels on either side (column by column where a row has no two
 * sides), then a number of iterations, along rows and columns alternately,
 * smooth the first derivative across the filled run with a normalized
 * binomial kernel and integrate it again, the run's ends held at the valid
 * pixels: the flat filling is "pushed out" until it continues the
 * surrounding surface. Only filled pixels change. The mouth cavity (7.2, end)
 * is filled the same way, then bent away from the camera: a purely concave
 * surface from the inner border of the lips.
 *
 * The biharmonic filling (beyond the thesis) solves, for each hole, the
 * discrete biharmonic equation (the 5-point Laplacian applied twice) with the
 * two rings of valid pixels around it as its boundary: the surface of least
 * squared curvature that meets the border's values and slopes. It reproduces
 * any cubic surface exactly, and where a slope ends in a valley (the
 * projector's shadow beside the nose) it bends back instead of continuing it.
 * One sparse Cholesky factorization per hole serves every channel.
 */
#ifndef HoleFilling_h
#define HoleFilling_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "BiharmonicFilling.h"             // For BiharmonicFillOptions

#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

namespace articulate
{
/// The normalized binomial kernel of `size` taps (odd, >= 1): C(size-1, k) / 2^(size-1).
ARTICULATEPREPROCESSING_EXPORT std::vector<double> BinomialKernel(int size);


/// How the pixels of a hole are computed from the valid pixels around it.
enum class HoleFillMethod
{
  DerivativeSmoothing, ///< the thesis's (7.2): linear filling, then smoothed derivatives
  Biharmonic           ///< least squared curvature, matching the border's values and slopes
};

struct ARTICULATEPREPROCESSING_EXPORT HoleFillOptions
{
  HoleFillMethod Method = HoleFillMethod::Biharmonic;
  int KernelSize = 9;  ///< DerivativeSmoothing: binomial taps for the derivative (thesis: 9)
  int Iterations = 10; ///< DerivativeSmoothing: iterations, rows and columns alternately (thesis: 10)
  /// Valid pixels this close (4-connected steps) to a hole are filled too:
  /// a shadow's edge is where a decoder's pixels are least reliable (the
  /// thesis: 0).
  int BorderWidth = 2;
  BiharmonicFillOptions Biharmonic; ///< Biharmonic: its membrane and robust border
  /// Biharmonic: where >= 0, only this channel (the depth z) is solved and
  /// the others follow it along their pixel's ray, at their ratio to it from
  /// the linear filling: a camera's point lies on its pixel's ray, whose
  /// x / z and y / z vary slowly across the image (affinely, for a pinhole).
  /// A third of the solves, and no point off its ray. -1: every channel
  /// solved alike.
  int RayDepthChannel = -1;
};

/**
 * Fills the pixels where `hole` is 1 in each of the `channels` images
 * (e.g. x, y, z) from the valid pixels (`valid`, 1) around them, as above.
 * Returns the number of pixels filled (a hole pixel with no valid pixel on
 * its row or column stays as it was and is not counted); `filled` gets them.
 */
ARTICULATEPREPROCESSING_EXPORT long FillHoles(std::vector<std::vector<float>*> channels,
  const std::vector<std::uint8_t>& valid, const std::vector<std::uint8_t>& hole, int width, int height,
  const HoleFillOptions& options = {}, std::vector<std::uint8_t>* filled = nullptr);

/**
 * The mouth cavity: the pixels where `region` is 1 get a membrane (the
 * harmonic interpolation of the valid pixels around the region) pushed away
 * from the camera along z by up to `depth` mm in its middle (a solution of
 * Poisson's equation, zero on the border): concave, meeting the lips.
 */
ARTICULATEPREPROCESSING_EXPORT long FillCavity(std::vector<std::vector<float>*> channels, int depthChannel,
  const std::vector<std::uint8_t>& valid, const std::vector<std::uint8_t>& region, int width, int height,
  double depth);
} // namespace articulate

#endif
