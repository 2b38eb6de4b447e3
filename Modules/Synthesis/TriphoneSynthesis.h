/**
 * @file TriphoneSynthesis.h
 * @brief The triphone selection and concatenation of thesis chapter 11 (Eqs 11.1-11.6) as a plain Eigen kernel.
 *
 * The target is a phoneme sequence with its timing; each segment i, with its
 * neighbours, is a target triphone (SIL beyond the ends). Its candidates are
 * the database's triphones whose central viseme's code is included in the
 * target's (thesis 10.3), with the substitution cost theta: the sum over the
 * three visemes, the central one counted twice, where a context viseme that
 * is not included counts as substituted by PIT (the digit sum of the
 * target's code: 10.3's last resort), so that a small corpus still gives
 * candidates; the MaximumCandidates of least theta are kept. The
 * concatenation cost phi of consecutive candidates is, by default, -cos of
 * the angle between the curves' tangents at the two central visemes (Eq.
 * 11.5, the thesis's choice), or the integral of the distance between the
 * two transitions that will be blended (Eq. 11.4), or one of appendix
 * 16.3's costs of continuity and direction (Eqs 16.1-16.2). The sequence of least
 * total cost is found by dynamic programming over the candidate lattice (Eq.
 * 11.6, Fig. 11.3); the total over the number of triphones is the thesis's
 * quality measure.
 *
 * The trajectory: each chosen central viseme at its segment's start; between
 * two, the "quadriphone" morph: the first candidate's transition from v2 to
 * v3 and the second's from w1 to w2, both time-normalized (u in [0, 1],
 * piecewise linear between frames), blended as (1 - s(u)) a1(u) + s(u)
 * a2(u) with s(u) = u^2 / (u^2 + (1 - u)^2) (Eqs 11.2-11.3), so that the
 * central visemes keep their position and tangent; sampled at the output
 * rate and low-pass filtered (Fig. 11.4). A target triphone without any
 * candidate, and a long pause, take the neutral face (PIT, the options'
 * NeutralFace); after a long pause the mouth rests until the next
 * triphone's own transition into its central viseme (w1 to w2, as long as
 * it was recorded) and restarts then, before the next word (12.2).
 */
#ifndef TriphoneSynthesis_h
#define TriphoneSynthesis_h

#include "ArticulateSynthesisModule.h" // For export macro
#include "TriphoneDatabase.h"

