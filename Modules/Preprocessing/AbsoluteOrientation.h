/**
 * @file AbsoluteOrientation.h
 * @brief 3D-3D absolute orientation (thesis 8.1.1): the least-squares similarity between two point sets.
 *
 * Plain C++ kernel of the Preprocessing module: Umeyama's closed form, as the
 * rigid head alignment of vtkRigidHeadAlignment uses it on marker pairs.
 */
#ifndef AbsoluteOrientation_h
#define AbsoluteOrientation_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <array>  // For std::array
#include <vector> // For std::vector

namespace articulate
{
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
