#include "BoundaryRefinement.h"

#include "AlignmentEvaluation.h"
#include "ArticulateArrayNames.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace articulate
{
namespace
{
double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The expected log-duration of each segment from the utterance's own
// uncollapsed phones (by label, else by class, else all), and their spread.
struct DurationPriors
{
  std::vector<double> Expected; // per segment, log seconds; NaN for pauses
  double Spread = 0.25;         // log seconds

  DurationPriors(const std::vector<PhonemeSegment>& segments, const std::vector<bool>& collapsed, int samples)
  {
    std::map<std::string, std::vector<double>> byLabel, byClass;
    std::vector<double> all;
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
      const double d = segments[k].End - segments[k].Start;
      if (segments[k].Label == SilenceName || collapsed[k] || d <= 0.0)
      {
        continue;
      }
      byLabel[segments[k].Label].push_back(std::log(d));
      byClass[BoundaryKind(segments[k].Label)].push_back(std::log(d));
      all.push_back(std::log(d));
    }
    const double overall = Median(all);
    auto expected = [&](const std::string& label) {
      const auto l = byLabel.find(label);
      if (l != byLabel.end() && static_cast<int>(l->second.size()) >= samples)
      {
        return Median(l->second);
      }
      const auto c = byClass.find(BoundaryKind(label));
      return c != byClass.end() && static_cast<int>(c->second.size()) >= samples ? Median(c->second) : overall;
    };
    std::vector<double> deviations;
    for (std::size_t k = 0; k < segments.size(); ++k)
    {
      const bool pause = segments[k].Label == SilenceName;
      this->Expected.push_back(pause || all.empty() ? std::nan("") : expected(segments[k].Label));
      const double d = segments[k].End - segments[k].Start;
      if (!pause && !collapsed[k] && d > 0.0)
      {
        deviations.push_back(std::abs(std::log(d) - this->Expected.back()));
      }
    }
    // 1.4826: the median absolute deviation of a normal distribution, as sigma.
    this->Spread = std::max(this->Spread, 1.4826 * Median(deviations));
  }

  /// -z^2 / 2 of a segment lasting `duration` (0 for pauses).
  double LogPrior(std::size_t k, double duration) const
  {
    if (std::isnan(this->Expected[k]) || duration <= 0.0)
    {
      return 0.0;
    }
    const double z = (std::log(duration) - this->Expected[k]) / this->Spread;
    return -0.5 * z * z;
  }
};
} // namespace

