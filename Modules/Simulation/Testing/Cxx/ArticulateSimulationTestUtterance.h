// Phoneme segments of a test utterance: the phones with durations typical of
// read speech (vowels 90 ms, consonants 60 ms), between 200 ms silences.
#ifndef ArticulateSimulationTestUtterance_h
#define ArticulateSimulationTestUtterance_h

#include "PhonemeSegmentFormats.h"
#include "vtkPhonemeInventory.h"

#include <sstream>
#include <string>
#include <vector>

namespace articulate_test
{
inline std::vector<articulate::PhonemeSegment> Utterance(const std::string& phones)
{
  std::vector<articulate::PhonemeSegment> segments;
  std::istringstream in("SIL " + phones + " SIL");
  std::string p;
  double t = 0.0;
  while (in >> p)
  {
    const double d = p == "SIL" ? 0.2 : vtkPhonemeInventory::IsVowel(p) ? 0.09 : 0.06;
    segments.push_back({ t, t + d, p });
    t += d;
  }
  return segments;
}
} // namespace articulate_test

#endif
