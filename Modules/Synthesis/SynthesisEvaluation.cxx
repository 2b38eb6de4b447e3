#include "SynthesisEvaluation.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateCorpusLayout.h"
#include "WeightedPCA.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRegisteredMeshReader.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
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
// The one-to-one association is searched over all permutations (8! = 40,320).
constexpr std::size_t MaximumAssociated = 8;
}

const char* MethodName(int method)
{
  static const char* names[NumberOfMethods] = { "triphone", "pca", "average" };
  return method >= 0 && method < NumberOfMethods ? names[method] : "";
}

namespace
{
/// The sequences of `rows`, in table order.
std::vector<std::string> SequencesOf(const std::vector<FrameRow>& rows)
{
  std::vector<std::string> sequences;
  for (const FrameRow& row : rows)
  {
    if (std::find(sequences.begin(), sequences.end(), row.Sequence) == sequences.end())
    {
      sequences.push_back(row.Sequence);
    }
  }
  return sequences;
}

/// A recorded sequence's own timing: a segment from each viseme frame to the
/// next (the last to the sequence's last frame), empty ones left out.
std::vector<TargetSegment> TargetsOf(const std::vector<FrameRow>& own)
{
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
  if (!targets.empty())
  {
    targets.back().End = own.back().Time;
  }
  targets.erase(std::remove_if(targets.begin(), targets.end(), [](const TargetSegment& t) { return !(t.End > t.Start); }),
    targets.end());
  return targets;
}

/// What the three methods synthesize from: the database and averages of the
/// training sequences, the codes and the PCA rule's averages (those of the
/// full corpus where it is reduced).
struct Methods
{
  std::vector<Triphone> Database;
  std::map<std::string, Eigen::VectorXd> Averages;
  std::map<std::string, Eigen::VectorXd> RuleAverages;
  const std::map<std::string, std::vector<int>>* Codes = nullptr;
  SynthesisOptions Options;

  /// `ruleRows`: the rows of the PCA rule's distances where they are not
  /// the training rows (a reduced corpus); nullptr: the training rows.
  Methods(const std::vector<FrameRow>& training, const std::vector<FrameRow>* ruleRows,
    const std::map<std::string, std::vector<int>>& codes, double rate, ConcatenationCost concatenation)
    : Database(BuildTriphones(training))
    , Averages(AverageVisemes(training))
    , RuleAverages(ruleRows ? AverageVisemes(*ruleRows) : Averages)
    , Codes(&codes)
  {
    this->Options.Rate = rate;
    this->Options.Concatenation = concatenation;
    this->Options.NeutralFace = NeutralFace(training, Silence); // as vtkTriphoneSynthesizer does
  }

  SynthesisResult Run(int method, const std::vector<TargetSegment>& targets, Eigen::Index K) const
  {
    return method == 0 ? Synthesize(this->Database, *this->Codes, targets, K, this->Options)
      : method == 1
      ? Synthesize(this->Database, DistanceSubstitutionRule(this->RuleAverages, NearestAverages, 0.0), targets, K, this->Options)
      : SynthesizeAverage(this->Averages, targets, K, this->Options);
  }
};
} // namespace

Eigen::MatrixXd LipPositions(const WeightedPCABasis& basis, const std::vector<Eigen::Index>& lips, const Eigen::VectorXd& a)
{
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
}

Eigen::MatrixXd LipTrajectory(
  const WeightedPCABasis& basis, const std::vector<Eigen::Index>& lips, const Eigen::MatrixXd& coefficients)
{
  const auto L = static_cast<Eigen::Index>(lips.size());
  Eigen::MatrixXd trajectory(coefficients.rows(), 3 * L);
  for (Eigen::Index s = 0; s < coefficients.rows(); ++s)
  {
    const Eigen::MatrixXd p = LipPositions(basis, lips, coefficients.row(s).transpose());
    for (Eigen::Index v = 0; v < L; ++v)
    {
      trajectory.block(s, 3 * v, 1, 3) = p.row(v);
    }
  }
  return trajectory;
}

double DynamicTimeWarpingDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  if (a.rows() == 0 || b.rows() == 0 || a.cols() != b.cols())
  {
    throw std::invalid_argument("dynamic time warping needs two trajectories of the same width, not " +
      std::to_string(a.rows()) + " x " + std::to_string(a.cols()) + " and " + std::to_string(b.rows()) + " x " +
      std::to_string(b.cols()));
  }
  const Eigen::Index n = a.rows(), m = b.rows();
  const double infinity = std::numeric_limits<double>::infinity();
  // One row of the cumulative cost at a time.
  std::vector<double> previous(static_cast<std::size_t>(m + 1), infinity), current(previous.size());
  previous[0] = 0.0;
  for (Eigen::Index i = 1; i <= n; ++i)
  {
    current[0] = infinity;
    for (Eigen::Index j = 1; j <= m; ++j)
    {
      const double d = (a.row(i - 1) - b.row(j - 1)).norm();
      const auto J = static_cast<std::size_t>(j);
      current[J] = std::min({ previous[J] + d, current[J - 1] + d, previous[J - 1] + 2.0 * d });
    }
    std::swap(previous, current);
  }
  return previous[static_cast<std::size_t>(m)] / static_cast<double>(n + m);
}

LipReadingResult MatchByDynamicTimeWarping(
  const std::vector<Eigen::MatrixXd>& syntheses, const std::vector<Eigen::MatrixXd>& recordings)
{
  const std::size_t n = syntheses.size();
  if (n == 0 || n != recordings.size() || n > MaximumAssociated)
  {
    throw std::invalid_argument("a lip-reading test matches 1 to " + std::to_string(MaximumAssociated) +
      " syntheses to as many recordings, not " + std::to_string(n) + " to " + std::to_string(recordings.size()));
  }
  LipReadingResult result;
  result.Distances.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      result.Distances(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
        DynamicTimeWarpingDistance(syntheses[i], recordings[j]);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    Eigen::Index nearest = 0;
    result.Distances.row(static_cast<Eigen::Index>(i)).minCoeff(&nearest);
    result.Nearest.push_back(static_cast<int>(nearest));
    result.NearestCorrect += nearest == static_cast<Eigen::Index>(i) ? 1 : 0;
  }
  // The one-to-one association of least total distance, over all permutations.
  std::vector<int> permutation(n);
  std::iota(permutation.begin(), permutation.end(), 0);
  double least = std::numeric_limits<double>::infinity();
  do
  {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      total += result.Distances(static_cast<Eigen::Index>(i), permutation[i]);
    }
    if (total < least)
    {
      least = total;
      result.Assignment = permutation;
    }
  } while (std::next_permutation(permutation.begin(), permutation.end()));
  for (std::size_t i = 0; i < n; ++i)
  {
    result.AssignmentCorrect += result.Assignment[i] == static_cast<int>(i) ? 1 : 0;
  }
  return result;
}

std::array<LipReadingResult, NumberOfMethods> LipReadingTest(const std::vector<FrameRow>& rows,
  const std::map<std::string, std::vector<int>>& codes, const WeightedPCABasis& basis,
  const std::vector<Eigen::Index>& lips, double rate, const std::vector<std::vector<TargetSegment>>& targets,
  const std::vector<Eigen::MatrixXd>& recorded, ConcatenationCost concatenation)
{
  if (lips.empty() || rows.empty())
  {
    throw std::invalid_argument("a lip-reading test needs a corpus and lip vertices");
  }
  const Methods methods(rows, nullptr, codes, rate, concatenation);
  const Eigen::Index K = rows.front().Coefficients.size();
  std::vector<Eigen::MatrixXd> recordings;
  for (const Eigen::MatrixXd& r : recorded)
  {
    recordings.push_back(LipTrajectory(basis, lips, r));
  }
  std::array<LipReadingResult, NumberOfMethods> results;
  for (int m = 0; m < NumberOfMethods; ++m)
  {
    std::vector<Eigen::MatrixXd> syntheses;
    for (const auto& sentence : targets)
    {
      syntheses.push_back(LipTrajectory(basis, lips, methods.Run(m, sentence, K).Trajectory));
    }
    results[static_cast<std::size_t>(m)] = MatchByDynamicTimeWarping(syntheses, recordings);
  }
  return results;
}

