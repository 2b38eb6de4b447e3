/**
 * @file StripeSmoothing.h
 * @brief Stripe smoothing (thesis 7.2): a horizontal binomial filter over the valid pixels.
 *
 * Plain C++ kernel of the Preprocessing module: against the residue of the
 * projected fringes, which run along the image's columns.
 */
#ifndef StripeSmoothing_h
#define StripeSmoothing_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

namespace articulate
{
/// Horizontal binomial smoothing of the valid pixels of each channel
/// (invalid neighbours left out and the weights renormalized), `passes` times.
ARTICULATEPREPROCESSING_EXPORT void SmoothRows(const std::vector<std::vector<float>*>& channels,
  const std::vector<std::uint8_t>& valid, int width, int height, int kernelSize, int passes);
/**
 * Vertical binomial smoothing of the valid pixels of each channel (beyond the
 * thesis, against the decoder's per-pixel phase noise, which the rows' filter
 * halves only), `passes` times, respecting edges: a neighbour whose `guide`
 * channel (the depth) differs from the pixel's by more than `edgeStop` is
 * left out like an invalid one, so the lids, brows and lips keep their steps.
 */
ARTICULATEPREPROCESSING_EXPORT void SmoothColumns(std::vector<std::vector<float>*> channels, int guide,
  const std::vector<std::uint8_t>& valid, int width, int height, int kernelSize, int passes, double edgeStop);
} // namespace articulate

#endif
