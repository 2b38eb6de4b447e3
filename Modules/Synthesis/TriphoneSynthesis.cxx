#include "TriphoneSynthesis.h"

#include "ArticulateArrayNames.h"
#include "VisemeSubstitution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>
#include <stdexcept>

namespace articulate
{
namespace synthesis
{
namespace
{
/// Samples of Eq. 11.4's integral.
constexpr int DistanceSamples = 10;
/// Gaussian -3 dB point: sigma * f = sqrt(ln 2 / 2) / (2 pi) ... = 0.1325.
constexpr double GaussianBandwidth = 0.13248;

void CheckTargets(const std::vector<TargetSegment>& targets)
{
  if (targets.empty())
  {
    throw std::invalid_argument("there are no phonemes to synthesize");
  }
  for (std::size_t i = 0; i < targets.size(); ++i)
  {
    const TargetSegment& t = targets[i];
    std::ostringstream reason;
    if (!std::isfinite(t.Start) || !std::isfinite(t.End) || t.End < t.Start)
    {
      reason << "segment " << i + 1 << " (" << t.Phoneme << ") ends before it starts";
    }
    else if (i > 0 && t.Start < targets[i - 1].End - 1e-9)
    {
      reason << "segment " << i + 1 << " (" << t.Phoneme << ") starts before segment " << i << " ends";
    }
    if (!reason.str().empty())
    {
      throw std::invalid_argument(reason.str());
    }
  }
}

/// Each output frame the mean of `subframes` consecutive samples (thesis 8.6's
/// motion blur), at the time of the first.
void Blur(SynthesisResult& result, int subframes)
{
  if (subframes <= 1)
  {
    return;
  }
  const Eigen::Index frames = (result.Trajectory.rows() + subframes - 1) / subframes;
  Eigen::MatrixXd blurred(frames, result.Trajectory.cols());
  Eigen::VectorXd times(frames);
  for (Eigen::Index f = 0; f < frames; ++f)
  {
    const Eigen::Index first = f * subframes;
    const Eigen::Index count = std::min<Eigen::Index>(subframes, result.Trajectory.rows() - first);
    blurred.row(f) = result.Trajectory.middleRows(first, count).colwise().mean();
    times(f) = result.Times(first);
  }
  result.Trajectory = blurred;
  result.Times = times;
}

Eigen::RowVectorXd Tangent(const Triphone& t)
{
  const Eigen::Index c = t.CentralRow();
  const Eigen::Index before = std::max<Eigen::Index>(0, c - 1);
  const Eigen::Index after = std::min<Eigen::Index>(t.Curve.rows() - 1, c + 1);
  return t.Curve.row(after) - t.Curve.row(before);
}
/// A silence long enough to take the neutral face (thesis 12.2).
bool IsLongPause(const TargetSegment& target, const SynthesisOptions& options)
{
  return options.LongPause > 0.0 && target.Phoneme == SilenceName && target.End - target.Start > options.LongPause;
}

/// The cosine of the angle between two vectors; 0 where either is zero (no
/// direction: neither good nor bad).
double Cosine(const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b)
{
  const double norms = a.norm() * b.norm();
  return norms > 0.0 ? a.dot(b) / norms : 0.0;
}
} // namespace

double ContinuityCost(double x, double y)
{
  return -0.25 * x * (y + 1.0) + 0.5;
}

double SignedContinuityCost(double x, double y)
{
  const double sign = x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0;
  return -0.125 * sign * (y + 1.0) * (y + 1.0) + 0.5;
}

/// phi with the tangents at the central visemes given (the lattice computes
/// each triphone's once).
static double ConcatenationOf(const Triphone& previous, const Triphone& next, const Eigen::RowVectorXd& before,
  const Eigen::RowVectorXd& after, ConcatenationCost cost)
{
  if (cost == ConcatenationCost::Distance)
  {
    double integral = 0.0;
    for (int s = 0; s < DistanceSamples; ++s)
    {
      const double u = (s + 0.5) / DistanceSamples;
      integral += (SampleNormalized(previous.Curve, previous.CentralRow(), previous.Curve.rows() - 1, u) -
        SampleNormalized(next.Curve, 0, next.CentralRow(), u)).norm();
    }
    return integral / DistanceSamples;
  }
  const double direction = Cosine(before, after);
  if (cost == ConcatenationCost::Tangent)
  {
    return -direction;
  }
  const double continuity =
    Cosine(before, next.Curve.row(next.CentralRow()) - previous.Curve.row(previous.CentralRow()));
  return cost == ConcatenationCost::Continuity ? ContinuityCost(continuity, direction)
                                               : SignedContinuityCost(continuity, direction);
}

double Concatenation(const Triphone& previous, const Triphone& next, ConcatenationCost cost)
{
  return ConcatenationOf(previous, next, Tangent(previous), Tangent(next), cost);
}

CodeSubstitutionRule::CodeSubstitutionRule(const std::map<std::string, std::vector<int>>& codes)
  : Codes(codes)
  , Pit(codes.empty() ? 1 : codes.begin()->second.size(), 0)
{
}

const std::vector<int>& CodeSubstitutionRule::CodeOf(const std::string& phoneme) const
{
  const auto found = this->Codes.find(phoneme);
  return found == this->Codes.end() ? this->Pit : found->second;
}

double CodeSubstitutionRule::Central(const std::string& target, const std::string& candidate) const
{
  return substitution::Cost(this->CodeOf(target), this->CodeOf(candidate));
}

double CodeSubstitutionRule::Context(const std::string& target, const std::string& candidate) const
{
  const int cost = substitution::Cost(this->CodeOf(target), this->CodeOf(candidate));
  return cost >= 0 ? cost : this->Neutral(target);
}

double CodeSubstitutionRule::Neutral(const std::string& target) const
{
  return substitution::Cost(this->CodeOf(target), this->Pit);
}

DistanceSubstitutionRule::DistanceSubstitutionRule(
  const std::map<std::string, Eigen::VectorXd>& averages, int nearest, double maximumDistance)
  : Averages(averages)
{
  double largest = 0.0;
  for (const auto& a : averages)
  {
    std::vector<std::pair<double, std::string>> order;
    for (const auto& b : averages)
    {
      const double d = (a.second - b.second).norm();
      largest = std::max(largest, d);
      if (maximumDistance <= 0.0 || d <= maximumDistance)
      {
        order.emplace_back(d, b.first);
      }
    }
    std::sort(order.begin(), order.end());
    order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::max(1, nearest))));
    for (const auto& o : order)
    {
      this->Allowed[a.first].push_back(o.second);
    }
  }
  this->Limit = maximumDistance > 0.0 ? maximumDistance : largest;
}

