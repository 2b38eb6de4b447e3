/**
 * @file LipstickSearch.h
 * @brief The mouth's region of interest in a scan frame, found from the lipstick (thesis 7.3).
 *
 * Plain C++ kernel of the Preprocessing module. The thesis's actor wore
 * white lipstick so that the lips stand out in the texture. In the face's
 * box (the valid pixels), the mouth is searched in the lower middle (rows are
 * upright: row 0 at the bottom); there the lipstick is what is bright against
 * its neighbourhood, not in absolute terms, because the projector's light
 * falls off across the face far more than lipstick stands out. Its blobs
 * wider than the markers (dots) are the lips; their box, grown on every side
 * (an open mouth may show only one lip's lipstick), is the region. The
 * constants below are the ones the filter has always used, named.
 */
#ifndef LipstickSearch_h
#define LipstickSearch_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <array>   // For std::array
#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATEPREPROCESSING_EXPORT LipstickSearchOptions
{
  /// The search box: the face's box less 1/SideMarginDivisor of its width on
  /// the left and right, and its lowest SearchHeightNumerator /
  /// SearchHeightDenominator.
  int SideMarginDivisor = 4;
  int SearchHeightNumerator = 2, SearchHeightDenominator = 5;
  /// The neighbourhood: a window of +-(face width / HalfWindowDivisor),
  /// an eighth of the face's width, at least +-MinimumHalfWindow pixels.
  int HalfWindowDivisor = 16;
  int MinimumHalfWindow = 2;
  /// Bright: at least BrightRatio times the neighbourhood's mean texture;
  /// with BrightRatio 0, at least AbsoluteThreshold (a grey value).
  double BrightRatio = 1.25;
  double AbsoluteThreshold = 0.0;
  /// Hysteresis: the lips' box widened to the columns of the pixels joined
  /// to the lip blobs at least WeakBrightRatio times their neighbourhood's
  /// mean (the mouth's corner away from the projector is dimmer). Sideways
  /// only: below an open mouth the chin can be as bright. 0: off.
  double WeakBrightRatio = 1.1;
  /// Lip blobs are wider than the face's width / BlobWidthDivisor.
  int BlobWidthDivisor = 10;
  /// The lips' box grown by its width / GrowthDivisor + 1 on its left and
  /// right, and by its width / VerticalGrowthDivisor + 1 above and below.
  /// Sideways further: the mouth's corners, dim and moving, are what a box
  /// of the lipstick misses (of the garbage pixels a decoder keeps over the
  /// preprocessing benchmark's sequence, 983 outside the region grown by a
  /// third sideways, 1,547 by a quarter); below an open mouth lies the chin,
  /// whose holes a taller box would take for the cavity.
  int GrowthDivisor = 3;
  int VerticalGrowthDivisor = 4;
};

/**
 * The mouth's region (i0, i1, j0, j1, inclusive) in a frame of W x H pixels
 * (row 0 first): the grown box of the lipstick, or the search box where no
 * lipstick is found. `found` says which. Throws where no pixel is valid.
 */
ARTICULATEPREPROCESSING_EXPORT std::array<int, 4> FindLipstickRegion(const std::vector<float>& texture,
  const std::vector<std::uint8_t>& valid, int width, int height, const LipstickSearchOptions& options = {},
  bool* found = nullptr);
} // namespace articulate

#endif
