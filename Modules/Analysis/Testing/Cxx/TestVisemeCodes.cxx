// The kernels after the embedding, on inputs whose answer is known: the
// homogeneous subsampling (thesis 10.1.2) against a brute-force check and a
// curve of known knee; the star's branches and the codes (Eqs 10.1-10.2) on
// a synthetic four-branched star with a spurious fifth branch; the inclusion
// and substitution rules (10.3) on the thesis's own examples.
#include "ArticulateTestCheck.h"
#include "HomogeneousSubsampling.h"
#include "StarAnalysis.h"
#include "VisemeSubstitution.h"

#include <random>
#include <stdexcept>

int TestVisemeCodes(int, char*[])
{
  int failures = 0;
  std::mt19937 random(11);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  // Subsampling: random walks (articulation curves) in 4-D.
  {
    const int m = 1500;
    Eigen::MatrixXd points(m, 4);
    Eigen::RowVector4d at = Eigen::RowVector4d::Zero();
    for (int i = 0; i < m; ++i)
    {
      if (i % 150 == 0)
      {
        at = 5.0 * Eigen::RowVector4d::Random();
      }
      at += 0.05 * Eigen::RowVector4d(gaussian(random), gaussian(random), gaussian(random), gaussian(random));
      points.row(i) = at;
    }
    const double threshold = 0.3;
    const auto result = articulate::subsampling::Subsample(points, threshold);
    long kept = 0;
    for (int i = 0; i < m; ++i)
    {
      if (result.Kept[i])
      {
        ++kept;
        for (int j = 0; j < i; ++j)
        {
          if (result.Kept[j] && (points.row(i) - points.row(j)).norm() < threshold)
          {
            ARTICULATE_CHECK(failures, false, "kept samples " << j << " and " << i << " are closer than the threshold");
          }
        }
        ARTICULATE_CHECK(failures, result.Representative[i] == i, "a kept sample holds its own label");
        continue;
      }
      bool near = false;
      double closest = 1e300;
      Eigen::Index closestRow = -1;
      for (int j = 0; j < m; ++j)
      {
        if (!result.Kept[j])
        {
          continue;
        }
        const double distance = (points.row(i) - points.row(j)).norm();
        near = near || (j < i && distance < threshold);
        if (distance < closest)
        {
          closest = distance;
          closestRow = j;
        }
      }
      ARTICULATE_CHECK(failures, near, "removed sample " << i << " has a kept sample before it within the threshold");
      ARTICULATE_CHECK(failures,
        (points.row(i) - points.row(result.Representative[i])).norm() <= closest + 1e-12,
        "sample " << i << "'s label goes to its closest kept sample " << closestRow);
    }
    ARTICULATE_CHECK(failures, kept == result.KeptCount && kept < m && kept > 10, "kept " << kept << " of " << m);
    ARTICULATE_CHECK(failures, articulate::subsampling::CountKept(points, threshold) == kept, "CountKept agrees");

    const auto curve = articulate::subsampling::MeasureReductionCurve(points, 30, 0.05);
    ARTICULATE_CHECK(failures, curve.Remaining.front() == m, "threshold 0 keeps every sample");
    for (std::size_t i = 1; i < curve.Remaining.size(); ++i)
    {
      ARTICULATE_CHECK(failures, curve.Remaining[i] <= curve.Remaining[i - 1], "the reduction curve falls");
    }
    ARTICULATE_CHECK(failures, curve.Remaining.back() <= m / 20, "the curve ends at 5 % of the samples");
  }
  // The knee of a curve that falls slowly to k = 1 and steeply after.
  {
    std::vector<double> k;
    std::vector<Eigen::Index> remaining;
    for (int i = 0; i <= 40; ++i)
    {
      const double t = 0.05 * i;
      k.push_back(t);
      remaining.push_back(static_cast<Eigen::Index>(t < 1.0 ? 1000 - 50 * t : std::max(0.0, 950 - 1800 * (t - 1.0))));
    }
    const double knee = k[articulate::subsampling::KneeOf(k, remaining)];
    ARTICULATE_CHECK(failures, std::abs(knee - 1.0) < 0.06, "knee at the start of the steep fall, got " << knee);
    // 300 coincident samples (a still face) fall at the first threshold: no knee there.
    remaining[0] += 300;
    const double withDuplicates = k[articulate::subsampling::KneeOf(k, remaining)];
    ARTICULATE_CHECK(failures, std::abs(withDuplicates - 1.0) < 0.06, "duplicates' drop is no knee, got " << withDuplicates);
    // A curve without a knee (falling ever more slowly): the first threshold above 0.
    std::vector<Eigen::Index> convex;
    for (double t : k)
    {
      convex.push_back(static_cast<Eigen::Index>(1000.0 / (1.0 + 5.0 * t)));
    }
    ARTICULATE_CHECK(failures, articulate::subsampling::KneeOf(k, convex) == 1, "no knee: the smallest threshold");
  }

  // A star in 6-D: four branches of 150 samples each, a centre of 200, and a
  // spurious fifth branch of 3 far samples (as thesis 10.1.2's badly
  // registered segment).
  {
    Eigen::MatrixXd axes = Eigen::MatrixXd::Random(6, 6);
    axes = Eigen::HouseholderQR<Eigen::MatrixXd>(axes).householderQ(); // orthonormal columns
    std::vector<Eigen::RowVectorXd> rows;
    std::vector<int> branchOf;
    const double lengths[4] = { 1.0, 0.8, 0.9, 0.7 };
    for (int b = 0; b < 4; ++b)
    {
      for (int i = 0; i < 150; ++i)
      {
        const double t = lengths[b] * (i + 1) / 150.0;
        Eigen::RowVectorXd p = t * axes.col(b).transpose();
        for (int c = 0; c < 6; ++c)
        {
          p(c) += 0.01 * gaussian(random);
        }
        rows.push_back(p);
        branchOf.push_back(b);
      }
    }
    for (int i = 0; i < 200; ++i)
    {
      Eigen::RowVectorXd p(6);
      for (int c = 0; c < 6; ++c)
      {
        p(c) = 0.03 * gaussian(random);
      }
      rows.push_back(p);
      branchOf.push_back(-1);
    }
    for (int i = 0; i < 3; ++i)
    {
      rows.push_back((0.85 + 0.02 * i) * axes.col(4).transpose());
      branchOf.push_back(4);
    }
    Eigen::MatrixXd coordinates(static_cast<Eigen::Index>(rows.size()), 6);
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      coordinates.row(static_cast<Eigen::Index>(i)) = rows[i];
    }
    articulate::star::Parameters parameters;
    const auto branches = articulate::star::FindBranches(coordinates, parameters);
    ARTICULATE_CHECK(failures, branches.Tips.size() == 4, "four branches, the spurious one dropped: " << branches.Tips.size());
    std::vector<int> found(5, 0);
    for (const Eigen::Index tip : branches.Tips)
    {
      const int b = branchOf[static_cast<std::size_t>(tip)];
      if (b >= 0)
      {
        ++found[static_cast<std::size_t>(b)];
      }
      ARTICULATE_CHECK(failures, b >= 0 && b < 4, "tip " << tip << " ends a real branch");
    }
    for (int b = 0; b < 4; ++b)
    {
      ARTICULATE_CHECK(failures, found[b] == 1, "branch " << b << " has one tip");
    }
    // Viseme samples: W far out on branch 0 only; G spread to the middle of
    // branches 0 and 1; K near the centre; ZH a single sample.
    std::vector<std::string> phonemes;
    std::vector<Eigen::RowVectorXd> visemes;
    auto add = [&](const std::string& name, int b, double t) {
      phonemes.push_back(name);
      visemes.push_back(t * lengths[b] * axes.col(b).transpose());
    };
    for (int i = 0; i < 10; ++i)
    {
      add("W", 0, 0.9 + 0.01 * i);
      add("G", i % 2, 0.5);
      add("K", i % 4, 0.1);
    }
    add("ZH", 3, 0.6);
    Eigen::MatrixXd visemeRows(static_cast<Eigen::Index>(visemes.size()), 6);
    for (std::size_t i = 0; i < visemes.size(); ++i)
    {
      visemeRows.row(static_cast<Eigen::Index>(i)) = visemes[i];
    }
    const auto spreads = articulate::star::MeasureSpreads(branches, visemeRows, phonemes, 6);
    ARTICULATE_CHECK(failures, spreads.size() == 4, "one row per phoneme");
    // Branch order follows the tips; find the axis of the true branch 0, 1, 3.
    auto axisOf = [&](int b) {
      int axis = -1;
      double position = 0.0;
      articulate::star::Project(branches, lengths[b] * axes.col(b).transpose(), axis, position);
      return axis;
    };
    for (const auto& spread : spreads)
    {
      const std::string code = articulate::substitution::CodeString(spread.Code);
      if (spread.Phoneme == "W")
      {
        ARTICULATE_CHECK(failures, spread.Code[axisOf(0)] == 6, "W reaches Q on its branch: " << code);
        ARTICULATE_CHECK(failures, spread.Code[axisOf(1)] == 0, "W is on branch 0 only: " << code);
        // q = mean square position: W's positions 0.9..0.99 give 0.89; that is Q.
        ARTICULATE_CHECK(failures, std::abs(spread.Spread[axisOf(0)] - 0.8934) < 0.03, "Eq. 10.2 " << spread.Spread[axisOf(0)]);
      }
      if (spread.Phoneme == "G")
      {
        // q = 0.5 * 0.25 = 0.125 on each of two axes; 0.125 / 0.8934 * 6 = 0.84 -> 1.
        ARTICULATE_CHECK(failures, spread.Code[axisOf(0)] == 1 && spread.Code[axisOf(1)] == 1, "G: " << code);
        ARTICULATE_CHECK(failures, spread.OnAxis[axisOf(0)] == 5, "half of G's samples on each axis");
      }
      if (spread.Phoneme == "K")
      {
        ARTICULATE_CHECK(failures, code == "0000", "K stays near the centre: " << code);
      }
      if (spread.Phoneme == "ZH")
      {
        ARTICULATE_CHECK(failures, spread.Samples == 1 && spread.Code[axisOf(3)] == 2, "a single sample: " << code);
      }
    }
    // Given tips give the same axes.
    const auto given = articulate::star::BranchesOfTips(coordinates, branches.Tips);
    ARTICULATE_CHECK(failures, (given.Directions - branches.Directions).norm() < 1e-12, "tips given");
    try
    {
      articulate::star::BranchesOfTips(coordinates, { static_cast<Eigen::Index>(rows.size()) });
      ARTICULATE_CHECK(failures, false, "a tip out of range is refused");
    }
    catch (const std::invalid_argument&)
    {
    }
  }

  // The inclusion and substitution rules, on thesis 10.3's examples.
  {
    using namespace articulate::substitution;
    ARTICULATE_CHECK(failures, Cost(ParseCode("2131"), ParseCode("1111")) == 3, "[1111] costs 3 over [2131]");
    ARTICULATE_CHECK(failures, Cost(ParseCode("1111"), ParseCode("2131")) == -1, "not the reverse");
    ARTICULATE_CHECK(failures, Cost(ParseCode("2122"), ParseCode("0000")) == 7, "PIT stands in for anything");
    // Fig. 10.10: [1112] in [2122] is a second-degree edge; Eq. 10.4: two
    // codes included in a third need not include each other.
    const std::vector<Code> codes{ ParseCode("2122"), ParseCode("1112"), ParseCode("2022"), ParseCode("1122"),
      ParseCode("0000") };
    const auto edges = Edges(codes);
    auto hasEdge = [&](std::size_t from, std::size_t to, int cost) {
      for (const auto& edge : edges)
      {
        if (edge.From == from && edge.To == to)
        {
          return edge.Cost == cost;
        }
      }
      return false;
    };
    ARTICULATE_CHECK(failures, hasEdge(0, 1, 2), "the second-degree edge [2122] -> [1112]");
    ARTICULATE_CHECK(failures, hasEdge(0, 2, 1) && hasEdge(0, 3, 1), "first-degree edges");
    ARTICULATE_CHECK(failures, !hasEdge(2, 3, 1) && !hasEdge(3, 2, 1), "[2022] and [1122] do not include each other");
    ARTICULATE_CHECK(failures, hasEdge(1, 4, 5) && hasEdge(0, 4, 7), "every code reaches PIT");
    std::size_t expected = 0;
    for (std::size_t a = 0; a < codes.size(); ++a)
    {
      for (std::size_t b = 0; b < codes.size(); ++b)
      {
        expected += (a != b && Includes(codes[a], codes[b])) ? 1 : 0;
      }
    }
    ARTICULATE_CHECK(failures, edges.size() == expected, "every included pair is an edge");
    // |AA, P, UH| = |2112, 2113, 2411|: the central viseme counts twice.
    ARTICULATE_CHECK(failures,
      TriphoneCost(ParseCode("2112"), ParseCode("2113"), ParseCode("2411"), ParseCode("2112"), ParseCode("2112"),
        ParseCode("2401")) == 1 * 2 + 1,
      "theta = previous + 2 central + next");
    ARTICULATE_CHECK(failures,
      TriphoneCost(ParseCode("2112"), ParseCode("2113"), ParseCode("2411"), ParseCode("2112"), ParseCode("2114"),
        ParseCode("2411")) == -1,
      "a central viseme that is not included is refused");
    try
    {
      ParseCode("21a3");
      ARTICULATE_CHECK(failures, false, "a code of non-digits is refused");
    }
    catch (const std::invalid_argument&)
    {
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
