// vtkMultistageFlow streams the multistage flow over a scan sequence's maps
// one time step at a time: frames asked for in order (k, k+1, ...; then
// backwards) cost one step each and give exactly the kernel's flows
// (RegisterSequence, tested against the truth in TestMultistageFlow); a frame
// asked for out of order is computed again from k and is the same; with a
// global reference the output is G_k o F_i on the reference's grid; a
// sequence of maps of another size is refused.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "FlowMapArrays.h"
#include "MultistageFlowEstimation.h"
#include "vtkCylindricalProjection.h"
#include "vtkImageData.h"
#include "vtkMultistageFlow.h"
#include "vtkNew.h"
#include "vtkScanSequenceReader.h"
#include "vtkSessionSimulator.h"

#include <cmath>

namespace
{
double Difference(const articulate::FlowField& a, const articulate::FlowField& b)
{
  double worst = a.U.size() == b.U.size() ? 0.0 : 1e9;
  for (std::size_t c = 0; c < a.U.size() && c < b.U.size(); ++c)
  {
    worst = std::max(worst, static_cast<double>(std::max(std::abs(a.U[c] - b.U[c]), std::abs(a.V[c] - b.V[c]))));
  }
  return worst;
}
} // namespace

int TestMultistageFlowFilter(int, char*[])
{
  int failures = 0;
  const std::string corpus = articulate_test::Output("multistage-corpus");
  vtkNew<vtkSessionSimulator> simulator;
  simulator->SetOutputDirectory(corpus.c_str());
  simulator->SetImageSize(160, 120);
  simulator->AddSentence("a", "Pop up.");
  ARTICULATE_CHECK(failures, simulator->Write(), simulator->GetErrorMessage());
  vtkNew<vtkScanSequenceReader> scans;
  scans->SetFileName((corpus + "/sequences/a/scans.pvd").c_str());
  scans->UpdateInformation();
  const int frames = std::min(30, scans->GetNumberOfFrames());
  vtkNew<vtkCylindricalProjection> project;
  project->SetInputConnection(scans->GetOutputPort());
  project->SetMapSize(64, 64);
  project->AutomaticAxisOff();
  project->SetAxisOrigin(0, 0, 400);
  project->SetHeightRange(-120, 90);

  // The kernel on the same maps.
  const int k = 10;
  std::vector<articulate::FlowMap> maps;
  for (int i = 0; i < frames; ++i)
  {
    project->UpdateTimeStep(scans->GetFrameTime(i));
    maps.push_back(articulate::ReadFlowMap(project->GetOutput(), { articulate::names::Radius, articulate::names::Texture }, "map"));
  }
  std::vector<articulate::FlowField> expected(static_cast<std::size_t>(frames));
  articulate::RegisterSequence(0, frames - 1, k, [&](int i) { return maps[static_cast<std::size_t>(i)]; },
    [&](int i, const articulate::FlowField& f) { expected[static_cast<std::size_t>(i)] = f; });

  vtkNew<vtkMultistageFlow> flow;
  flow->SetInputConnection(project->GetOutputPort());
  flow->SetLocalReferenceFrame(k);
  double worst = 0;
  std::vector<int> order;
  for (int i = k; i < frames; ++i)
    order.push_back(i);
  for (int i = k - 1; i >= 0; --i)
    order.push_back(i);
  for (int i : order)
  {
    flow->UpdateTimeStep(scans->GetFrameTime(i));
    ARTICULATE_CHECK(failures, std::string(flow->GetErrorMessage()).empty(), flow->GetErrorMessage());
    worst = std::max(worst, Difference(articulate::ReadFlowField(flow->GetOutput(), "flow"), expected[static_cast<std::size_t>(i)]));
  }
  std::printf("%d frames in order from k = %d: %d steps, at most %.2g cells from the kernel's flows\n", frames, k,
    flow->GetNumberOfSteps(), worst);
  ARTICULATE_CHECK(failures, flow->GetNumberOfSteps() == frames - 1 && worst < 1e-5,
    flow->GetNumberOfSteps() << " steps, " << worst << " from the kernel");
  // Out of order: frame 20 again after frame 0 (computed again from k).
  flow->UpdateTimeStep(scans->GetFrameTime(20));
  const double again = Difference(articulate::ReadFlowField(flow->GetOutput(), "flow"), expected[20]);
  ARTICULATE_CHECK(failures, again < 1e-5 && flow->GetNumberOfSteps() == frames - 1 + 10, "frame 20 again: " << again
    << ", " << flow->GetNumberOfSteps() << " steps");

  // With a global reference: G_k o F_i.
  vtkNew<vtkImageData> reference;
  project->UpdateTimeStep(scans->GetFrameTime(0));
  reference->DeepCopy(project->GetOutput());
  vtkNew<vtkMultistageFlow> global;
  global->SetInputConnection(project->GetOutputPort());
  global->SetInputData(1, reference);
  global->SetLocalReferenceFrame(k);
  global->UpdateTimeStep(scans->GetFrameTime(15));
  const articulate::FlowField g = articulate::AlignToReference(maps[0], maps[static_cast<std::size_t>(k)], nullptr);
  const double composed = Difference(articulate::ReadFlowField(global->GetOutput(), "flow"), articulate::ComposeFlows(g, expected[15]));
  ARTICULATE_CHECK(failures, composed < 1e-5, "G_k o F_i: " << composed);

  // A blink (the simulator's lids are down in frames 23-31 of this
  // sentence): seen closed through the flow, held across, and the frames
  // after it see the eyes open again. (On these clean scans the induction
  // also recovers without the hold; on the demo's decoded 160x120 corpus it
  // did not: BENCHMARKS.md, closed-eye flags.)
  {
    std::vector<articulate::FlowMap> all;
    for (int i = 0; i < scans->GetNumberOfFrames(); ++i)
    {
      project->UpdateTimeStep(scans->GetFrameTime(i));
      all.push_back(articulate::ReadFlowMap(project->GetOutput(), { articulate::names::Radius, articulate::names::Texture }, "map"));
    }
    const int last = static_cast<int>(all.size()) - 1;
    const auto eyes = articulate::FindEyeVertices(all[0], 1);
    int closedAfter[2] = { 0, 0 }, closedDuring[2] = { 0, 0 };
    for (int hold = 0; hold < 2; ++hold)
    {
      articulate::MultistageOptions o;
      o.HoldAcrossClosedEyes = hold == 1;
      articulate::RegisterSequence(0, last, 0, [&](int i) { return all[static_cast<std::size_t>(i)]; },
        [&](int i, const articulate::FlowField& f) {
          const bool closed = articulate::EyesLookClosed(all[0], eyes, all[static_cast<std::size_t>(i)], f, 1);
          closedDuring[hold] += closed && i >= 24 && i <= 29;
          closedAfter[hold] += closed && i >= 34;
        },
        o);
    }
    std::printf("eyes closed through the flow: during the blink %d (held: %d), after it %d of %d frames (held: %d)\n",
      closedDuring[0], closedDuring[1], closedAfter[0], last - 33, closedAfter[1]);
    ARTICULATE_CHECK(failures, closedDuring[1] >= 4 && closedAfter[1] <= 2,
      "held: " << closedDuring[1] << " blink frames seen closed, " << closedAfter[1] << " frames after it");
  }

  // Maps of another size in the same sequence.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkCylindricalProjection> other;
  other->SetInputConnection(scans->GetOutputPort());
  other->SetMapSize(48, 40);
  vtkNew<vtkMultistageFlow> mismatched;
  mismatched->SetInputConnection(other->GetOutputPort());
  mismatched->SetInputData(1, reference);
  mismatched->UpdateTimeStep(scans->GetFrameTime(3));
  ARTICULATE_CHECK(failures,
    std::string(mismatched->GetErrorMessage()) == "the local reference is a 48x40 map, the global reference 64x64",
    mismatched->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
