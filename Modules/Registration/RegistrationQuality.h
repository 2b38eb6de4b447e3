/**
 * @file RegistrationQuality.h
 * @brief Which registered frames are not to be trusted (thesis 8.2, Fig. 8.5), with named thresholds.
 *
 * A frame is flagged when too few of the reference's vertices were found in
 * it, or when its eyes look closed: the flow cannot follow a lid over the
 * iris (Fig. 8.5), so the vertices there are wrong. The eyes are the cells of
 * the reference map's upper half darkest against their surround (a ring of
 * cells around each: irises and pupils against sclera and lids; not the
 * shading at the face's sides, which is dark everywhere around); a lid over
 * them takes that contrast away. Of the groups those cells make, the two of
 * the greatest contrast are the eyes (NumberOfEyes): the other dark groups,
 * e.g. the shadow at the nose's bridge, no lid covers. Contrast, not brightness: as the head turns
 * the shading changes by more than a lid does (the first criterion, 30 grey
 * levels brighter than the reference, flagged 175 of 336 frames of open eyes
 * in the demo's corpus). Flagged frames are what the model leaves out. Not
 * wrapped: the kernel of vtkRegistrationQuality.
 */
#ifndef RegistrationQuality_h
#define RegistrationQuality_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "OpticalFlowEstimation.h"       // For FlowMap, FlowField

#include <cstdint> // For std::uint8_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATEREGISTRATION_EXPORT RegistrationQualityOptions
{
  /// Fewer of the reference's vertices found than this share: flagged.
  double MinimumValidFraction = 0.7;
  /// The share of the reference's valid cells in the map's upper half that
  /// are the eyes: those darkest against their surround.
  double EyeShare = 0.02;
  /// The groups (8-connected) of those cells that are kept, those of the
  /// greatest summed contrast: a face's two eyes (0: every group).
  int NumberOfEyes = 2;
  /// The surround of a cell: the ring of cells this far from it (0: a
  /// twentieth of the map's width, at least 2; 3 cells at 64 x 64, about
  /// 10 mm: past the iris, within the eye's opening).
  int EyeSurroundRadius = 0;
  /// Grey levels an eye cell is at least darker than three quarters of its
  /// surround (the ring's lower quartile; the edge of a dark region, half of
  /// its ring as dark, is not an eye).
  double MinimumEyeContrast = 20.0;
  /// An eye vertex is covered when it has lost this share of its contrast
  /// (EyesSeenOpen: which of them a local reference shows open; EyeCoverage
  /// counts it half covered there).
  double ClosedEyeContrastLoss = 0.5;
  /// The eye vertices' mean covered share (EyeCoverage) above which the eyes
  /// look closed. Under the lids-alone response at half closure (0.44-0.50
  /// at 64 x 64, 96 x 96 and 256 x 256 maps, the head still), since a flow
  /// follows the lid's edge and a registered half shut lid reads less: at
  /// 0.45, that response's mean at 45 and 50 %, the flags benchmark's
  /// corpora passed 0.9 / 0.9 in 2 of 6, at 0.35 in 5 (BENCHMARKS.md
  /// 2026-12-18, fifth session).
  double ClosedEyeShare = 0.35;
  /// Cells an eye cell may move against its surround (SurroundFlow): the
  /// flow's own value within this of the surround's median, so that small
  /// errors of either do not uncover an open iris, nor can the flow follow
  /// a lid far over it (half a cell: a cell let the flow drag the lid's
  /// edge a fifth of the opening down at 96 x 96; BENCHMARKS.md 2026-12-18).
  double EyeFlowTolerance = 0.5;
};

/// An eye vertex of the registered mesh (its index among the reference's
/// valid cells, and the cell), the reference's texture there, its contrast
/// (the surround's lower quartile less its texture) and the surround's
/// vertices and cells.
struct ARTICULATEREGISTRATION_EXPORT EyeVertex
{
  long long Vertex = 0;
  long long Cell = 0;
  double Texture = 0.0;
  double Contrast = 0.0;
  std::vector<long long> Surround;
  std::vector<long long> SurroundCells;
};

/**
 * The eye vertices of a reference map of width x height cells (row-major
 * `valid` and `texture`; rows above the middle are the upper half).
 */
ARTICULATEREGISTRATION_EXPORT std::vector<EyeVertex> FindEyeVertices(const std::vector<std::uint8_t>& valid,
  const std::vector<double>& texture, int width, int height, const RegistrationQualityOptions& options = {});

