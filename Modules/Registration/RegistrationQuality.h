/**
 * @file RegistrationQuality.h
 * @brief Which registered frames are not to be trusted (thesis 8.2, Fig. 8.5), with named thresholds.
 *
 * A frame is flagged when too few of the reference's vertices were found in
 * it, or when its eyes look closed: the flow cannot follow a lid over the
 * iris (Fig. 8.5), so the vertices there are wrong. The eyes are the darkest
 * cells of the reference map's upper half (irises, pupils; the shadow beside
 * the nose is invalid); a lid over them makes those vertices much brighter
 * than in the reference. Flagged frames are what the model leaves out. Not
 * wrapped: the kernel of vtkRegistrationQuality.
 */
#ifndef RegistrationQuality_h
#define RegistrationQuality_h

#include "ArticulateRegistrationModule.h" // For export macro

#include <cstdint> // For std::uint8_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATEREGISTRATION_EXPORT RegistrationQualityOptions
{
  /// Fewer of the reference's vertices found than this share: flagged.
  double MinimumValidFraction = 0.7;
  /// The darkest share of the reference's valid cells in the map's upper half: the eyes.
  double EyeShare = 0.02;
  /// Grey levels brighter than in the reference that make an eye vertex covered.
  double ClosedEyeBrightening = 30.0;
  /// Share of the eye vertices covered above which the eyes look closed.
  double ClosedEyeShare = 0.2;
};

/// An eye vertex of the registered mesh (its index among the reference's
/// valid cells) and the reference's texture there.
struct ARTICULATEREGISTRATION_EXPORT EyeVertex
{
  long long Vertex = 0;
  double Texture = 0.0;
};

/**
 * The eye vertices of a reference map of width x height cells (row-major
 * `valid` and `texture`; rows above the middle are the upper half).
 */
ARTICULATEREGISTRATION_EXPORT std::vector<EyeVertex> FindEyeVertices(const std::vector<std::uint8_t>& valid,
  const std::vector<double>& texture, int width, int height, const RegistrationQualityOptions& options = {});

/**
 * Why a registered frame is not to be trusted, empty when it is: `fraction`
 * the share of the reference's vertices found, `valid` and `texture` the
 * registered vertices'.
 */
ARTICULATEREGISTRATION_EXPORT std::string RegistrationProblemOf(double fraction, const std::vector<std::uint8_t>& valid,
  const std::vector<double>& texture, const std::vector<EyeVertex>& eyes, const RegistrationQualityOptions& options = {});

/// A problem without its per-frame figures ("only 61 %" -> "too few", a
/// parenthesis with a share dropped, a leading "frame N: " dropped): frames
/// are reported by kind.
ARTICULATEREGISTRATION_EXPORT std::string ProblemKind(const std::string& problem);
} // namespace articulate

#endif
