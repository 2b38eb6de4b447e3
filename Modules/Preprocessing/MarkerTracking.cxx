#include "MarkerTracking.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <tuple>
#include <cmath>
#include <limits>
#include <numeric>

namespace articulate
{
namespace
{
// Local mean over a window of valid pixels (summed-area tables).
std::vector<float> LocalMean(const MarkerImage& m, int window)
{
  const int w = m.Width, h = m.Height, r = window / 2;
  std::vector<double> sum(static_cast<std::size_t>(w + 1) * (h + 1), 0.0), count(sum.size(), 0.0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      const std::size_t s = static_cast<std::size_t>(j + 1) * (w + 1) + (i + 1);
      const double valid = m.Valid.empty() || m.Valid[c] ? 1.0 : 0.0;
      sum[s] = valid * m.Texture[c] + sum[s - 1] + sum[s - (w + 1)] - sum[s - (w + 1) - 1];
      count[s] = valid + count[s - 1] + count[s - (w + 1)] - count[s - (w + 1) - 1];
    }
  std::vector<float> mean(static_cast<std::size_t>(w) * h, 0.0f);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const int x0 = std::max(0, i - r), x1 = std::min(w, i + r + 1), y0 = std::max(0, j - r), y1 = std::min(h, j + r + 1);
      auto box = [&](const std::vector<double>& t) {
        return t[static_cast<std::size_t>(y1) * (w + 1) + x1] - t[static_cast<std::size_t>(y0) * (w + 1) + x1] -
          t[static_cast<std::size_t>(y1) * (w + 1) + x0] + t[static_cast<std::size_t>(y0) * (w + 1) + x0];
      };
      const double n = box(count);
      mean[static_cast<std::size_t>(j) * w + i] = n > 0 ? static_cast<float>(box(sum) / n) : 0.0f;
    }
  return mean;
}

bool Valid(const MarkerImage& m, int i, int j)
{
  return i >= 0 && j >= 0 && i < m.Width && j < m.Height &&
    (m.Valid.empty() || m.Valid[static_cast<std::size_t>(j) * m.Width + i]);
}

// Mean squared difference of the patch of `a` at (ai, aj) and of `b` at
// (bi, bj) over the pixels valid in both; infinity when fewer than half are.
double PatchDifference(const MarkerImage& a, int ai, int aj, const MarkerImage& b, int bi, int bj, int patch)
{
  const int h0 = -patch / 2, h1 = patch - patch / 2;
  double sum = 0;
  int n = 0;
  for (int dj = h0; dj < h1; ++dj)
    for (int di = h0; di < h1; ++di)
    {
      if (Valid(a, ai + di, aj + dj) && Valid(b, bi + di, bj + dj))
      {
        const double d = a.Texture[static_cast<std::size_t>(aj + dj) * a.Width + ai + di] -
          b.Texture[static_cast<std::size_t>(bj + dj) * b.Width + bi + di];
        sum += d * d;
        ++n;
      }
    }
  return 2 * n >= patch * patch ? sum / n : std::numeric_limits<double>::infinity();
}

double Vertex(double l, double c, double r)
{
  const double d = l - 2 * c + r;
  return d > 1e-12 ? std::max(-0.5, std::min(0.5, 0.5 * (l - r) / d)) : 0.0;
}
} // namespace

namespace
{
// A 5 x 5 binomial blur over valid pixels: one blob per marker, however
// its paint breaks up at the pixel level.
MarkerImage Blurred(const MarkerImage& m)
{
  static const float k[5] = { 1, 4, 6, 4, 1 };
  MarkerImage out = m;
  const int w = m.Width, h = m.Height;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      if (!Valid(m, i, j))
      {
        continue;
      }
      float s = 0, sw = 0;
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di)
        {
          if (Valid(m, i + di, j + dj))
          {
            const float weight = k[di + 2] * k[dj + 2];
            s += weight * m.Texture[static_cast<std::size_t>(j + dj) * w + i + di];
            sw += weight;
          }
        }
      out.Texture[static_cast<std::size_t>(j) * w + i] = s / sw;
    }
  return out;
}

