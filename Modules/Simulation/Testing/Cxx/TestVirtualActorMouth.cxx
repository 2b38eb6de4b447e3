// The built-in head speaking, measured on the mesh: P B M close the lips, AA
// opens them, W and UW round and protrude them, IY spreads them, F V tuck the
// lower lip, TH shows the tongue tip; the same K takes different lip shapes
// before UW and before IY; the teeth stay behind the lips; the topology never
// changes (a vertex id is the true correspondence between frames).
#include "ArticulateSimulationTestUtterance.h"
#include "ArticulateTestCheck.h"
#include "CoarticulationModel.h"
#include "ParametricHead.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPhonemeInventory.h"
#include "vtkPolyData.h"

#include <sstream>

namespace
{
using namespace articulate;

using articulate_test::Utterance;

struct Mouth
{
  double Gap, Width, Protrusion, LowerLipZ, TongueFront;
};

Mouth Measure(const ParametricHead& head, const Articulation& a)
{
  const auto p = head.Articulate(a);
  const auto& rest = head.GetRestPoints();
  Mouth m;
  m.Gap = p[head.UpperLipCenter][1] - p[head.LowerLipCenter][1];
  m.Width = p[head.MouthCornerLeft][0] - p[head.MouthCornerRight][0];
  m.Protrusion = p[head.UpperLipCenter][2] - rest[head.UpperLipCenter][2];
  m.LowerLipZ = p[head.LowerLipCenter][2] - rest[head.LowerLipCenter][2];
  m.TongueFront = -1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    if (head.GetRegions()[i] == RegionTongue)
    {
      m.TongueFront = std::max(m.TongueFront, p[i][2]);
    }
  }
  return m;
}

Mouth At(const ParametricHead& head, const std::vector<PhonemeSegment>& s, std::size_t i)
{
  return Measure(head, CoarticulationModel(s).Evaluate(0.5 * (s[i].Start + s[i].End)));
}
} // namespace

