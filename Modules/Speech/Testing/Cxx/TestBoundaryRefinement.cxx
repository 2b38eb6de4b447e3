// BoundaryRefinement.h against cepstra whose spectrum changes at known
// frames: a vowel-liquid boundary the aligner put 20 ms early moves to the
// change; a kind not listed stays; no segment becomes shorter than the
// minimum; a boundary farther than the search from any change does not jump;
// a collapsed segment's boundary is searched farther into its neighbour;
// with duration priors, a collapsed segment and its neighbours are re-placed
// together, reaching a change beyond the collapsed search; a vowel>pause
// boundary listed in VoicingKinds moves to where the periodicity falls.
#include "ArticulateTestCheck.h"
#include "BoundaryRefinement.h"

#include <cmath>
#include <cstdio>

namespace
{
articulate::PhonemeSegment Segment(const char* label, double start, double end)
{
  articulate::PhonemeSegment s;
  s.Label = label;
  s.Start = start;
  s.End = end;
  return s;
}
} // namespace

int TestBoundaryRefinement(int, char*[])
{
  using namespace articulate;
  int failures = 0;
  const double shift = 0.005, firstCentre = 0.0025; // boundary of frame b at b * 5 ms
  const int size = 13, frames = 200;
  // Three spectra: frames 0-59, 60-139, 140-199 (changes at 0.300 s and 0.700 s).
  std::vector<float> cepstra(static_cast<std::size_t>(frames) * size);
  for (int f = 0; f < frames; ++f)
  {
    const int part = f < 60 ? 0 : f < 140 ? 1 : 2;
    for (int c = 0; c < size; ++c)
    {
      cepstra[static_cast<std::size_t>(f) * size + c] =
        static_cast<float>((part == 1 ? 3.0 : part == 2 ? -2.0 : 0.0) * std::cos(c) + 0.01 * std::sin(7.0 * f + c));
    }
  }
  auto refined = [&](const char* a, const char* b, double boundary, const BoundaryRefinementOptions& options) {
    std::vector<PhonemeSegment> segments = { Segment(a, 0.0, boundary), Segment(b, boundary, 0.7),
      Segment("SIL", 0.7, 1.0) };
    RefineBoundaries(segments, cepstra, size, firstCentre, shift, options);
    ARTICULATE_CHECK(failures, std::abs(segments[0].End - segments[1].Start) < 1e-12, "segments no longer touch");
    return segments[0].End;
  };
  const BoundaryRefinementOptions defaults;
  const double moved = refined("AA", "L", 0.280, defaults);
  std::printf("vowel>liquid boundary at 0.280 s refined to %.4f s (change at 0.300 s)\n", moved);
  ARTICULATE_CHECK(failures, std::abs(moved - 0.300) < 1e-9, moved);
  ARTICULATE_CHECK(failures, std::abs(refined("L", "AA", 0.322, defaults) - 0.300) < 1e-9, "liquid>vowel");
  ARTICULATE_CHECK(failures, std::abs(refined("T", "AA", 0.280, defaults) - 0.280) < 1e-9, "a stop>vowel boundary moved");
  BoundaryRefinementOptions every;
  every.Kinds.clear();
  ARTICULATE_CHECK(failures, std::abs(refined("T", "AA", 0.280, every) - 0.300) < 1e-9, "every kind: not moved");
  // Beyond the search (+-30 ms): the change is not reached.
  const double far = refined("AA", "L", 0.200, defaults);
  ARTICULATE_CHECK(failures, far >= 0.170 - 1e-9 && far <= 0.230 + 1e-9, far);
  // The minimum duration: a first segment starting at 0.29 cannot end before 0.305.
  std::vector<PhonemeSegment> shortFirst = { Segment("SIL", 0.0, 0.29), Segment("AA", 0.29, 0.31),
    Segment("L", 0.31, 0.7) };
  RefineBoundaries(shortFirst, cepstra, size, firstCentre, shift, defaults);
  ARTICULATE_CHECK(failures, shortFirst[1].End - shortFirst[1].Start >= 3 * shift - 1e-9,
    shortFirst[1].Start << " - " << shortFirst[1].End);
  // A collapsed segment (3 frames, Y starting at `start`) and its longer
  // neighbour: the segments still tile and none is under the minimum.
  auto collapsedEnd = [&](double start, const BoundaryRefinementOptions& options) {
    std::vector<PhonemeSegment> segments = { Segment("B", 0.0, start), Segment("Y", start, start + 0.015),
      Segment("UW", start + 0.015, 0.7), Segment("SIL", 0.7, 1.0) };
    RefineBoundaries(segments, cepstra, size, firstCentre, shift, options);
    for (std::size_t k = 0; k + 1 < segments.size(); ++k)
    {
      ARTICULATE_CHECK(failures, segments[k].End == segments[k + 1].Start, "segments " << k << " no longer touch");
      ARTICULATE_CHECK(failures, segments[k].End - segments[k].Start >= 3 * shift - 1e-9, "segment " << k << " too short");
    }
    return segments[1].End;
  };
  // It takes from its longer neighbour: the change 35 ms into it is found,
  // beyond the kinds' 30 ms.
  BoundaryRefinementOptions noCollapsedSearch;
  noCollapsedSearch.CollapsedDuration = 0.0;
  ARTICULATE_CHECK(failures, std::abs(collapsedEnd(0.25, defaults) - 0.300) < 1e-9, collapsedEnd(0.25, defaults));
  ARTICULATE_CHECK(failures, collapsedEnd(0.25, noCollapsedSearch) < 0.2975,
    "without the collapsed search: " << collapsedEnd(0.25, noCollapsedSearch));
  // Duration priors: the change lies 50 ms into the collapsed segment's
  // neighbour, beyond the collapsed search's 40 ms but within their 60 ms.
  BoundaryRefinementOptions priors;
  priors.DurationPrior = 1.0;
  std::printf("collapsed Y ends at %.4f s without priors, %.4f s with (change at 0.300 s)\n",
    collapsedEnd(0.235, defaults), collapsedEnd(0.235, priors));
  ARTICULATE_CHECK(failures, collapsedEnd(0.235, defaults) < 0.2975,
    "the collapsed search reached 50 ms: " << collapsedEnd(0.235, defaults));
  ARTICULATE_CHECK(failures, std::abs(collapsedEnd(0.235, priors) - 0.300) < 1e-9, collapsedEnd(0.235, priors));
  // Voicing: the voice stops at frame 110 (0.550 s); the aligner ended the
  // vowel at 0.520 s. Not listed, or without the periodicity: unchanged.
  std::vector<float> periodicity(frames, 0.1f);
  for (int f = 0; f < 110; ++f)
  {
    periodicity[static_cast<std::size_t>(f)] = 0.9f;
  }
  auto vowelEnd = [&](bool listed, const std::vector<float>& p) {
    std::vector<PhonemeSegment> segments = { Segment("T", 0.3, 0.4), Segment("AA", 0.4, 0.52),
      Segment("SIL", 0.52, 1.0) };
    BoundaryRefinementOptions options;
    if (listed)
    {
      options.VoicingKinds = { "vowel>pause" };
    }
    RefineBoundaries(segments, cepstra, size, firstCentre, shift, options, p);
    ARTICULATE_CHECK(failures, segments[1].End == segments[2].Start, "the pause no longer touches");
    return segments[1].End;
  };
  std::printf("vowel>pause at 0.520 s: by the voice %.4f s (voice stops at 0.550 s)\n", vowelEnd(true, periodicity));
  ARTICULATE_CHECK(failures, std::abs(vowelEnd(true, periodicity) - 0.550) < 1e-9, vowelEnd(true, periodicity));
  ARTICULATE_CHECK(failures, vowelEnd(false, periodicity) == 0.52, vowelEnd(false, periodicity));
  ARTICULATE_CHECK(failures, vowelEnd(true, {}) == 0.52, vowelEnd(true, {}));
  // Nothing to refine from: no cepstra.
  std::vector<PhonemeSegment> untouched = { Segment("AA", 0.0, 0.28), Segment("L", 0.28, 0.7) };
  RefineBoundaries(untouched, {}, size, firstCentre, shift, defaults);
  ARTICULATE_CHECK(failures, untouched[0].End == 0.28, untouched[0].End);
  return failures ? 1 : 0;
}
