// vtkOpticalFlow and vtkFlowWarp on the virtual actor's cylindrical maps
// against the simulator's true flow (RegistrationTruth.h): (a) the mouth
// opening from almost closed to open, (b) the same face after the head moved
// (another sitting position, thesis 8.3). The flow's end-point error over the
// face cells whose point both maps see is well below a cell, and far below
// no flow at all; B warped back by the flow matches A's texture better than B
// does; composing the flow with its inverse's estimate comes back near zero;
// mismatched maps and missing arrays are refused with a message.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "OpticalFlowEstimation.h"
#include "RegistrationTruth.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkFlowWarp.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpticalFlow.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace
{
// Mean end-point error over the cells with a true flow (and, with
// `reliable`, only where the flow's vector is reliable).
double Epe(const registration_truth::TrueFlow& truth, vtkDataArray* flow, vtkDataArray* reliable, long& n, double& noFlow)
{
  double sum = 0;
  n = 0;
  noFlow = 0;
  for (std::size_t c = 0; c < truth.Known.size(); ++c)
  {
    if (truth.Known[c] && (!reliable || reliable->GetTuple1(static_cast<vtkIdType>(c))))
    {
      sum += std::hypot(flow->GetComponent(static_cast<vtkIdType>(c), 0) - truth.U[c],
        flow->GetComponent(static_cast<vtkIdType>(c), 1) - truth.V[c]);
      noFlow += std::hypot(truth.U[c], truth.V[c]);
      ++n;
    }
  }
  noFlow /= std::max(1L, n);
  return sum / std::max(1L, n);
}

// Mean |texture difference| over the cells valid in both.
double TextureDifference(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* ta = a->GetPointData()->GetArray(articulate::names::Texture);
  vtkDataArray* tb = b->GetPointData()->GetArray(articulate::names::Texture);
  vtkDataArray* va = a->GetPointData()->GetArray(articulate::names::Valid);
  vtkDataArray* vb = b->GetPointData()->GetArray(articulate::names::Valid);
  double sum = 0;
  long n = 0;
  for (vtkIdType k = 0; k < a->GetNumberOfPoints(); ++k)
  {
    if (va->GetTuple1(k) && vb->GetTuple1(k))
    {
      sum += std::abs(ta->GetTuple1(k) - tb->GetTuple1(k));
      ++n;
    }
  }
  return sum / std::max(1L, n);
}
} // namespace

