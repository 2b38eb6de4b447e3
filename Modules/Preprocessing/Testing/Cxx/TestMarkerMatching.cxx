// MatchMarkerSets (thesis 8.1.1 across sequences): another sequence's
// markers named after the reference's. The head sits elsewhere, some
// markers are lost in one set and others found only in the other: a set
// moved 10 mm and turned 3 degrees, a set moved 65 mm and turned 25 degrees
// with 4 of the reference's markers missing and 8 markers the reference does
// not have (on one side, so that the centroids disagree), and a set of
// nothing in common. Every marker in common gets its own reference marker,
// no two the same one, and the others none.
#include "ArticulateTestCheck.h"
#include "MarkerTracking.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <vector>

namespace
{
using Points = std::vector<std::vector<double>>;

// Markers on a face: a half cylinder of 80 mm radius, 120 mm high, 480 mm from the camera.
Points Face(int n, std::mt19937& random)
{
  std::uniform_real_distribution<double> angle(-1.1, 1.1), height(-60.0, 60.0);
  Points p;
  while (static_cast<int>(p.size()) < n)
  {
    const double a = angle(random), h = height(random);
    const std::vector<double> q = { 80.0 * std::sin(a), h, 480.0 - 80.0 * std::cos(a) };
    bool apart = true;
    for (const auto& o : p)
    {
      apart &= std::hypot(std::hypot(o[0] - q[0], o[1] - q[1]), o[2] - q[2]) > 15.0;
    }
    if (apart)
    {
      p.push_back(q);
    }
  }
  return p;
}

Points Move(const Points& p, double degrees, const Eigen::Vector3d& shift)
{
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  const Eigen::Vector3d centre(0, 0, 480);
  Points q;
  for (const auto& x : p)
  {
    const Eigen::Vector3d y = turn * (Eigen::Vector3d(x[0], x[1], x[2]) - centre) + centre + shift;
    q.push_back({ y.x(), y.y(), y.z() });
  }
  return q;
}

// Checks that points[k] matched truth[k] (-1: none), and that no reference marker was given twice.
int Check(const std::vector<int>& match, const std::vector<int>& truth, const char* what)
{
  int failures = 0, right = 0;
  std::set<int> used;
  bool twice = false;
  for (std::size_t k = 0; k < truth.size(); ++k)
  {
    right += match[k] == truth[k];
    if (match[k] >= 0)
    {
      twice |= !used.insert(match[k]).second;
    }
  }
  ARTICULATE_CHECK(failures, right == static_cast<int>(truth.size()) && !twice,
    what << ": " << right << " of " << truth.size() << " markers named right" << (twice ? ", a reference marker given twice" : ""));
  return failures;
}
} // namespace

int TestMarkerMatching(int, char*[])
{
  using namespace articulate;
  int failures = 0;
  std::mt19937 random(7);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Points reference = Face(19, random);

  // Moved a little: every marker.
  {
    const Points moved = Move(reference, 3.0, Eigen::Vector3d(10, -4, 5));
    std::vector<int> truth(moved.size());
    for (std::size_t k = 0; k < truth.size(); ++k)
    {
      truth[k] = static_cast<int>(k);
    }
    failures += Check(MatchMarkerSets(reference, moved), truth, "moved 10 mm, turned 3 degrees");
  }

  // Moved far, 4 of the reference's lost, 8 others found on one side, in another order.
  {
    Points common;
    std::vector<int> commonIds;
    for (int k = 0; k < 19; ++k)
    {
      if (k % 5 != 2) // 2, 7, 12, 17 lost
      {
        common.push_back(reference[static_cast<std::size_t>(k)]);
        commonIds.push_back(k);
      }
    }
    Points extra = Face(60, random);
    Points others;
    for (const auto& e : extra)
    {
      bool apart = e[0] > 10.0; // one side of the face
      for (const auto& r : reference)
      {
        apart &= std::hypot(std::hypot(r[0] - e[0], r[1] - e[1]), r[2] - e[2]) > 15.0;
      }
      if (apart && others.size() < 8)
      {
        others.push_back(e);
      }
    }
    Points points;
    std::vector<int> truth;
    for (std::size_t k = 0; k < common.size() || k < others.size(); ++k)
    {
      if (k < others.size())
      {
        points.push_back(others[k]);
        truth.push_back(-1);
      }
      if (k < common.size())
      {
        points.push_back(common[common.size() - 1 - k]);
        truth.push_back(commonIds[common.size() - 1 - k]);
      }
    }
    points = Move(points, 25.0, Eigen::Vector3d(60, 20, -15));
    points.push_back({ nan, nan, nan }); // a marker lost in the frame
    truth.push_back(-1);
    ARTICULATE_CHECK(failures, others.size() == 8, others.size() << " extra markers made");
    failures += Check(MatchMarkerSets(reference, points), truth, "moved 65 mm, turned 25 degrees, 4 lost, 8 others");
  }

  // Nothing in common: a face of other markers far away.
  {
    const Points strangers = Move(Face(6, random), 40.0, Eigen::Vector3d(300, 0, 0));
    const std::vector<int> match = MatchMarkerSets(reference, strangers);
    int named = 0;
    for (int m : match)
    {
      named += m >= 0;
    }
    ARTICULATE_CHECK(failures, named <= 2, named << " of 6 markers of another face 300 mm away named after the reference's");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