void RefineBoundaries(std::vector<PhonemeSegment>& segments, const std::vector<float>& cepstra, int size,
  double firstCentre, double shift, const BoundaryRefinementOptions& options, const std::vector<float>& periodicity)
{
  const int frames = size > 0 ? static_cast<int>(cepstra.size() / static_cast<std::size_t>(size)) : 0;
  if (frames < 4 || segments.size() < 2 || shift <= 0)
  {
    return;
  }
  // Prefix sums of the cepstra: any window's mean in O(size).
  std::vector<double> prefix((static_cast<std::size_t>(frames) + 1) * size, 0.0);
  for (int f = 0; f < frames; ++f)
  {
    for (int c = 0; c < size; ++c)
    {
      prefix[(f + 1) * static_cast<std::size_t>(size) + c] =
        prefix[f * static_cast<std::size_t>(size) + c] + cepstra[f * static_cast<std::size_t>(size) + c];
    }
  }
  const int window = std::max(1, static_cast<int>(std::lround(options.Window / shift)));
  const int search = static_cast<int>(std::lround(options.Search / shift));
  // Spectral change at boundary frame b (between frames b-1 and b).
  auto change = [&](int b) {
    const int from = std::max(0, b - window), to = std::min(frames, b + window);
    if (b - from < 1 || to - b < 1)
    {
      return -1.0;
    }
    double d = 0.0;
    for (int c = 0; c < size; ++c)
    {
      const double left = (prefix[b * static_cast<std::size_t>(size) + c] - prefix[from * static_cast<std::size_t>(size) + c]) / (b - from);
      const double right = (prefix[to * static_cast<std::size_t>(size) + c] - prefix[b * static_cast<std::size_t>(size) + c]) / (to - b);
      d += (left - right) * (left - right);
    }
    return std::sqrt(d);
  };
  // A boundary at time t lies between the frames centred before and after it.
  auto frameOf = [&](double t) { return static_cast<int>(std::ceil((t - firstCentre) / shift - 1e-9)); };
  auto timeOf = [&](int b) { return firstCentre + (b - 0.5) * shift; };
  // Which segments the aligner collapsed, decided before any boundary moves.
  const double shortest = options.CollapsedDuration < 0.0 ? 3 * shift : options.CollapsedDuration;
  std::vector<double> durations;
  for (const auto& s : segments)
  {
    durations.push_back(s.End - s.Start);
  }
  std::vector<bool> collapsed;
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    collapsed.push_back(shortest > 0.0 && segments[k].Label != SilenceName && durations[k] <= shortest + 1e-6);
  }
  auto isCollapsed = [&](std::size_t k) { return collapsed[k]; };
  const bool durationPriors = options.DurationPrior > 0.0 && shortest > 0.0;
  const double minimum = options.MinimumDuration < 0.0 ? 3 * shift : options.MinimumDuration;
  for (std::size_t k = 0; k + 1 < segments.size(); ++k)
  {
    auto& a = segments[k];
    auto& b = segments[k + 1];
    const std::string kind = BoundaryKind(a.Label) + ">" + BoundaryKind(b.Label);
    if (durationPriors && (collapsed[k] || collapsed[k + 1]))
    {
      continue; // re-placed with its neighbours below
    }
    // A collapsed segment takes from its longer neighbour: its boundary
    // with that neighbour is searched into it.
    int before = search, after = search;
    // The longer of a segment's two neighbours.
    auto longerIsNext = [&](std::size_t j) {
      return j + 1 < durations.size() && (j == 0 || durations[j + 1] >= durations[j - 1]);
    };
    if (shortest > 0.0 && isCollapsed(k) && longerIsNext(k) && durations[k + 1] > durations[k])
    {
      after = static_cast<int>(std::lround(options.CollapsedSearch / shift));
    }
    else if (shortest > 0.0 && isCollapsed(k + 1) && !longerIsNext(k + 1) && durations[k] > durations[k + 1])
    {
      before = static_cast<int>(std::lround(options.CollapsedSearch / shift));
    }
    const bool listed =
      options.Kinds.empty() || std::find(options.Kinds.begin(), options.Kinds.end(), kind) != options.Kinds.end();
    if (!listed && before == search && after == search)
    {
      continue;
    }
    const double boundary = a.End;
    const double earliest = a.Start + minimum - 1e-9, latest = b.End - minimum + 1e-9;
    const int centre = frameOf(boundary);
    double best = -1.0;
    int chosen = centre;
    for (int f = centre - before; f <= centre + after; ++f)
    {
      const double t = timeOf(f);
      if (t < earliest || t > latest || f < 1 || f >= frames)
      {
        continue;
      }
      const double score = change(f) - options.Prior * std::abs(f - centre);
      if (score > best)
      {
        best = score;
        chosen = f;
      }
    }
    if (best >= 0.0 && chosen != centre)
    {
      const double t = timeOf(chosen);
      a.End = t;
      b.Start = t;
    }
  }
  // Into and out of pauses: where the voice stops or starts.
  const int voicingSearch = static_cast<int>(std::lround(options.VoicingSearch / shift));
  for (std::size_t k = 0; !periodicity.empty() && k + 1 < segments.size(); ++k)
  {
    auto& a = segments[k];
    auto& b = segments[k + 1];
    const std::string kind = BoundaryKind(a.Label) + ">" + BoundaryKind(b.Label);
    if (std::find(options.VoicingKinds.begin(), options.VoicingKinds.end(), kind) == options.VoicingKinds.end())
    {
      continue;
    }
    // +1: voiced before the boundary, the pause after.
    const double side = b.Label == SilenceName ? 1.0 : -1.0;
    const int centre = frameOf(a.End);
    const int from = std::max(1, centre - voicingSearch);
    const int to = std::min(static_cast<int>(periodicity.size()) - 1, centre + voicingSearch);
    if (from >= to)
    {
      continue;
    }
    // The split's score: frames [from, f) on the voiced side, [f, to) on the other.
    double score = 0.0;
    for (int g = from; g < to; ++g)
    {
      score -= side * (periodicity[static_cast<std::size_t>(g)] - options.VoicingThreshold);
    }
    double best = -1e300;
    int chosen = centre;
    for (int f = from; f <= to; ++f)
    {
      const double t = timeOf(f);
      if (t >= a.Start + minimum - 1e-9 && t <= b.End - minimum + 1e-9 &&
        (score > best || (score == best && std::abs(f - centre) < std::abs(chosen - centre))))
      {
        best = score;
        chosen = f;
      }
      if (f < to)
      {
        score += 2.0 * side * (periodicity[static_cast<std::size_t>(f)] - options.VoicingThreshold);
      }
    }
    if (best > -1e300 && chosen != centre)
    {
      a.End = b.Start = timeOf(chosen);
    }
  }
  if (!durationPriors)
  {
    return;
  }
  // A collapsed phone and its neighbours, re-placed together: both
  // boundaries where the spectrum changes and the three durations likely.
  const DurationPriors priors(segments, collapsed, options.DurationSamples);
  const int reach = static_cast<int>(std::lround(options.DurationSearch / shift));
  for (std::size_t k = 1; k + 1 < segments.size(); ++k)
  {
    if (!collapsed[k])
    {
      continue;
    }
    auto& a = segments[k - 1];
    auto& c = segments[k];
    auto& b = segments[k + 1];
    auto score = [&](int f1, double t1, int f2, double t2) {
      return change(f1) + change(f2) +
        options.DurationPrior *
        (priors.LogPrior(k - 1, t1 - a.Start) + priors.LogPrior(k, t2 - t1) + priors.LogPrior(k + 1, b.End - t2));
    };
    const int first = frameOf(c.Start), second = frameOf(c.End);
    double best = score(first, c.Start, second, c.End);
    double chosen1 = c.Start, chosen2 = c.End;
    for (int f1 = std::max(1, first - reach); f1 <= std::min(frames - 1, first + reach); ++f1)
    {
      const double t1 = timeOf(f1);
      if (t1 < a.Start + minimum - 1e-9)
      {
        continue;
      }
      for (int f2 = std::max(f1 + 1, second - reach); f2 <= std::min(frames - 1, second + reach); ++f2)
      {
        const double t2 = timeOf(f2);
        if (t2 - t1 < minimum - 1e-9 || t2 > b.End - minimum + 1e-9)
        {
          continue;
        }
        const double s = score(f1, t1, f2, t2);
        if (s > best)
        {
          best = s;
          chosen1 = t1;
          chosen2 = t2;
        }
      }
    }
    a.End = c.Start = chosen1;
    c.End = b.Start = chosen2;
  }
}
} // namespace articulate
