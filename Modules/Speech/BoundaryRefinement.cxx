#include "BoundaryRefinement.h"

#include "AlignmentEvaluation.h"
#include "ArticulateArrayNames.h"

#include <algorithm>
#include <cmath>

namespace articulate
{
void RefineBoundaries(std::vector<PhonemeSegment>& segments, const std::vector<float>& cepstra, int size,
  double firstCentre, double shift, const BoundaryRefinementOptions& options)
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
  auto isCollapsed = [&](std::size_t k) {
    return segments[k].Label != SilenceName && durations[k] <= shortest + 1e-6;
  };
  for (std::size_t k = 0; k + 1 < segments.size(); ++k)
  {
    auto& a = segments[k];
    auto& b = segments[k + 1];
    const std::string kind = BoundaryKind(a.Label) + ">" + BoundaryKind(b.Label);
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
    const double minimum = options.MinimumDuration < 0.0 ? 3 * shift : options.MinimumDuration;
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
}
} // namespace articulate
