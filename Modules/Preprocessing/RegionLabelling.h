/**
 * @file RegionLabelling.h
 * @brief Regions of a binary image by two-pass labelling with a union-find (thesis Algorithms 1-2), and the holes of a mask.
 *
 * Plain C++ kernel of the Preprocessing module, on images of W x H pixels in
 * row order (row 0 first, as VTK stores them). The holes are the invalid
 * regions the face encloses (not connected to the image border, where the
 * background is), up to a size.
 */
#ifndef RegionLabelling_h
#define RegionLabelling_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <utility> // For std::pair
#include <vector>  // For std::vector

namespace articulate
{
/// The runs of a row's nonzero pixels, [first, last) each, in order (appended
/// to `runs`).
ARTICULATEPREPROCESSING_EXPORT void AppendRowRuns(
  const std::uint8_t* row, int width, std::vector<std::pair<int, int>>& runs);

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
} // namespace articulate

#endif
