/**
 * @file FaceShape.h
 * @brief Who the virtual actor is: the shape parameters of an identity (thesis chapter 9).
 *
 * Plain C++ kernel of the Simulation module. The thesis relates one actor's
 * articulation to an identity model of many people's faces; the simulator
 * makes those people, with truth. An identity is a smooth deformation of the
 * built-in head: the face's relief (nose, lips, chin, cheeks, brows) scaled
 * where it is made, then a warp of the whole head - wider or narrower, taller,
 * deeper, a longer jaw, a wider mouth, eyes further apart. The rig moves the
 * canonical face, and each vertex's motion is carried by the local stretch of
 * the warp where the vertex sits at rest (the warp's Jacobian there: the
 * motion belongs to the tissue, not to the place it moves to), so every
 * identity articulates in proportion to its own anatomy (a wider mouth
 * spreads further, a longer jaw drops the chin further) and a vertex id is the
 * same point of the face in every identity: the correspondence the truth of
 * an identity transfer needs. The relief's change is not a stretch: fuller
 * lips move as the built-in lips do, from where they are.
 * All parameters at their defaults give the head the simulator always had.
 */
#ifndef FaceShape_h
#define FaceShape_h

#include "ArticulateSimulationModule.h" // For export macro

#include <array>  // For std::array
#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct ARTICULATESIMULATION_EXPORT FaceShape
{
  ///@{
  /// Scales of the whole head about its centre (x across, y up, z forward).
  double FaceWidth = 1.0;
  double FaceHeight = 1.0;
  double FaceDepth = 1.0;
  ///@}
  /// Stretch of the lower face below the mouth (the chin's distance from it).
  double JawLength = 1.0;
  /// Stretch across the mouth region (the mouth's width and the lips' reach).
  double MouthWidth = 1.0;
  /// How far each eye sits further out than the built-in head's, mm.
  double EyeSpacing = 0.0;
  ///@{
  /// Relief amplitudes: nose, lips, chin, cheeks, brow ridges.
  double NoseSize = 1.0;
  double LipFullness = 1.0;
  double ChinProminence = 1.0;
  double CheekFullness = 1.0;
  double BrowRidge = 1.0;
  ///@}
  ///@{
  /// Relief widths: the nose's, the lips' height, the chin's. Unlike the
  /// amplitudes these change the face nonlinearly, as real faces differ: no
  /// linear model of a few dozen heads spans them exactly.
  double NoseWidth = 1.0;
  double LipHeight = 1.0;
  double ChinWidth = 1.0;
  ///@}
  ///@{
  /// The person's own detail: smooth bumps of the face drawn from DetailSeed
  /// (DetailCount of them, heights normal with DetailAmplitude mm, 8-20 mm
  /// wide, anywhere on the front of the face). No parameter of the others
  /// makes them: like real faces, a person is more than a few numbers, and a
  /// model of other people reaches them only approximately. 0 mm: none.
  unsigned DetailSeed = 0;
  double DetailAmplitude = 0.0;
  ///@}

  /// One bump of the detail: centre x, y, width, height (mm).
  struct Bump
  {
    double X, Y, Width, Height;
  };
  /// The detail's bumps (none when DetailAmplitude is 0).
  std::vector<Bump> DetailBumps() const;

  /// True for the built-in actor (every parameter at its default).
  bool IsDefault() const;
  /// The warp of the canonical head (mm) into this identity's.
  std::array<double, 3> Warp(const std::array<double, 3>& canonical) const;
  /// A vertex at `rest` moved by the rig to `moved` (both canonical), in this
  /// identity: Warp(rest) + J(rest) (moved - rest), J the warp's Jacobian.
  std::array<double, 3> Carry(const std::array<double, 3>& rest, const std::array<double, 3>& moved) const;
  /// JSON object of the parameters ("format": "articulate-face-shape").
  std::string ToJSON() const;
};

/**
 * An identity drawn at random (seeded): each parameter normal about its
 * default with the spread of adult faces (a few per cent in the head's
 * proportions, 10-25 % in the relief), cut at 2.5 standard deviations, and
 * the person's own detail (DetailSeed = seed, 1 mm).
 */
ARTICULATESIMULATION_EXPORT FaceShape DrawFaceShape(unsigned seed);

/// The parameters of a JSON object (as ToJSON writes; missing keys keep
/// their default); std::runtime_error "WHERE: reason" for unknown keys,
/// values that are not numbers or lie outside what the warp keeps smooth.
ARTICULATESIMULATION_EXPORT FaceShape FaceShapeFromJSON(const std::string& text, const std::string& where);
} // namespace articulate

#endif
