#include "AlignmentEvaluation.h"

#include "ArticulateArrayNames.h"
#include "vtkPhonemeInventory.h"

#include <algorithm>
#include <cmath>

namespace articulate
{
namespace
{
void Summarize(BoundaryAccuracy& a)
{
  a.Boundaries = static_cast<int>(a.Errors.size());
  if (a.Errors.empty())
  {
    return;
  }
  std::vector<double> absolute;
  double sum = 0.0, signedSum = 0.0;
  int w10 = 0, w20 = 0, w30 = 0;
  for (double e : a.Errors)
  {
    const double x = std::abs(e);
    absolute.push_back(x);
    sum += x;
    signedSum += e;
    // 1 us tolerance: a boundary exactly 20 ms off counts as within 20 ms.
    w10 += x <= 0.010 + 1e-6;
    w20 += x <= 0.020 + 1e-6;
    w30 += x <= 0.030 + 1e-6;
  }
  const double n = static_cast<double>(a.Errors.size());
  std::sort(absolute.begin(), absolute.end());
  a.Within10ms = w10 / n;
  a.Within20ms = w20 / n;
  a.Within30ms = w30 / n;
  a.MeanError = sum / n;
  a.MeanSignedError = signedSum / n;
  a.MedianError = absolute[absolute.size() / 2];
  a.MaxError = absolute.back();
}
} // namespace

BoundaryAccuracy CompareBoundaries(
  const std::vector<PhonemeSegment>& reference, const std::vector<PhonemeSegment>& hypothesis)
{
  std::vector<const PhonemeSegment*> ref, hyp;
  std::vector<std::string> before, after; // the kinds around each reference phone
  for (std::size_t k = 0; k < reference.size(); ++k)
  {
    const auto& s = reference[k];
    if (s.Label != SilenceName)
    {
      ref.push_back(&s);
      const bool touchesPrevious = k > 0 && std::abs(reference[k - 1].End - s.Start) < 1e-6;
      const bool touchesNext = k + 1 < reference.size() && std::abs(reference[k + 1].Start - s.End) < 1e-6;
      before.push_back(touchesPrevious ? BoundaryKind(reference[k - 1].Label) : "pause");
      after.push_back(touchesNext ? BoundaryKind(reference[k + 1].Label) : "pause");
    }
  }
  for (const auto& s : hypothesis)
  {
    if (s.Label != SilenceName)
    {
      hyp.push_back(&s);
    }
  }
  // Edit distance of the label sequences, then the matched pairs by backtracking.
  const std::size_t n = ref.size(), m = hyp.size();
  std::vector<std::vector<int>> cost(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i)
  {
    cost[i][0] = static_cast<int>(i);
  }
  for (std::size_t j = 0; j <= m; ++j)
  {
    cost[0][j] = static_cast<int>(j);
  }
  for (std::size_t i = 1; i <= n; ++i)
  {
    for (std::size_t j = 1; j <= m; ++j)
    {
      const int substitute = cost[i - 1][j - 1] + (ref[i - 1]->Label == hyp[j - 1]->Label ? 0 : 1);
      cost[i][j] = std::min({ substitute, cost[i - 1][j] + 1, cost[i][j - 1] + 1 });
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = n, j = m; i > 0 && j > 0;)
  {
    const bool same = ref[i - 1]->Label == hyp[j - 1]->Label;
    if (cost[i][j] == cost[i - 1][j - 1] + (same ? 0 : 1))
    {
      if (same)
      {
        pairs.emplace_back(i - 1, j - 1);
      }
      --i;
      --j;
    }
    else if (cost[i][j] == cost[i - 1][j] + 1)
    {
      --i;
    }
    else
    {
      --j;
    }
  }
  std::reverse(pairs.begin(), pairs.end());
  BoundaryAccuracy a;
  a.ReferencePhones = static_cast<int>(n);
  a.MatchedPhones = static_cast<int>(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const auto* r = ref[pairs[k].first];
    const auto* h = hyp[pairs[k].second];
    const std::string kind = BoundaryKind(r->Label);
    a.Errors.push_back(h->Start - r->Start);
    a.Kinds.push_back(before[pairs[k].first] + ">" + kind);
    // The end is a boundary of its own unless the next matched phone starts there.
    const bool nextStartsHere = k + 1 < pairs.size() && pairs[k + 1].first == pairs[k].first + 1 &&
      std::abs(ref[pairs[k + 1].first]->Start - r->End) < 1e-9;
    if (!nextStartsHere)
    {
      a.Errors.push_back(h->End - r->End);
      a.Kinds.push_back(kind + ">" + after[pairs[k].first]);
    }
  }
  Summarize(a);
  return a;
}

BoundaryAccuracy PoolBoundaries(const std::vector<BoundaryAccuracy>& parts)
{
  BoundaryAccuracy a;
  for (const auto& p : parts)
  {
    a.ReferencePhones += p.ReferencePhones;
    a.MatchedPhones += p.MatchedPhones;
    a.Errors.insert(a.Errors.end(), p.Errors.begin(), p.Errors.end());
    a.Kinds.insert(a.Kinds.end(), p.Kinds.begin(), p.Kinds.end());
  }
  Summarize(a);
  return a;
}

std::string BoundaryKind(const std::string& phone)
{
  if (phone == SilenceName || vtkPhonemeInventory::IsSilence(phone))
  {
    return "pause";
  }
  if (!vtkPhonemeInventory::IsKnown(phone))
  {
    return "other";
  }
  if (vtkPhonemeInventory::IsVowel(phone))
  {
    return "vowel";
  }
  const std::string manner = vtkPhonemeInventory::GetManner(phone);
  if (manner == "stop" || manner == "nasal")
  {
    return manner;
  }
  return manner == "fricative" || manner == "affricate" ? "fricative" : "liquid";
}

BoundaryAccuracy BoundariesOfKind(const BoundaryAccuracy& all, const std::string& kind)
{
  BoundaryAccuracy a;
  for (std::size_t k = 0; k < all.Errors.size() && k < all.Kinds.size(); ++k)
  {
    if (all.Kinds[k] == kind)
    {
      a.Errors.push_back(all.Errors[k]);
      a.Kinds.push_back(kind);
    }
  }
  Summarize(a);
  return a;
}
} // namespace articulate
