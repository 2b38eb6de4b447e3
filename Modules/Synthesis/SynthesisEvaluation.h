/**
 * @file SynthesisEvaluation.h
 * @brief Leave-one-sentence-out evaluation of the synthesis (the and thesis 13's objective measure): LVE and mean lip vertex error of the triphone method and its two baselines.
 *
 * Each held-out sentence is synthesized from the others' triphones with its
 * own frame-quantized timing (its viseme frames as the targets), at the
 * corpus's frame rate, and compared with its recorded coefficients at the
 * lip vertices (thesis Eq. 8.15 there): per frame the largest L2 error over
 * the lip vertices (LVE, as VOCA and FaceFormer report it) and their mean,
 * averaged over frames (over the lip vertices the reference saw: the
 * recording projected into the model by default, or e.g. the registered
 * recording or the simulator's truth). Methods: the triphone method (codes' substitution
 * rule, chapter 11), PCA-distance substitution (13.4, the 5 nearest average
 * visemes) and average visemes (8.6, Eq. 8.16). Thesis 13.4 halves the
 * corpus three times to force substitutions, keeping the substitution rules
 * of the full corpus: CorpusDivisor keeps every n-th training sequence as
 * the database while the codes and the PCA rule's distances stay those of
 * the whole.
 *
 * The lip-reading test (thesis 13.3, Tables 13.1-13.2) as a machine does it:
 * each synthesis is matched to the recordings of the same sentences by the
 * dynamic-time-warping distance of their lip-vertex trajectories, one to one
 * (the assignment of least total distance, as the thesis's subjects
 * associated five animations to five sentences) and to the nearest. Chance
 * is one correct association on average. Not wrapped: plain C++ kernels of
 * Synthesis; vtkSynthesisEvaluation is their filter.
 */
#ifndef SynthesisEvaluation_h
#define SynthesisEvaluation_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "TriphoneDatabase.h"
#include "TriphoneSynthesis.h"

#include <array>  // For std::array
#include <functional> // For std::function
#include <map>    // For std::map
#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
struct WeightedPCABasis;

