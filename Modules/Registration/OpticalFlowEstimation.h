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
 * (contrast); after each level the relaxation of thesis 4.1 lets the
 * unreliable cells' flow relax towards their neighbours' (a mass-spring grid
 * in which the reliable vectors are fixed). Cells invalid in A are
 * relaxation-only; invalid cells of B do not contribute. Each window solves
 * one translation (the neighbours' residuals carried to the centre's flow to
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
  int Iterations = 3;      ///< warping iterations per level
  std::vector<double> Weights; ///< per channel, relative to 1 / the channel's standard deviation over A (missing: 1)
  double MinimumContrast = 0.01; ///< smaller eigenvalue (weighted units) below which a cell is unreliable
  int RelaxationSweeps = 30;    ///< relaxation sweeps after each level
  /// Laplacian pyramid: each level minus its binomial blur, so sharp features
  /// (lips, the face's edge) lead rather than shading (thesis 8.2: better
  /// across identities; Gaussian, the default, better for one face).
  bool Laplacian = false;
  /// Levels that refine an initial flow (the finest ones; default 1). More
  /// levels correct larger errors of it but, where the contrast is low, pull
  /// it towards the absolute flow's mistakes (TestMultistageFlow: mean error
  /// 1.01 cells with 1 level, 2.44 with 3).
  int RefinementLevels = 1;
};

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
