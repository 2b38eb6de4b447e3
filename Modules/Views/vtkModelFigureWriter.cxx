#include "vtkModelFigureWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateFigureFiles.h"
#include "MorphableModel.h"
#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlot.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

vtkStandardNewMacro(vtkModelFigureWriter);


vtkModelFigureWriter::vtkModelFigureWriter()
{
  this->SetNumberOfOutputPorts(0);
}

int vtkModelFigureWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

bool vtkModelFigureWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    // Debian's VTK renders through X only (no EGL or OSMesa window).
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      throw std::runtime_error("the model's figures need an X display for VTK's OpenGL window (run under xvfb-run)");
    }
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection)
    {
      throw std::runtime_error("no model to draw");
    }
    connection->GetProducer()->Update(connection->GetIndex());
    vtkPolyData* model = vtkPolyData::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
    const WeightedPCABasis basis = PolyDataToBasis(model);
    const int shown = std::min<int>(this->NumberOfComponents, static_cast<int>(basis.GetNumberOfComponents()));

    // Fig. 8.7's layout: the mean face on the left, then a column per
    // component: mean + d sigma_k u_k above, mean - d sigma_k u_k below.
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(this->PanelSize[0] * (shown + 1), 2 * this->PanelSize[1]);
    double bounds[6];
    model->GetBounds(bounds);
    const double centre[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2 };
    const double height = bounds[3] - bounds[2];
    auto panel = [&](const Eigen::VectorXd& shape, double x0, double y0, double x1, double y1) {
      vtkNew<vtkPolyData> face;
      ShapeToPolyData(model, shape, face);
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(face);
      normals->SplittingOff();
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(normals->GetOutputPort());
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.85, 0.78, 0.72);
      vtkNew<vtkRenderer> renderer;
      renderer->SetViewport(x0, y0, x1, y1);
      renderer->SetBackground(1, 1, 1);
      renderer->AddActor(actor);
      // Seen as the scanner's camera sees it: from the origin, its image rows (y) downwards.
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetFocalPoint(centre);
      camera->SetPosition(centre[0], centre[1], centre[2] - 4.0 * height);
      camera->SetViewUp(0, -1, 0);
      camera->SetViewAngle(18.0);
      window->AddRenderer(renderer);
    };
    const double width = 1.0 / (shown + 1);
    panel(basis.Mean, 0.0, 0.0, width, 1.0);
    for (int k = 0; k < shown; ++k)
    {
      const Eigen::VectorXd step = this->Deviations * std::sqrt(basis.Variances(k)) * basis.Components.col(k);
      panel(basis.Mean + step, (k + 1) * width, 0.5, (k + 2) * width, 1.0);
      panel(basis.Mean - step, (k + 1) * width, 0.0, (k + 2) * width, 0.5);
    }
    articulate::figures::SaveWindow(window, this->Directory + "/components.png");

    // The variance curve (Eq. 5.5 on variances).
    const Eigen::VectorXd cumulative = basis.CumulativeVariance();
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> count, share;
    count->SetName("components");
    share->SetName("cumulative share of the region's variance");
    for (Eigen::Index k = 0; k < cumulative.size(); ++k)
    {
      count->InsertNextValue(static_cast<double>(k + 1));
      share->InsertNextValue(cumulative(k));
    }
    table->AddColumn(count);
    table->AddColumn(share);
    vtkNew<vtkChartXY> chart;
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(0, 0, 0, 255);
    line->SetWidth(2.0);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("components");
    chart->GetAxis(vtkAxis::LEFT)->SetTitle("cumulative share of the region's variance");
    chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, 1.0);
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    // The same window (one X connection: ArticulateFigureFiles.h), resized.
    window->SetSize(640, 400);
    articulate::figures::ShowChart(window, chart);
    articulate::figures::SaveWindow(window, this->Directory + "/variance.png");
  }) != 0;
}

void vtkModelFigureWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Directory: " << this->Directory << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "Deviations: " << this->Deviations << "\n";
}