EvaluationResult LeaveOneOut(const std::vector<FrameRow>& rows, const std::map<std::string, std::vector<int>>& codes,
  const WeightedPCABasis& basis, const std::vector<Eigen::Index>& lips, double rate, const EvaluationOptions& options)
{
  if (lips.empty())
  {
    throw std::invalid_argument("no lip vertices to compare");
  }
  const std::vector<std::string> sequences = SequencesOf(rows);
  if (sequences.size() < 2)
  {
    throw std::invalid_argument("a leave-one-out evaluation needs at least 2 sequences, the table has " +
      std::to_string(sequences.size()));
  }
  const Eigen::Index K = rows.front().Coefficients.size();
  const std::size_t step = static_cast<std::size_t>(std::max(1, options.Step));
  const std::size_t divisor = static_cast<std::size_t>(std::max(1, options.CorpusDivisor));
  // Each sequence's rows, in table order, gathered once.
  std::vector<std::vector<FrameRow>> bySequence(sequences.size());
  {
    std::map<std::string, std::size_t> indexOf;
    for (std::size_t q = 0; q < sequences.size(); ++q)
    {
      indexOf[sequences[q]] = q;
    }
    for (const FrameRow& row : rows)
    {
      bySequence[indexOf[row.Sequence]].push_back(row);
    }
  }
  EvaluationResult result;
  for (std::size_t s = 0; s < sequences.size(); s += step)
  {
    // The others; of them every divisor-th is the database.
    std::vector<FrameRow> others, training;
    std::size_t other = 0;
    for (std::size_t q = 0; q < sequences.size(); ++q)
    {
      if (q == s)
      {
        continue;
      }
      const auto& part = bySequence[q];
      others.insert(others.end(), part.begin(), part.end());
      if (other % divisor == 0)
      {
        training.insert(training.end(), part.begin(), part.end());
      }
      ++other;
    }
    const std::vector<FrameRow>& own = bySequence[s];
    const std::vector<TargetSegment> targets = TargetsOf(own);
    if (targets.empty())
    {
      continue; // an unlabelled sequence has nothing to synthesize
    }
    const Methods methods(training, divisor > 1 ? &others : nullptr, codes, rate, options.Concatenation);
    if (methods.Database.empty())
    {
      continue;
    }
    const bool traced = sequences[s] == options.TracedSequence;
    if (traced)
    {
      result.RecordedTrace.resize(static_cast<Eigen::Index>(own.size()), K);
      result.RecordedTimes.resize(static_cast<Eigen::Index>(own.size()));
      for (std::size_t f = 0; f < own.size(); ++f)
      {
        result.RecordedTrace.row(static_cast<Eigen::Index>(f)) = own[f].Coefficients.transpose();
        result.RecordedTimes(static_cast<Eigen::Index>(f)) = own[f].Time;
      }
    }
    // Each recorded frame's reference, read once for the three methods.
    std::vector<Eigen::MatrixXd> references(own.size());
    for (std::size_t f = 0; f < own.size(); ++f)
    {
      references[f] = options.Reference ? options.Reference(own[f], lips) : LipPositions(basis, lips, own[f].Coefficients);
      if (references[f].size() != 0 && (references[f].rows() != static_cast<Eigen::Index>(lips.size()) || references[f].cols() != 3))
      {
        throw std::invalid_argument("the reference of frame " + std::to_string(own[f].Frame) + " of " + own[f].Sequence +
          " is not one position per lip vertex");
      }
    }
    for (int m = 0; m < NumberOfMethods; ++m)
    {
      const auto start = std::chrono::steady_clock::now();
      const SynthesisResult synthesized = methods.Run(m, targets, K);
      result.Seconds[m] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (traced)
      {
        result.Traces[static_cast<std::size_t>(m)] = synthesized.Trajectory;
        result.TraceTimes[static_cast<std::size_t>(m)] = synthesized.Times;
      }
      for (Eigen::Index i = 0; i < synthesized.Times.size(); ++i)
      {
        const double t = synthesized.Times(i);
        const auto recorded =
          std::find_if(own.begin(), own.end(), [t](const FrameRow& r) { return std::abs(r.Time - t) < 1e-6; });
        if (recorded == own.end())
        {
          continue;
        }
        const Eigen::MatrixXd& reference = references[static_cast<std::size_t>(recorded - own.begin())];
        const Eigen::MatrixXd synthesizedLips = LipPositions(basis, lips, synthesized.Trajectory.row(i).transpose());
        double largest = 0.0, sum = 0.0;
        int seen = 0;
        for (Eigen::Index v = 0; v < reference.rows(); ++v)
        {
          if (reference.row(v).allFinite())
          {
            const double d = (synthesizedLips.row(v) - reference.row(v)).norm();
            largest = std::max(largest, d);
            sum += d;
            ++seen;
          }
        }
        if (seen == 0)
        {
          continue; // the reference saw none of the lips in this frame
        }
        result.LVE[m] += largest;
        result.MeanVertexError[m] += sum / seen;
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
LipReference RegisteredLipReference(const std::string& corpus)
{
  // The open sequence's reader and where each of its frames is a time step.
  struct Open
  {
    std::string Sequence;
    vtkSmartPointer<vtkRegisteredMeshReader> Reader;
    std::map<int, double> TimeOfFrame;
  };
  auto open = std::make_shared<Open>();
  return [corpus, open](const FrameRow& frame, const std::vector<Eigen::Index>& lips) -> Eigen::MatrixXd {
    if (open->Sequence != frame.Sequence || !open->Reader)
    {
      open->Sequence = frame.Sequence;
      open->Reader = vtkSmartPointer<vtkRegisteredMeshReader>::New();
      open->Reader->SetFileName(layout::RegisteredFrames(corpus, frame.Sequence).c_str());
      QuietMessages(open->Reader);
      open->Reader->UpdateInformation();
      if (*open->Reader->GetErrorMessage())
      {
        throw std::runtime_error(open->Reader->GetErrorMessage());
      }
      open->TimeOfFrame.clear();
      for (int i = 0; i < open->Reader->GetNumberOfFrames(); ++i)
      {
        open->TimeOfFrame[open->Reader->GetFrameIndex(i)] = open->Reader->GetFrameTime(i);
      }
    }
    const auto time = open->TimeOfFrame.find(frame.Frame);
    if (time == open->TimeOfFrame.end())
    {
      return Eigen::MatrixXd(); // flagged: the registration does not vouch for it
    }
    open->Reader->UpdateTimeStep(time->second);
    vtkPolyData* mesh = open->Reader->GetOutput();
    vtkDataArray* valid = mesh->GetPointData()->GetArray(names::Valid);
    Eigen::MatrixXd positions(static_cast<Eigen::Index>(lips.size()), 3);
    for (std::size_t i = 0; i < lips.size(); ++i)
    {
      const vtkIdType v = static_cast<vtkIdType>(lips[i]);
      if (v >= mesh->GetNumberOfPoints())
      {
        throw std::runtime_error(open->Reader->GetFileName() + std::string(": lip vertex ") + std::to_string(v) +
          " is not one of the registered mesh's");
      }
      double p[3];
      mesh->GetPoint(v, p);
      positions.row(static_cast<Eigen::Index>(i)) << p[0], p[1], p[2];
      if (valid && valid->GetTuple1(v) == 0)
      {
        positions.row(static_cast<Eigen::Index>(i)).setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    }
    return positions;
  };
}
} // namespace synthesis
} // namespace articulate
