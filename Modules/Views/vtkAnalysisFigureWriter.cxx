#include "vtkAnalysisFigureWriter.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateFigureFiles.h"
#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <map>
#include <stdexcept>

vtkStandardNewMacro(vtkAnalysisFigureWriter);

vtkAnalysisFigureWriter::vtkAnalysisFigureWriter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(0);
}

int vtkAnalysisFigureWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
// Figure sizes in pixels.
constexpr int FigureWidth = 800;
constexpr int FigureHeight = 600;
// Point sizes: every frame, and the viseme frames over them.
constexpr float FramePointSize = 2.0f;
constexpr float VisemePointSize = 7.0f;

vtkTable* InputTable(vtkAlgorithm* self, int port)
{
  vtkAlgorithmOutput* connection = self->GetNumberOfInputConnections(port) ? self->GetInputConnection(port, 0) : nullptr;
  if (!connection)
  {
    return nullptr;
  }
  connection->GetProducer()->Update(connection->GetIndex());
  return vtkTable::SafeDownCast(connection->GetProducer()->GetOutputDataObject(connection->GetIndex()));
}

/// A colour per phoneme, in order of first appearance among the viseme rows.
std::map<std::string, int> PhonemeColours(
  const std::vector<std::string>& phonemes, const std::vector<long long>& isViseme)
{
  std::map<std::string, int> colours;
  for (std::size_t r = 0; r < phonemes.size(); ++r)
  {
    if (isViseme[r] && !colours.count(phonemes[r]))
    {
      const int next = static_cast<int>(colours.size());
      colours[phonemes[r]] = next;
    }
  }
  return colours;
}

/// Points as a vertex cloud actor, coloured per point.
vtkSmartPointer<vtkActor> PointCloud(vtkPoints* points, vtkUnsignedCharArray* colours, float size)
{
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    vertices->InsertNextCell(1, &i);
  }
  cloud->SetVerts(vertices);
  cloud->GetPointData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(size);
  actor->GetProperty()->SetRenderPointsAsSpheres(size > FramePointSize);
  return actor;
}
} // namespace

