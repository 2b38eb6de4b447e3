/**
 * @file MultistageFlowEstimation.h
 * @brief The multistage optical flow of thesis 8.3 (Algorithm 4, Eqs 8.7-8.10) as a plain kernel.
 *
 * Flows follow OpticalFlowEstimation.h: F from map A to map B says where
 * A's cells are in B, A(p) ~ B(p + F(p)). For a sequence of maps f_0..f_n
 * with a local reference f_k, the flow F_i of frame i (from f_k's cells to
 * f_i) is found by induction from k outwards, in both directions:
 *
 *   P_i = F_{i-1} o F_{(i-1)->i}   (Eq. 8.7; the thesis adds the two flows to
 *                                   avoid composing them, composing is exact)
 *   F_i = F_{k->i} o P_i           (Eq. 8.10: F_{k->i} the correction flow
 *                                   from f_k to f_i^(1), f_i warped back by P_i)
 *
 * with F_k = 0 (Eq. 8.8). The correction is found by the finest level's
 * warping iterations started at P_i, which compose it with P_i exactly. The
 * thesis's literal form (f_i resampled to f_i^(1), blurred, a second flow,
 * then composition) was measured on the virtual actor over a 24-frame jaw
 * opening (TestMultistageFlow): resampling twice and composing let each
 * step's estimation noise build up, to a mean error of 1.75 cells (2.45
 * with the blur) against 0.86 for this form. f_i's texture is equalized to
 * f_k's (mean and spread over the cells both see) before the correction. The global
 * reference f_ref is reached through G_k: a constant pre-alignment F_preK
 * (phase correlation of the textures, or given) composed with the flow from
 * f_ref to f_k warped back by it; frame i's flow to the reference grid is
 * G_k o F_i. AbsoluteOnly (one flow from f_k to each frame) and RelativeOnly
 * (the chain of relative flows, no correction) are the thesis's two
 * baselines.
 */
#ifndef MultistageFlowEstimation_h
#define MultistageFlowEstimation_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "OpticalFlowEstimation.h"     // For FlowMap, FlowField, FlowOptions
#include "RegistrationQuality.h"       // For RegistrationQualityOptions

#include <functional> // For std::function

namespace articulate
{
struct ARTICULATEREGISTRATION_EXPORT MultistageOptions
{
  enum Modes
  {
    Multistage = 0,
    AbsoluteOnly = 1,
    RelativeOnly = 2,
    /// The thesis's literal form: f_i warped back by P_i and blurred
    /// (Blur), the correction a whole pyramidal flow, then composed.
    Literal = 3
  };
  int Mode = Multistage;
  FlowOptions Flow = MapFlowOptions(); ///< (r, g) maps: the radius weighted MapRadiusWeight
  /// The smoothness of G_k's flow (FlowOptions::Smoothness): between two
  /// sessions the face moved as a whole, so the flow is far smoother than a
  /// frame's (the flow benchmark's other sitting position: 1.49 cells with
  /// 10, 2.54 with the frames' 0.3; the demo-sized corpus's third sentence
  /// 3.98 mm against 10.19 mm).
  double AlignmentSmoothness = 10.0;
  bool EqualizeLuminosity = true;
  int TextureChannel = 1;       ///< the channel equalized and used for phase correlation (-1: none)
  double Blur = 0.7;            ///< Literal: sigma (cells) of the blur of f_i^(1); 0: none
  /// A frame whose eyes look closed through its flow (RegistrationQuality.h)
  /// is no ground for the next step: the induction holds the last open frame
  /// (the lid breaks the mapping, thesis Fig. 8.5, and carried on it stayed broken).
  bool HoldAcrossClosedEyes = true;
  RegistrationQualityOptions Eyes; ///< what closed eyes are (the quality flags' thresholds)
};

/**
 * Registers the frames `first`..`last` of a sequence to its frame k (first
 * <= k <= last). `frame(i)` gives map i (once per frame; no more than
 * three maps are held); `done(i, F_i)` receives each frame's
 * flow from f_k, in the order k, k+1..last, k-1..first. The next frame
 * steps from the last frame with a valid cell and, with
 * HoldAcrossClosedEyes, open eyes. Maps of another size than f_k's throw
 * std::runtime_error.
 */
ARTICULATEREGISTRATION_EXPORT void RegisterSequence(int first, int last, int k,
  const std::function<FlowMap(int)>& frame, const std::function<void(int, const FlowField&)>& done,
  const MultistageOptions& options = {});

/// False for a map without a valid cell (a frame that could not be aligned
/// or mapped): the induction goes over it, its flow the previous frame's.
ARTICULATEREGISTRATION_EXPORT bool HasValidCell(const FlowMap& map);
/// One step of the induction: frame i's flow F_i from the local reference
/// f_k, given the previous frame's map and flow F_{i-1} (Eqs 8.7-8.10; in
/// AbsoluteOnly mode only f_k and f_i count).
ARTICULATEREGISTRATION_EXPORT FlowField MultistageStep(const FlowMap& fk, const FlowMap& previous,
  const FlowField& previousFlow, const FlowMap& fi, const MultistageOptions& options = {});

/// Where the induction stands in one direction: the frame just before and
/// its flow, and while a hold is on (HoldAcrossClosedEyes) the last frame
/// whose eyes looked open, which the next frame steps from instead.
struct ARTICULATEREGISTRATION_EXPORT InductionState
{
  FlowMap Last, Held;
  FlowField LastFlow, HeldFlow;
  bool Holding = false;
  /// The flow of the frame the next one steps from.
  const FlowField& GroundFlow() const { return this->Holding ? this->HeldFlow : this->LastFlow; }
};
/// The state at f_k (F_k = 0, Eq. 8.8).
ARTICULATEREGISTRATION_EXPORT InductionState StartInduction(const FlowMap& fk);
/**
 * One step of the induction with the hold across closed eyes: frame i's
 * flow from the ground. Where its eyes look closed while a hold is on, the
 * step from the frame just before is tried too, and taken if its eyes look
 * open: the lid is up again and that frame's mapping was kept (with the
 * combined flow the correction against f_k repairs the eyes after a blink,
 * and stepping on from the held frame broke them for 6 frames in
 * TestMultistageFlowFilter); where the mapping broke at the blink (the
 * demo's decoded corpus) the held step stands. A frame with open eyes
 * becomes the ground. `eyes` empty: no hold.
 */
ARTICULATEREGISTRATION_EXPORT FlowField InductionStep(const FlowMap& fk, const std::vector<EyeVertex>& eyes,
  InductionState& state, FlowMap fi, const MultistageOptions& options = {});

/// The translation d (cells) with A(p) ~ B(p + d), by phase correlation of
/// one channel (invalid cells at the channel's mean, a Hann window),
/// subcell by a parabola through the peak.
ARTICULATEREGISTRATION_EXPORT void PhaseCorrelation(const FlowMap& a, const FlowMap& b, int channel, double& du, double& dv);

/// A W x H flow of the constant (du, dv).
ARTICULATEREGISTRATION_EXPORT FlowField ConstantFlow(int width, int height, double du, double dv);

/**
 * G_k, the flow from the global reference to a sequence's local reference
 * f_k: the pre-alignment `pre` (nullptr: by phase correlation of the texture
 * channel), then the flow from f_ref to f_k warped back by it, composed.
 */
ARTICULATEREGISTRATION_EXPORT FlowField AlignToReference(
  const FlowMap& reference, const FlowMap& local, const FlowField* pre, const MultistageOptions& options = {});
} // namespace articulate

#endif