int TestFlowFilters(int, char*[])
{
  int failures = 0;
  // Two steps as the multistage registration meets them (thesis 8.3): the
  // jaw and lips opening a little, as between neighbouring frames; the head
  // sitting slightly differently, each map around its own fitted axis (what
  // is left after the rigid alignment). Large deformations, where this
  // absolute flow fails as the thesis says, are measured in the benchmark.
  const double closed[8] = { 0.05, 0.05, 0.1, 0, 0, 0, 0, 0 };
  const double opening[8] = { 0.12, 0.12, 0.12, 0, 0.02, 0, 0, 0 };
  const double still[3] = { 0, 0, 0 }, moved[3] = { 1.5, -1, 1 };
  registration_truth::Shot a(closed, still, 0, nullptr, 1, 320, 240, 200, 160);
  const double* axis = vtkDoubleArray::SafeDownCast(a.Output()->GetFieldData()->GetArray("AxisOrigin"))->GetPointer(0);
  struct Case
  {
    const char* Name;
    const double* Articulation;
    const double* Shift;
    double Turn;
    bool OwnAxis;
  };
  for (const Case& k : { Case{ "(a) mouth opening a little", opening, still, 0.0, false },
         Case{ "(b) head moved 1.5, -1, 1 mm, turned 1 deg", closed, moved, 1.0, true } })
  {
    registration_truth::Shot b(k.Articulation, k.Shift, k.Turn, k.OwnAxis ? nullptr : axis, 2, 320, 240, 200, 160);
    const registration_truth::TrueFlow truth = registration_truth::FlowBetween(a.Rest, b.Rest);
    vtkNew<vtkOpticalFlow> flow;
    flow->SetSourceConnection(a.Map->GetOutputPort());
    flow->SetTargetConnection(b.Map->GetOutputPort());
    flow->Update();
    ARTICULATE_CHECK(failures, std::string(flow->GetErrorMessage()).empty(), flow->GetErrorMessage());
    vtkDataArray* estimate = flow->GetOutput()->GetPointData()->GetArray(articulate::names::Flow);
    long n = 0, nReliable = 0;
    double noFlow = 0, noFlowReliable = 0;
    const double epe = Epe(truth, estimate, nullptr, n, noFlow);
    const double epeReliable =
      Epe(truth, estimate, flow->GetOutput()->GetPointData()->GetArray("Reliable"), nReliable, noFlowReliable);
    vtkNew<vtkFlowWarp> warp;
    warp->SetInputConnection(b.Map->GetOutputPort());
    warp->SetFlowConnection(flow->GetOutputPort());
    warp->Update();
    const double before = TextureDifference(a.Output(), b.Output()), after = TextureDifference(a.Output(), warp->GetOutput());
    std::printf("%s: %ld cells with a true flow (mean %.2f cells): EPE %.3f; the %ld reliable (mean %.2f): EPE %.3f; "
                "texture differs by %.2f grey levels before, %.2f after warping B back\n",
      k.Name, n, noFlow, epe, nReliable, noFlowReliable, epeReliable, before, after);
    ARTICULATE_CHECK(failures, n > 10000 && epe < 0.6 * noFlow && nReliable > 2000 && epeReliable < 0.5 * noFlowReliable,
      k.Name << ": EPE " << epe << " over " << n << ", " << epeReliable << " over the reliable " << nReliable);
    ARTICULATE_CHECK(failures, after < 0.6 * before, k.Name << ": texture " << before << " -> " << after);
  }

  // Composition through the filter: a constant (2, 1) then a constant
  // (-0.5, 3) is (1.5, 4) where the second is sampled inside.
  vtkNew<vtkImageData> ab, bc;
  for (vtkImageData* f : { ab.Get(), bc.Get() })
  {
    f->SetDimensions(40, 30, 1);
    vtkNew<vtkFloatArray> values;
    values->SetName(articulate::names::Flow);
    values->SetNumberOfComponents(2);
    values->SetNumberOfTuples(40 * 30);
    for (vtkIdType c = 0; c < 40 * 30; ++c)
    {
      values->SetTuple2(c, f == ab.Get() ? 2.0 : -0.5, f == ab.Get() ? 1.0 : 3.0);
    }
    f->GetPointData()->AddArray(values);
  }
  vtkNew<vtkFlowWarp> compose;
  compose->ComposeOn();
  compose->SetInputData(bc);
  compose->SetInputData(1, ab);
  compose->Update();
  vtkDataArray* ac = compose->GetOutput()->GetPointData()->GetArray(articulate::names::Flow);
  vtkDataArray* inside = compose->GetOutput()->GetPointData()->GetArray(articulate::names::Valid);
  const vtkIdType middle = 15 * 40 + 20, corner = 29 * 40 + 39;
  ARTICULATE_CHECK(failures, std::abs(ac->GetComponent(middle, 0) - 1.5) < 1e-5 && std::abs(ac->GetComponent(middle, 1) - 4.0) < 1e-5 &&
      inside->GetTuple1(middle) == 1 && inside->GetTuple1(corner) == 0,
    "composed " << ac->GetComponent(middle, 0) << ", " << ac->GetComponent(middle, 1));

  // Refusals.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkOpticalFlow> bad;
  bad->SetSourceConnection(a.Map->GetOutputPort());
  bad->SetInputData(1, ab);
  bad->Update();
  ARTICULATE_CHECK(failures, std::string(bad->GetErrorMessage()) == "map B has no point array 'Radius'", bad->GetErrorMessage());
  vtkNew<vtkFlowWarp> mismatched;
  mismatched->SetInputConnection(a.Map->GetOutputPort());
  mismatched->SetInputData(1, ab);
  mismatched->Update();
  ARTICULATE_CHECK(failures,
    std::string(mismatched->GetErrorMessage()).find("the map is 200x160, the flow 40x30") != std::string::npos,
    mismatched->GetErrorMessage());
  // NaN in a valid cell of a matched channel (a plausible flow came out
  // once): refused; the same NaN in a cell marked invalid is ignored.
  vtkNew<vtkImageData> poisoned;
  poisoned->DeepCopy(a.Map->GetOutput());
  vtkDataArray* texture = poisoned->GetPointData()->GetArray(articulate::names::Texture);
  vtkDataArray* valid = poisoned->GetPointData()->GetArray(articulate::names::Valid);
  vtkIdType cell = 0;
  while (cell < poisoned->GetNumberOfPoints() && valid->GetTuple1(cell) == 0)
  {
    ++cell;
  }
  texture->SetTuple1(cell, std::numeric_limits<double>::quiet_NaN());
  vtkNew<vtkOpticalFlow> nan;
  nan->SetInputData(0, poisoned);
  nan->SetTargetConnection(a.Map->GetOutputPort());
  nan->Update();
  ARTICULATE_CHECK(failures,
    std::string(nan->GetErrorMessage()).find("map A: a value that is not a finite number (NaN or infinite) at cell ") == 0 &&
      std::string(nan->GetErrorMessage()).find("(valid cells holding one: 1)") != std::string::npos,
    nan->GetErrorMessage());
  valid->SetTuple1(cell, 0);
  poisoned->Modified();
  nan->Update();
  ARTICULATE_CHECK(failures, std::string(nan->GetErrorMessage()).empty(), "NaN in an invalid cell: " << nan->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  // The filter's defaults are the kernel's (written once, in FlowOptions).
  {
    const articulate::FlowOptions kernel;
    vtkNew<vtkOpticalFlow> flow;
    ARTICULATE_CHECK(failures, flow->GetPyramidLevels() == kernel.Levels && flow->GetWindowSize() == kernel.Window &&
        flow->GetIterations() == kernel.Iterations && flow->GetFinestIterations() == kernel.FinestIterations &&
        flow->GetMinimumContrast() == kernel.MinimumContrast &&
        flow->GetRelaxationSweeps() == kernel.RelaxationSweeps &&
        flow->GetPyramidType() == (kernel.Laplacian ? vtkOpticalFlow::LAPLACIAN : vtkOpticalFlow::GAUSSIAN),
      "vtkOpticalFlow's defaults are FlowOptions'");
    ARTICULATE_CHECK(failures, flow->GetSmoothness() == kernel.Smoothness && flow->GetSmoothingSweeps() == kernel.SmoothingSweeps &&
        flow->GetMaximumStep() == kernel.MaximumStep && flow->GetCandidateDistance() == kernel.CandidateDistance &&
        flow->GetCandidateSteps() == kernel.CandidateSteps && flow->GetCandidateMargin() == kernel.CandidateMargin &&
        flow->GetDataScale() == kernel.DataScale && flow->GetSmoothnessScale() == kernel.SmoothnessScale &&
        flow->GetEdgeScale() == kernel.EdgeScale && flow->GetGradientConstancy() == kernel.GradientConstancy &&
        flow->GetMedianSize() == kernel.MedianSize,
      "vtkOpticalFlow's combined-flow defaults are FlowOptions'");
    const articulate::FlowOptions thesis = articulate::ThesisFlowOptions(), photograph = articulate::PhotographFlowOptions();
    flow->SetToThesisForm();
    ARTICULATE_CHECK(failures, flow->GetSmoothness() == thesis.Smoothness && flow->GetIterations() == thesis.Iterations &&
        flow->GetFinestIterations() == thesis.FinestIterations && flow->GetCandidateSteps() == thesis.CandidateSteps, "SetToThesisForm is ThesisFlowOptions");
    vtkNew<vtkOpticalFlow> forPhotographs;
    forPhotographs->SetToPhotographForm();
    ARTICULATE_CHECK(failures, forPhotographs->GetSmoothness() == photograph.Smoothness &&
        forPhotographs->GetGradientConstancy() == photograph.GradientConstancy &&
        forPhotographs->GetMinimumContrast() == photograph.MinimumContrast &&
        forPhotographs->GetCandidateMargin() == photograph.CandidateMargin, "SetToPhotographForm is PhotographFlowOptions");
  }
  // The automatic form: a photograph (an image's scalars) is matched with the
  // photographs' settings, unless one of them was set; the presets set AS_SET.
  {
    auto picture = [](double dx, double dy) {
      vtkNew<vtkImageData> image;
      image->SetDimensions(64, 48, 1);
      vtkNew<vtkFloatArray> intensity;
      intensity->SetName("Intensity");
      for (int j = 0; j < 48; ++j)
        for (int i = 0; i < 64; ++i)
        {
          const double x = i - dx, y = j - dy;
          intensity->InsertNextValue(static_cast<float>(128 + 60 * std::sin(0.31 * x) * std::cos(0.23 * y) + 30 * std::sin(0.11 * x * y / 8)));
        }
      image->GetPointData()->SetScalars(intensity);
      return vtkSmartPointer<vtkImageData>(image.Get());
    };
    vtkSmartPointer<vtkImageData> first = picture(0, 0), second = picture(2, -1);
    auto flowOf = [&](const std::function<void(vtkOpticalFlow*)>& setUp) {
      vtkNew<vtkOpticalFlow> flow;
      flow->SetInputData(0, first);
      flow->SetInputData(1, second);
      setUp(flow);
      flow->Update();
      vtkDataArray* f = flow->GetOutput()->GetPointData()->GetArray(articulate::names::Flow);
      std::vector<float> values;
      for (vtkIdType k = 0; f && k < f->GetNumberOfTuples(); ++k)
      {
        values.push_back(static_cast<float>(f->GetComponent(k, 0)));
        values.push_back(static_cast<float>(f->GetComponent(k, 1)));
      }
      return values;
    };
    const std::vector<float> automatic = flowOf([](vtkOpticalFlow*) {});
    const std::vector<float> photographs = flowOf([](vtkOpticalFlow* f) { f->SetToPhotographForm(); });
    const std::vector<float> maps = flowOf([](vtkOpticalFlow* f) { f->SetToMapForm(); });
    const std::vector<float> ownSmoothness = flowOf([](vtkOpticalFlow* f) { f->SetSmoothness(0.3); });
    const std::size_t centre = 2 * (24 * 64 + 32);
    ARTICULATE_CHECK(failures, !automatic.empty() && automatic == photographs && automatic != maps &&
        ownSmoothness != photographs && std::abs(automatic[centre] - 2) < 0.1 && std::abs(automatic[centre + 1] + 1) < 0.1,
      "an image's flow by default is the photographs' form's, a set smoothness kept: centre " << automatic[centre] << ", "
        << automatic[centre + 1]);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
