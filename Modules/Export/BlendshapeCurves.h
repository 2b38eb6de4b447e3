/**
 * @file BlendshapeCurves.h
 * @brief ARKit-style blendshape curves (jawOpen, mouthPucker, ...) from the geometry of an animated face.
 *
 * What Live Link Face, Audio2Face and MetaHuman-style rigs take: per frame a
 * weight in [0, 1] for each of ARKit's 52 face shapes (and, in Live Link
 * Face's files, 9 head and eye angles). We measure the mouth and jaw on five
 * vertices and drive the mouth and jaw curves from them; the others (eyes,
 * brows, cheeks, nose, tongue, head) are written as 0.
 *
 * The vertices (FindLandmarks, from how the face moves over the frames; or
 * given): the lips' middles are the two vertices of one column, within 12 mm
 * of each other, whose heights differ the most over the frames (the mouth
 * opens there most; of the pairs within 90 % of the most, the closest: the
 * inner edges); the corners the vertices on the line where the lips meet
 * (within 3 mm) that move most sideways, on either side; the chin the
 * vertex 15 to 45 mm below the lower lip that moves most up and down (the
 * lower lip itself on a face cut off below the lips: JawOpen then follows
 * it, MouthLowerDown stays 0). Each measure is a displacement
 * from the rest frame (the first, by default: animations and recordings
 * start in silence), "left" is the actor's left (+x in the corpus's camera
 * frame and in the head's):
 *
 * | curve | measure |
 * |---|---|
 * | JawOpen | the chin down |
 * | MouthLowerDownLeft/Right | the lower lip down, less the chin (the lip's own part) |
 * | MouthUpperUpLeft/Right | the upper lip up |
 * | MouthClose | JawOpen less the aperture's opening (the jaw open, the lips not) |
 * | MouthPressLeft/Right | the aperture below rest (lips pressed) |
 * | MouthPucker, MouthFunnel | rounding r (the corners' distance narrowing and the lips forward, the mean of both) split by the aperture a: r (1 - a), r a |
 * | MouthStretchLeft/Right | that corner outwards |
 * | MouthSmileLeft/Right, MouthFrownLeft/Right | that corner up, down |
 * | MouthLeft, MouthRight | the corners' midpoint sideways |
 * | MouthRollLower, MouthRollUpper | that lip backwards (rolled in, tucked) |
 *
 * Each is scaled by its range over the frames given (the 95th percentile of
 * the displacement in the curve's direction is 1) and clamped to [0, 1]. Not
 * wrapped: a plain C++ helper of Export.
 */
#ifndef BlendshapeCurves_h
#define BlendshapeCurves_h

#include "ArticulateExportModule.h" // For export macro

#include <Eigen/Core> // For Eigen::VectorXd

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
namespace blendshapes
{
/// Which way is up and which way the face looks.
enum class Axes
{
  Camera, ///< the corpus's camera frame: y down, z away from the viewer (registered meshes, models)
  YUp     ///< y up, z towards the viewer (the simulator's head, glTF)
};

struct ARTICULATEEXPORT_EXPORT Landmarks
{
  Eigen::Index UpperLip = -1;
  Eigen::Index LowerLip = -1;
  Eigen::Index Chin = -1;
  Eigen::Index LeftCorner = -1;
  Eigen::Index RightCorner = -1;
};

/// The five vertices from the frames' motion (3n vectors, all of one mesh);
/// std::runtime_error when the face does not move so that they can be told.
ARTICULATEEXPORT_EXPORT Landmarks FindLandmarks(const std::vector<Eigen::VectorXd>& frames, Axes axes);

/// Live Link Face's 61 columns after Timecode and BlendShapeCount: ARKit's 52
/// shapes (PascalCase, as its CSV files name them), then head and eye angles.
ARTICULATEEXPORT_EXPORT const std::vector<std::string>& CurveNames();

/// The curves (frames x 61, rows in [0, 1]; angles 0) of the frames, measured from frame `rest`.
ARTICULATEEXPORT_EXPORT Eigen::MatrixXd Curves(
  const std::vector<Eigen::VectorXd>& frames, const Landmarks& landmarks, Axes axes, std::size_t rest = 0);

/**
 * Live Link Face's CSV: `Timecode,BlendShapeCount,EyeBlinkLeft,...`, one
 * line per frame, the timecode HH:MM:SS:FF.mmm at `fps` frames a second.
 */
ARTICULATEEXPORT_EXPORT std::string ToLiveLinkCSV(
  const std::vector<double>& times, const Eigen::MatrixXd& curves, double fps);

/// JSON: `{"fps", "names": [ARKit's camelCase names], "frames": [{"time", "weights": [...]}]}`.
ARTICULATEEXPORT_EXPORT std::string ToJSON(const std::vector<double>& times, const Eigen::MatrixXd& curves, double fps);

/// What a curve file holds: times (s) and the frames x 61 curves.
struct ARTICULATEEXPORT_EXPORT CurveTrack
{
  std::vector<double> Times;
  Eigen::MatrixXd Curves;
  double FramesPerSecond = 0.0;
};

/**
 * Reads either layout (by content): Live Link Face's CSV (its timecodes at
 * `fps` frames a second, the columns by name, in any order, missing ones 0)
 * or our JSON. std::runtime_error "SOURCE:LINE: reason".
 */
ARTICULATEEXPORT_EXPORT CurveTrack Parse(const std::string& text, const std::string& source, double fps);

/// ARKit's own spelling of a name (camelCase: JawOpen -> jawOpen).
ARTICULATEEXPORT_EXPORT std::string ARKitName(const std::string& name);
} // namespace blendshapes
} // namespace articulate

#endif