int TestVirtualActorMouth(int, char*[])
{
  int failures = 0;
  const ParametricHead head;
  const auto rest = Measure(head, GetArticulationTarget("SIL").Target);
  std::printf("rest: gap %.2f mm, width %.1f mm\n", rest.Gap, rest.Width);
  ARTICULATE_CHECK(failures, std::abs(rest.Gap) < 0.2 && rest.Width > 40, "rest mouth");

  const auto s = Utterance("B AA M AA P IY W IY UW F AA V AA TH AA");
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    const Mouth m = At(head, s, i);
    const std::string& p = s[i].Label;
    std::printf("%-3s gap %5.2f width %5.1f protrusion %5.2f lower lip z %+5.2f tongue z %5.1f\n", p.c_str(),
      m.Gap, m.Width, m.Protrusion, m.LowerLipZ, m.TongueFront);
    if (p == "P" || p == "B" || p == "M")
    {
      ARTICULATE_CHECK(failures, m.Gap < 0.5, p << ": lips not closed, gap " << m.Gap << " mm");
    }
    if (p == "AA")
    {
      ARTICULATE_CHECK(failures, m.Gap > 8.0, "AA gap " << m.Gap);
    }
    if (p == "W" || p == "UW")
    {
      ARTICULATE_CHECK(failures, m.Width < 0.85 * rest.Width && m.Protrusion > 4.0,
        p << ": width " << m.Width << ", protrusion " << m.Protrusion);
    }
    if (p == "F" || p == "V")
    {
      ARTICULATE_CHECK(failures, m.LowerLipZ < -3.0, p << ": lower lip not tucked, " << m.LowerLipZ);
    }
  }
  // IY spreads the lips (here between S and T, away from any rounding).
  const auto seat = Utterance("S IY T");
  ARTICULATE_CHECK(failures, At(head, seat, 2).Width > rest.Width + 4.0, "IY width " << At(head, seat, 2).Width);

  // TH: the tongue tip comes forward between the teeth.
  const auto th = At(head, s, s.size() - 3);
  double teethAtRest = -1e9;
  for (std::size_t i = 0; i < head.GetRestPoints().size(); ++i)
  {
    if (head.GetRegions()[i] == RegionTeeth)
    {
      teethAtRest = std::max(teethAtRest, head.GetRestPoints()[i][2]);
    }
  }
  ARTICULATE_CHECK(failures, th.TongueFront > teethAtRest + 2.0 && rest.TongueFront < teethAtRest,
    "TH tongue front " << th.TongueFront << ", teeth front " << teethAtRest);

  // The same K, before UW and before IY.
  const auto coo = Utterance("K UW"), key = Utterance("K IY");
  const auto kCoo = At(head, coo, 1), kKey = At(head, key, 1);
  ARTICULATE_CHECK(failures, kKey.Width - kCoo.Width > 5.0 && kCoo.Protrusion - kKey.Protrusion > 2.0,
    "K: width " << kCoo.Width << " before UW, " << kKey.Width << " before IY");

  // Expressions (thesis 8.5), measured on the mesh against neutral.
  {
    const Articulation neutral = GetArticulationTarget("SIL").Target;
    const auto base = head.Articulate(neutral);
    auto cornerY = [&](const std::vector<ParametricHead::Point>& p) {
      return 0.5 * (p[head.MouthCornerLeft][1] + p[head.MouthCornerRight][1]);
    };
    auto highest = [&](const std::vector<ParametricHead::Point>& p, double x0, double y0) {
      // The rest vertex nearest (x0, y0) on the front of the face, followed.
      std::size_t best = 0;
      double d = 1e30;
      for (std::size_t i = 0; i < head.GetRestPoints().size(); ++i)
      {
        const auto& r = head.GetRestPoints()[i];
        const double e = (r[0] - x0) * (r[0] - x0) + (r[1] - y0) * (r[1] - y0);
        if (r[2] > 0 && head.GetRegions()[i] <= RegionEye && e < d)
        {
          d = e;
          best = i;
        }
      }
      return p[best][1];
    };
    const auto happy = head.Articulate(neutral, 0.0, MakeExpression("happiness"));
    const auto sad = head.Articulate(neutral, 0.0, MakeExpression("sadness"));
    const auto fear = head.Articulate(neutral, 0.0, MakeExpression("fear"));
    const auto disgust = head.Articulate(neutral, 0.0, MakeExpression("disgust"));
    ARTICULATE_CHECK(failures, cornerY(happy) - cornerY(base) > 4.0, "happiness: corners up " << cornerY(happy) - cornerY(base));
    ARTICULATE_CHECK(failures, cornerY(base) - cornerY(sad) > 3.0, "sadness: corners down " << cornerY(base) - cornerY(sad));
    ARTICULATE_CHECK(failures, highest(fear, 28, 48) - highest(base, 28, 48) > 4.0, "fear: brows up");
    ARTICULATE_CHECK(failures, highest(sad, 14, 50) - highest(base, 14, 50) > 3.0, "sadness: inner brows up");
    ARTICULATE_CHECK(failures, highest(disgust, 0, ParametricHead::MouthLine + 6) - highest(base, 0, ParametricHead::MouthLine + 6) > 2.5,
      "disgust: upper lip up");
    ARTICULATE_CHECK(failures,
      happy[head.MouthCornerLeft][0] - happy[head.MouthCornerRight][0] > rest.Width + 4.0, "happiness: wider mouth");
    bool refused = false;
    try
    {
      MakeExpression("boredom");
    }
    catch (const std::exception&)
    {
      refused = true;
    }
    ARTICULATE_CHECK(failures, refused, "unknown expression accepted");
  }

  // The teeth stay behind the lips, the topology is fixed, the mesh is sound.
  vtkNew<vtkParametricHeadSource> source;
  source->Update();
  const vtkIdType points = source->GetOutput()->GetNumberOfPoints();
  const vtkIdType cells = source->GetOutput()->GetNumberOfCells();
  const double open[8] = { 0.85, 0.8, 0.2, 0.0, 0.1, 0.0, 0.0, 0.0 };
  source->SetArticulation(open);
  source->Update();
  vtkPolyData* mesh = source->GetOutput();
  ARTICULATE_CHECK(failures, mesh->GetNumberOfPoints() == points && mesh->GetNumberOfCells() == cells &&
      points == static_cast<vtkIdType>(head.GetRestPoints().size()), "topology");
  const auto moved = head.Articulate(GetArticulationTarget("AA").Target);
  double teethFront = -1e9;
  for (std::size_t i = 0; i < moved.size(); ++i)
  {
    for (double c : moved[i])
    {
      ARTICULATE_CHECK(failures, std::isfinite(c), "vertex " << i);
    }
    if (head.GetRegions()[i] == RegionTeeth)
    {
      teethFront = std::max(teethFront, moved[i][2]);
    }
  }
  ARTICULATE_CHECK(failures, teethFront < moved[head.UpperLipCenter][2] - 5.0 &&
      teethFront < moved[head.LowerLipCenter][2] - 5.0, "teeth in front of the lips");
  for (const auto& cell : head.GetCells())
  {
    for (long long id : cell)
    {
      ARTICULATE_CHECK(failures, id >= 0 && id < static_cast<long long>(moved.size()), "cell id " << id);
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
