/**
 * @file SynthesisEvaluation.h
 * @brief Leave-one-sentence-out evaluation of the synthesis (the and thesis 13's objective measure): LVE and mean lip vertex error of the triphone method and its two baselines.
 *
 * Each held-out sentence is synthesized from the others' triphones with its
 * own frame-quantized timing (its viseme frames as the targets), at the
 * corpus's frame rate, and compared with its recorded coefficients at the
 * lip vertices (thesis Eq. 8.15 there): per frame the largest L2 error over
 * the lip vertices (LVE, as VOCA and FaceFormer report it) and their mean,
 * averaged over frames. Methods: the triphone method (codes' substitution
 * rule, chapter 11), PCA-distance substitution (13.4, the 5 nearest average
 * visemes) and average visemes (8.6, Eq. 8.16). Not wrapped: a plain C++
 * kernel of Synthesis; vtkSynthesisEvaluation is its filter.
 */
#ifndef SynthesisEvaluation_h
#define SynthesisEvaluation_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "TriphoneDatabase.h"
#include "TriphoneSynthesis.h"

#include <array>  // For std::array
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

struct ARTICULATESYNTHESIS_EXPORT EvaluationResult
{
  int HeldOut = 0;     ///< sentences synthesized
  long long Frames = 0; ///< frames compared (per method)
  std::array<double, NumberOfMethods> LVE{};           ///< mm
  std::array<double, NumberOfMethods> MeanVertexError{}; ///< mm
  std::array<double, NumberOfMethods> Seconds{};       ///< synthesis time, all sentences
};

/**
 * Holds out every `step`-th sequence of `rows` (in table order), each
 * synthesized from the rest. `lips` are vertex ids of `basis`; `rate` the
 * frame rate of the rows (their times are frame-quantized at it).
 * std::invalid_argument when there are fewer than 2 sequences or no lip
 * vertex.
 */
ARTICULATESYNTHESIS_EXPORT EvaluationResult LeaveOneOut(const std::vector<FrameRow>& rows,
  const std::map<std::string, std::vector<int>>& codes, const WeightedPCABasis& basis,
  const std::vector<Eigen::Index>& lips, double rate, int step = 1);
} // namespace synthesis
} // namespace articulate

#endif
