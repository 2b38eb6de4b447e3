/**
 * @file MouthInterior.h
 * @brief Teeth and tongue (thesis 7.3): the edges of the mouth, dilated and eroded without degeneration, and the region they bound.
 *
 * Plain C++ kernel of the Preprocessing module (images of W x H pixels, row 0
 * first): edges (the mask, depth jumps or the white lipstick), dilated and
 * eroded without degeneration (Fig. 7.8), merged with the source edges;
 * regions by two-pass labelling with a union-find (Algorithms 1-3, see
 * RegionLabelling.h); all but the largest region in the region of interest
 * are removed.
 */
#ifndef MouthInterior_h
#define MouthInterior_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

namespace articulate
{
/**
 * Dilation (7.3.1): every pixel under an n x n patch centred on a source edge
 * pixel becomes an edge in the result; `passes` times.
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<std::uint8_t> DilateEdges(
  const std::vector<std::uint8_t>& edges, int width, int height, int patch, int passes);

/**
 * Non-degenerative erosion (Fig. 7.8): an edge pixel stays an edge if the
 * other edge pixels of the n x n patch around it divide the patch's
 * non-edge pixels into two or more 4-connected zones, else it is cleared;
 * `passes` times. Lines stay closed; their ends regress (merge the source
 * edges back afterwards).
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<std::uint8_t> ErodeEdges(
  const std::vector<std::uint8_t>& edges, int width, int height, int patch, int passes);

struct ARTICULATEPREPROCESSING_EXPORT MouthOptions
{
  int Roi[4] = { 0, -1, 0, -1 }; ///< i0, i1, j0, j1 (inclusive); i1 < 0: the whole image
  bool TextureEdges = false;     ///< edges from the white lipstick (second corpus) instead of depth jumps
  double DepthJump = 3.0;        ///< mm between 4-neighbours that makes an edge
  double TextureThreshold = 200; ///< grey value above which the texture is lipstick
  int DilatePatch = 5, DilatePasses = 1;
  int ErodePatch = 5, ErodePasses = 2;
  /// The decoder's reliability: a valid pixel of the region of interest
  /// whose fringe modulation is below this share of the region's median
  /// (the lips' and the skin's) is an edge that no region takes back, so it
  /// is removed. The teeth, tongue and cavity pixels a decoder keeps are
  /// dark or mixed with the lips' rim (their modulation a quarter of the
  /// lips'); their depth may continue the lips, which the depth edges cannot
  /// see. 0: off; used only where a modulation is given.
  double MinimumRelativeModulation = 0.0;
  /// The decoder's fringe residual (its second harmonic over the fringe): a
  /// valid pixel of the region above it is removed, as the unreliable ones
  /// above. On skin and lips it is a few hundredths (the camera's noise); the
  /// mixed rim of the lips over the cavity, which moves between the fringe
  /// images, has ten times that. 0: off; used only where a residual is given.
  double MaximumFringeResidual = 0.0;
};

/// What the decoder and the sequence tell about each pixel beyond its depth
/// and texture; each one optional (empty: not used).
struct ARTICULATEPREPROCESSING_EXPORT MouthEvidence
{
  std::vector<float> Modulation;     ///< the decoder's fringe amplitude (names::Modulation)
  std::vector<float> FringeResidual; ///< the decoder's second harmonic over the fringe (names::FringeResidual)
};

/**
 * The teeth and tongue (7.3): the valid pixels of the region of interest
 * outside its largest edge-bounded region, and those the `evidence` finds
 * unreliable (modulation too low, fringe residual too high). Returns the
 * mask to remove.
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<std::uint8_t> FindMouthInterior(const std::vector<float>& z,
  const std::vector<float>& texture, const std::vector<std::uint8_t>& valid, int width, int height,
  const MouthOptions& options, const MouthEvidence& evidence = {});

/**
 * The mouth cavity to close (7.2, end) once the teeth and tongue are gone:
 * the removed pixels, and the invalid ones joined to them inside the region
 * of interest `roi` (i0, i1, j0, j1, inclusive), unless such a joined region
 * reaches the region's border (then it is not the mouth's inside).
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<std::uint8_t> MouthCavityRegion(const std::vector<std::uint8_t>& removed,
  const std::vector<std::uint8_t>& valid, const int roi[4], int width, int height);
} // namespace articulate

#endif
