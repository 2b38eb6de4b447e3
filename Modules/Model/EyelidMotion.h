/**
 * @file EyelidMotion.h
 * @brief The eyes of a synthesized face (thesis 12.2, Fig. 12.2): blinks learned from the corpus's own, gaze by texture displacement.
 *
 * The flow cannot follow a lid over the iris, so registration flags the
 * frames whose eyes look closed (RegistrationQuality.h) and the model leaves
 * them out. Registered, they still hold what the lid does: the reference's
 * grid held from the last open frame over the closed lid's surface and
 * texture. Each recorded blink (a run of closed-eye frames) against the open
 * frames around it gives, per vertex, the closed lid's displacement and
 * texture change; their mean over the blinks is the eyelid motion. The
 * eyes' opening is where the lid changes the texture by at least
 * MinimumTextureChange grey levels (outside the mouth region, whose texture
 * changes with speech); the order in which the lid covers its vertices is
 * learned from how many of the recorded blink frames each is covered in (the
 * lid comes down from the top: the top is covered longest).
 *
 * A face's eyes at closure c: vertex v of the opening is covered by the share
 * clamp((c - h_v (1 - LidEdge)) / LidEdge) of the lid (h_v its order, 0 first),
 * and takes that share of the lid's displacement and texture. The upper lid
 * follows vertical gaze (Fig. 12.2, bottom): looking 30 degrees down closes
 * LidFollowsGaze of the opening. Gaze moves the eyes' open texture over the
 * opening (Deng et al. 2003's texture displacement) by EyeRadius sin(angle),
 * along the eyes' axes: horizontal joins the two eyes, down is the direction
 * the lid sweeps. Not wrapped: the kernel of vtkEyelidMotion and of
 * vtkModelReconstruction's eyes.
 */
#ifndef EyelidMotion_h
#define EyelidMotion_h

#include "ArticulateModelModule.h" // For export macro

#include <Eigen/Core>

#include <vector> // For std::vector

class vtkPolyData;

namespace articulate
{
struct ARTICULATEMODEL_EXPORT EyelidMotionOptions
{
  /// Grey levels by which the closed lid changes a vertex's texture, at
  /// least, for the vertex to be of the eyes' opening (the registration's
  /// MinimumEyeContrast).
  double MinimumTextureChange = 20.0;
  /// Open frames either side of a blink whose mean is its open face.
  int OpenNeighbours = 3;
  /// The share of a blink's closure over which the lid's edge covers one
  /// vertex: 0 a sharp edge; the lid is a few mm thick.
  double LidEdge = 0.25;
  /// Whether the lid's edge is a straight line sweeping each eye (the
  /// order fitted by a plane per eye) rather than each vertex's own order.
  bool StraightLid = true;
  /// Eyeball radius, mm: a gaze of angle a moves the iris by EyeRadius sin(a).
  double EyeRadius = 12.0;
  /// The share of the opening the upper lid covers when the eyes look
  /// GazeDownForLid degrees down.
  double LidFollowsGaze = 0.3;
  double GazeDownForLid = 30.0;
};

/// One recorded blink: the mean of the open frames around it, and its closed frames in time order.
struct ARTICULATEMODEL_EXPORT RecordedBlink
{
  Eigen::VectorXd OpenShape;   ///< 3n
  Eigen::VectorXd OpenTexture; ///< n
  std::vector<Eigen::VectorXd> ClosedShapes, ClosedTextures;
};

/// The eyelid motion of a model: per vertex, zero outside the opening.
struct ARTICULATEMODEL_EXPORT EyelidMotion
{
  Eigen::VectorXd Displacement;  ///< 3n: the shut lid's surface less the open eye's
  Eigen::VectorXd TextureChange; ///< n: the shut lid's texture less the open eye's
  Eigen::VectorXd Order;         ///< n: 0 covered first .. 1 last; -1 outside the opening
  int Blinks = 0;                ///< recorded blinks it is the mean of
  bool IsEmpty() const { return this->Order.size() == 0 || this->Order.maxCoeff() < 0; }
};

/**
 * The eyelid motion of the recorded blinks; `excluded` (n, may be empty)
 * marks vertices that cannot be of the opening (the mouth region). Where
 * `normals` (3n unit vectors, may be empty) are given, the lid's
 * displacement is its part along them (the vertex normals of the model's
 * mean face, vtkEyelidMotion's AlongNormals): a lid covers the eye in front
 * of it, and what a registered vertex moves along the surface while the grid
 * is held over a blink is mostly the mapping's drift. Empty when there is
 * no blink or no vertex changes enough. Throws std::runtime_error when the
 * blinks' sizes disagree.
 */
ARTICULATEMODEL_EXPORT EyelidMotion LearnEyelidMotion(const std::vector<RecordedBlink>& blinks,
  const std::vector<bool>& excluded, const Eigen::VectorXd& normals = Eigen::VectorXd(),
  const EyelidMotionOptions& options = {});

/// The eyes' state at one time: lid closure 0 (open) to 1 (shut), gaze in degrees (x along the eyes' horizontal axis, y up).
struct ARTICULATEMODEL_EXPORT EyeState
{
  double Closure = 0.0;
  double GazeX = 0.0;
  double GazeY = 0.0;
};

/**
 * The eyes of a face drawn from the model's mean shape (3n, where the
 * opening's geometry is taken): ready to apply to any of its faces.
 */
class ARTICULATEMODEL_EXPORT EyeAnimator
{
public:
  EyeAnimator(const EyelidMotion& motion, const Eigen::VectorXd& meanShape, const EyelidMotionOptions& options = {});

  /// Adds the lid's share to `shape` (3n) and sets the eyes' `texture` (n; the open eyes' on input).
  void Apply(const EyeState& state, Eigen::Ref<Eigen::VectorXd> shape, Eigen::Ref<Eigen::VectorXd> texture) const;

  /// The eyes' axes in the model's coordinates (unit vectors) and which eye (0, 1) each opening vertex is of.
  const Eigen::Vector3d& GetHorizontal() const { return this->Horizontal; }
  const Eigen::Vector3d& GetUp() const { return this->Up; }
  const std::vector<Eigen::Index>& GetOpening() const { return this->Opening; }
  const std::vector<int>& GetEyeOf() const { return this->EyeOf; }

private:
  EyelidMotion Motion;
  EyelidMotionOptions Options;
  std::vector<Eigen::Index> Opening;
  std::vector<int> EyeOf;
  Eigen::MatrixX2d Plane; ///< per opening vertex: along Horizontal, along Up (mm)
  Eigen::Vector3d Horizontal = Eigen::Vector3d::UnitX();
  Eigen::Vector3d Up = Eigen::Vector3d::UnitY();
  double Spacing = 0.0; ///< the opening's vertex spacing, mm
};

/// The model's point arrays of an eyelid motion: EyelidDisplacement, EyelidTextureChange, EyelidOrder, and field data EyelidBlinks.
ARTICULATEMODEL_EXPORT void EyelidMotionToPolyData(const EyelidMotion& motion, vtkPolyData* model);
/// The eyelid motion a model holds, empty where it has none; std::runtime_error when its arrays are malformed.
ARTICULATEMODEL_EXPORT EyelidMotion EyelidMotionOf(vtkPolyData* model);
} // namespace articulate

#endif