std::vector<MarkerPosition> DetectBlobs(const MarkerImage& m, const MarkerOptions& o)
{
  const int w = m.Width, h = m.Height;
  const std::vector<float> mean = LocalMean(m, o.Background);
  std::vector<std::uint8_t> bright(static_cast<std::size_t>(w) * h, 0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      bright[c] = Valid(m, i, j) && m.Texture[c] - mean[c] > o.Contrast;
    }
  // Connected blobs (4-neighbours), by a stack.
  std::vector<int> label(bright.size(), -1);
  std::vector<MarkerPosition> markers;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < bright.size(); ++seed)
  {
    if (!bright[seed] || label[seed] >= 0)
    {
      continue;
    }
    double su = 0, sv = 0, sw = 0;
    int area = 0, x0 = w, x1 = -1, y0 = h, y1 = -1;
    stack.assign(1, seed);
    label[seed] = 1;
    while (!stack.empty())
    {
      const std::size_t c = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(c % static_cast<std::size_t>(w)), j = static_cast<int>(c / static_cast<std::size_t>(w));
      const double weight = m.Texture[c] - mean[c];
      su += weight * i;
      sv += weight * j;
      sw += weight;
      ++area;
      x0 = std::min(x0, i);
      x1 = std::max(x1, i);
      y0 = std::min(y0, j);
      y1 = std::max(y1, j);
      const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
      for (const auto& q : nb)
      {
        if (q[0] >= 0 && q[1] >= 0 && q[0] < w && q[1] < h)
        {
          const std::size_t t = static_cast<std::size_t>(q[1]) * w + q[0];
          if (bright[t] && label[t] < 0)
          {
            label[t] = 1;
            stack.push_back(t);
          }
        }
      }
    }
    const int ew = x1 - x0 + 1, eh = y1 - y0 + 1;
    const double elongation = static_cast<double>(std::max(ew, eh)) / std::min(ew, eh);
    if (area >= o.MinimumArea && ew <= o.MaximumExtent && eh <= o.MaximumExtent && elongation <= o.MaximumElongation)
    {
      MarkerPosition p;
      p.U = su / sw;
      p.V = sv / sw;
      markers.push_back(p);
    }
  }
  return markers;
}
} // namespace

std::vector<MarkerPosition> DetectMarkers(const MarkerImage& image, const MarkerOptions& o)
{
  std::vector<MarkerPosition> blobs = DetectBlobs(Blurred(image), o);
  // Blobs closer than MergeDistance are one marker.
  std::vector<MarkerPosition> markers;
  std::vector<int> count;
  for (const MarkerPosition& b : blobs)
  {
    bool merged = false;
    for (std::size_t k = 0; k < markers.size() && !merged; ++k)
    {
      if (std::hypot(markers[k].U - b.U, markers[k].V - b.V) < o.MergeDistance)
      {
        markers[k].U = (markers[k].U * count[k] + b.U) / (count[k] + 1);
        markers[k].V = (markers[k].V * count[k] + b.V) / (count[k] + 1);
        ++count[k];
        merged = true;
      }
    }
    if (!merged)
    {
      markers.push_back(b);
      count.push_back(1);
    }
  }
  return markers;
}

