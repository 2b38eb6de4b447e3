/**
 * @file CoarticulationModel.h
 * @brief Articulatory parameters of the virtual actor over time, with coarticulation.
 *
 * Plain C++ kernel of the Simulation module. Each phoneme has a target for
 * each articulatory parameter and a dominance over time (Cohen & Massaro
 * 1993): D(t) = alpha exp(-theta |t - middle|), theta_before before the
 * phoneme's middle (anticipation) and theta_after after it (carry-over). A
 * parameter's value at t is the dominance-weighted mean of the targets of the
 * phonemes around t, so a phoneme's mouth shape depends on its neighbours, the
 * effect the thesis studies. The table is `Data/articulation_targets.tsv`
 * (compiled in); phonemes that must reach a target whatever the context (lip
 * closure of P B M, ...) have their dominance for it raised 20-fold and its
 * fall-off made 3 times steeper, so that the target is reached at the phoneme
 * without spilling onto its neighbours.
 *
 * Per-utterance variability: Strength scales every target's distance from
 * rest (SIL), Jitter adds seeded Gaussian noise to each phoneme's targets.
 */
#ifndef CoarticulationModel_h
#define CoarticulationModel_h

#include "ArticulateSimulationModule.h" // For export macro
#include "PhonemeSegmentFormats.h"   // For PhonemeSegment

#include <array>  // For std::array
#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
enum ArticulatoryParameter
{
  JawOpen = 0,
  LipOpen,
  LipSpread,
  LipRound,
  UpperLipRaise,
  LowerLipTuck,
  LipPress,
  TongueTip,
  NumberOfArticulatoryParameters
};

using Articulation = std::array<double, NumberOfArticulatoryParameters>;

/// "jaw_open", "lip_open", ... as in the data table.
ARTICULATESIMULATION_EXPORT const char* ArticulatoryParameterName(int parameter);

struct ARTICULATESIMULATION_EXPORT ArticulationTarget
{
  Articulation Target{};
  /// Dominance magnitude per parameter (alpha, times 20 where dominant).
  Articulation Alpha{};
  /// Fall-off rates per parameter, 1/s (three times steeper where dominant:
  /// a closure is strong at its phoneme and local in time).
  Articulation ThetaBefore{};
  Articulation ThetaAfter{};
};

/// The target of an inventory phoneme; std::runtime_error for one the table lacks.
ARTICULATESIMULATION_EXPORT const ArticulationTarget& GetArticulationTarget(const std::string& phoneme);

struct ARTICULATESIMULATION_EXPORT UtteranceStyle
{
  /// 1: the table's targets; below 1 hypo-articulated, above hyper-articulated.
  double Strength = 1.0;
  /// Standard deviation of the noise added to each phoneme's targets.
  double Jitter = 0.0;
  unsigned Seed = 0;
};

class ARTICULATESIMULATION_EXPORT CoarticulationModel
{
public:
  /// Segments in time order (ARPAbet and SIL). Throws for unknown phonemes.
  CoarticulationModel(const std::vector<PhonemeSegment>& segments, const UtteranceStyle& style = {});

  /// The articulation at time t (seconds, the segments' clock).
  Articulation Evaluate(double t) const;

  /// The articulation at count instants start + i / rate.
  std::vector<Articulation> Sample(double start, double rate, int count) const;

private:
  struct Unit
  {
    double Middle;
    Articulation Target;
    Articulation Alpha;
    Articulation ThetaBefore, ThetaAfter;
  };
  std::vector<Unit> Units;
  Articulation Rest{};
};
} // namespace articulate

#endif
