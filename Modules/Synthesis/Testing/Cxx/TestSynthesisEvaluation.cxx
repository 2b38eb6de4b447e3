// The evaluation kernels on inputs whose answer is known: dynamic time
// warping ignores a change of tempo and measures an offset; the one-to-one
// association of the lip-reading test (thesis 13.3) recovers sentences that
// the nearest-neighbour match confuses; the halved corpus of thesis 13.4 is
// the database while the sentence's own recording is left out of it; the
// traced sentence's curves (Fig. 13.1) are kept.
#include "ArticulateTestCheck.h"
#include "SynthesisEvaluation.h"
#include "WeightedPCA.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace
{
using namespace articulate::synthesis;

// A random walk of n samples in `width` dimensions.
Eigen::MatrixXd Walk(Eigen::Index n, Eigen::Index width, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian;
  Eigen::MatrixXd walk(n, width);
  Eigen::RowVectorXd at = Eigen::RowVectorXd::Zero(width);
  for (Eigen::Index s = 0; s < n; ++s)
  {
    for (Eigen::Index c = 0; c < width; ++c)
    {
      at(c) += gaussian(random);
    }
    walk.row(s) = at;
  }
  return walk;
}

// Every row twice: the same motion at half the tempo.
Eigen::MatrixXd Slower(const Eigen::MatrixXd& a)
{
  Eigen::MatrixXd slow(2 * a.rows(), a.cols());
  for (Eigen::Index s = 0; s < a.rows(); ++s)
  {
    slow.row(2 * s) = a.row(s);
    slow.row(2 * s + 1) = a.row(s);
  }
  return slow;
}

// A sequence of spans with the coefficients of `curve` (one row a frame, 40 Hz).
std::vector<FrameRow> Recorded(const std::string& id, const std::vector<std::pair<std::string, int>>& spans,
  const Eigen::MatrixXd& curve)
{
  std::vector<FrameRow> rows;
  int frame = 0;
  for (const auto& span : spans)
  {
    for (int f = 0; f < span.second; ++f, ++frame)
    {
      FrameRow row;
      row.Sequence = id;
      row.Frame = frame;
      row.Time = frame / 40.0;
      row.Phoneme = span.first;
      row.IsViseme = f == 0;
      row.Coefficients = curve.row(frame).transpose();
      rows.push_back(row);
    }
  }
  return rows;
}
} // namespace

