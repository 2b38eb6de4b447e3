// The coefficient curves view against a baseline image (thesis Fig. 13.1):
// a1 of a "recording" (a sequence's rows of a coefficient table, starting at
// 0.4 s in its clock) and of two "syntheses" (from 0), all drawn from 0 so
// that they line up, in three colours with a legend. A component the tables
// lack, and a sequence that is not there, are refused.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateTestCheck.h"
#include "vtkCoefficientCurvesView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>

namespace
{
vtkSmartPointer<vtkTable> Curve(double start, double amplitude, double phase, const char* sequence)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkStringArray> sequences;
  sequences->SetName("Sequence");
  vtkNew<vtkDoubleArray> time, a1, a2;
  time->SetName("Time");
  a1->SetName("a1");
  a2->SetName("a2");
  for (int i = 0; i < 120; ++i)
  {
    sequences->InsertNextValue(sequence);
    time->InsertNextValue(start + i * 0.01);
    a1->InsertNextValue(amplitude * std::sin(6.0 * i * 0.01 + phase) * std::exp(-i * 0.01));
    a2->InsertNextValue(0.0);
  }
  table->AddColumn(sequences);
  table->AddColumn(time);
  table->AddColumn(a1);
  table->AddColumn(a2);
  return table;
}
} // namespace

int TestCoefficientCurvesView(int argc, char* argv[])
{
  int failures = 0;
  vtkSmartPointer<vtkTable> recording = Curve(0.4, 30.0, 0.0, "s1");
  vtkSmartPointer<vtkTable> triphone = Curve(0.0, 26.0, 0.15, "");
  vtkSmartPointer<vtkTable> average = Curve(0.0, 15.0, 0.5, "");
  vtkNew<vtkCoefficientCurvesView> view;
  view->AddTrajectory(recording, "s1", "recording");
  view->AddTrajectory(triphone, "", "triphone");
  view->AddTrajectory(average, "", "average visemes");
  view->SetSize(480, 300);
  ARTICULATE_CHECK(failures, view->Update(), view->GetErrorMessage());
  vtkRenderWindow* window = view->GetRenderWindow();
  window->Render();
  const int result = vtkRegressionTestImage(window);
  ARTICULATE_CHECK(failures, result != vtkTesting::FAILED, "the image differs from the baseline");

  vtkNew<vtkCoefficientCurvesView> refused;
  articulate::QuietMessages(refused);
  refused->AddTrajectory(recording, "s1", "recording");
  refused->SetComponent(3);
  ARTICULATE_CHECK(failures, !refused->Update() && std::string(refused->GetErrorMessage()).find("a3") != std::string::npos,
    "no a3: " << refused->GetErrorMessage());
  refused->SetComponent(1);
  refused->RemoveAllTrajectories();
  refused->AddTrajectory(recording, "s9", "nothing");
  ARTICULATE_CHECK(failures, !refused->Update() && std::string(refused->GetErrorMessage()).find("s9") != std::string::npos,
    "no sequence s9: " << refused->GetErrorMessage());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
