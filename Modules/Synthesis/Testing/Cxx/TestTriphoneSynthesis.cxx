// The Synthesis kernels on inputs whose answer is known: triphones from a
// coefficient table (a flagged frame breaks the run); a recorded sentence
// synthesized from its own triphones with its own timing is the recording
// itself (the quadriphone morph of Eqs 11.2-11.3 blends two equal curves);
// the dynamic programme finds the least total cost of Eq. 11.6 (against
// brute force); a phoneme the database never saw gets the neutral face; the
// low-pass filter keeps mouth motion and removes flicker; bad targets are
// refused.
#include "ArticulateTestCheck.h"
#include "TriphoneDatabase.h"
#include "TriphoneSynthesis.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace
{
using namespace articulate::synthesis;

// A sequence's rows: spans of the given phonemes and lengths, coefficients
// from a smooth random curve.
std::vector<FrameRow> Sequence(const std::string& id, const std::vector<std::pair<std::string, int>>& spans, int K,
  unsigned seed, int dropFrame = -1)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian;
  std::vector<FrameRow> rows;
  Eigen::VectorXd at = Eigen::VectorXd::Zero(K);
  int frame = 0;
  for (const auto& span : spans)
  {
    for (int f = 0; f < span.second; ++f, ++frame)
    {
      for (int k = 0; k < K; ++k)
      {
        at(k) += gaussian(random);
      }
      if (frame == dropFrame)
      {
        continue;
      }
      FrameRow row;
      row.Sequence = id;
      row.Frame = frame;
      row.Time = frame / 40.0;
      row.Phoneme = span.first;
      row.IsViseme = f == 0;
      row.Coefficients = at;
      rows.push_back(row);
    }
  }
  return rows;
}
} // namespace