int TestSynthesisEvaluation(int, char*[])
{
  int failures = 0;

  // Dynamic time warping.
  const Eigen::MatrixXd a = Walk(30, 6, 1);
  ARTICULATE_CHECK(failures, DynamicTimeWarpingDistance(a, a) == 0.0 && DynamicTimeWarpingDistance(a, Slower(a)) == 0.0,
    "a trajectory against itself and at half its tempo: " << DynamicTimeWarpingDistance(a, Slower(a)));
  const Eigen::MatrixXd shifted = a.rowwise() + Eigen::RowVectorXd::Constant(6, 0.5);
  ARTICULATE_CHECK(failures, std::abs(DynamicTimeWarpingDistance(a, shifted) - 0.5 * std::sqrt(6.0)) < 1e-9,
    "an offset of 0.5 in 6 dimensions: " << DynamicTimeWarpingDistance(a, shifted));
  const Eigen::MatrixXd b = Walk(17, 6, 2);
  ARTICULATE_CHECK(failures, std::abs(DynamicTimeWarpingDistance(a, b) - DynamicTimeWarpingDistance(b, a)) < 1e-12 &&
      DynamicTimeWarpingDistance(a, b) > 0.5,
    "symmetric, and far for another walk: " << DynamicTimeWarpingDistance(a, b));
  // Two samples against three, by hand: 0,1 against 0,0,1 aligns 0-0, 0-0, 1-1 at no cost.
  ARTICULATE_CHECK(failures, DynamicTimeWarpingDistance(Eigen::MatrixXd((Eigen::MatrixXd(2, 1) << 0, 1).finished()),
                               Eigen::MatrixXd((Eigen::MatrixXd(3, 1) << 0, 0, 1).finished())) == 0.0 &&
      std::abs(DynamicTimeWarpingDistance(Eigen::MatrixXd((Eigen::MatrixXd(2, 1) << 0, 1).finished()),
                 Eigen::MatrixXd((Eigen::MatrixXd(2, 1) << 1, 1).finished())) - 0.5) < 1e-15,
    "small cases by hand");

  // The lip-reading association: four sentences recognized at another tempo
  // with noise, all four.
  {
    std::vector<Eigen::MatrixXd> recordings, syntheses;
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.2);
    for (unsigned s = 0; s < 4; ++s)
    {
      recordings.push_back(Walk(20 + 5 * s, 6, 10 + s));
      syntheses.push_back(Slower(recordings.back()).unaryExpr([&](double v) { return v + noise(random); }));
    }
    const LipReadingResult r = MatchByDynamicTimeWarping(syntheses, recordings);
    ARTICULATE_CHECK(failures, r.AssignmentCorrect == 4 && r.NearestCorrect == 4 && r.Distances.rows() == 4,
      "four sentences at half tempo with noise: " << r.AssignmentCorrect << " and " << r.NearestCorrect << " correct");
  }
  // Two syntheses nearest to the same recording: one to one, both are right.
  {
    auto constant = [](double v) { return Eigen::MatrixXd(Eigen::MatrixXd::Constant(5, 1, v)); };
    const LipReadingResult r = MatchByDynamicTimeWarping({ constant(1.0), constant(1.2) }, { constant(0.0), constant(3.0) });
    ARTICULATE_CHECK(failures, r.Nearest == std::vector<int>({ 0, 0 }) && r.NearestCorrect == 1 &&
        r.Assignment == std::vector<int>({ 0, 1 }) && r.AssignmentCorrect == 2,
      "one to one: " << r.Assignment[0] << " " << r.Assignment[1] << ", nearest " << r.Nearest[0] << " " << r.Nearest[1]);
  }
  for (const auto& bad : { std::pair<std::size_t, std::size_t>(0, 0), { 2, 3 }, { 9, 9 } })
  {
    try
    {
      MatchByDynamicTimeWarping(std::vector<Eigen::MatrixXd>(bad.first, a), std::vector<Eigen::MatrixXd>(bad.second, a));
      ARTICULATE_CHECK(failures, false, bad.first << " syntheses to " << bad.second << " recordings accepted");
    }
    catch (const std::invalid_argument&)
    {
    }
  }

  // The halved corpus (13.4). A basis whose 5 vertices' x are the 5
  // coefficients; sentence "held" is recorded again as "copy" (the same
  // curve), two others speak other phonemes whose codes may not stand in.
  const int K = 5;
  articulate::WeightedPCABasis basis;
  basis.Mean = Eigen::VectorXd::Zero(3 * K);
  basis.Components = Eigen::MatrixXd::Zero(3 * K, K);
  for (int k = 0; k < K; ++k)
  {
    basis.Components(3 * k, k) = 1.0;
  }
  const std::vector<Eigen::Index> lips{ 0, 1, 2, 3, 4 };
  const std::vector<std::pair<std::string, int>> spoken{ { "SIL", 4 }, { "AA", 6 }, { "B", 4 }, { "IY", 6 }, { "SIL", 5 } };
  const std::vector<std::pair<std::string, int>> other{ { "SIL", 4 }, { "OW", 6 }, { "P", 4 }, { "EH", 6 }, { "SIL", 5 } };
  const Eigen::MatrixXd curve = Walk(25, K, 3);
  std::vector<FrameRow> rows = Recorded("held", spoken, curve);
  for (const auto& part : { Recorded("first", other, Walk(25, K, 4)), Recorded("copy", spoken, curve),
         Recorded("third", other, Walk(25, K, 5)) })
  {
    rows.insert(rows.end(), part.begin(), part.end());
  }
  const std::map<std::string, std::vector<int>> codes{ { "SIL", { 0, 0, 0, 1 } }, { "AA", { 5, 0, 0, 0 } },
    { "B", { 0, 5, 0, 0 } }, { "IY", { 0, 0, 5, 0 } }, { "OW", { 0, 4, 4, 4 } }, { "P", { 4, 0, 4, 4 } },
    { "EH", { 4, 4, 0, 4 } } };
  EvaluationOptions options;
  options.Step = 4; // "held" only
  options.TracedSequence = "held";
  const EvaluationResult whole = LeaveOneOut(rows, codes, basis, lips, 40.0, options);
  options.CorpusDivisor = 2; // "first" and "third": the copy is gone
  const EvaluationResult half = LeaveOneOut(rows, codes, basis, lips, 40.0, options);
  ARTICULATE_CHECK(failures, whole.HeldOut == 1 && half.HeldOut == 1 && whole.Frames == half.Frames && whole.Frames > 15,
    "one sentence held out: " << whole.HeldOut << ", " << whole.Frames << " frames");
  // The copy's triphones reproduce the sentence (up to the 12 Hz low-pass);
  // without them the mouth takes the neutral face. Its visemes are the
  // average visemes (Eq. 8.16 then blends them); without them the mean face.
  ARTICULATE_CHECK(failures, whole.LVE[0] < 0.25 * half.LVE[0] && whole.LVE[2] < 0.75 * half.LVE[2],
    "the whole corpus holds the copy, its half not: triphone " << whole.LVE[0] << " against " << half.LVE[0]
                                                                 << ", average " << whole.LVE[2] << " against " << half.LVE[2]);
  // Other references: the projection's own positions give the same figures;
  // a reference 1 mm off along y at every lip adds that to no frame's error
  // by more than 1 mm; lips it did not see (NaN) are left out, frames it
  // has none of are not counted.
  {
    EvaluationOptions other = options;
    other.CorpusDivisor = 1;
    other.Reference = [&](const FrameRow& row, const std::vector<Eigen::Index>& at) {
      return LipPositions(basis, at, row.Coefficients);
    };
    const EvaluationResult same = LeaveOneOut(rows, codes, basis, lips, 40.0, other);
    other.Reference = [&](const FrameRow& row, const std::vector<Eigen::Index>& at) {
      Eigen::MatrixXd p = LipPositions(basis, at, row.Coefficients);
      p.col(1).array() += 1.0;
      return p;
    };
    const EvaluationResult shifted = LeaveOneOut(rows, codes, basis, lips, 40.0, other);
    other.Reference = [&](const FrameRow& row, const std::vector<Eigen::Index>& at) {
      if (row.Frame % 2 == 1)
      {
        return Eigen::MatrixXd();
      }
      Eigen::MatrixXd p = LipPositions(basis, at, row.Coefficients);
      p.row(0).setConstant(std::numeric_limits<double>::quiet_NaN());
      p(0, 0) = 1e6; // a vertex unseen: its row is left out whole
      p.row(0).tail(2).setConstant(std::numeric_limits<double>::quiet_NaN());
      return p;
    };
    const EvaluationResult partial = LeaveOneOut(rows, codes, basis, lips, 40.0, other);
    ARTICULATE_CHECK(failures, same.Frames == whole.Frames && same.LVE == whole.LVE && same.MeanVertexError == whole.MeanVertexError,
      "the projection as a reference function: " << same.LVE[0] << " against " << whole.LVE[0]);
    ARTICULATE_CHECK(failures, shifted.Frames == whole.Frames && shifted.LVE[0] > whole.LVE[0] &&
        shifted.LVE[0] <= whole.LVE[0] + 1.0 + 1e-9, "a reference 1 mm off: " << shifted.LVE[0] << " against " << whole.LVE[0]);
    ARTICULATE_CHECK(failures, partial.Frames == (whole.Frames + 1) / 2 && partial.LVE[0] < 1e3 && partial.LVE[0] > 0,
      "half the frames and one lip unseen: " << partial.Frames << " frames of " << whole.Frames << ", LVE " << partial.LVE[0]);
  }
  ARTICULATE_CHECK(failures, whole.RecordedTrace.rows() == 25 && (whole.RecordedTrace - curve).norm() == 0.0 &&
      whole.Traces[0].rows() == whole.TraceTimes[0].size() && whole.Traces[0].rows() > 15 && whole.Traces[0].cols() == K,
    "the traced sentence's curves: " << whole.Traces[0].rows() << " samples");

  // The lip-reading test through the methods: the two sentences of the
  // corpus, synthesized from it with their own timing, against their
  // recordings.
  {
    std::vector<std::vector<TargetSegment>> targets(2);
    std::vector<Eigen::MatrixXd> recorded;
    for (int s = 0; s < 2; ++s)
    {
      const auto& spans = s == 0 ? spoken : other;
      const Eigen::MatrixXd own = s == 0 ? curve : Walk(25, K, 4);
      int frame = 0;
      for (const auto& span : spans)
      {
        targets[static_cast<std::size_t>(s)].push_back({ frame / 40.0, (frame + span.second) / 40.0, span.first });
        frame += span.second;
      }
      recorded.push_back(own);
    }
    const auto tests = LipReadingTest(rows, codes, basis, lips, 40.0, targets, recorded);
    ARTICULATE_CHECK(failures, tests[0].AssignmentCorrect == 2 && tests[1].AssignmentCorrect == 2,
      "the corpus's own sentences read back: triphone " << tests[0].AssignmentCorrect << ", pca " << tests[1].AssignmentCorrect);
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