bool vtkAnalysisFigureWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkTable* frames = InputTable(this, 0);
    if (!frames || this->Directory.empty())
    {
      throw std::runtime_error("vtkAnalysisFigureWriter: no input or no Directory");
    }
    const Eigen::MatrixXd coordinates = tables::NumberedColumns(frames, names::EmbeddingPrefix);
    for (const int d : this->Dimensions)
    {
      if (d < 1 || d > coordinates.cols())
      {
        throw std::runtime_error("LLE dimension " + std::to_string(d) + " is not one of the embedding's 1.." +
          std::to_string(coordinates.cols()));
      }
    }
    const auto phonemes = tables::TextColumn(frames, names::Phoneme);
    const auto isViseme = tables::IntegerColumn(frames, names::IsViseme);
    const auto colourOf = PhonemeColours(phonemes, isViseme);
    auto rgb = [&](const std::string& phoneme, unsigned char out[3]) {
      const auto colour = figures::CategoryColour(colourOf.at(phoneme));
      for (int c = 0; c < 3; ++c)
      {
        out[c] = static_cast<unsigned char>(255.0 * colour[static_cast<std::size_t>(c)]);
      }
    };

    const auto window = figures::NewFigureWindow(FigureWidth, FigureHeight);

    // embedding.png: the frames in three LLE dimensions (Figs 10.5, 10.7).
    {
      vtkNew<vtkPoints> all, visemes;
      vtkNew<vtkUnsignedCharArray> allColours, visemeColours;
      allColours->SetNumberOfComponents(3);
      visemeColours->SetNumberOfComponents(3);
      const unsigned char grey[3] = { 150, 150, 150 };
      for (Eigen::Index r = 0; r < coordinates.rows(); ++r)
      {
        const double p[3] = { coordinates(r, this->Dimensions[0] - 1), coordinates(r, this->Dimensions[1] - 1),
          coordinates(r, this->Dimensions[2] - 1) };
        all->InsertNextPoint(p);
        allColours->InsertNextTypedTuple(grey);
        if (isViseme[static_cast<std::size_t>(r)])
        {
          unsigned char colour[3];
          rgb(phonemes[static_cast<std::size_t>(r)], colour);
          visemes->InsertNextPoint(p);
          visemeColours->InsertNextTypedTuple(colour);
        }
      }
      vtkNew<vtkRenderer> renderer;
      renderer->SetBackground(1, 1, 1);
      renderer->AddActor(PointCloud(all, allColours, FramePointSize));
      renderer->AddActor(PointCloud(visemes, visemeColours, VisemePointSize));
      renderer->GetActiveCamera()->SetPosition(1, 1, 1);
      renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
      renderer->GetActiveCamera()->SetViewUp(0, 0, 1);
      renderer->ResetCamera();
      figures::ShowRenderer(window, renderer);
      figures::SaveWindow(window, this->Directory + "/embedding.png");
    }

    // branches.png: each viseme frame's place on its branch (Fig. 10.8).
    if (frames->GetColumnByName(names::Branch) && frames->GetColumnByName(names::BranchPosition))
    {
      const auto branch = tables::IntegerColumn(frames, names::Branch);
      vtkNew<vtkChartXY> chart;
      vtkAbstractArray* positions = frames->GetColumnByName(names::BranchPosition);
      for (const auto& entry : colourOf)
      {
        vtkNew<vtkTable> rows;
        vtkNew<vtkDoubleArray> x, y;
        x->SetName("position on the branch (0 origin, 1 tip)");
        y->SetName(entry.first.c_str());
        for (std::size_t r = 0; r < phonemes.size(); ++r)
        {
          if (isViseme[r] && phonemes[r] == entry.first && branch[r] > 0)
          {
            x->InsertNextValue(positions->GetVariantValue(static_cast<vtkIdType>(r)).ToDouble());
            y->InsertNextValue(static_cast<double>(branch[r]));
          }
        }
        rows->AddColumn(x);
        rows->AddColumn(y);
        vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
        points->SetInputData(rows, 0, 1);
        unsigned char colour[3];
        rgb(entry.first, colour);
        points->SetColor(colour[0], colour[1], colour[2], 255);
        if (auto* marks = vtkPlotPoints::SafeDownCast(points))
        {
          marks->SetMarkerSize(VisemePointSize);
        }
      }
      chart->SetShowLegend(true);
      chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("position on the branch (0 origin, 1 tip)");
      chart->GetAxis(vtkAxis::LEFT)->SetTitle("branch");
      const long long branches = branch.empty() ? 1 : *std::max_element(branch.begin(), branch.end());
      chart->GetAxis(vtkAxis::LEFT)->SetRange(0.5, static_cast<double>(branches) + 0.5);
      chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
      chart->GetAxis(vtkAxis::BOTTOM)->SetRange(-0.05, 1.05);
      chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
      figures::ShowChart(window, chart);
      figures::SaveWindow(window, this->Directory + "/branches.png");
    }

    // reduction.png: the samples left against the threshold (Fig. 10.4).
    if (vtkTable* curve = InputTable(this, 1))
    {
      vtkNew<vtkChartXY> chart;
      vtkNew<vtkTable> line;
      vtkNew<vtkDoubleArray> threshold, remaining;
      threshold->SetName("threshold k");
      remaining->SetName("samples left");
      for (vtkIdType r = 0; r < curve->GetNumberOfRows(); ++r)
      {
        threshold->InsertNextValue(curve->GetValueByName(r, "Threshold").ToDouble());
        remaining->InsertNextValue(curve->GetValueByName(r, "Remaining").ToDouble());
      }
      line->AddColumn(threshold);
      line->AddColumn(remaining);
      vtkPlot* plot = chart->AddPlot(vtkChart::LINE);
      plot->SetInputData(line, 0, 1);
      plot->SetColor(0, 0, 0, 255);
      plot->SetWidth(2.0);
      if (this->Threshold >= 0.0 && remaining->GetNumberOfValues() > 0)
      {
        vtkNew<vtkTable> marker;
        vtkNew<vtkDoubleArray> mx, my;
        mx->SetName("k");
        my->SetName("used");
        mx->InsertNextValue(this->Threshold);
        my->InsertNextValue(0.0);
        mx->InsertNextValue(this->Threshold);
        my->InsertNextValue(remaining->GetValue(0));
        marker->AddColumn(mx);
        marker->AddColumn(my);
        vtkPlot* used = chart->AddPlot(vtkChart::LINE);
        used->SetInputData(marker, 0, 1);
        used->SetColor(220, 0, 0, 255);
        used->SetWidth(2.0);
      }
      chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("threshold k");
      chart->GetAxis(vtkAxis::LEFT)->SetTitle("samples left");
      figures::ShowChart(window, chart);
      figures::SaveWindow(window, this->Directory + "/reduction.png");
    }
  }) != 0;
}

void vtkAnalysisFigureWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Directory: " << this->Directory << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " " << this->Dimensions[2] << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
}
