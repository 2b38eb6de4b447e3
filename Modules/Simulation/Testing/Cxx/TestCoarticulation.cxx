// The virtual actor's articulation: every phoneme has targets; P B M close the
// lips and W UW round them in any context; the same phoneme in two contexts
// takes measurably different shapes (coarticulation); strength and seeded
// jitter vary an utterance reproducibly.
#include "ArticulateSimulationTestUtterance.h"
#include "ArticulateTestCheck.h"
#include "CoarticulationModel.h"
#include "PhonemeSegmentTable.h"
#include "vtkCoarticulationFilter.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <sstream>

namespace
{
using articulate::PhonemeSegment;

using articulate_test::Utterance;

double Middle(const std::vector<PhonemeSegment>& s, std::size_t i)
{
  return 0.5 * (s[i].Start + s[i].End);
}
} // namespace

int TestCoarticulation(int, char*[])
{
  int failures = 0;
  using namespace articulate;
  for (int i = 0; i < vtkPhonemeInventory::GetNumberOfPhonemes(); ++i)
  {
    const std::string p = vtkPhonemeInventory::GetPhoneme(i);
    bool found = true;
    try
    {
      GetArticulationTarget(p);
    }
    catch (const std::exception&)
    {
      found = false;
    }
    ARTICULATE_CHECK(failures, found, "no target for " << p);
  }

  // Bilabials close the lips between open vowels, whatever the vowels; W and
  // UW round them between spread vowels.
  const auto bobby = Utterance("B AA B IY R IH P T DH AH L EH JH ER M AA M AA");
  const CoarticulationModel model(bobby);
  for (std::size_t i = 0; i < bobby.size(); ++i)
  {
    const auto a = model.Evaluate(Middle(bobby, i));
    const std::string& p = bobby[i].Label;
    if (p == "P" || p == "B" || p == "M")
    {
      ARTICULATE_CHECK(failures, a[LipOpen] < 0.05 && a[LipPress] > 0.5,
        p << " at " << Middle(bobby, i) << ": lip_open " << a[LipOpen] << ", lip_press " << a[LipPress]);
    }
    if (p == "AA")
    {
      ARTICULATE_CHECK(failures, a[LipOpen] > 0.4 && a[JawOpen] > 0.4, "AA open: " << a[LipOpen]);
    }
  }
  const auto wee = Utterance("IY W IY UW IY");
  const CoarticulationModel rounding(wee);
  ARTICULATE_CHECK(failures, rounding.Evaluate(Middle(wee, 2))[LipRound] > 0.7, "W rounded");
  ARTICULATE_CHECK(failures, rounding.Evaluate(Middle(wee, 4))[LipRound] > 0.7, "UW rounded");
  // The IY before W anticipates the rounding a little, far less than W.
  ARTICULATE_CHECK(failures, rounding.Evaluate(Middle(wee, 2))[LipRound] - rounding.Evaluate(Middle(wee, 1))[LipRound] > 0.3,
    "IY before W: round " << rounding.Evaluate(Middle(wee, 1))[LipRound]);

  // The same K in "key" and in "coo": rounded before UW (anticipation), spread before IY.
  const auto key = Utterance("K IY"), coo = Utterance("K UW");
  const auto kKey = CoarticulationModel(key).Evaluate(Middle(key, 1));
  const auto kCoo = CoarticulationModel(coo).Evaluate(Middle(coo, 1));
  ARTICULATE_CHECK(failures, kCoo[LipRound] - kKey[LipRound] > 0.3 && kKey[LipSpread] - kCoo[LipSpread] > 0.3,
    "K before UW round " << kCoo[LipRound] << " vs before IY " << kKey[LipRound]);
  // A bilabial keeps its closure in both contexts, but not the same rounding.
  const auto boo = Utterance("B UW"), bee = Utterance("B IY");
  const auto bBoo = CoarticulationModel(boo).Evaluate(Middle(boo, 1));
  const auto bBee = CoarticulationModel(bee).Evaluate(Middle(bee, 1));
  ARTICULATE_CHECK(failures, bBoo[LipOpen] < 0.05 && bBee[LipOpen] < 0.05 && bBoo[LipRound] - bBee[LipRound] > 0.1,
    "B: round " << bBoo[LipRound] << " vs " << bBee[LipRound]);

  // Strength and jitter: weaker articulation opens less but still closes;
  // the same seed gives the same values, another seed others.
  UtteranceStyle weak;
  weak.Strength = 0.5;
  const CoarticulationModel lazy(bobby, weak);
  ARTICULATE_CHECK(failures, lazy.Evaluate(Middle(bobby, 2))[JawOpen] < model.Evaluate(Middle(bobby, 2))[JawOpen] - 0.15 &&
      lazy.Evaluate(Middle(bobby, 1))[LipOpen] < 0.05, "strength");
  UtteranceStyle noisy;
  noisy.Jitter = 0.05;
  noisy.Seed = 7;
  const auto a1 = CoarticulationModel(bobby, noisy).Sample(0.0, 200.0, 200);
  const auto a2 = CoarticulationModel(bobby, noisy).Sample(0.0, 200.0, 200);
  noisy.Seed = 8;
  const auto a3 = CoarticulationModel(bobby, noisy).Sample(0.0, 200.0, 200);
  double same = 0.0, different = 0.0;
  for (std::size_t i = 0; i < a1.size(); ++i)
  {
    for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
    {
      same = std::max(same, std::abs(a1[i][p] - a2[i][p]));
      different = std::max(different, std::abs(a1[i][p] - a3[i][p]));
    }
  }
  ARTICULATE_CHECK(failures, same == 0.0 && different > 0.01, "seeded jitter: " << same << " " << different);
  ARTICULATE_CHECK(failures, CoarticulationModel(bobby, noisy).Evaluate(Middle(bobby, 1))[LipOpen] < 0.05,
    "jitter keeps closures");

  // Smooth: no jump between 5 ms samples larger than a fast lip movement allows.
  const auto samples = model.Sample(0.0, 200.0, static_cast<int>(bobby.back().End * 200));
  double step = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i)
  {
    for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
    {
      step = std::max(step, std::abs(samples[i][p] - samples[i - 1][p]));
    }
  }
  ARTICULATE_CHECK(failures, step < 0.25, "largest 5 ms step " << step);

  // The filter: Time and the eight parameters at 200 Hz over the segments.
  vtkNew<vtkTable> table;
  SegmentsToTable(bobby, table);
  vtkNew<vtkCoarticulationFilter> filter;
  filter->SetInputData(table);
  filter->Update();
  vtkTable* out = filter->GetOutput();
  const auto expectedRows = static_cast<vtkIdType>(std::floor(bobby.back().End * 200.0)) + 1;
  ARTICULATE_CHECK(failures, out->GetNumberOfColumns() == 9 && out->GetNumberOfRows() == expectedRows &&
      out->GetColumnByName("lip_round") != nullptr, out->GetNumberOfRows() << " rows");
  ARTICULATE_CHECK(failures, std::abs(out->GetValueByName(40, "jaw_open").ToDouble() - model.Evaluate(0.2)[JawOpen]) < 1e-12, "");

  // Unknown phonemes are refused.
  bool refused = false;
  try
  {
    CoarticulationModel({ { 0.0, 0.1, "XX" } });
  }
  catch (const std::exception& e)
  {
    refused = std::string(e.what()).find("no articulation target for phoneme 'XX'") == 0;
  }
  ARTICULATE_CHECK(failures, refused, "unknown phoneme");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