std::vector<MarkerPosition> TrackMarkers(
  const MarkerImage& before, const MarkerImage& after, const std::vector<MarkerPosition>& previous, const MarkerOptions& o)
{
  std::vector<MarkerPosition> next(previous.size());
  // The template's centre anywhere in the Search x Search neighbourhood.
  const int reach = o.Search / 2;
  for (std::size_t k = 0; k < previous.size(); ++k)
  {
    const MarkerPosition& p = previous[k];
    MarkerPosition& q = next[k];
    q = p;
    if (p.Lost)
    {
      continue;
    }
    const int pi = static_cast<int>(std::lround(p.U)), pj = static_cast<int>(std::lround(p.V));
    double best = std::numeric_limits<double>::infinity();
    int bi = pi, bj = pj;
    std::vector<double> cost(static_cast<std::size_t>((2 * reach + 1) * (2 * reach + 1)), std::numeric_limits<double>::infinity());
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di)
      {
        const double d = PatchDifference(before, pi, pj, after, pi + di, pj + dj, o.Patch);
        cost[static_cast<std::size_t>((dj + reach) * (2 * reach + 1) + di + reach)] = d;
        if (d < best)
        {
          best = d;
          bi = pi + di;
          bj = pj + dj;
        }
      }
    if (!std::isfinite(best))
    {
      q.Lost = true;
      continue;
    }
    // Subpixel: a parabola through the best cost and its neighbours; the
    // fractional part of the previous position carries over.
    auto at = [&](int di, int dj) {
      const int x = di - pi + reach, y = dj - pj + reach;
      if (x < 0 || y < 0 || x > 2 * reach || y > 2 * reach)
      {
        return std::numeric_limits<double>::infinity();
      }
      return cost[static_cast<std::size_t>(y * (2 * reach + 1) + x)];
    };
    const double l = at(bi - 1, bj), r = at(bi + 1, bj), d = at(bi, bj - 1), u = at(bi, bj + 1);
    q.U = bi + (p.U - pi) + (std::isfinite(l) && std::isfinite(r) ? Vertex(l, best, r) : 0.0);
    q.V = bj + (p.V - pj) + (std::isfinite(d) && std::isfinite(u) ? Vertex(d, best, u) : 0.0);
    q.Score = best;
    q.Weak = best > o.WeakMatch;
  }
  // Springs: a weak marker moves as its nearest well-matched neighbours did.
  for (std::size_t k = 0; k < next.size(); ++k)
  {
    if (!next[k].Weak || next[k].Lost)
    {
      continue;
    }
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t m = 0; m < next.size(); ++m)
    {
      if (m != k && !next[m].Weak && !next[m].Lost)
      {
        near.emplace_back(std::hypot(previous[m].U - previous[k].U, previous[m].V - previous[k].V), m);
      }
    }
    std::sort(near.begin(), near.end());
    const std::size_t count = std::min<std::size_t>(near.size(), static_cast<std::size_t>(o.Neighbours));
    if (count == 0)
    {
      continue;
    }
    double du = 0, dv = 0;
    for (std::size_t n = 0; n < count; ++n)
    {
      du += next[near[n].second].U - previous[near[n].second].U;
      dv += next[near[n].second].V - previous[near[n].second].V;
    }
    next[k].U = previous[k].U + du / count;
    next[k].V = previous[k].V + dv / count;
  }
  for (MarkerPosition& q : next)
  {
    const int i = static_cast<int>(std::lround(q.U)), j = static_cast<int>(std::lround(q.V));
    q.Lost = q.Lost || !Valid(after, i, j);
  }
  return next;
}

namespace
{
// [1 2 1] / 4 over time, `passes` times, of every value `at` gives access
// to, skipping the samples `skip` says are lost (and their neighbours).
template <class Track, class At, class Skip>
void SmoothInTime(std::vector<Track>& tracks, int passes, int values, At at, Skip skip)
{
  for (int pass = 0; pass < passes; ++pass)
  {
    const auto original = tracks;
    for (std::size_t f = 1; f + 1 < tracks.size(); ++f)
    {
      for (std::size_t k = 0; k < tracks[f].size(); ++k)
      {
        const auto &a = original[f - 1][k], &b = original[f][k], &c = original[f + 1][k];
        if (skip(a) || skip(b) || skip(c))
        {
          continue;
        }
        for (int x = 0; x < values; ++x)
        {
          at(tracks[f][k], x) = 0.25 * at(a, x) + 0.5 * at(b, x) + 0.25 * at(c, x);
        }
      }
    }
  }
}
} // namespace

