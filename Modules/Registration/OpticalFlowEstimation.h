/**
 * @file OpticalFlowEstimation.h
 * @brief Coarse-to-fine optical flow on multi-channel maps (thesis 4.1, 8.2, Eqs 8.3-8.4).
 *
 * Plain C++ kernel of the Registration module. The flow F from a map A to a
 * map B says where each cell of A is found in B: A(p) ~ B(p + F(p)). In an
 * extension of Bergen & Hingorani's method, at every level of a Gaussian
 * pyramid (from the coarsest) and for a few warping iterations, B is warped
 * back by the current flow and each cell solves the least-squares system of
 * Eq. 8.3 over its Window x Window neighbourhood, summed over the channels
 * with their weights (Eq. 8.4: ||I||^2 = w_r^2 r^2 + w_g^2 g^2). A cell is
 * reliable where the system's smaller eigenvalue clears a threshold
 * (contrast). Two forms solve the systems:
 *  - the default, a combined local-global flow (Bruhn et al. 2005): every
 *    window's system, weighted by its contrast, is solved together with the
 *    flow's smoothness between neighbours (red-black over-relaxation), and on
 *    the coarser levels each cell may take a neighbour's flow across an edge
 *    where that matches far better (a window there saw both sides);
 *  - the thesis's: each window solved alone, then the relaxation of thesis
 *    4.1 lets the unreliable cells' flow relax towards their neighbours' (a
 *    mass-spring grid in which the reliable vectors are fixed).
 * On the flow benchmark's face maps the default is 0.5-0.7 times the
 * thesis's error and at most DIS's (BENCHMARKS.md). Cells invalid in A have
 * no data term; invalid cells of B do not contribute. Each window solves one
 * translation (the neighbours' residuals carried to the centre's flow to
 * first order), steps are limited to a cell per iteration, and the cells'
 * solutions run on vtkSMPTools threads.
 */
#ifndef OpticalFlowEstimation_h
#define OpticalFlowEstimation_h

#include "ArticulateRegistrationModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
/// A map of W x H cells in VTK order (row 0 at the bottom), with channels
/// (e.g. radius, texture) and validity.
struct ARTICULATEREGISTRATION_EXPORT FlowMap
{
  int Width = 0, Height = 0;
  std::vector<std::vector<float>> Channels;
  std::vector<std::uint8_t> Valid; ///< empty: every cell valid
};

struct ARTICULATEREGISTRATION_EXPORT FlowOptions
{
  /// Pyramid levels (1: the map alone). 0, the default: as many as keep the
  /// coarsest level's shorter side at 32 cells or more (3 for a 200 x 160
  /// map, 4 for 640 x 480: the benchmark's large motions need the fourth).
  int Levels = 0;
  int Window = 5;          ///< neighbourhood, odd (thesis: 5 x 5)
  int Iterations = 5;      ///< warping iterations per level (the thesis's form: 3)
  /// Warping iterations on the finest level when coarser levels came before
  /// it (0: Iterations). The coarser levels have found the motion and the
  /// finest holds three quarters of the cells. Measured (BENCHMARKS.md,
  /// 2026-12-18, sixth session): 3 keeps the errors within 0.6 % of 5's on
  /// small maps (64 x 64, the 1000-frame run's 200 x 160; 1 cost 1.3 % and
  /// 2.8 % there), and on the 640 x 480 face pairs is within 1.1 % of it
  /// or better, with a 640 x 480 flow a fifth faster. A flow refining
  /// an initial one on the finest level alone (RefinementLevels 1) has no
  /// coarser level and takes Iterations.
  int FinestIterations = 3;
  std::vector<double> Weights; ///< per channel, relative to 1 / the channel's standard deviation over A (missing: 1)
  /// The window's smaller eigenvalue per cell (weighted units) at which a
  /// cell is reliable; in the global solve, the contrast at which its data
  /// term counts half (confidence = contrast / (contrast + this)).
  double MinimumContrast = 0.01;
  int RelaxationSweeps = 30;    ///< the thesis's form: relaxation sweeps after each level
  /// Laplacian pyramid: each level minus its binomial blur, so sharp features
  /// (lips, the face's edge) lead rather than shading (thesis 8.2: better
  /// across identities; Gaussian, the default, better for one face).
  bool Laplacian = false;
  /// Levels that refine an initial flow (the finest ones; default 1). More
  /// levels correct larger errors of it but, where the contrast is low, pull
  /// it towards the absolute flow's mistakes (TestMultistageFlow with the
  /// thesis's form: mean error 1.01 cells with 1 level, 2.44 with 3; with
  /// the combined flow 0.87 with 1, 0.88 with all 4).
  int RefinementLevels = 1;
  /// The global part of a combined local-global flow (Bruhn, Weickert and
  /// Schnoerr, IJCV 2005): the weight of the flow's smoothness against the
  /// windows' data term (each window's weighted by its contrast), relative to
  /// the level's mean contrast (so the same on any map size), solved for
  /// every cell at once.
  /// Low-contrast cells follow their neighbours as the thesis's relaxation
  /// has them, but softly, and the neighbours' flows inform each window.
  /// 0: the thesis's form, each window solved alone, the unreliable cells
  /// relaxed from the reliable ones (thesis 4.1).
  double Smoothness = 0.3;
  int SmoothingSweeps = 10; ///< over-relaxed Gauss-Seidel sweeps of the global solve per warping iteration
  double MaximumStep = 1.0; ///< cells a vector may move in one warping iteration (the linearization's reach)
  /// Each cell may take a neighbour's flow, CandidateDistance cells away and
  /// that doubled CandidateSteps - 1 times, in 8 directions, where that
  /// flow's photometric cost (3 x 3 cells) is under CandidateMargin times the
  /// cell's own, after the first and the last warping iteration of every
  /// level but the finest: a cell the coarser level gave the motion of the
  /// other side of an edge (its window saw both) finds its own side's again.
  /// 0 steps: none.
  int CandidateDistance = 2;
  int CandidateSteps = 2;
  double CandidateMargin = 0.5;
  /// Robust (Charbonnier) penalties in the global solve: on the data (per
  /// cell, weighted units), on the flow's differences (cells), and the
  /// smoothness lowered across A's edges (weighted units). 0: quadratic,
  /// the same everywhere (the default: on the flow benchmark's four pairs
  /// 0.3 / 0.3 / 0.1 moved the errors by -4 to +4 %, -1 to +11 %, +3 to +34 %).
  double DataScale = 0.0;
  double SmoothnessScale = 0.0;
  double EdgeScale = 0.0;
  /// Gradient constancy (Brox et al., ECCV 2004): each channel's gradient
  /// as two more channels, this times its channel's weight. It holds where
  /// the light changes (real photographs) and not where shading moves with
  /// the surface (the flow benchmark with 2: the other sitting position
  /// 2.54 -> 1.34 cells, but the open jaw 3.81 -> 4.41 and neighbouring
  /// frames 0.63 -> 0.79). 0: none.
  double GradientConstancy = 0.0;
  /// A median filter of this size over the flow after each warping
  /// iteration (Sun, Roth and Black, "Secrets of optical flow", 2010); 0: none.
  int MedianSize = 0;
};