Eigen::VectorXd DistanceSubstitutionRule::AverageOf(const std::string& phoneme) const
{
  const auto found = this->Averages.find(phoneme);
  if (found != this->Averages.end())
  {
    return found->second;
  }
  return this->Averages.empty() ? Eigen::VectorXd() : Eigen::VectorXd::Zero(this->Averages.begin()->second.size());
}

double DistanceSubstitutionRule::Central(const std::string& target, const std::string& candidate) const
{
  if (target == candidate)
  {
    return 0.0;
  }
  const auto allowed = this->Allowed.find(target);
  if (allowed == this->Allowed.end() ||
    std::find(allowed->second.begin(), allowed->second.end(), candidate) == allowed->second.end())
  {
    return -1.0;
  }
  return (this->AverageOf(target) - this->AverageOf(candidate)).norm();
}

double DistanceSubstitutionRule::Context(const std::string& target, const std::string& candidate) const
{
  const double cost = this->Central(target, candidate);
  return cost >= 0.0 ? cost : this->Limit;
}

double DistanceSubstitutionRule::Neutral(const std::string& target) const
{
  return this->AverageOf(target).norm();
}

Eigen::VectorXd SampleNormalized(const Eigen::MatrixXd& curve, Eigen::Index first, Eigen::Index last, double u)
{
  if (last <= first)
  {
    return curve.row(first).transpose();
  }
  const double x = std::clamp(u, 0.0, 1.0) * static_cast<double>(last - first);
  const Eigen::Index below = std::min<Eigen::Index>(last - 1, first + static_cast<Eigen::Index>(std::floor(x)));
  const double f = x - static_cast<double>(below - first);
  return ((1.0 - f) * curve.row(below) + f * curve.row(below + 1)).transpose();
}

