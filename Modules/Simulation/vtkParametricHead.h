/**
 * @file vtkParametricHead.h
 * @brief The virtual actor's built-in face and how articulation moves it.
 *
 * Plain C++ kernel of the Simulation module: a head made by our code, so the
 * demo needs no external file. The skin is a grid over (phi, y), phi around
 * the head's vertical axis (the cylindrical map of thesis Eq. 8.1), with
 * forehead, brow ridges, eye sockets with eyeballs, nose, cheeks, lips and
 * chin as smooth bumps on an ellipsoidal skull. The mouth is a slit: the grid
 * row of the mouth line is doubled, and between the two rows there is no
 * surface where the lips are, so the mouth opens. Teeth (upper fixed, lower on
 * the jaw), a tongue and the back of the mouth cavity sit behind the lips.
 *
 * Units mm; x to the actor's left, y up, z out of the face (towards the
 * scanner). Articulate() moves the vertices for one articulation (see
 * vtkCoarticulationModel.h): the jaw turns about an axis below the ears, the
 * lip gap is lip_open x 22 mm at the middle (lens-shaped to the corners), less
 * what lip_press seals; spread (7 mm a corner), rounding (the mouth half as
 * wide, 9 mm of protrusion), upper-lip raise, lower-lip tuck and the tongue
 * tip (18 mm forward) act on the lip and tongue regions.
 */
#ifndef vtkParametricHead_h
#define vtkParametricHead_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkCoarticulationModel.h"     // For Articulation

#include <array>  // For std::array
#include <vector> // For std::vector

namespace articulate
{
/// Region codes of the `Region` point array of the actor's mesh.
enum FaceRegion
{
  RegionSkin = 0,
  RegionUpperLip = 1,
  RegionLowerLip = 2,
  RegionRigid = 3, ///< forehead, nose bridge, temples: what head alignment uses
  RegionEye = 4,
  RegionTeeth = 5,
  RegionTongue = 6,
  RegionMouthCavity = 7 ///< the inside of the mouth behind teeth and tongue
};

struct ARTICULATESIMULATION_EXPORT HeadOptions
{
  /// Grid spacing: degrees around the head and mm up it.
  double PhiStep = 2.5;
  double HeightStep = 2.5;
};

class ARTICULATESIMULATION_EXPORT ParametricHead
{
public:
  explicit ParametricHead(const HeadOptions& options = {});

  using Point = std::array<double, 3>;
  const std::vector<Point>& GetRestPoints() const { return this->Rest; }
  /// Quads (skin, teeth) and triangles (tongue) as vertex id lists.
  const std::vector<std::vector<long long>>& GetCells() const { return this->Cells; }
  const std::vector<int>& GetRegions() const { return this->Regions; }

  /// The vertices moved by an articulation.
  std::vector<Point> Articulate(const Articulation& a) const;

  ///@{
  /// Landmarks: vertex ids.
  long long UpperLipCenter = -1; ///< inner edge of the upper lip, middle
  long long LowerLipCenter = -1; ///< inner edge of the lower lip, middle
  long long MouthCornerLeft = -1;
  long long MouthCornerRight = -1;
  long long NoseTip = -1;
  long long ChinTip = -1;
  ///@}

  /// Where the lips meet at rest (y of the mouth line), mm; half the mouth's width.
  static constexpr double MouthLine = -48.0;
  static constexpr double MouthHalfWidth = 24.0;

private:
  std::vector<Point> Rest;
  std::vector<std::vector<long long>> Cells;
  std::vector<int> Regions;
  // Per vertex: weights of the upper lip, lower lip and jaw, and for the
  // tongue how much of the tip it is.
  std::vector<double> UpperLip, LowerLip, Jaw, TipWeight;
  // Lip edge vertices (the slit): +1 upper, -1 lower, 0 not on the edge.
  std::vector<int> LipEdge;
};
} // namespace articulate

#endif
