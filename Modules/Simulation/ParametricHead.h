/**
 * @file ParametricHead.h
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
 * CoarticulationModel.h): the jaw turns about an axis below the ears, the
 * lip gap is lip_open x 22 mm at the middle (lens-shaped to the corners), less
 * what lip_press seals; spread (7 mm a corner), rounding (the mouth half as
 * wide, 9 mm of protrusion), upper-lip raise, lower-lip tuck and the tongue
 * tip (18 mm forward) act on the lip and tongue regions.
 */
#ifndef ParametricHead_h
#define ParametricHead_h

#include "ArticulateEyeSchedule.h"       // For DrawBlinks, EyelidClosureAt (the blinks)
#include "ArticulateSimulationModule.h" // For export macro
#include "CoarticulationModel.h"     // For Articulation
#include "FaceShape.h"                  // For FaceShape

#include <array>  // For std::array
#include <string> // For std::string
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

/// Emotional expressions of thesis section 8.5, each weighted 0 (neutral) to 1.
struct ARTICULATESIMULATION_EXPORT Expression
{
  double Happiness = 0.0; ///< mouth corners up and out, cheeks raised
  double Sadness = 0.0;   ///< mouth corners down, inner brows raised, lower lip pushed up
  double Fear = 0.0;      ///< brows raised and drawn together, mouth stretched sideways
  double Disgust = 0.0;   ///< upper lip raised, nose wrinkled, brows lowered
};

/// "happiness", "sadness", "fear", "disgust" to a full expression; std::runtime_error otherwise.
ARTICULATESIMULATION_EXPORT Expression MakeExpression(const std::string& name, double weight = 1.0);

struct ARTICULATESIMULATION_EXPORT HeadOptions
{
  /// Grid spacing: degrees around the head and mm up it.
  double PhiStep = 2.5;
  double HeightStep = 2.5;
  /// Who the actor is (FaceShape.h); the default is the built-in actor.
  FaceShape Shape;
};

class ARTICULATESIMULATION_EXPORT ParametricHead
{
public:
  explicit ParametricHead(const HeadOptions& options = {});

  using Point = std::array<double, 3>;

  /**
   * A user's face mesh (points in its own units, polygons) with its landmark
   * map (a JSON file, see Data/landmarks/mediapipe-canonical.json: the inner
   * lip contours, lip centres, mouth corners, nose tip, chin, eye points, in
   * the mesh's vertex ids, and the factor to mm). The mesh is placed and
   * scaled onto the built-in head by its landmarks (least-squares similarity,
   * Umeyama), rigged by the same rules, and gets the same teeth, tongue and
   * mouth cavity; a mouth open at rest is closed by the rig first. Throws
   * std::runtime_error naming what is wrong (a missing key, an id out of
   * range).
   */
  static ParametricHead FromMesh(const std::vector<Point>& points,
    const std::vector<std::vector<long long>>& polygons, const std::string& landmarkFile);

  /// The vertices at rest, in this identity's shape.
  const std::vector<Point>& GetRestPoints() const { return this->Shape.IsDefault() ? this->Rest : this->ShapedRest; }

  /**
   * Makes this head another identity's (FaceShape.h): the rest and every
   * articulation are warped; the rig, the appearance and the vertex ids stay.
   * The relief amplitudes act only where the built-in head is made
   * (HeadOptions::Shape); on a user's mesh only the warp does.
   */
  void SetShape(const FaceShape& shape);
  const FaceShape& GetShape() const { return this->Shape; }
  /// Quads (skin, teeth) and triangles (tongue) as vertex id lists.
  const std::vector<std::vector<long long>>& GetCells() const { return this->Cells; }
  const std::vector<int>& GetRegions() const { return this->Regions; }

  /// The vertices moved by an articulation; eyelidClosure in [0, 1] closes
  /// both eyes (1: shut), which flattens the eye openings.
  std::vector<Point> Articulate(
    const Articulation& a, double eyelidClosure = 0.0, const Expression& expression = {}) const;