/**
 * How much of the eyes a registered frame's lids cover (`valid`, `texture`:
 * the registered vertices'): over the eye vertices seen, the mean of each
 * one's covered share, which ramps from 0 to 1 as its share of contrast lost
 * goes from ClosedEyeContrastLoss - 0.25 to ClosedEyeContrastLoss + 0.25
 * (the ramp moved within [0, 1] where the setting would take it out).
 * What the closed-eye flag measures, against ClosedEyeShare; -1 when no eye
 * vertex is seen. A vertex the lid's edge half covers counts about half, so
 * the measure moves with the lid rather than in steps of whole vertices (an
 * eye has about 15 at 64 x 64), and the little contrast a registration's
 * drift takes from an open iris counts nothing (BENCHMARKS.md 2026-12-18).
 */
ARTICULATEREGISTRATION_EXPORT double EyeCoverage(const std::vector<std::uint8_t>& valid,
  const std::vector<double>& texture, const std::vector<EyeVertex>& eyes, const RegistrationQualityOptions& options = {});

/**
 * Why a registered frame is not to be trusted, empty when it is: `fraction`
 * the share of the reference's vertices found, `valid` and `texture` the
 * registered vertices'.
 */
ARTICULATEREGISTRATION_EXPORT std::string RegistrationProblemOf(double fraction, const std::vector<std::uint8_t>& valid,
  const std::vector<double>& texture, const std::vector<EyeVertex>& eyes, const RegistrationQualityOptions& options = {});

/// The same from the frame's EyeCoverage, where the caller has it already.
ARTICULATEREGISTRATION_EXPORT std::string RegistrationProblemOf(
  double fraction, double eyeCoverage, const RegistrationQualityOptions& options = {});

/**
 * `flow` (from the map whose eyes these are) with each eye cell moved as its
 * surround moved (the median of the ring's flow), within `tolerance` cells,
 * rather than as the flow found: a smooth flow follows a lid part way over the iris and keeps the
 * eye cells on what is left of it, so a lid half down covered few of them
 * at 256 x 256 (recall 0.53, BENCHMARKS.md); the eye's surround (brow, the
 * eye's corners, the lower lid) moves with the head, not with the lid.
 */
ARTICULATEREGISTRATION_EXPORT FlowField SurroundFlow(
  const FlowField& flow, const std::vector<EyeVertex>& eyes, double tolerance = 1.0);

/**
 * EyeCoverage of frame `frame` seen through SurroundFlow(flow, eyes): the
 * frame warped back onto the cells of `cells` (its valid cells are the
 * vertices), channel `textureChannel`.
 */
ARTICULATEREGISTRATION_EXPORT double EyeCoverageThroughSurround(const FlowMap& cells, const std::vector<EyeVertex>& eyes,
  const FlowMap& frame, const FlowField& flow, int textureChannel, const RegistrationQualityOptions& options = {});

/**
 * The eye vertices that frame `frame`, seen as EyeCoverageThroughSurround
 * sees it, shows open (seen and not covered). A sequence reached through
 * G_k sees the reference's eyes through the flow between two sessions, which
 * can put some of them on a lid's skin: at 64 x 64, open eyes of such
 * sequences looked 27-41 % covered from their first frame on (BENCHMARKS.md).
 * Judged against the eyes its local reference f_k shows open, a sequence's
 * coverage measures its own lids.
 */
ARTICULATEREGISTRATION_EXPORT std::vector<EyeVertex> EyesSeenOpen(const FlowMap& cells, const std::vector<EyeVertex>& eyes,
  const FlowMap& frame, const FlowField& flow, int textureChannel, const RegistrationQualityOptions& options = {});

/**
 * Whether the eyes look closed in frame `frame` seen through `flow` (from a
 * map `local` to the frame, FlowMap cells): EyeCoverageThroughSurround
 * against ClosedEyeShare, with the local map's eye vertices (FindEyeVertices
 * of `local`).
 * The multistage flow steps from the last frame whose eyes were open: a
 * frame under a lid is no ground to carry the mapping on from.
 */
ARTICULATEREGISTRATION_EXPORT bool EyesLookClosed(const FlowMap& local, const std::vector<EyeVertex>& eyes,
  const FlowMap& frame, const FlowField& flow, int textureChannel, const RegistrationQualityOptions& options = {});

/// FindEyeVertices of a flow map's channel `textureChannel`.
ARTICULATEREGISTRATION_EXPORT std::vector<EyeVertex> FindEyeVertices(
  const FlowMap& map, int textureChannel, const RegistrationQualityOptions& options = {});

/// Whether a frame's problem (RegistrationProblemOf) is its eyes looking
/// closed: such frames hold the lid's motion (EyelidMotion.h).
ARTICULATEREGISTRATION_EXPORT bool IsClosedEyesProblem(const std::string& problem);

/// A problem without its per-frame figures ("only 61 %" -> "too few", a
/// parenthesis with a share dropped, a leading "frame N: " dropped): frames
/// are reported by kind.
ARTICULATEREGISTRATION_EXPORT std::string ProblemKind(const std::string& problem);
} // namespace articulate

#endif