/// The thesis's flow (4.1, 8.2): each window solved alone, 3 warping
/// iterations a level, the unreliable cells relaxed from the reliable ones.
ARTICULATEREGISTRATION_EXPORT FlowOptions ThesisFlowOptions();

/// For photographs rather than face maps: weaker smoothness, gradient
/// constancy 2, a lower contrast for the data's confidence (MinimumContrast
/// 0.001) and candidates that need only match 1 / 0.7 times better (the
/// Motorcycle pair: 2.39 px against the defaults' 4.65; DIS MEDIUM 2.64).
ARTICULATEREGISTRATION_EXPORT FlowOptions PhotographFlowOptions();

/// The weight of the radius relative to the texture in the toolkit's (r, g)
/// maps: the radius of a chin point changes as the jaw rotates, so its
/// constancy fails where the motion is largest (the flow benchmark's open
/// jaw: 8.29 cells with the thesis's equal weights, 3.83 with 0.1).
constexpr double MapRadiusWeight = 0.1;
/// The default options for (r, g) maps: Weights {MapRadiusWeight, 1}.
ARTICULATEREGISTRATION_EXPORT FlowOptions MapFlowOptions();

struct ARTICULATEREGISTRATION_EXPORT FlowField
{
  int Width = 0, Height = 0;
  std::vector<float> U, V;           ///< cells in VTK order; U along rows, V along columns (upwards)
  std::vector<std::uint8_t> Reliable; ///< at the finest level
};

/// The flow from A to B; std::runtime_error on mismatched maps. With an
/// `initial` flow, the RefinementLevels finest levels refine it (the
/// initial flow halved on each, their warping iterations starting there)
/// instead of the whole pyramid starting from zero.
ARTICULATEREGISTRATION_EXPORT FlowField EstimateFlow(
  const FlowMap& a, const FlowMap& b, const FlowOptions& options = {}, const FlowField* initial = nullptr);

/// B warped back by F (bilinear): W(p) = B(p + F(p)) for each channel; cells
/// falling outside B or on its invalid cells are invalid. B and F must have
/// the same size (std::runtime_error).
ARTICULATEREGISTRATION_EXPORT FlowMap WarpBack(const FlowMap& b, const FlowField& f);

/// The flow of A to C through B: F_ac(p) = F_ab(p) + F_bc(p + F_ab(p)).
/// Where p + F_ab(p) falls outside, F_ab alone, and `inside` (when given) 0.
ARTICULATEREGISTRATION_EXPORT FlowField ComposeFlows(
  const FlowField& ab, const FlowField& bc, std::vector<std::uint8_t>* inside = nullptr);

/**
 * Middlebury `.flo`: "PIEH" (the float 202021.25), width and height as
 * 32-bit integers, then u, v for each cell, rows from the top, little-endian
 * floats, v downwards (rows are flipped and v negated from and to the VTK
 * order). Writes atomically; reading throws "FILE: reason".
 */
ARTICULATEREGISTRATION_EXPORT void WriteFlo(const std::string& fileName, const FlowField& f);
ARTICULATEREGISTRATION_EXPORT FlowField ReadFlo(const std::string& fileName);
} // namespace articulate

#endif