Eigen::MatrixXd LowPass(const Eigen::MatrixXd& samples, double rate, double cutOff)
{
  if (!(cutOff > 0.0) || samples.rows() < 2)
  {
    return samples;
  }
  const double sigma = GaussianBandwidth / cutOff * rate; // in samples
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  Eigen::VectorXd kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k)
  {
    kernel(k + radius) = std::exp(-0.5 * k * k / (sigma * sigma));
  }
  kernel /= kernel.sum();
  const Eigen::Index n = samples.rows();
  auto reflect = [n](Eigen::Index i) {
    while (i < 0 || i >= n)
    {
      i = i < 0 ? -i : 2 * (n - 1) - i;
    }
    return i;
  };
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, samples.cols());
  for (Eigen::Index i = 0; i < n; ++i)
  {
    for (int k = -radius; k <= radius; ++k)
    {
      out.row(i) += kernel(k + radius) * samples.row(reflect(i + k));
    }
  }
  return out;
}

SynthesisResult Synthesize(const std::vector<Triphone>& database, const std::map<std::string, std::vector<int>>& codes,
  const std::vector<TargetSegment>& targets, Eigen::Index coefficients, const SynthesisOptions& options)
{
  return Synthesize(database, CodeSubstitutionRule(codes), targets, coefficients, options);
}

