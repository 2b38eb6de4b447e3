// The blendshape curves against the articulation that made the face: the
// simulator's head speaks a sentence (Cohen-Massaro coarticulation of its
// phonemes, 100 frames a second); its visible surface (skin and lips, as a
// scanner sees it) goes to the curves with the landmarks found from the
// motion alone. Over the sentence, JawOpen follows jaw_open and MouthPucker
// + MouthFunnel (the rounding) lip_round with a correlation of at least 0.9,
// MouthStretch (which rounding also moves) lip_spread with 0.7; the
// landmarks are the head's own lip centres and corners (within 5 and 10
// mm); the rest frame gives 0; every weight is in [0, 1]; the same face in
// the camera frame gives the same curves; Live Link Face's CSV has
// its 63 columns and the timecodes of 25 fps; a face that does not move is
// refused.
#include "ArticulateTestCheck.h"
#include "BlendshapeCurves.h"
#include "CoarticulationModel.h"
#include "ParametricHead.h"

#include <cmath>
#include <sstream>

namespace
{
using namespace articulate;

double Correlation(const std::vector<double>& a, const std::vector<double>& b)
{
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb + 1e-300);
}

std::vector<double> Column(const Eigen::MatrixXd& curves, const std::string& name)
{
  const auto& names = blendshapes::CurveNames();
  const auto c = std::find(names.begin(), names.end(), name) - names.begin();
  return std::vector<double>(curves.col(c).data(), curves.col(c).data() + curves.rows());
}
} // namespace

