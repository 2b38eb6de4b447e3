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
 */
#ifndef HoleFilling_h
#define HoleFilling_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

namespace articulate
{
/// The normalized binomial kernel of `size` taps (odd, >= 1): C(size-1, k) / 2^(size-1).
ARTICULATEPREPROCESSING_EXPORT std::vector<double> BinomialKernel(int size);


struct ARTICULATEPREPROCESSING_EXPORT HoleFillOptions
{
  int KernelSize = 9;  ///< binomial taps for the derivative (thesis: 9)
  int Iterations = 10; ///< smoothing iterations, rows and columns alternately (thesis: 10)
  /// Valid pixels this close (4-connected steps) to a hole are filled too:
  /// a shadow's edge is where a decoder's pixels are least reliable.
  int BorderWidth = 0;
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
