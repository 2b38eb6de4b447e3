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
// The frames' grid and what is measured on it: the spectral change between
// the mean cepstra either side of a boundary frame, from prefix sums.
struct FrameGrid
{
  int Size = 0, Frames = 0, Window = 1;
  double FirstCentre = 0.0, Shift = 0.01;
  std::vector<double> Prefix;

  FrameGrid(const std::vector<float>& cepstra, int size, double firstCentre, double shift, double window)
    : Size(size)
    , Frames(size > 0 ? static_cast<int>(cepstra.size() / static_cast<std::size_t>(size)) : 0)
    , Window(std::max(1, static_cast<int>(std::lround(window / shift))))
    , FirstCentre(firstCentre)
    , Shift(shift)
    , Prefix((static_cast<std::size_t>(this->Frames) + 1) * static_cast<std::size_t>(std::max(0, size)), 0.0)
  {
    const std::size_t n = static_cast<std::size_t>(size);
    for (std::size_t f = 0; f < static_cast<std::size_t>(this->Frames); ++f)
    {
      for (std::size_t c = 0; c < n; ++c)
      {
        this->Prefix[(f + 1) * n + c] = this->Prefix[f * n + c] + cepstra[f * n + c];
      }
    }
  }

  /// Spectral change at boundary frame b (between frames b-1 and b); -1 at the ends.
  double Change(int b) const
  {
    const int from = std::max(0, b - this->Window), to = std::min(this->Frames, b + this->Window);
    if (b - from < 1 || to - b < 1)
    {
      return -1.0;
    }
    const std::size_t n = static_cast<std::size_t>(this->Size);
    double d = 0.0;
    for (std::size_t c = 0; c < n; ++c)
    {
      const double left = (this->Prefix[b * n + c] - this->Prefix[from * n + c]) / (b - from);
      const double right = (this->Prefix[to * n + c] - this->Prefix[b * n + c]) / (to - b);
      d += (left - right) * (left - right);
    }
    return std::sqrt(d);
  }

  /// A boundary at time t lies between the frames centred before and after it.
  int FrameOf(double t) const { return static_cast<int>(std::ceil((t - this->FirstCentre) / this->Shift - 1e-9)); }
  double TimeOf(int b) const { return this->FirstCentre + (b - 0.5) * this->Shift; }
  /// Whole frames in `seconds`.
  int FramesIn(double seconds) const { return static_cast<int>(std::lround(seconds / this->Shift)); }
};

// Which segments the aligner collapsed (decided before any boundary moves).
struct Collapse
{
  std::vector<double> Durations;
  std::vector<bool> Collapsed;

  Collapse(const std::vector<PhonemeSegment>& segments, double shortest)
  {
    for (const auto& s : segments)
    {
      this->Durations.push_back(s.End - s.Start);
      this->Collapsed.push_back(shortest > 0.0 && s.Label != SilenceName && s.End - s.Start <= shortest + 1e-6);
    }
  }

  /// Whether segment j's longer neighbour is the next one.
  bool LongerIsNext(std::size_t j) const
  {
    return j + 1 < this->Durations.size() && (j == 0 || this->Durations[j + 1] >= this->Durations[j - 1]);
  }
};

// The listed kinds' boundaries to the largest spectral change within the
// search; a collapsed segment's boundary with its longer neighbour searched
// CollapsedSearch into it (unless the duration priors re-place it).
void RefineByKind(std::vector<PhonemeSegment>& segments, const FrameGrid& grid, const Collapse& collapse,
  const BoundaryRefinementOptions& options, double minimum, bool durationPriors)
{
  const int search = grid.FramesIn(options.Search);
  const auto& collapsed = collapse.Collapsed;
  const auto& durations = collapse.Durations;
  for (std::size_t k = 0; k + 1 < segments.size(); ++k)
  {
    auto& a = segments[k];
    auto& b = segments[k + 1];
    if (durationPriors && (collapsed[k] || collapsed[k + 1]))
    {
      continue; // re-placed with its neighbours by RefineCollapsedByDuration
    }
    int before = search, after = search;
    if (collapsed[k] && collapse.LongerIsNext(k) && durations[k + 1] > durations[k])
    {
      after = grid.FramesIn(options.CollapsedSearch);
    }
    else if (collapsed[k + 1] && !collapse.LongerIsNext(k + 1) && durations[k] > durations[k + 1])
    {
      before = grid.FramesIn(options.CollapsedSearch);
    }
    const std::string kind = BoundaryKind(a.Label) + ">" + BoundaryKind(b.Label);
    const bool listed =
      options.Kinds.empty() || std::find(options.Kinds.begin(), options.Kinds.end(), kind) != options.Kinds.end();
    if (!listed && before == search && after == search)
    {
      continue;
    }
    const double earliest = a.Start + minimum - 1e-9, latest = b.End - minimum + 1e-9;
    const int centre = grid.FrameOf(a.End);
    double best = -1.0;
    int chosen = centre;
    for (int f = centre - before; f <= centre + after; ++f)
    {
      const double t = grid.TimeOf(f);
      if (t < earliest || t > latest || f < 1 || f >= grid.Frames)
      {
        continue;
      }
      const double score = grid.Change(f) - options.Prior * std::abs(f - centre);
      if (score > best)
      {
        best = score;
        chosen = f;
      }
    }
    if (best >= 0.0 && chosen != centre)
    {
      a.End = b.Start = grid.TimeOf(chosen);
    }
  }
}