void SmoothTrajectories(std::vector<std::vector<MarkerPosition>>& tracks, int passes)
{
  SmoothInTime(tracks, passes, 2,
    [](auto& p, int x) -> decltype(auto) { return x == 0 ? (p.U) : (p.V); },
    [](const MarkerPosition& p) { return p.Lost; });
}

void SmoothPointTrajectories(std::vector<std::vector<std::vector<double>>>& points, int passes)
{
  SmoothInTime(points, passes, 3,
    [](auto& p, int x) -> decltype(auto) { return (p[static_cast<std::size_t>(x)]); },
    [](const std::vector<double>& p) { return std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2]); });
}

std::vector<bool> RigidMarkers(const std::vector<std::vector<std::vector<double>>>& points, double factor, int minimum)
{
  const std::size_t frames = points.size(), markers = frames ? points[0].size() : 0;
  std::vector<double> spread(markers, std::numeric_limits<double>::infinity());
  for (std::size_t a = 0; a < markers; ++a)
  {
    std::vector<double> deviations;
    for (std::size_t b = 0; b < markers; ++b)
    {
      if (a == b)
      {
        continue;
      }
      double s = 0, s2 = 0;
      int n = 0;
      for (std::size_t f = 0; f < frames; ++f)
      {
        const auto &p = points[f][a], &q = points[f][b];
        if (std::isnan(p[0]) || std::isnan(q[0]))
        {
          continue;
        }
        const double d = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
        s += d;
        s2 += d * d;
        ++n;
      }
      if (n >= 2)
      {
        deviations.push_back(std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n))));
      }
    }
    if (!deviations.empty())
    {
      std::nth_element(deviations.begin(), deviations.begin() + deviations.size() / 2, deviations.end());
      spread[a] = deviations[deviations.size() / 2];
    }
  }
  std::vector<double> sorted = spread;
  std::sort(sorted.begin(), sorted.end());
  std::vector<bool> rigid(markers, false);
  if (markers == 0)
  {
    return rigid;
  }
  const double quarter = sorted[std::min(markers - 1, markers / 8)];
  const double threshold = std::max(factor * quarter, sorted[std::min<std::size_t>(markers, static_cast<std::size_t>(minimum)) - 1]);
  for (std::size_t a = 0; a < markers; ++a)
  {
    rigid[a] = std::isfinite(spread[a]) && spread[a] <= threshold;
  }
  return rigid;
}
std::vector<int> MatchMarkerSets(
  const std::vector<std::vector<double>>& reference, const std::vector<std::vector<double>>& points, double tolerance)
{
  std::vector<Eigen::Vector3d> r, p;
  std::vector<int> rIndex, pIndex;
  for (std::size_t k = 0; k < reference.size(); ++k)
  {
    if (!std::isnan(reference[k][0]))
    {
      r.emplace_back(reference[k][0], reference[k][1], reference[k][2]);
      rIndex.push_back(static_cast<int>(k));
    }
  }
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    if (!std::isnan(points[k][0]))
    {
      p.emplace_back(points[k][0], points[k][1], points[k][2]);
      pIndex.push_back(static_cast<int>(k));
    }
  }
  std::vector<int> match(points.size(), -1);
  if (r.size() < 3 || p.size() < 3)
  {
    return match;
  }
  auto apply = [](const Eigen::Matrix4d& t, const Eigen::Vector3d& x) {
    return Eigen::Vector3d(t.block<3, 3>(0, 0) * x + t.block<3, 1>(0, 3));
  };
  // Markers of `p` within the tolerance of a reference marker under t.
  auto inliers = [&](const Eigen::Matrix4d& t) {
    int n = 0;
    for (const auto& x : p)
    {
      const Eigen::Vector3d y = apply(t, x);
      for (const auto& z : r)
      {
        if ((z - y).norm() < tolerance)
        {
          ++n;
          break;
        }
      }
    }
    return n;
  };
  // The start: the centroids put together, or better, the rigid motion of
  // three markers whose distances to each other the reference has too
  // (distances survive a rigid motion, so a large turn of the head or
  // markers found in one set only do not mislead it) that brings the most
  // markers within the tolerance.
  Eigen::Vector3d rc = Eigen::Vector3d::Zero(), pc = Eigen::Vector3d::Zero();
  for (const auto& x : r)
    rc += x;
  for (const auto& x : p)
    pc += x;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  transform.block<3, 1>(0, 3) = rc / r.size() - pc / p.size();
  int bestInliers = inliers(transform);
  bool fromTriplet = false;
  const double minimumSpan = 4.0 * tolerance; // short sides fix no orientation
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    for (std::size_t j = i + 1; j < p.size(); ++j)
    {
      const double dij = (p[i] - p[j]).norm();
      if (dij < minimumSpan)
      {
        continue;
      }
      for (std::size_t k = 0; k < r.size(); ++k)
      {
        for (std::size_t l = 0; l < r.size(); ++l)
        {
          if (k == l || std::abs((r[k] - r[l]).norm() - dij) > tolerance)
          {
            continue;
          }
          for (std::size_t m = 0; m < p.size(); ++m)
          {
            if (m == i || m == j || (p[m] - p[i]).norm() < minimumSpan || (p[m] - p[j]).norm() < minimumSpan)
            {
              continue;
            }
            for (std::size_t n = 0; n < r.size(); ++n)
            {
              if (n == k || n == l || std::abs((r[n] - r[k]).norm() - (p[m] - p[i]).norm()) > tolerance ||
                std::abs((r[n] - r[l]).norm() - (p[m] - p[j]).norm()) > tolerance)
              {
                continue;
              }
              Eigen::Matrix3d from, to;
              from << p[i], p[j], p[m];
              to << r[k], r[l], r[n];
              const Eigen::Matrix4d t = Eigen::umeyama(from, to, false);
              const int count = inliers(t);
              if (count > bestInliers && count > 3) // the triplet and one more: three alone may agree by chance
              {
                bestInliers = count;
                transform = t;
                fromTriplet = true;
              }
            }
          }
        }
      }
    }
  }
  // Iterative closest points from there, within a distance that shrinks as
  // the sets come together (from a triplet's motion the sets are close already).
  std::vector<int> nearest(p.size(), -1);
  for (int iteration = 0; iteration < 30; ++iteration)
  {
    const double gate = std::max(tolerance, (fromTriplet ? 2.0 * tolerance : 30.0) * std::pow(0.85, iteration));
    Eigen::Matrix3Xd from(3, static_cast<Eigen::Index>(p.size())), to(3, static_cast<Eigen::Index>(p.size()));
    int pairs = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
    {
      const Eigen::Vector3d x = apply(transform, p[a]);
      double best = gate;
      nearest[a] = -1;
      for (std::size_t b = 0; b < r.size(); ++b)
      {
        const double d = (r[b] - x).norm();
        if (d < best)
        {
          best = d;
          nearest[a] = static_cast<int>(b);
        }
      }
      if (nearest[a] >= 0)
      {
        from.col(pairs) = p[a];
        to.col(pairs) = r[static_cast<std::size_t>(nearest[a])];
        ++pairs;
      }
    }
    if (pairs < 3)
    {
      break;
    }
    transform = Eigen::umeyama(from.leftCols(pairs), to.leftCols(pairs), false);
  }
  // Each reference marker to one marker at most: the closest pairs first.
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t a = 0; a < p.size(); ++a)
  {
    const Eigen::Vector3d x = apply(transform, p[a]);
    for (std::size_t b = 0; b < r.size(); ++b)
    {
      const double d = (r[b] - x).norm();
      if (d < tolerance)
      {
        candidates.emplace_back(d, a, b);
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> takenP(p.size(), false), takenR(r.size(), false);
  for (const auto& c : candidates)
  {
    const std::size_t a = std::get<1>(c), b = std::get<2>(c);
    if (!takenP[a] && !takenR[b])
    {
      takenP[a] = takenR[b] = true;
      match[static_cast<std::size_t>(pIndex[a])] = rIndex[b];
    }
  }
  return match;
}
} // namespace articulate