int TestBlendshapeCurves(int, char*[])
{
  int failures = 0;
  // "Bobby ripped the ledger, and we'll go for a few chores." as the aligner would give it.
  const char* spoken = "SIL B AA B IY R IH P T DH AH L EH JH ER SIL AE N D W IY L G OW F AO R AH F Y UW CH AO R Z SIL";
  std::vector<PhonemeSegment> segments;
  std::istringstream words(spoken);
  double t = 0.0;
  for (std::string p; words >> p;)
  {
    const double length = p == "SIL" ? 0.3 : 0.09;
    segments.push_back({ t, t + length, p });
    t += length;
  }
  const CoarticulationModel coarticulation(segments);
  const std::vector<Articulation> truth = coarticulation.Sample(0.0, 100.0, static_cast<int>(t * 100));

  const ParametricHead head;
  std::vector<Eigen::Index> visible;
  for (std::size_t v = 0; v < head.GetRegions().size(); ++v)
  {
    if (head.GetRegions()[v] == RegionSkin || head.GetRegions()[v] == RegionUpperLip ||
      head.GetRegions()[v] == RegionLowerLip)
    {
      visible.push_back(static_cast<Eigen::Index>(v));
    }
  }
  std::vector<Eigen::VectorXd> frames, camera;
  for (const Articulation& a : truth)
  {
    const std::vector<ParametricHead::Point> points = head.Articulate(a);
    Eigen::VectorXd f(3 * visible.size()), c(3 * visible.size());
    for (std::size_t i = 0; i < visible.size(); ++i)
    {
      const auto& p = points[visible[i]];
      f.segment<3>(3 * i) << p[0], p[1], p[2];
      // The scanner's camera 400 mm in front, looking at the face: y down, z away.
      c.segment<3>(3 * i) << p[0], -p[1], 400.0 - p[2];
    }
    frames.push_back(f);
    camera.push_back(c);
  }

  const blendshapes::Landmarks l = blendshapes::FindLandmarks(frames, blendshapes::Axes::YUp);
  auto distance = [&](Eigen::Index found, long long id) {
    const auto& p = head.GetRestPoints()[static_cast<std::size_t>(id)];
    const auto& q = head.GetRestPoints()[static_cast<std::size_t>(visible[found])];
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  };
  // Within two grid steps (2.5 mm) of the head's own lip centres, within 10 mm of its corners.
  ARTICULATE_CHECK(failures, distance(l.LowerLip, head.LowerLipCenter) < 5.0 && distance(l.UpperLip, head.UpperLipCenter) < 5.0 &&
      distance(l.LeftCorner, head.MouthCornerLeft) < 10.0 && distance(l.RightCorner, head.MouthCornerRight) < 10.0,
    "the lip centres found: " << distance(l.LowerLip, head.LowerLipCenter) << " and "
                              << distance(l.UpperLip, head.UpperLipCenter) << " mm from the head's own; corners "
                              << distance(l.LeftCorner, head.MouthCornerLeft) << ", "
                              << distance(l.RightCorner, head.MouthCornerRight) << " mm");

  const Eigen::MatrixXd curves = blendshapes::Curves(frames, l, blendshapes::Axes::YUp);
  ARTICULATE_CHECK(failures, curves.rows() == static_cast<Eigen::Index>(truth.size()) && curves.cols() == 61 &&
      curves.minCoeff() >= 0.0 && curves.maxCoeff() <= 1.0 && curves.row(0).maxCoeff() == 0.0,
    "61 curves in [0, 1], 0 at rest");
  std::vector<double> jaw, round, spread;
  for (const Articulation& a : truth)
  {
    jaw.push_back(a[JawOpen]);
    round.push_back(a[LipRound]);
    spread.push_back(a[LipSpread]);
  }
  std::vector<double> rounding = Column(curves, "MouthPucker");
  const std::vector<double> funnel = Column(curves, "MouthFunnel");
  for (std::size_t i = 0; i < rounding.size(); ++i)
  {
    rounding[i] += funnel[i];
  }
  std::vector<double> stretch = Column(curves, "MouthStretchLeft");
  const std::vector<double> right = Column(curves, "MouthStretchRight");
  for (std::size_t i = 0; i < stretch.size(); ++i)
  {
    stretch[i] = 0.5 * (stretch[i] + right[i]);
  }
  const double rJaw = Correlation(Column(curves, "JawOpen"), jaw);
  const double rRound = Correlation(rounding, round);
  const double rSpread = Correlation(stretch, spread);
  std::cout << "correlation over the sentence: JawOpen/jaw_open " << rJaw << ", MouthPucker+MouthFunnel/lip_round "
            << rRound << " (MouthPucker alone " << Correlation(Column(curves, "MouthPucker"), round) << "), MouthStretch/lip_spread "
            << rSpread << "\n";
  ARTICULATE_CHECK(failures, rJaw >= 0.9, "JawOpen against jaw_open: " << rJaw);
  ARTICULATE_CHECK(failures, rRound >= 0.9, "the rounding against lip_round: " << rRound);
  // The corners go out with spreading and in with rounding: the stretch
  // (outwards only) follows lip_spread less closely (0.78 measured).
  ARTICULATE_CHECK(failures, rSpread >= 0.7, "MouthStretch against lip_spread: " << rSpread);

  // A pair at the face's lower edge opening far more than the lips (as a
  // registration leaves the vertices whose cells the chin left): no mouth,
  // no corners beside it; the lips are still found.
  {
    const Eigen::Index n = frames.front().size() / 3;
    double lowest = 1e300;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      lowest = std::min(lowest, frames.front()(3 * v + 1));
    }
    const double x = frames.front()(3 * l.LowerLip) + 25.0, z = frames.front()(3 * l.LowerLip + 2);
    std::vector<Eigen::VectorXd> edged;
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      Eigen::VectorXd e(frames[i].size() + 6);
      e.head(frames[i].size()) = frames[i];
      const double swing = 15.0 * std::sin(0.7 * static_cast<double>(i));
      e.segment<3>(3 * n) = Eigen::Vector3d(x, lowest - 20.0 - swing, z);
      e.segment<3>(3 * n + 3) = Eigen::Vector3d(x + 0.5, lowest - 12.0 + swing, z);
      edged.push_back(e);
    }
    const blendshapes::Landmarks le = blendshapes::FindLandmarks(edged, blendshapes::Axes::YUp);
    ARTICULATE_CHECK(failures, le.LowerLip == l.LowerLip && le.UpperLip == l.UpperLip && le.LeftCorner == l.LeftCorner &&
        le.RightCorner == l.RightCorner,
      "with a pair opening at the face's edge: lower lip " << le.LowerLip << " (without it " << l.LowerLip << ")");
  }

  // The camera frame: the same landmarks and curves.
  const blendshapes::Landmarks lc = blendshapes::FindLandmarks(camera, blendshapes::Axes::Camera);
  const Eigen::MatrixXd fromCamera = blendshapes::Curves(camera, lc, blendshapes::Axes::Camera);
  ARTICULATE_CHECK(failures, lc.LowerLip == l.LowerLip && lc.LeftCorner == l.LeftCorner &&
      (fromCamera - curves).cwiseAbs().maxCoeff() < 1e-9,
    "the camera frame gives the same curves: " << (fromCamera - curves).cwiseAbs().maxCoeff());

  // Live Link Face's CSV.
  std::vector<double> times;
  for (std::size_t i = 0; i < truth.size(); ++i)
  {
    times.push_back(i / 100.0);
  }
  const std::string csv = blendshapes::ToLiveLinkCSV(times, curves, 25.0);
  std::istringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  for (int i = 0; i <= 37; ++i)
  {
    std::getline(lines, row);
  }
  ARTICULATE_CHECK(failures, std::count(header.begin(), header.end(), ',') == 62 &&
      header.rfind("Timecode,BlendShapeCount,EyeBlinkLeft,", 0) == 0 && header.find(",JawOpen,") != std::string::npos,
    "Live Link Face's header");
  ARTICULATE_CHECK(failures, row.rfind("00:00:00:09.250,61,", 0) == 0, "the timecode of 0.37 s at 25 fps: " << row.substr(0, 20));

  // A coarse grid with no vertex near the lip line on one side (a partial or
  // low-resolution face): the band widens there and the corner is still found.
  {
    const auto& rest = head.GetRestPoints();
    const auto& lowerRest = rest[static_cast<std::size_t>(visible[l.LowerLip])];
    const double line = 0.5 * (rest[static_cast<std::size_t>(visible[l.UpperLip])][1] + lowerRest[1]);
    const double leftSign = rest[static_cast<std::size_t>(visible[l.LeftCorner])][0] > lowerRest[0] ? 1.0 : -1.0;
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < visible.size(); ++i)
    {
      const auto& p = rest[static_cast<std::size_t>(visible[i])];
      if (!(leftSign * (p[0] - lowerRest[0]) > 4.0 && std::abs(p[1] - line) < 4.5))
      {
        kept.push_back(i);
      }
    }
    std::vector<Eigen::VectorXd> coarse;
    for (const Eigen::VectorXd& f : frames)
    {
      Eigen::VectorXd c(3 * kept.size());
      for (std::size_t k = 0; k < kept.size(); ++k)
      {
        c.segment<3>(3 * k) = f.segment<3>(3 * kept[k]);
      }
      coarse.push_back(c);
    }
    std::string problem;
    blendshapes::Landmarks w;
    try
    {
      w = blendshapes::FindLandmarks(coarse, blendshapes::Axes::YUp);
    }
    catch (const std::runtime_error& e)
    {
      problem = e.what();
    }
    auto coarseDistance = [&](Eigen::Index found, long long id) {
      const auto& p = rest[static_cast<std::size_t>(id)];
      const auto& q = rest[static_cast<std::size_t>(visible[kept[static_cast<std::size_t>(found)]])];
      return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
    };
    // The best the coarse grid offers: its vertex nearest to the head's own corner.
    double available = 1e300;
    for (std::size_t k = 0; k < kept.size(); ++k)
    {
      available = std::min(available, coarseDistance(static_cast<Eigen::Index>(k), head.MouthCornerLeft));
    }
    const double off = w.LeftCorner >= 0 ? coarseDistance(w.LeftCorner, head.MouthCornerLeft) : -1.0;
    ARTICULATE_CHECK(failures, kept.size() < visible.size() && problem.empty() && w.LeftCorner >= 0 &&
        off < available + 5.0 && coarseDistance(w.RightCorner, head.MouthCornerRight) < 10.0,
      (visible.size() - kept.size()) << " vertices removed beside the lip line: " << problem << " left corner " << off
                                     << " mm off, the nearest vertex left " << available << " mm");
  }

  std::vector<Eigen::VectorXd> still(5, frames.front());
  bool refused = false;
  try
  {
    blendshapes::FindLandmarks(still, blendshapes::Axes::YUp);
  }
  catch (const std::runtime_error&)
  {
    refused = true;
  }
  ARTICULATE_CHECK(failures, refused, "a face that does not move has no landmarks to find");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