// Into and out of pauses (the VoicingKinds): where the voice stops or starts,
// the split of the periodicity into a part above the threshold on the
// phone's side and one below it on the pause's.
void RefineByVoice(std::vector<PhonemeSegment>& segments, const FrameGrid& grid, const std::vector<float>& periodicity,
  const BoundaryRefinementOptions& options, double minimum)
{
  const int search = grid.FramesIn(options.VoicingSearch);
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
    const int centre = grid.FrameOf(a.End);
    const int from = std::max(1, centre - search);
    const int to = std::min(static_cast<int>(periodicity.size()) - 1, centre + search);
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
      const double t = grid.TimeOf(f);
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
      a.End = b.Start = grid.TimeOf(chosen);
    }
  }
}

// A collapsed phone and its neighbours re-placed together: both boundaries
// where the spectrum changes and the three durations are likely.
void RefineCollapsedByDuration(std::vector<PhonemeSegment>& segments, const FrameGrid& grid, const Collapse& collapse,
  const BoundaryRefinementOptions& options, double minimum)
{
  const DurationPriors priors(segments, collapse.Collapsed, options.DurationSamples);
  const int reach = grid.FramesIn(options.DurationSearch);
  for (std::size_t k = 1; k + 1 < segments.size(); ++k)
  {
    if (!collapse.Collapsed[k])
    {
      continue;
    }
    auto& a = segments[k - 1];
    auto& c = segments[k];
    auto& b = segments[k + 1];
    auto score = [&](int f1, double t1, int f2, double t2) {
      return grid.Change(f1) + grid.Change(f2) +
        options.DurationPrior *
        (priors.LogPrior(k - 1, t1 - a.Start) + priors.LogPrior(k, t2 - t1) + priors.LogPrior(k + 1, b.End - t2));
    };
    const int first = grid.FrameOf(c.Start), second = grid.FrameOf(c.End);
    double best = score(first, c.Start, second, c.End);
    double chosen1 = c.Start, chosen2 = c.End;
    for (int f1 = std::max(1, first - reach); f1 <= std::min(grid.Frames - 1, first + reach); ++f1)
    {
      const double t1 = grid.TimeOf(f1);
      if (t1 < a.Start + minimum - 1e-9)
      {
        continue;
      }
      for (int f2 = std::max(f1 + 1, second - reach); f2 <= std::min(grid.Frames - 1, second + reach); ++f2)
      {
        const double t2 = grid.TimeOf(f2);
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
} // namespace

void RefineBoundaries(std::vector<PhonemeSegment>& segments, const std::vector<float>& cepstra, int size,
  double firstCentre, double shift, const BoundaryRefinementOptions& options, const std::vector<float>& periodicity)
{
  if (size <= 0 || shift <= 0 || segments.size() < 2)
  {
    return;
  }
  const FrameGrid grid(cepstra, size, firstCentre, shift, options.Window);
  if (grid.Frames < 4)
  {
    return;
  }
  const double shortest = options.CollapsedDuration < 0.0 ? 3 * shift : options.CollapsedDuration;
  const Collapse collapse(segments, shortest);
  const bool durationPriors = options.DurationPrior > 0.0 && shortest > 0.0;
  const double minimum = options.MinimumDuration < 0.0 ? 3 * shift : options.MinimumDuration;
  RefineByKind(segments, grid, collapse, options, minimum, durationPriors);
  RefineByVoice(segments, grid, periodicity, options, minimum);
  if (durationPriors)
  {
    RefineCollapsedByDuration(segments, grid, collapse, options, minimum);
  }
}
} // namespace articulate