int TestTriphoneSynthesis(int, char*[])
{
  int failures = 0;
  const int K = 5;
  const std::vector<std::pair<std::string, int>> spans{ { "SIL", 4 }, { "AA", 5 }, { "B", 3 }, { "IY", 6 }, { "SIL", 5 } };

  // Triphones: one per three consecutive spans.
  std::vector<FrameRow> rows = Sequence("s1", spans, K, 1);
  std::vector<Triphone> database = BuildTriphones(rows);
  // One per three consecutive spans, and one at each end of the sequence.
  ARTICULATE_CHECK(failures, database.size() == 5, "5 triphones from 5 spans: " << database.size());
  if (database.size() == 5)
  {
    ARTICULATE_CHECK(failures, database[0].Phonemes[0] == "SIL" && database[0].Frames[0] == 0 && database[0].Frames[1] == 0 &&
        database[0].Frames[2] == 4 && database[4].Phonemes[2] == "SIL" && database[4].Frames[2] == 22,
      "silence beyond the ends: |SIL, SIL, AA| from frame 0, |IY, SIL, SIL| to the last frame");
    const Triphone& t = database[2];
    ARTICULATE_CHECK(failures, t.Phonemes[0] == "AA" && t.Phonemes[1] == "B" && t.Phonemes[2] == "IY", "labels");
    ARTICULATE_CHECK(failures, t.Frames[0] == 4 && t.Frames[1] == 9 && t.Frames[2] == 12 && t.Curve.rows() == 9,
      "frames v1, v2, v3: " << t.Frames[0] << " " << t.Frames[1] << " " << t.Frames[2]);
    ARTICULATE_CHECK(failures, (t.Curve.row(t.CentralRow()) - rows[9].Coefficients.transpose()).norm() == 0.0, "the central viseme");
  }
  // A flagged frame (missing from the table) inside B breaks the run.
  const std::vector<Triphone> broken = BuildTriphones(Sequence("s2", spans, K, 1, 10));
  ARTICULATE_CHECK(failures, broken.size() == 3, "no triphone across a missing frame (2 before it, 1 after): " << broken.size());

  // The database as a table and back: the same triphones, their curves from
  // the rows; refused against rows it does not belong to.
  {
    vtkNew<vtkTable> table;
    TriphonesToTable(database, { { "AA", { 5, 0, 0, 0 } } }, table);
    const std::vector<Triphone> back = TriphonesFromTable(table, rows);
    bool same = back.size() == database.size() && table->GetNumberOfColumns() == 13;
    for (std::size_t i = 0; same && i < back.size(); ++i)
    {
      same = back[i].Phonemes == database[i].Phonemes && back[i].Frames == database[i].Frames &&
        back[i].Times == database[i].Times && back[i].Curve == database[i].Curve;
    }
    ARTICULATE_CHECK(failures, same && table->GetValueByName(1, "CentralCode").ToString() == "5000" &&
        table->GetValueByName(2, "CentralCode").ToString() == "0000",
      "the database's table reads back to the same triphones, coded (PIT's zeros without a code)");
    for (const auto& other : { Sequence("s1", spans, K, 1, 10), Sequence("s1", { { "SIL", 4 }, { "AA", 6 }, { "B", 2 },
                                                                   { "IY", 6 }, { "SIL", 5 } }, K, 1) })
    {
      try
      {
        TriphonesFromTable(table, other);
        ARTICULATE_CHECK(failures, false, "a database read against rows it does not belong to");
      }
      catch (const std::runtime_error& e)
      {
        ARTICULATE_CHECK(failures, std::string(e.what()).find("does not belong to this model") != std::string::npos,
          e.what());
      }
    }
  }

  // Resynthesis: codes far apart, so each target's only candidate is its own triphone.
  const std::map<std::string, std::vector<int>> codes{ { "SIL", { 0, 0, 0, 1 } }, { "AA", { 5, 0, 0, 0 } },
    { "B", { 0, 5, 0, 0 } }, { "IY", { 0, 0, 5, 0 } } };
  std::vector<TargetSegment> targets{ { 4 / 40.0, 9 / 40.0, "AA" }, { 9 / 40.0, 12 / 40.0, "B" }, { 12 / 40.0, 18 / 40.0, "IY" } };
  SynthesisOptions options;
  options.Rate = 40.0;
  options.CutOff = 0.0;
  const SynthesisResult again = Synthesize(database, codes, targets, K, options);
  double worst = 0.0;
  for (Eigen::Index s = 0; s < again.Trajectory.rows(); ++s)
  {
    const int frame = static_cast<int>(std::lround(again.Times(s) * 40.0));
    worst = std::max(worst, (again.Trajectory.row(s) - rows[static_cast<std::size_t>(frame)].Coefficients.transpose()).norm());
  }
  ARTICULATE_CHECK(failures, again.Trajectory.rows() == 15 && worst < 1e-9 && again.Substituted == 0 && again.Neutral == 0,
    "a recorded sentence from its own triphones is the recording: " << again.Trajectory.rows() << " samples, worst " << worst);
  ARTICULATE_CHECK(failures, again.Chosen == std::vector<int>({ 1, 2, 3 }), "its own triphones chosen");

  // The dynamic programme against brute force: two recordings of the same
  // sentence (same codes), so each target has two candidates.
  {
    std::vector<FrameRow> both = Sequence("a", spans, K, 3);
    const std::vector<FrameRow> other = Sequence("b", spans, K, 4);
    both.insert(both.end(), other.begin(), other.end());
    const std::vector<Triphone> pair = BuildTriphones(both);
    const SynthesisResult best = Synthesize(pair, codes, targets, K, options);
    auto tangent = [&](int j) {
      const Triphone& t = pair[static_cast<std::size_t>(j)];
      const Eigen::Index c = t.CentralRow();
      return Eigen::RowVectorXd(t.Curve.row(c + 1) - t.Curve.row(c - 1));
    };
    double brute = 1e300;
    for (int a = 0; a < 2; ++a)
    {
      for (int b = 0; b < 2; ++b)
      {
        for (int c = 0; c < 2; ++c)
        {
          const int j[3] = { 5 * a + 1, 5 * b + 2, 5 * c + 3 }; // sequence a's inner triphones are 1-3, b's 6-8
          double cost = 0.0;
          for (int i = 1; i < 3; ++i)
          {
            const Eigen::RowVectorXd p = tangent(j[i - 1]), q = tangent(j[i]);
            cost += -p.dot(q) / (p.norm() * q.norm());
          }
          brute = std::min(brute, cost);
        }
      }
    }
    ARTICULATE_CHECK(failures, std::abs(best.MeanCost * 3.0 - brute) < 1e-12,
      "Eq. 11.6's minimum: " << best.MeanCost * 3.0 << " against brute force " << brute);
    // The same with each of the other concatenation costs.
    for (ConcatenationCost cost :
      { ConcatenationCost::Distance, ConcatenationCost::Continuity, ConcatenationCost::SignedContinuity })
    {
      SynthesisOptions other = options;
      other.Concatenation = cost;
      double least = 1e300;
      for (int choice = 0; choice < 8; ++choice)
      {
        const int j[3] = { 5 * (choice & 1) + 1, 5 * ((choice >> 1) & 1) + 2, 5 * ((choice >> 2) & 1) + 3 };
        least = std::min(least, Concatenation(pair[static_cast<std::size_t>(j[0])], pair[static_cast<std::size_t>(j[1])], cost) +
            Concatenation(pair[static_cast<std::size_t>(j[1])], pair[static_cast<std::size_t>(j[2])], cost));
      }
      const double found = Synthesize(pair, codes, targets, K, other).MeanCost * 3.0;
      ARTICULATE_CHECK(failures, std::abs(found - least) < 1e-12,
        "Eq. 11.6 with cost " << static_cast<int>(cost) << ": " << found << " against brute force " << least);
    }
  }

  // Appendix 16.3's costs (Eqs 16.1-16.2) on curves whose angles are known:
  // the first triphone moves along e0 through its central viseme at 0; the
  // second's central viseme lies ahead (+e0) or behind (-e0), moving along
  // +e0 or -e0.
  {
    auto line = [&](double centre, double direction) {
      Triphone t;
      t.Curve = Eigen::MatrixXd::Zero(3, K);
      for (int r = 0; r < 3; ++r)
      {
        t.Curve(r, 0) = centre + direction * (r - 1);
      }
      t.Frames = { 0, 1, 2 };
      return t;
    };
    const Triphone first = line(0.0, 1.0);
    struct Case
    {
      double Centre, Direction, Continuity, SignedContinuity;
    };
    // (a) ahead, parallel: 0 and 0; (b) ahead, opposite: 1/2; (c) behind,
    // parallel: 1 for both; (d) behind, opposite: 1/2.
    for (const Case& c : { Case{ 1.0, 1.0, 0.0, 0.0 }, Case{ 1.0, -1.0, 0.5, 0.5 }, Case{ -1.0, 1.0, 1.0, 1.0 },
           Case{ -1.0, -1.0, 0.5, 0.5 }, Case{ 0.5, 1.0, 0.0, 0.0 } })
    {
      const Triphone second = line(c.Centre, c.Direction);
      const double tangent = Concatenation(first, second, ConcatenationCost::Tangent);
      const double phi1 = Concatenation(first, second, ConcatenationCost::Continuity);
      const double phi2 = Concatenation(first, second, ConcatenationCost::SignedContinuity);
      ARTICULATE_CHECK(failures, std::abs(tangent + c.Direction) < 1e-12 && std::abs(phi1 - c.Continuity) < 1e-12 &&
          std::abs(phi2 - c.SignedContinuity) < 1e-12,
        "centre " << c.Centre << " direction " << c.Direction << ": -cos " << tangent << ", Eq. 16.1 " << phi1 << " ("
                  << c.Continuity << "), Eq. 16.2 " << phi2 << " (" << c.SignedContinuity << ")");
    }
    // Half-way angles: x = cos 60 deg, y = cos 90 deg.
    ARTICULATE_CHECK(failures, std::abs(ContinuityCost(0.5, 0.0) - 0.375) < 1e-15 &&
        std::abs(SignedContinuityCost(0.5, 0.0) - 0.375) < 1e-15 && std::abs(SignedContinuityCost(0.1, 1.0)) < 1e-15,
      "Eq. 16.1 at (0.5, 0): " << ContinuityCost(0.5, 0.0) << "; Eq. 16.2 counts only the sign of x");
  }

  // A phoneme never seen: PIT's code, no candidate, the neutral face.
  {
    std::vector<TargetSegment> unseen{ { 0.0, 0.1, "AA" }, { 0.1, 0.2, "ZH" }, { 0.2, 0.3, "B" } };
    const SynthesisResult r = Synthesize(database, codes, unseen, K, options);
    ARTICULATE_CHECK(failures, r.Neutral >= 1 && r.Chosen[1] == -1, "ZH gets the neutral face: " << r.Neutral);
    const Eigen::Index middle = static_cast<Eigen::Index>(std::lround((0.1 - 0.0) * 40.0));
    ARTICULATE_CHECK(failures, r.Trajectory.row(middle).norm() < 1e-9, "the neutral face is the mean (coefficients 0)");
  }

  // The average-viseme baseline (Eq. 8.16): the keys at the slots' starts.
  {
    std::map<std::string, Eigen::VectorXd> averages;
    const char* names[4] = { "AA", "B", "IY", "UW" };
    for (int p = 0; p < 4; ++p)
    {
      averages[names[p]] = Eigen::VectorXd::Unit(K, p);
    }
    std::vector<TargetSegment> slots;
    for (int i = 0; i < 6; ++i)
    {
      slots.push_back({ 0.1 * i, 0.1 * (i + 1), names[i % 4] });
    }
    SynthesisOptions plain;
    plain.Rate = 100.0;
    plain.CutOff = 0.0;
    const SynthesisResult r = SynthesizeAverage(averages, slots, K, plain);
    // Slot 1 (B): 0.1 AA + 0.5 B + 0.3 IY + 0.1 slot 4 (AA).
    const Eigen::VectorXd expected = 0.2 * Eigen::VectorXd::Unit(K, 0) + 0.5 * Eigen::VectorXd::Unit(K, 1) + 0.3 * Eigen::VectorXd::Unit(K, 2);
    ARTICULATE_CHECK(failures, (r.Trajectory.row(10).transpose() - expected).norm() < 1e-12, "Eq. 8.16 at slot 1: " << r.Trajectory.row(10));
    // Halfway between slots 1 and 2: linear.
    const Eigen::VectorXd slot2 = 0.1 * Eigen::VectorXd::Unit(K, 1) + 0.5 * Eigen::VectorXd::Unit(K, 2) + 0.3 * Eigen::VectorXd::Unit(K, 3) +
      0.1 * Eigen::VectorXd::Unit(K, 1);
    ARTICULATE_CHECK(failures, (r.Trajectory.row(15).transpose() - 0.5 * (expected + slot2)).norm() < 1e-12, "linear between slots");
    // The PCA rule: symmetric distances, K closest clusters, D.
    const DistanceSubstitutionRule nearest(averages, 2, 0.0);
    ARTICULATE_CHECK(failures, std::abs(nearest.Central("AA", "B") - std::sqrt(2.0)) < 1e-12 && nearest.Central("AA", "AA") == 0.0,
      "distance of average visemes");
    std::map<std::string, Eigen::VectorXd> spread = averages;
    spread["UW"] = 3.0 * Eigen::VectorXd::Unit(K, 3);
    const DistanceSubstitutionRule limited(spread, 4, 2.0);
    ARTICULATE_CHECK(failures, limited.Central("AA", "UW") < 0.0 && limited.Context("AA", "UW") == 2.0 && limited.Central("AA", "IY") > 0.0,
      "D limits the substitutes; a context beyond it costs D");
  }

  // A long pause takes the neutral face; 4 sub-frames blurred into each frame.
  {
    std::vector<TargetSegment> pause{ { 4 / 40.0, 9 / 40.0, "AA" }, { 9 / 40.0, 12 / 40.0, "B" }, { 12 / 40.0, 1.0, "SIL" },
      { 1.0, 1.2, "IY" } };
    SynthesisOptions paused = options;
    const SynthesisResult r = Synthesize(database, codes, pause, K, paused);
    ARTICULATE_CHECK(failures, r.Chosen[2] == -1 && r.Neutral == 1, "a pause of 0.7 s is the neutral face");
    // The mouth rests (the neutral face, here the mean: 0) until IY's own
    // transition from B (frames 9 to 12: 0.075 s) before the next word, then restarts.
    double resting = 0.0, moving = 0.0;
    for (Eigen::Index s = 0; s < r.Times.size(); ++s)
    {
      const double t = r.Times(s);
      if (t >= 12 / 40.0 && t < 1.0 - 0.075 - 1e-9)
      {
        resting = std::max(resting, r.Trajectory.row(s).norm());
      }
      else if (t > 1.0 - 0.075 + 1e-9 && t < 1.0)
      {
        moving = std::max(moving, r.Trajectory.row(s).norm());
      }
    }
    ARTICULATE_CHECK(failures, resting == 0.0 && moving > 0.1,
      "at rest through the pause (" << resting << "), restarting 0.075 s before the word (" << moving << ")");
    // The neutral face of a corpus: the mean of all its silent frames.
    Eigen::VectorXd silent = Eigen::VectorXd::Zero(K);
    int count = 0;
    for (const FrameRow& row : rows)
    {
      if (row.Phoneme == "SIL")
      {
        silent += row.Coefficients;
        ++count;
      }
    }
    ARTICULATE_CHECK(failures, count == 9 && (NeutralFace(rows, "SIL") - silent / count).norm() < 1e-12 &&
        NeutralFace(rows, "PAU").size() == 0,
      "the neutral face: the mean of the 9 silent frames");
    paused.LongPause = 0.0;
    ARTICULATE_CHECK(failures, Synthesize(database, codes, pause, K, paused).Chosen[2] != -1, "LongPause 0: never");
    SynthesisOptions blur = options;
    blur.Rate = 100.0;
    const SynthesisResult sharp = Synthesize(database, codes, targets, K, blur);
    blur.MotionBlur = 4;
    const SynthesisResult blurred = Synthesize(database, codes, targets, K, blur);
    ARTICULATE_CHECK(failures, blurred.Trajectory.rows() == (sharp.Trajectory.rows() + 3) / 4 &&
        (blurred.Trajectory.row(1) - sharp.Trajectory.middleRows(4, 4).colwise().mean()).norm() < 1e-12 &&
        std::abs(blurred.Times(1) - sharp.Times(4)) < 1e-12,
      "25 fps from 100 Hz: each frame the mean of 4 sub-frames");
  }

  // The blend keeps both ends and their tangents (Eq. 11.2).
  ARTICULATE_CHECK(failures, BlendWeight(0.0) == 0.0 && BlendWeight(1.0) == 1.0 && std::abs(BlendWeight(0.5) - 0.5) < 1e-15 &&
      BlendWeight(0.01) < 2e-4 && BlendWeight(0.99) > 1.0 - 2e-4,
    "s(u) = u^2 / (u^2 + (1 - u)^2)");

  // Low-pass at 12 Hz, 100 Hz: 2 Hz motion kept, 30 Hz flicker removed.
  {
    const int n = 400;
    Eigen::MatrixXd signal(n, 2);
    for (int s = 0; s < n; ++s)
    {
      signal(s, 0) = std::sin(2.0 * M_PI * 2.0 * s / 100.0);
      signal(s, 1) = std::sin(2.0 * M_PI * 30.0 * s / 100.0);
    }
    const Eigen::MatrixXd filtered = LowPass(signal, 100.0, 12.0);
    const double slow = filtered.col(0).segment(100, 200).cwiseAbs().maxCoeff();
    const double fast = filtered.col(1).segment(100, 200).cwiseAbs().maxCoeff();
    // A Gaussian of -3 dB at f_c passes exp(-ln 2 (f / f_c)^2 / 2): 0.990 at 2 Hz, 0.115 at 30 Hz
    // (a 30 Hz sine sampled at 100 Hz misses its peaks by up to 5 %).
    const double expected2 = std::exp(-0.5 * std::log(2.0) * (2.0 / 12.0) * (2.0 / 12.0));
    const double expected30 = std::exp(-0.5 * std::log(2.0) * (30.0 / 12.0) * (30.0 / 12.0));
    ARTICULATE_CHECK(failures, std::abs(slow - expected2) < 0.01 && fast <= expected30 + 1e-3 && fast > 0.94 * expected30,
      "2 Hz kept " << slow << " (" << expected2 << "), 30 Hz left " << fast << " (" << expected30 << ")");
    const Eigen::MatrixXd atCutOff = LowPass(Eigen::MatrixXd(Eigen::VectorXd::NullaryExpr(n, [](Eigen::Index s) {
      return std::sin(2.0 * M_PI * 12.0 * s / 100.0);
    })), 100.0, 12.0);
    const double half = atCutOff.col(0).segment(100, 200).cwiseAbs().maxCoeff();
    ARTICULATE_CHECK(failures, std::abs(half - std::sqrt(0.5)) < 0.05, "-3 dB at the cut-off: " << half);
  }

  // Bad targets.
  for (const auto& bad : std::vector<std::vector<TargetSegment>>{
         {}, { { 0.2, 0.1, "AA" } }, { { 0.0, 0.2, "AA" }, { 0.1, 0.3, "B" } } })
  {
    try
    {
      Synthesize(database, codes, bad, K, options);
      ARTICULATE_CHECK(failures, false, "bad targets of " << bad.size() << " segments accepted");
    }
    catch (const std::invalid_argument&)
    {
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
