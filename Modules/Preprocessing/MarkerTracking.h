/**
 * @file MarkerTracking.h
 * @brief Finding and tracking the white make-up markers in scan textures (thesis 8.1).
 *
 * Plain kernels under vtkMarkerTracker. Images are W x H float textures in
 * VTK order with a validity mask. Thesis 8.1: square 10 x 10 patches over
 * each marker are matched in the next frame in a 20 x 20 neighbourhood by
 * the smallest sum of squared differences; markers that match weakly follow
 * their neighbours (springs); the trajectories are smoothed.
 */
#ifndef MarkerTracking_h
#define MarkerTracking_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATEPREPROCESSING_EXPORT MarkerImage
{
  int Width = 0, Height = 0;
  std::vector<float> Texture;
  std::vector<std::uint8_t> Valid;
};

struct ARTICULATEPREPROCESSING_EXPORT MarkerOptions
{
  double Contrast = 40.0;  ///< grey levels above the local mean that make a marker pixel
  int Background = 31;     ///< side of the local mean's window (pixels)
  double MergeDistance = 6.0; ///< pixels: blobs closer than this are one marker
  int MinimumArea = 3;     ///< pixels of the smallest marker
  int MaximumExtent = 24;  ///< pixels: blobs wider or taller (lipstick, eyes' glints joined) are not markers
  double MaximumElongation = 2.5; ///< bounding box's longer over shorter side
  int Patch = 10;          ///< template side (thesis: 10)
  int Search = 20;         ///< neighbourhood side (thesis: 20)
  /// A match is weak when its mean squared difference per pixel exceeds this
  /// (grey levels squared); weak markers follow their neighbours.
  double WeakMatch = 400.0;
  int Neighbours = 4;      ///< markers a weak one follows (springs)
};

/// A marker's position (pixel coordinates, VTK order) in one frame.
struct ARTICULATEPREPROCESSING_EXPORT MarkerPosition
{
  double U = 0, V = 0;
  double Score = 0; ///< mean squared difference of the match (0 in the first frame)
  bool Weak = false; ///< placed by its neighbours, not by its own match
  bool Lost = false; ///< outside the image or on invalid pixels
};

/// White blobs that are markers (after a 5 x 5 binomial blur): centroids
/// weighted by their brightness above the local mean, blobs closer than
/// MergeDistance merged.
ARTICULATEPREPROCESSING_EXPORT std::vector<MarkerPosition> DetectMarkers(const MarkerImage& image, const MarkerOptions& options = {});

/// Each marker of `previous` (positions in `before`) matched in `after`.
ARTICULATEPREPROCESSING_EXPORT std::vector<MarkerPosition> TrackMarkers(const MarkerImage& before, const MarkerImage& after,
  const std::vector<MarkerPosition>& previous, const MarkerOptions& options = {});

/// Trajectories (frames x markers) smoothed in time with a [1 2 1] / 4
/// binomial, `passes` times; lost positions are left as they are.
ARTICULATEPREPROCESSING_EXPORT void SmoothTrajectories(std::vector<std::vector<MarkerPosition>>& tracks, int passes);

/// The same smoothing of 3D trajectories (frames x markers x (x, y, z));
/// NaN (lost) positions and their neighbours are left as they are.
ARTICULATEPREPROCESSING_EXPORT void SmoothPointTrajectories(std::vector<std::vector<std::vector<double>>>& points, int passes);

/**
 * The markers on rigid regions: those whose 3D distances to the other
 * markers vary least over the sequence. `points` is frames x markers of x, y,
 * z (NaN where lost). A marker's spread is the median, over the others, of
 * the standard deviation of their distance; the rigid ones are those whose
 * spread is below `factor` times the lowest quarter's median spread, at
 * least `minimum`.
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<bool> RigidMarkers(
  const std::vector<std::vector<std::vector<double>>>& points, double factor = 2.0, int minimum = 4);
/**
 * The markers of another sequence matched to the reference's: `points` and
 * `reference` are 3D marker positions (NaN where lost) of one frame each.
 * The head sits elsewhere in another sequence (turned, too, in another
 * sitting position), and each set may hold markers the other lost, so the
 * two sets are aligned first: the rigid motion of three markers whose
 * distances to each other match three of the reference's, the one that
 * brings the most markers within `tolerance` (distances do not change under
 * a rigid motion; the centroids, which extra markers move, only where no
 * triplet does better), refined by iterative closest points (Umeyama's
 * rigid fit). Then each reference marker goes to the closest marker within
 * `tolerance` mm, one each. Returns, per marker of `points`, the index of
 * its reference marker or -1.
 */
ARTICULATEPREPROCESSING_EXPORT std::vector<int> MatchMarkerSets(const std::vector<std::vector<double>>& reference,
  const std::vector<std::vector<double>>& points, double tolerance = 4.0);
} // namespace articulate

#endif