SynthesisResult Synthesize(const std::vector<Triphone>& database, const SubstitutionRule& rule,
  const std::vector<TargetSegment>& targets, Eigen::Index coefficients, const SynthesisOptions& options)
{
  CheckTargets(targets);
  const std::size_t n = targets.size();
  const int keep = std::max(1, options.MaximumCandidates);

  // Candidates per target triphone, least theta first (-1: the neutral face).
  std::vector<std::vector<int>> candidates(n);
  std::vector<std::vector<double>> theta(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (IsLongPause(targets[i], options))
    {
      candidates[i].push_back(-1); // a long pause: the neutral face (12.2)
      theta[i].push_back(0.0);
      continue;
    }
    const std::string& previous = i > 0 ? targets[i - 1].Phoneme : std::string(SilenceName);
    const std::string& next = i + 1 < n ? targets[i + 1].Phoneme : std::string(SilenceName);
    // (theta, how inexact, triphone): where costs tie, an exact triphone first.
    std::vector<std::tuple<double, int, int>> ranked;
    for (std::size_t j = 0; j < database.size(); ++j)
    {
      const Triphone& t = database[j];
      const double central = rule.Central(targets[i].Phoneme, t.Phonemes[1]);
      if (central < 0.0 || t.Curve.cols() != coefficients)
      {
        continue;
      }
      const double cost = rule.Context(previous, t.Phonemes[0]) + 2.0 * central + rule.Context(next, t.Phonemes[2]);
      const int inexact = (t.Phonemes[1] == targets[i].Phoneme ? 0 : 2) + (t.Phonemes[0] == previous ? 0 : 1) +
        (t.Phonemes[2] == next ? 0 : 1);
      ranked.emplace_back(cost, inexact, static_cast<int>(j));
    }
    // "Ideally, a triphone matching the phoneme combination is found; if this
    // is not the case, one has to look for similar visemes" (10.3): where the
    // database has the central phoneme itself, its other visemes do not
    // stand in for it.
    const bool haveCentral = std::any_of(ranked.begin(), ranked.end(), [&](const std::tuple<double, int, int>& r) {
      return database[static_cast<std::size_t>(std::get<2>(r))].Phonemes[1] == targets[i].Phoneme;
    });
    if (haveCentral && options.PreferSamePhoneme)
    {
      ranked.erase(std::remove_if(ranked.begin(), ranked.end(), [&](const std::tuple<double, int, int>& r) {
        return database[static_cast<std::size_t>(std::get<2>(r))].Phonemes[1] != targets[i].Phoneme;
      }), ranked.end());
    }
    std::sort(ranked.begin(), ranked.end());
    if (ranked.size() > static_cast<std::size_t>(keep))
    {
      ranked.resize(static_cast<std::size_t>(keep));
    }
    for (const auto& r : ranked)
    {
      candidates[i].push_back(std::get<2>(r));
      theta[i].push_back(std::get<0>(r));
    }
    if (candidates[i].empty())
    {
      candidates[i].push_back(-1);
      theta[i].push_back(2.0 * rule.Neutral(targets[i].Phoneme));
    }
  }

  // The concatenation cost of candidate a (target i - 1) then b (target i).
  std::vector<Eigen::RowVectorXd> tangents(database.size());
  for (std::size_t j = 0; j < database.size(); ++j)
  {
    tangents[j] = Tangent(database[j]);
  }
  auto phi = [&](int a, int b) {
    const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
    return a < 0 || b < 0 ? 0.0
                          : ConcatenationOf(database[ia], database[ib], tangents[ia], tangents[ib], options.Concatenation);
  };

  // Eq. 11.6 by dynamic programming over the lattice.
  std::vector<std::vector<double>> total(n);
  std::vector<std::vector<int>> from(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    total[i].assign(candidates[i].size(), std::numeric_limits<double>::infinity());
    from[i].assign(candidates[i].size(), -1);
    for (std::size_t j = 0; j < candidates[i].size(); ++j)
    {
      if (i == 0)
      {
        total[i][j] = theta[i][j];
        continue;
      }
      for (std::size_t k = 0; k < candidates[i - 1].size(); ++k)
      {
        const double cost = total[i - 1][k] + theta[i][j] + phi(candidates[i - 1][k], candidates[i][j]);
        if (cost < total[i][j])
        {
          total[i][j] = cost;
          from[i][j] = static_cast<int>(k);
        }
      }
    }
  }
  SynthesisResult result;
  result.Chosen.assign(n, -1);
  result.SubstitutionCost.assign(n, 0.0);
  result.Concatenation.assign(n, 0.0);
  std::size_t best = static_cast<std::size_t>(
    std::min_element(total[n - 1].begin(), total[n - 1].end()) - total[n - 1].begin());
  result.MeanCost = total[n - 1][best] / static_cast<double>(n);
  for (std::size_t i = n; i-- > 0;)
  {
    result.Chosen[i] = candidates[i][best];
    result.SubstitutionCost[i] = theta[i][best];
    result.Substituted += theta[i][best] > 0 ? 1 : 0;
    result.Neutral += candidates[i][best] < 0 ? 1 : 0;
    const int previous = from[i][best];
    if (i > 0)
    {
      result.Concatenation[i] = phi(candidates[i - 1][static_cast<std::size_t>(previous)], candidates[i][best]);
      best = static_cast<std::size_t>(previous);
    }
  }

  // The trajectory: central visemes at the segments' starts, quadriphone
  // morphs between them (Eqs 11.2-11.3).
  const double start = targets.front().Start, end = targets.back().End;
  const Eigen::Index samples = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::floor((end - start) * options.Rate + 1e-9)) + 1);
  result.Times.resize(samples);
  Eigen::MatrixXd trajectory(samples, coefficients);
  const Eigen::VectorXd rest =
    options.NeutralFace.size() == coefficients ? options.NeutralFace : Eigen::VectorXd::Zero(coefficients);
  std::size_t i = 0;
  for (Eigen::Index s = 0; s < samples; ++s)
  {
    const double t = start + static_cast<double>(s) / options.Rate;
    result.Times(s) = t;
    while (i + 1 < n && t >= targets[i + 1].Start)
    {
      ++i;
    }
    const int a = result.Chosen[i];
    double centre = targets[i].Start;
    if (i + 1 < n)
    {
      const int b = result.Chosen[i + 1];
      double span = targets[i + 1].Start - centre;
      if (a < 0 && b >= 0 && IsLongPause(targets[i], options))
      {
        // The mouth rests and restarts before the next word (12.2), as fast
        // as the next triphone's own transition into its central viseme.
        const Triphone& next = database[static_cast<std::size_t>(b)];
        const double lead = next.Times[1] - next.Times[0];
        if (lead > 0.0 && lead < span)
        {
          centre = targets[i + 1].Start - lead;
          span = lead;
        }
      }
      if (t < centre)
      {
        trajectory.row(s) = rest.transpose();
        continue;
      }
      const double u = (t - centre) / span;
      const Eigen::VectorXd a1 = a < 0 ? rest
        : SampleNormalized(database[static_cast<std::size_t>(a)].Curve, database[static_cast<std::size_t>(a)].CentralRow(),
            database[static_cast<std::size_t>(a)].Curve.rows() - 1, u);
      const Eigen::VectorXd a2 = b < 0 ? rest
        : SampleNormalized(database[static_cast<std::size_t>(b)].Curve, 0, database[static_cast<std::size_t>(b)].CentralRow(), u);
      const double w = BlendWeight(u);
      trajectory.row(s) = ((1.0 - w) * a1 + w * a2).transpose();
    }
    else
    {
      // After the last central viseme: its own transition, over the segment.
      const double u = end > centre ? (t - centre) / (end - centre) : 0.0;
      trajectory.row(s) = (a < 0 ? rest
        : SampleNormalized(database[static_cast<std::size_t>(a)].Curve, database[static_cast<std::size_t>(a)].CentralRow(),
            database[static_cast<std::size_t>(a)].Curve.rows() - 1, u)).transpose();
    }
  }
  result.Trajectory = LowPass(trajectory, options.Rate, options.CutOff);
  Blur(result, options.MotionBlur);
  return result;
}