namespace synthesis
{
/// The methods, in the order of the results.
constexpr int NumberOfMethods = 3;
ARTICULATESYNTHESIS_EXPORT const char* MethodName(int method); // "triphone", "pca", "average"

/**
 * What a held-out frame is compared with: the positions of the lip vertices
 * `lips` in that frame (one row a lip vertex, in their order; a row of NaN
 * where the reference did not see that vertex), or an empty matrix where
 * the frame has no reference. E.g. the registered recording
 * (RegisteredLipReference) or the simulator's truth (Simulation's
 * TruthLipReference).
 */
using LipReference = std::function<Eigen::MatrixXd(const FrameRow& frame, const std::vector<Eigen::Index>& lips)>;

/**
 * The registered recording as the reference: the frame's mesh of
 * `CORPUS/registered/<sequence>/frames.pvd` at the lip vertices, NaN where
 * the registration did not find a vertex (`Valid` 0); none for a frame the
 * registration flagged. One sequence's reader is kept open at a time.
 */
ARTICULATESYNTHESIS_EXPORT LipReference RegisteredLipReference(const std::string& corpus);

struct ARTICULATESYNTHESIS_EXPORT EvaluationOptions
{
  /// Every Step-th sequence is held out.
  int Step = 1;
  /// Of the other sequences, every CorpusDivisor-th is the database (thesis
  /// 13.4's halved corpora: 2, 4, 8); the codes and the PCA rule's average
  /// visemes stay those of all the others.
  int CorpusDivisor = 1;
  /// The concatenation cost of the two triphone methods.
  ConcatenationCost Concatenation = ConcatenationCost::Tangent;
  /// A held-out sequence whose trajectories are kept (thesis Fig. 13.1); empty: none.
  std::string TracedSequence;
  /// What the syntheses are compared with; empty: the recording projected
  /// into the model (its coefficients' lip positions), which measures the
  /// synthesis alone.
  LipReference Reference;
};

struct ARTICULATESYNTHESIS_EXPORT EvaluationResult
{
  int HeldOut = 0;     ///< sentences synthesized
  long long Frames = 0; ///< frames compared (per method)
  std::array<double, NumberOfMethods> LVE{};           ///< mm
  std::array<double, NumberOfMethods> MeanVertexError{}; ///< mm
  std::array<double, NumberOfMethods> Seconds{};       ///< synthesis time, all sentences
  /// The traced sequence's synthesized trajectories (samples x K) and its
  /// recording (frames x K), with their times; empty when not traced.
  std::array<Eigen::MatrixXd, NumberOfMethods> Traces;
  std::array<Eigen::VectorXd, NumberOfMethods> TraceTimes;
  Eigen::MatrixXd RecordedTrace;
  Eigen::VectorXd RecordedTimes;
};

/// The positions of the `lips` vertices of `basis` for coefficients `a`
/// (Eq. 8.15 there), one row a vertex.
ARTICULATESYNTHESIS_EXPORT Eigen::MatrixXd LipPositions(
  const WeightedPCABasis& basis, const std::vector<Eigen::Index>& lips, const Eigen::VectorXd& a);

/// A coefficient trajectory (samples x K) as lip-vertex trajectories: one
/// row a sample, x y z of each lip vertex in turn.
ARTICULATESYNTHESIS_EXPORT Eigen::MatrixXd LipTrajectory(
  const WeightedPCABasis& basis, const std::vector<Eigen::Index>& lips, const Eigen::MatrixXd& coefficients);

/**
 * The dynamic-time-warping distance of two trajectories (one row a sample):
 * the least sum along a monotone alignment of the rows' Euclidean distances,
 * a diagonal step counted twice (the symmetric form of Sakoe and Chiba),
 * over the lengths' sum, so that it is a mean distance per sample and
 * sentences of different lengths compare. std::invalid_argument for an empty
 * trajectory or different widths.
 */
ARTICULATESYNTHESIS_EXPORT double DynamicTimeWarpingDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

struct ARTICULATESYNTHESIS_EXPORT LipReadingResult
{
  /// Syntheses x recordings: their DTW distances.
  Eigen::MatrixXd Distances;
  /// Per synthesis: the recording it was associated with one to one (least
  /// total distance), and the nearest recording.
  std::vector<int> Assignment;
  std::vector<int> Nearest;
  /// Syntheses associated with their own sentence (synthesis i with recording i).
  int AssignmentCorrect = 0;
  int NearestCorrect = 0;
};

/**
 * Matches syntheses to recordings of the same sentences (synthesis i is of
 * recording i's sentence) by DTW distance. The one-to-one association is
 * searched over all permutations: std::invalid_argument for more than 8
 * sentences, for none, or for different counts.
 */
ARTICULATESYNTHESIS_EXPORT LipReadingResult MatchByDynamicTimeWarping(
  const std::vector<Eigen::MatrixXd>& syntheses, const std::vector<Eigen::MatrixXd>& recordings);

/**
 * The lip-reading test of the three methods: each target (a sentence's
 * phonemes, e.g. espeak-ng's for its text) synthesized from the whole of
 * `rows` at `rate`, its lip trajectory matched to the `recorded` coefficient
 * trajectories (frames x K, the same sentences recorded). Results in the
 * order of MethodName.
 */
ARTICULATESYNTHESIS_EXPORT std::array<LipReadingResult, NumberOfMethods> LipReadingTest(
  const std::vector<FrameRow>& rows, const std::map<std::string, std::vector<int>>& codes,
  const WeightedPCABasis& basis, const std::vector<Eigen::Index>& lips, double rate,
  const std::vector<std::vector<TargetSegment>>& targets, const std::vector<Eigen::MatrixXd>& recorded,
  ConcatenationCost concatenation = ConcatenationCost::Tangent);

/**
 * Holds out every options.Step-th sequence of `rows` (in table order), each
 * synthesized from the rest (or every CorpusDivisor-th of the rest). `lips`
 * are vertex ids of `basis`; `rate` the frame rate of the rows (their times
 * are frame-quantized at it). std::invalid_argument when there are fewer
 * than 2 sequences or no lip vertex.
 */
ARTICULATESYNTHESIS_EXPORT EvaluationResult LeaveOneOut(const std::vector<FrameRow>& rows,
  const std::map<std::string, std::vector<int>>& codes, const WeightedPCABasis& basis,
  const std::vector<Eigen::Index>& lips, double rate, const EvaluationOptions& options = {});
} // namespace synthesis
} // namespace articulate

#endif
