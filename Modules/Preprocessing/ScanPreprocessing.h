/**
 * @file ScanPreprocessing.h
 * @brief The clean-up of scan frames in their array form (thesis 7.2-7.3).
 *
 * Plain C++ kernel of the Preprocessing module, on images of W x H pixels in
 * row order (row 0 first, as VTK stores them):
 * - Holes: the invalid regions the face encloses (not connected to the image
 *   border, where the background is), up to a size.
 * - Hole filling (7.2): each hole row by row by linear interpolation between
 *   the valid pixels on either side (column by column where a row has no two
 *   sides), then a number of iterations, along rows and columns alternately,
 *   that smooth the first derivative across the filled run with a normalized
 *   binomial kernel and integrate it again, the run's ends held at the valid
 *   pixels: the flat filling is "pushed out" until it continues the
 *   surrounding surface. Only filled pixels change.
 * - The mouth cavity (7.2, end): a membrane from the inner border of the lips
 *   bent away from the camera, a purely concave surface.
 * - Stripe smoothing (7.2): a horizontal binomial filter over valid pixels
 *   against the residue of the projected fringes.
 * - Teeth and tongue (7.3): edges (the mask, depth jumps or the white
 *   lipstick), dilated and eroded without degeneration (Fig. 7.8), merged with
 *   the source edges; regions by two-pass labelling with a union-find
 *   (Algorithms 1-3); all but the largest region in the region of interest
 *   are removed.
 */
#ifndef ScanPreprocessing_h
#define ScanPreprocessing_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <array>   // For std::array
#include <cstdint> // For uint8_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
/// The normalized binomial kernel of `size` taps (odd, >= 1): C(size-1, k) / 2^(size-1).
ARTICULATEPREPROCESSING_EXPORT std::vector<double> BinomialKernel(int size);

/**
 * Labels of the 4-connected regions of pixels where `inside` is 1 (0 for the
 * others), numbered 1, 2, ... in order of their first pixel; two passes with
 * a union-find of the labels (the thesis's Algorithms 1-2). `areas` gets each
 * label's pixel count (index 0 unused).
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<int> LabelRegions(
  const std::vector<std::uint8_t>& inside, int width, int height, std::vector<long>* areas = nullptr);

/// The holes of a mask: invalid pixels in regions that touch no image border
/// and have at most maxArea pixels (<= 0: any size).
ARTICULATEPREPROCESSING_EXPORT std::vector<std::uint8_t> FindHoles(
  const std::vector<std::uint8_t>& valid, int width, int height, long maxArea);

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

/// Horizontal binomial smoothing of the valid pixels (invalid neighbours left
/// out and the weights renormalized), `passes` times.
ARTICULATEPREPROCESSING_EXPORT void SmoothRows(std::vector<float>& values, const std::vector<std::uint8_t>& valid,
  int width, int height, int kernelSize, int passes);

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
};

/**
 * The teeth and tongue (7.3): the valid pixels of the region of interest
 * outside its largest edge-bounded region. Returns the mask to remove.
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<std::uint8_t> FindMouthInterior(const std::vector<float>& z,
  const std::vector<float>& texture, const std::vector<std::uint8_t>& valid, int width, int height,
  const MouthOptions& options);
struct ARTICULATEPREPROCESSING_EXPORT Similarity
{
  double Matrix[12] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0 }; ///< s R | t, 3 x 4, row major
  double Scale = 1.0;
  double Residual = 0.0; ///< RMS distance of the points after the transform
};

/**
 * 3D-3D absolute orientation (thesis 8.1.1): the similarity (with scale, or
 * rigid) that maps `from` onto `to` in the least-squares sense (Umeyama's
 * closed form). Throws with fewer than 3 pairs.
 */
ARTICULATEPREPROCESSING_EXPORT Similarity AbsoluteOrientation(const std::vector<std::array<double, 3>>& from,
  const std::vector<std::array<double, 3>>& to, bool withScale);
} // namespace articulate

#endif