SynthesisResult SynthesizeAverage(const std::map<std::string, Eigen::VectorXd>& averages,
  const std::vector<TargetSegment>& targets, Eigen::Index coefficients, const SynthesisOptions& options)
{
  CheckTargets(targets);
  const auto n = static_cast<Eigen::Index>(targets.size());
  Eigen::MatrixXd slots(n, coefficients);
  SynthesisResult result;
  result.Chosen.assign(targets.size(), -1);
  result.SubstitutionCost.assign(targets.size(), 0.0);
  result.Concatenation.assign(targets.size(), 0.0);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const auto found = averages.find(targets[static_cast<std::size_t>(i)].Phoneme);
    const bool known = found != averages.end() && found->second.size() == coefficients;
    slots.row(i) = known ? Eigen::RowVectorXd(found->second.transpose()) : Eigen::RowVectorXd::Zero(coefficients);
    result.Neutral += known ? 0 : 1;
  }
  // Eq. 8.16: the context-dependent viseme of each slot.
  auto slot = [&](Eigen::Index i) { return slots.row(std::clamp<Eigen::Index>(i, 0, n - 1)); };
  Eigen::MatrixXd keys(n, coefficients);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    keys.row(i) = 0.1 * slot(i - 1) + 0.5 * slot(i) + 0.3 * slot(i + 1) + 0.1 * slot(i + 3);
  }
  // Linear between the slots' starts, held after the last.
  const double start = targets.front().Start, end = targets.back().End;
  const Eigen::Index samples = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::floor((end - start) * options.Rate + 1e-9)) + 1);
  result.Times.resize(samples);
  Eigen::MatrixXd trajectory(samples, coefficients);
  Eigen::Index i = 0;
  for (Eigen::Index s = 0; s < samples; ++s)
  {
    const double t = start + static_cast<double>(s) / options.Rate;
    result.Times(s) = t;
    while (i + 1 < n && t >= targets[static_cast<std::size_t>(i + 1)].Start)
    {
      ++i;
    }
    if (i + 1 < n)
    {
      const double a = targets[static_cast<std::size_t>(i)].Start, b = targets[static_cast<std::size_t>(i + 1)].Start;
      const double u = b > a ? (t - a) / (b - a) : 0.0;
      trajectory.row(s) = (1.0 - u) * keys.row(i) + u * keys.row(i + 1);
    }
    else
    {
      trajectory.row(s) = keys.row(i);
    }
  }
  result.Trajectory = LowPass(trajectory, options.Rate, options.CutOff);
  Blur(result, options.MotionBlur);
  return result;
}
} // namespace synthesis
} // namespace articulate
