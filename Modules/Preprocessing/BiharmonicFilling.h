/**
 * @file BiharmonicFilling.h
 * @brief The biharmonic filling of one hole of a scan frame, with a robust border.
 *
 * Plain C++ kernel of the Preprocessing module, beyond the thesis (7.2 fills
 * by smoothed derivatives). A hole's pixels get the surface of least energy
 *
 *   E = sum |L z|^2 + Tension * sum |grad z|^2 + sum_band w_k |z_k - z_k^obs|^2
 *
 * where L is the 5-point Laplacian (the curvature; its normal equations are
 * the biharmonic equation) and the gradient a membrane term. Over a length
 * of l pixels the curvature costs about 1 / l^2 of the membrane, so holes
 * wider than about 1 / sqrt(Tension) pixels keep the border's slopes (a
 * valley beside the nose bends back), narrower ones are spanned flat (their
 * border's slopes are mostly the decoder's noise).
 *
 * The valid pixels within SoftBorderWidth steps of the hole are data, not
 * constraints: a decoder's pixels next to a shadow are its least reliable,
 * and one wrong one would otherwise set the slope of the whole filling. Their
 * weights w_k = 1 / (1 + (r_k / BorderNoise)^2) (Cauchy) are found by
 * iteratively reweighted least squares from the residual r_k of the last
 * solution. The valid pixels beyond the band are fixed. One sparse Cholesky
 * factorization (the band weighted 1) serves every channel (x, y, z); the
 * reweighted systems are solved by conjugate gradients it preconditions.
 * Holes of CoarseHoleSize pixels or more (the projector's shadow beside the
 * nose) are solved the same way on 2 x 2 blocks and interpolated back.
 */
#ifndef BiharmonicFilling_h
#define BiharmonicFilling_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <cstddef> // For std::size_t
#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATEPREPROCESSING_EXPORT BiharmonicFillOptions
{
  /// The membrane's weight beside the curvature (1: holes wider than about a
  /// pixel keep their border's slopes; on the Preprocessing benchmark's
  /// decoded frames the best of 1, 10 and 100 with the default band).
  double Tension = 1.0;
  /// Valid pixels this close (4-connected steps) to the hole are robust data.
  int SoftBorderWidth = 8;
  /// The Cauchy scale of the border's data term, in the channels' unit (mm):
  /// about twice a decoder's per-pixel noise.
  double BorderNoise = 1.0;
  /// Reweighting iterations of the border (0: every border pixel weight 1).
  int RobustIterations = 1;
  /// Holes of at least this many pixels are solved at half resolution (2 x 2
  /// blocks, the soft border in half as many rings, the energy's rows scaled
  /// to the same surface) and interpolated back: a quarter of the unknowns.
  /// 0: every hole at full resolution. On the Preprocessing benchmark's
  /// decoded frames (640 x 480) 2000 gave the same depth error as full
  /// resolution (2.930 mm), the factorizations 16.6 -> 4.6 ms a frame and
  /// the holes 46 -> 29 ms; 500 gave 2.918 mm and 27 ms, but on the mouth
  /// test's smaller scans holes of 1,500-2,000 pixels came out 10 % worse
  /// than at full resolution (BENCHMARKS.md, 2026-12-18).
  long CoarseHoleSize = 2000;
};

/**
 * Fills the `hole` pixels (one 4-connected hole; the channels hold a first
 * guess there, e.g. the linear filling) of each channel, from the pixels
 * where `known` is 1. Pixels neither in the hole nor known take no part.
 * Only the hole's pixels change. `scratch` is an image-sized array of -1,
 * returned so (it lets many holes share one allocation). Returns false,
 * leaving the channels as they were, where the system cannot be solved.
 */
ARTICULATEPREPROCESSING_EXPORT bool FillHoleBiharmonic(const std::vector<std::size_t>& hole,
  std::vector<std::vector<float>*>& channels, const std::vector<std::uint8_t>& known, int width, int height,
  const BiharmonicFillOptions& options, std::vector<int>& scratch);
} // namespace articulate

#endif
