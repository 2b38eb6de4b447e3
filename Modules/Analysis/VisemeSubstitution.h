/**
 * @file VisemeSubstitution.h
 * @brief The inclusion and substitution rules of thesis 10.3 (Eqs 10.3-10.4, Fig. 10.10) on viseme codes.
 *
 * A code is one digit per branch of the star (StarAnalysis.h). B is included
 * in A (|B| in |A|) when every digit of B is at most A's: instances of the
 * smaller cluster B may stand in for A, not the reverse. The cost of
 * substituting B for A is the sum of the digit differences. The inclusion is
 * transitive (Eq. 10.3) but the edges of the graph are not all derivable
 * from the first-degree ones (Eq. 10.4), so every included pair is an edge.
 * PIT, all zeros, is included in every code: the last resort. A triphone's
 * cost is the sum over its three visemes, the central one counted twice.
 */
#ifndef VisemeSubstitution_h
#define VisemeSubstitution_h

#include "ArticulateAnalysisModule.h" // For export macro

#include <string> // For std::string
#include <vector> // For std::vector

namespace articulate
{
namespace substitution
{
using Code = std::vector<int>;

/// A code from its digits ("2113"); std::invalid_argument for anything else.
ARTICULATEANALYSIS_EXPORT Code ParseCode(const std::string& digits);

/// A code as its digits ("2113").
ARTICULATEANALYSIS_EXPORT std::string CodeString(const Code& code);

/// True when `candidate` is included in `target` (every digit <=).
ARTICULATEANALYSIS_EXPORT bool Includes(const Code& target, const Code& candidate);

/// The cost of substituting `candidate` for `target`: the sum of the digit
/// differences, or -1 where the inclusion rule forbids it (or the codes have
/// different lengths).
ARTICULATEANALYSIS_EXPORT int Cost(const Code& target, const Code& candidate);

/// theta of a triphone: Cost of each viseme, the central one twice; -1 where
/// any of the three is forbidden.
ARTICULATEANALYSIS_EXPORT int TriphoneCost(const Code& previousTarget, const Code& centralTarget,
  const Code& nextTarget, const Code& previousCandidate, const Code& centralCandidate, const Code& nextCandidate);

/// The L1 distance of two codes (no inclusion asked): how near they are.
ARTICULATEANALYSIS_EXPORT int Distance(const Code& a, const Code& b);

struct ARTICULATEANALYSIS_EXPORT Edge
{
  std::size_t From = 0; ///< the code substituted (the larger)
  std::size_t To = 0;   ///< the code that may stand in for it (included)
  int Cost = 0;
};

/// Every substitution among `codes` (distinct codes), of every degree.
ARTICULATEANALYSIS_EXPORT std::vector<Edge> Edges(const std::vector<Code>& codes);
} // namespace substitution
} // namespace articulate

#endif
