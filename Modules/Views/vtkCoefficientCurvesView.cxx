#include "vtkCoefficientCurvesView.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateFigureFiles.h"
#include "CoefficientTrajectory.h"
#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkRenderer.h"
#include "vtkDoubleArray.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"

#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkCoefficientCurvesView);

namespace
{
constexpr float LineWidth = 2.0f;
}

struct vtkCoefficientCurvesView::Internals
{
  struct Trajectory
  {
    vtkSmartPointer<vtkTable> Table;
    std::string Sequence;
    std::string Name;
  };
  std::vector<Trajectory> Trajectories;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkChartXY> Chart;
  std::vector<vtkSmartPointer<vtkTable>> Curves; // the plotted tables, kept alive
  bool Built = false;
};

vtkCoefficientCurvesView::vtkCoefficientCurvesView()
  : Scene(new Internals)
{
}

vtkCoefficientCurvesView::~vtkCoefficientCurvesView() = default;

void vtkCoefficientCurvesView::AddTrajectory(vtkTable* coefficients, const char* sequence, const char* name)
{
  this->Scene->Trajectories.push_back({ coefficients, sequence ? sequence : "", name ? name : "" });
  this->Scene->Built = false;
  this->Modified();
}

void vtkCoefficientCurvesView::RemoveAllTrajectories()
{
  this->Scene->Trajectories.clear();
  this->Scene->Built = false;
  this->Modified();
}

vtkRenderWindow* vtkCoefficientCurvesView::GetRenderWindow()
{
  if (!this->Scene->Window)
  {
    this->Scene->Window = articulate::figures::NewFigureWindow(this->Size[0], this->Size[1]);
  }
  return this->Scene->Window;
}

bool vtkCoefficientCurvesView::Update()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    Internals& s = *this->Scene;
    if (s.Trajectories.empty())
    {
      throw std::runtime_error("vtkCoefficientCurvesView: no trajectory (AddTrajectory)");
    }
    s.Chart->ClearPlots();
    s.Curves.clear();
    for (std::size_t i = 0; i < s.Trajectories.size(); ++i)
    {
      const auto& t = s.Trajectories[i];
      const CoefficientTrajectory trajectory = TrajectoryOf(t.Table, t.Sequence, this->Component);
      if (trajectory.Coefficients.cols() < this->Component)
      {
        throw std::runtime_error(t.Name + ": no coefficient a" + std::to_string(this->Component));
      }
      auto curve = vtkSmartPointer<vtkTable>::New();
      vtkNew<vtkDoubleArray> time, value;
      time->SetName("time (s)");
      value->SetName(t.Name.c_str());
      for (std::size_t r = 0; r < trajectory.Times.size(); ++r)
      {
        time->InsertNextValue(trajectory.Times[r] - trajectory.Times.front());
        value->InsertNextValue(trajectory.Coefficients(static_cast<Eigen::Index>(r), this->Component - 1));
      }
      curve->AddColumn(time);
      curve->AddColumn(value);
      vtkPlot* line = s.Chart->AddPlot(vtkChart::LINE);
      line->SetInputData(curve, 0, 1);
      const auto colour = figures::CategoryColour(static_cast<int>(i));
      line->SetColor(colour[0], colour[1], colour[2]);
      line->SetWidth(LineWidth);
      line->SetLabel(t.Name.c_str());
      s.Curves.push_back(curve);
    }
    s.Chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("time (s)");
    s.Chart->GetAxis(vtkAxis::LEFT)->SetTitle("a" + std::to_string(this->Component) + " (mm)");
    s.Chart->SetShowLegend(true);
    s.Chart->GetLegend()->GetLabelProperties()->SetFontSize(14);
    s.Chart->GetAxis(vtkAxis::BOTTOM)->GetTitleProperties()->SetFontSize(14);
    s.Chart->GetAxis(vtkAxis::LEFT)->GetTitleProperties()->SetFontSize(14);
    vtkRenderWindow* window = this->GetRenderWindow();
    window->SetSize(this->Size[0], this->Size[1]);
    figures::ShowChart(window, s.Chart);
    s.Built = true;
  }) != 0;
}

bool vtkCoefficientCurvesView::Screenshot(const char* fileName)
{
  if (!this->Scene->Built && !this->Update())
  {
    return false;
  }
  return articulate::RunReportingErrors(this, this->ErrorMessage,
           [&] { articulate::figures::SaveWindow(this->GetRenderWindow(), fileName ? fileName : ""); }) != 0;
}

void vtkCoefficientCurvesView::Start()
{
  if (!this->Scene->Built && !this->Update())
  {
    return;
  }
  // A window of its own on the screen, whose interactor drives the chart (zoom, pan).
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetSize(this->Size[0], this->Size[1]);
  view->GetRenderWindow()->SetWindowName("Articulate: coefficient curves");
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetScene()->AddItem(this->Scene->Chart);
  view->GetInteractor()->Initialize();
  view->GetInteractor()->Start();
}

void vtkCoefficientCurvesView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Component: " << this->Component << "\n";
}
