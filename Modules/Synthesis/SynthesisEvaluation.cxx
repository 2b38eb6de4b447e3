#include "SynthesisEvaluation.h"

#include "ArticulateArrayNames.h"
#include "WeightedPCA.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace articulate
{
namespace synthesis
{
namespace
{
// PCA-distance substitution (13.4): the nearest average visemes considered.
constexpr int NearestAverages = 5;
// The silence whose average viseme is the neutral face (12.2).
constexpr const char* Silence = "SIL";
}

const char* MethodName(int method)
{
  static const char* names[NumberOfMethods] = { "triphone", "pca", "average" };
  return method >= 0 && method < NumberOfMethods ? names[method] : "";
}

EvaluationResult LeaveOneOut(const std::vector<FrameRow>& rows, const std::map<std::string, std::vector<int>>& codes,
  const WeightedPCABasis& basis, const std::vector<Eigen::Index>& lips, double rate, int step)
{
  if (lips.empty())
  {
    throw std::invalid_argument("no lip vertices to compare");
  }
  std::vector<std::string> sequences;
  for (const FrameRow& row : rows)
  {
    if (std::find(sequences.begin(), sequences.end(), row.Sequence) == sequences.end())
    {
      sequences.push_back(row.Sequence);
    }
  }
  if (sequences.size() < 2)
  {
    throw std::invalid_argument("a leave-one-out evaluation needs at least 2 sequences, the table has " +
      std::to_string(sequences.size()));
  }
  const Eigen::Index K = rows.front().Coefficients.size();
  // Lip positions of a coefficient vector (Eq. 8.15 at the lips).
  auto lipPositions = [&](const Eigen::VectorXd& a) {
    Eigen::MatrixXd p(static_cast<Eigen::Index>(lips.size()), 3);
    for (std::size_t v = 0; v < lips.size(); ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Eigen::Index i = 3 * lips[v] + c;
        p(static_cast<Eigen::Index>(v), c) = basis.Mean(i) + basis.Components.row(i).head(a.size()).dot(a);
      }
    }
    return p;
  };
  EvaluationResult result;
  for (std::size_t s = 0; s < sequences.size(); s += static_cast<std::size_t>(std::max(1, step)))
  {
    std::vector<FrameRow> training, own;
    for (const FrameRow& row : rows)
    {
      (row.Sequence == sequences[s] ? own : training).push_back(row);
    }
    std::vector<TargetSegment> targets;
    for (const FrameRow& row : own)
    {
      if (row.IsViseme)
      {
        if (!targets.empty())
        {
          targets.back().End = row.Time;
        }
        targets.push_back({ row.Time, row.Time, row.Phoneme });
      }
    }
    if (targets.empty())
    {
      continue; // an unlabelled sequence has nothing to synthesize
    }
    targets.back().End = own.back().Time;
    targets.erase(std::remove_if(targets.begin(), targets.end(), [](const TargetSegment& t) { return !(t.End > t.Start); }),
      targets.end());
    if (targets.empty())
    {
      continue;
    }
    const std::vector<Triphone> database = BuildTriphones(training);
    const std::map<std::string, Eigen::VectorXd> averages = AverageVisemes(training);
    if (database.empty())
    {
      continue;
    }
    SynthesisOptions options;
    options.Rate = rate;
    if (averages.count(Silence))
    {
      options.NeutralFace = averages.at(Silence); // as vtkTriphoneSynthesizer does
    }
    for (int m = 0; m < NumberOfMethods; ++m)
    {
      const auto start = std::chrono::steady_clock::now();
      const SynthesisResult synthesized = m == 0 ? Synthesize(database, codes, targets, K, options)
        : m == 1 ? Synthesize(database, DistanceSubstitutionRule(averages, NearestAverages, 0.0), targets, K, options)
                 : SynthesizeAverage(averages, targets, K, options);
      result.Seconds[m] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (Eigen::Index i = 0; i < synthesized.Times.size(); ++i)
      {
        const double t = synthesized.Times(i);
        const auto recorded =
          std::find_if(own.begin(), own.end(), [t](const FrameRow& r) { return std::abs(r.Time - t) < 1e-6; });
        if (recorded == own.end())
        {
          continue;
        }
        const Eigen::VectorXd distances =
          (lipPositions(synthesized.Trajectory.row(i).transpose()) - lipPositions(recorded->Coefficients)).rowwise().norm();
        result.LVE[m] += distances.maxCoeff();
        result.MeanVertexError[m] += distances.mean();
        result.Frames += m == 0 ? 1 : 0;
      }
    }
    ++result.HeldOut;
  }
  for (int m = 0; m < NumberOfMethods; ++m)
  {
    result.LVE[m] /= std::max<long long>(1, result.Frames);
    result.MeanVertexError[m] /= std::max<long long>(1, result.Frames);
  }
  return result;
}
} // namespace synthesis
} // namespace articulate