#include <map>    // For std::map
#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
namespace synthesis
{
struct ARTICULATESYNTHESIS_EXPORT TargetSegment
{
  double Start = 0.0;
  double End = 0.0;
  std::string Phoneme;
};

/**
 * The concatenation cost phi of a candidate |v1, v2, v3| followed by
 * |w1, w2, w3|. Appendix 16.3's two functions observe two angles: alpha, the
 * continuity (cos alpha = 1 where w2 lies ahead of v2 along v2's tangent),
 * and beta, the relative direction (cos beta = 1 where the tangents at v2 and
 * w2 are parallel); with x = cos alpha and y = cos beta, Eq. 16.1 is
 * -x (y + 1) / 4 + 1/2 and Eq. 16.2 -sign(x) (y + 1)^2 / 8 + 1/2. (Eq. 11.5's
 * alpha is 16.3's beta: the angle between the tangents.)
 */
enum class ConcatenationCost
{
  Tangent,    ///< -cos of the angle between the central visemes' tangents (Eq. 11.5)
  Distance,   ///< the integral of the distance between the blended transitions (Eq. 11.4)
  Continuity, ///< Eq. 16.1: continuity and direction, bilinear
  SignedContinuity ///< Eq. 16.2: continuity by its sign and direction, quadratic
};

/// Eq. 16.1 and Eq. 16.2 of x = cos alpha (continuity) and y = cos beta (direction).
ARTICULATESYNTHESIS_EXPORT double ContinuityCost(double x, double y);
ARTICULATESYNTHESIS_EXPORT double SignedContinuityCost(double x, double y);

struct ARTICULATESYNTHESIS_EXPORT SynthesisOptions
{
  /// Candidates kept per target triphone, least theta first.
  int MaximumCandidates = 50;
  /// Where the database holds the target's central phoneme, only its
  /// triphones are candidates (thesis 10.3: "ideally, a triphone matching the
  /// phoneme combination is found; if this is not the case, one has to look
  /// for similar visemes"); otherwise every viseme the rule allows.
  bool PreferSamePhoneme = true;
  /// A silence longer than this (s) takes the neutral face (PIT) and the
  /// mouth restarts before the next word (thesis 12.2), as fast as the next
  /// triphone's recorded transition; 0: never.
  double LongPause = 0.3;
  /// The neutral face's coefficients (PIT, "the neutral head, a slightly
  /// open mouth", Table 10.1); empty: the model's mean (0). vtkTriphoneSynthesizer
  /// takes the mean of the corpus's silent frames (NeutralFace()).
  Eigen::VectorXd NeutralFace;
  /// Sub-frames averaged into each output frame (thesis 8.6: 100 Hz
  /// synthesis shown at 25 fps, 4 sub-frames combined for a motion blur); 1:
  /// none. The output rate is then Rate / MotionBlur.
  int MotionBlur = 1;
  ConcatenationCost Concatenation = ConcatenationCost::Tangent;
  /// Output samples per second (thesis 8.6: 100 Hz).
  double Rate = 100.0;
  /// Low-pass cut-off (Hz), a Gaussian's -3 dB point; 0: no filtering. The
  /// default lies above the 2-10 Hz of natural mouth motion (thesis 12.2:
  /// "above the spectral range of natural mouth movements").
  double CutOff = 12.0;
};

/**
 * How far a candidate viseme is from a target viseme, for the substitution
 * cost theta: Central() for the central viseme (negative: it may not stand
 * in), Context() for the previous and next ones (always a cost: the last
 * resort where nothing else may), Neutral() for the neutral face (PIT) in
 * place of the central viseme.
 */
class ARTICULATESYNTHESIS_EXPORT SubstitutionRule
{
public:
  virtual ~SubstitutionRule() = default;
  virtual double Central(const std::string& target, const std::string& candidate) const = 0;
  virtual double Context(const std::string& target, const std::string& candidate) const = 0;
  virtual double Neutral(const std::string& target) const = 0;
};

/**
 * The LLE codes' rule (thesis 10.3): the sum of the digit differences where
 * the candidate's code is included in the target's; a context viseme that is
 * not counts as substituted by PIT (the digit sum of the target's code). A
 * phoneme without a code counts as PIT.
 */
class ARTICULATESYNTHESIS_EXPORT CodeSubstitutionRule : public SubstitutionRule
{
public:
  explicit CodeSubstitutionRule(const std::map<std::string, std::vector<int>>& codes);
  double Central(const std::string& target, const std::string& candidate) const override;
  double Context(const std::string& target, const std::string& candidate) const override;
  double Neutral(const std::string& target) const override;

private:
  const std::vector<int>& CodeOf(const std::string& phoneme) const;
  std::map<std::string, std::vector<int>> Codes;
  std::vector<int> Pit;
};

/**
 * The PCA baseline's rule (thesis 13.4): the Euclidean distance between the
 * phonemes' average visemes, symmetric, limited to each phoneme's Nearest
 * closest clusters (K, itself included) and to MaximumDistance (D; 0: no
 * limit); a context viseme beyond them counts as D (or as the largest
 * distance between averages when D is 0). A phoneme without an average is
 * the mean face (coefficients 0).
 */
class ARTICULATESYNTHESIS_EXPORT DistanceSubstitutionRule : public SubstitutionRule
{
public:
  DistanceSubstitutionRule(const std::map<std::string, Eigen::VectorXd>& averages, int nearest, double maximumDistance);
  double Central(const std::string& target, const std::string& candidate) const override;
  double Context(const std::string& target, const std::string& candidate) const override;
  double Neutral(const std::string& target) const override;

private:
  Eigen::VectorXd AverageOf(const std::string& phoneme) const;
  std::map<std::string, Eigen::VectorXd> Averages;
  std::map<std::string, std::vector<std::string>> Allowed;
  double Limit = 0.0;
};

struct ARTICULATESYNTHESIS_EXPORT SynthesisResult
{
  /// Samples x K coefficients, and their times (s).
  Eigen::MatrixXd Trajectory;
  Eigen::VectorXd Times;
  /// Per target triphone: the chosen database triphone (-1: the neutral
  /// face), its theta and the concatenation cost to the previous choice.
  std::vector<int> Chosen;
  std::vector<double> SubstitutionCost;
  std::vector<double> Concatenation;
  /// Eq. 11.6's total over the triphones, and the triphones substituted
  /// (theta > 0) or given the neutral face.
  double MeanCost = 0.0;
  int Substituted = 0;
  int Neutral = 0;
};

/**
 * Synthesizes the targets from the database. `codes` maps each phoneme to its
 * viseme code (the viseme table); a phoneme without a code counts as PIT
 * (all zeros: only neutral-coded triphones stand in). `coefficients` is K,
 * the trajectory's width. Throws std::invalid_argument for an empty target,
 * a segment that ends before it starts, or segments that overlap or go back
 * in time.
 */
ARTICULATESYNTHESIS_EXPORT SynthesisResult Synthesize(const std::vector<Triphone>& database,
  const SubstitutionRule& rule, const std::vector<TargetSegment>& targets, Eigen::Index coefficients,
  const SynthesisOptions& options = {});

/// Synthesize with the codes' rule (CodeSubstitutionRule).
ARTICULATESYNTHESIS_EXPORT SynthesisResult Synthesize(const std::vector<Triphone>& database,
  const std::map<std::string, std::vector<int>>& codes, const std::vector<TargetSegment>& targets,
  Eigen::Index coefficients, const SynthesisOptions& options = {});

/**
 * The thesis's first synthesis (8.6, Eq. 8.16): each slot's average viseme
 * a_i, made context dependent as a'_i = 0.1 a_{i-1} + 0.5 a_i + 0.3 a_{i+1} +
 * 0.1 a_{i+3} (indices beyond the ends take the first or last slot), placed
 * at the slot's start and interpolated linearly; sampled and filtered as
 * Synthesize does. A phoneme without an average is the mean face.
 */
ARTICULATESYNTHESIS_EXPORT SynthesisResult SynthesizeAverage(const std::map<std::string, Eigen::VectorXd>& averages,
  const std::vector<TargetSegment>& targets, Eigen::Index coefficients, const SynthesisOptions& options = {});

/// The concatenation cost of `previous` then `next` (both database
/// triphones) by `cost`; tangents by central differences at the central visemes.
ARTICULATESYNTHESIS_EXPORT double Concatenation(const Triphone& previous, const Triphone& next, ConcatenationCost cost);

/// Eq. 11.2.
inline double BlendWeight(double u)
{
  return u * u / (u * u + (1.0 - u) * (1.0 - u));
}

/// A curve's rows [first, last] time-normalized to u in [0, 1], linear
/// between rows.
ARTICULATESYNTHESIS_EXPORT Eigen::VectorXd SampleNormalized(
  const Eigen::MatrixXd& curve, Eigen::Index first, Eigen::Index last, double u);

/// Gaussian low-pass of every column (samples at `rate` per second) with its
/// -3 dB point at `cutOff` Hz; edges by reflection.
ARTICULATESYNTHESIS_EXPORT Eigen::MatrixXd LowPass(const Eigen::MatrixXd& samples, double rate, double cutOff);
} // namespace synthesis
} // namespace articulate

#endif