  /**
   * Albedo per vertex: skin, white make-up markers (`Data/face_markers.tsv`),
   * white lipstick on the lip borders (the second corpus of the thesis), and
   * the eyes - sclera, iris, pupil - where the lids leave them open.
   */
  std::vector<double> Albedo(double eyelidClosure = 0.0) const;

  /// Markers: their names, whether on a rigid region, and the vertex at each one's centre.
  int GetNumberOfMarkers() const { return static_cast<int>(this->MarkerCentres.size()); }
  const std::string& GetMarkerName(int i) const { return this->MarkerNames[static_cast<std::size_t>(i)]; }
  bool IsMarkerRigid(int i) const { return this->MarkerRigid[static_cast<std::size_t>(i)]; }
  long long GetMarkerVertex(int i) const { return this->MarkerCentres[static_cast<std::size_t>(i)]; }
  /// The marker a vertex is painted with, -1 for none.
  int GetMarkerOf(long long vertex) const { return this->MarkerOf[static_cast<std::size_t>(vertex)]; }

  ///@{
  /// Landmarks: vertex ids.
  long long UpperLipCenter = -1; ///< inner edge of the upper lip, middle
  long long LowerLipCenter = -1; ///< inner edge of the lower lip, middle
  long long MouthCornerLeft = -1;
  long long MouthCornerRight = -1;
  long long NoseTip = -1;
  long long ChinTip = -1;
  ///@}

  /**
   * The landmark map of this head (the JSON format of
   * Data/landmarks/mediapipe-canonical.json, in this head's vertex ids, mm):
   * inner lip contours, lip centres, mouth corners, nose tip, chin and the
   * corners of the eye openings. It is the same for every identity of the
   * built-in head, whose vertex ids are the same points of the face.
   */
  std::string LandmarkMap() const;

  /// Where the lips meet at rest (y of the mouth line), mm; half the mouth's width.
  static constexpr double MouthLine = -48.0;
  static constexpr double MouthHalfWidth = 24.0;

private:
  struct Empty
  {
  };
  explicit ParametricHead(Empty) {}
  // One skin vertex with its rig weights and region: side +1 above the mouth
  // slit, -1 below; edge +1/-1 on the upper/lower lip's inner edge; front the
  // share of it that faces forward.
  void AddSkinVertex(const Point& p, int side, int edge, double front);
  // Teeth, tongue, mouth cavity behind the lips, and the appearance.
  void FinishFace();

  // The rig works on the canonical rest; an identity's warp comes after it.
  std::vector<Point> Rest;
  std::vector<Point> ShapedRest;
  FaceShape Shape;
  std::vector<std::vector<long long>> Cells;
  std::vector<int> Regions;
  // Per vertex: weights of the upper lip, lower lip and jaw, and for the
  // tongue how much of the tip it is.
  std::vector<double> UpperLip, LowerLip, Jaw, TipWeight;
  // Lip edge vertices (the slit): +1 upper, -1 lower, 0 not on the edge.
  std::vector<int> LipEdge;
  // The lips' vertical distance at rest where a mesh has its mouth open (0 for
  // the built-in head), closed first by the rig.
  std::vector<double> RestGap;
  // Appearance: base albedo, markers, and for eye vertices their place in the
  // eye opening (relative to its centre, in units of its half axes; 9 = none).
  std::vector<double> BaseAlbedo;
  std::vector<int> MarkerOf;
  std::vector<long long> MarkerCentres;
  std::vector<std::string> MarkerNames;
  std::vector<bool> MarkerRigid;
  std::vector<double> EyeX, EyeY;
  // The lid edge's width (units of the opening's half height): the mesh's
  // vertical step in the openings.
  double LidEdgeWidth = 0.5;
  // How much of a vertex the lids cover at a closure: 1 outside the eyes, 0
  // to 1 within a row of the lid's edge (Albedo and Articulate share it).
  double LidCover(std::size_t vertex, double closure) const;
};
} // namespace articulate

#endif
