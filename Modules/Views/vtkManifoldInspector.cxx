#include "vtkManifoldInspector.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateFigureFiles.h"
#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCubeAxesActor.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGlyph3DMapper.h"
#include "vtkLegendBoxActor.h"
#include "vtkLookupTable.h"
#include "vtkModelReconstruction.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointPicker.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkManifoldInspector);

namespace
{
// The layout: the scatter on the left, the picked face and the legend on the right.
constexpr double ScatterWidth = 0.7;
constexpr double FaceBottom = 0.45;
// A point's radius, as a share of the scatter's diagonal; the picked one's.
constexpr double PointRadius = 0.008;
constexpr double PickedRadius = 0.025;
constexpr unsigned char Grey[3] = { 90, 90, 95 };
constexpr double Background[3] = { 0.12, 0.12, 0.14 };
constexpr double Skin[3] = { 0.85, 0.78, 0.72 };
// The picked face, as the scanner's camera sees it (as the video and the mesh inspector show it).
constexpr double CameraDistanceInHeights = 4.0;
} // namespace

struct vtkManifoldInspector::Internals
{
  vtkSmartPointer<vtkTable> Embedding;
  vtkSmartPointer<vtkAlgorithmOutput> Model;
  vtkSmartPointer<vtkAlgorithmOutput> Coefficients;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Scatter;
  vtkNew<vtkRenderer> FacePanel;
  vtkNew<vtkRenderer> LegendPanel;
  vtkNew<vtkPolyData> Points;
  vtkNew<vtkPolyData> Marker;
  vtkNew<vtkPolyData> Face;
  vtkNew<vtkModelReconstruction> Reconstruction;
  vtkSmartPointer<vtkTextActor> Caption;
  vtkSmartPointer<vtkActor> FaceActor;
  std::vector<std::string> Sequences, Phonemes;
  std::vector<double> Times;
  Eigen::MatrixXd Coordinates;
  double Diagonal = 1.0;
  bool Built = false;
};

vtkManifoldInspector::vtkManifoldInspector()
  : Scene(new Internals)
{
}

vtkManifoldInspector::~vtkManifoldInspector() = default;

void vtkManifoldInspector::SetEmbedding(vtkTable* embedding)
{
  this->Scene->Embedding = embedding;
  this->Scene->Built = false;
  this->Modified();
}

void vtkManifoldInspector::SetModelConnection(vtkAlgorithmOutput* port)
{
  this->Scene->Model = port;
  this->Modified();
}

void vtkManifoldInspector::SetCoefficientsConnection(vtkAlgorithmOutput* port)
{
  this->Scene->Coefficients = port;
  this->Modified();
}

vtkRenderWindow* vtkManifoldInspector::GetRenderWindow()
{
  if (!this->Scene->Window)
  {
    this->Scene->Window = articulate::figures::NewFigureWindow(this->Size[0], this->Size[1]);
  }
  return this->Scene->Window;
}

bool vtkManifoldInspector::Update()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    Internals& s = *this->Scene;
    if (!s.Embedding)
    {
      throw std::runtime_error("vtkManifoldInspector: no embedding (SetEmbedding)");
    }
    std::vector<std::string> columns;
    const Eigen::MatrixXd all = tables::NumberedColumns(s.Embedding, this->ColumnPrefix, &columns);
    for (int d : this->Dimensions)
    {
      if (d < 1 || d > all.cols())
      {
        throw std::runtime_error("dimension " + std::to_string(d) + " is not one of the embedding's " +
          std::to_string(all.cols()) + " (" + this->ColumnPrefix + ")");
      }
    }
    s.Coordinates.resize(all.rows(), 3);
    for (int k = 0; k < 3; ++k)
    {
      s.Coordinates.col(k) = all.col(this->Dimensions[k] - 1);
    }
    s.Phonemes = tables::TextColumn(s.Embedding, names::Phoneme);
    s.Sequences = s.Embedding->GetColumnByName(names::Sequence) ? tables::TextColumn(s.Embedding, names::Sequence)
                                                                 : std::vector<std::string>(all.rows());
    s.Times.assign(static_cast<std::size_t>(all.rows()), 0.0);
    if (vtkAbstractArray* time = s.Embedding->GetColumnByName(names::Time))
    {
      for (vtkIdType r = 0; r < all.rows(); ++r)
      {
        s.Times[static_cast<std::size_t>(r)] = time->GetVariantValue(r).ToDouble();
      }
    }
    // Colours by phoneme, in the order of the inventory's symbols as they appear sorted.
    std::vector<std::string> present = s.Phonemes;
    std::sort(present.begin(), present.end());
    present.erase(std::unique(present.begin(), present.end()), present.end());
    std::map<std::string, int> index;
    for (std::size_t i = 0; i < present.size(); ++i)
    {
      index[present[i]] = static_cast<int>(i);
    }
    vtkNew<vtkPoints> points;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("Colour");
    colours->SetNumberOfComponents(3);
    for (Eigen::Index r = 0; r < s.Coordinates.rows(); ++r)
    {
      points->InsertNextPoint(s.Coordinates(r, 0), s.Coordinates(r, 1), s.Coordinates(r, 2));
      const std::string& phoneme = s.Phonemes[static_cast<std::size_t>(r)];
      if (!this->HighlightPhoneme.empty() && phoneme != this->HighlightPhoneme)
      {
        colours->InsertNextTypedTuple(Grey);
      }
      else
      {
        const auto c = figures::CategoryColour(index[phoneme]);
        const unsigned char rgb[3] = { static_cast<unsigned char>(255 * c[0]), static_cast<unsigned char>(255 * c[1]),
          static_cast<unsigned char>(255 * c[2]) };
        colours->InsertNextTypedTuple(rgb);
      }
    }
    s.Points->SetPoints(points);
    s.Points->GetPointData()->SetScalars(colours);
    double bounds[6];
    s.Points->GetBounds(bounds);
    s.Diagonal = std::max(1e-12, std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
                                   std::pow(bounds[5] - bounds[4], 2)));
    vtkNew<vtkSphereSource> ball;
    ball->SetRadius(PointRadius * s.Diagonal);
    ball->SetThetaResolution(10);
    ball->SetPhiResolution(8);
    vtkNew<vtkGlyph3DMapper> glyphs;
    glyphs->SetInputData(s.Points);
    glyphs->SetSourceConnection(ball->GetOutputPort());
    glyphs->ScalingOff();
    glyphs->SetColorModeToDirectScalars();
    vtkNew<vtkActor> cloud;
    cloud->SetMapper(glyphs);

    vtkRenderWindow* window = this->GetRenderWindow();
    window->GetRenderers()->RemoveAllItems();
    s.Scatter->RemoveAllViewProps();
    s.Scatter->SetViewport(0, 0, ScatterWidth, 1);
    s.Scatter->SetBackground(Background[0], Background[1], Background[2]);
    s.Scatter->AddActor(cloud);
    vtkNew<vtkCubeAxesActor> axes;
    axes->SetBounds(bounds);
    axes->SetCamera(s.Scatter->GetActiveCamera());
    axes->SetXTitle(columns[static_cast<std::size_t>(this->Dimensions[0] - 1)].c_str());
    axes->SetYTitle(columns[static_cast<std::size_t>(this->Dimensions[1] - 1)].c_str());
    axes->SetZTitle(columns[static_cast<std::size_t>(this->Dimensions[2] - 1)].c_str());
    axes->SetFlyModeToClosestTriad();
    axes->SetScreenSize(8.0);
    for (int k = 0; k < 3; ++k)
    {
      axes->GetTitleTextProperty(k)->SetColor(0.85, 0.85, 0.85);
      axes->GetLabelTextProperty(k)->SetColor(0.6, 0.6, 0.6);
    }
    axes->XAxisMinorTickVisibilityOff();
    axes->YAxisMinorTickVisibilityOff();
    axes->ZAxisMinorTickVisibilityOff();
    s.Scatter->AddActor(axes);
    // The picked row: a larger white ball.
    vtkNew<vtkPoints> markerPoint;
    markerPoint->InsertNextPoint(0, 0, 0);
    s.Marker->SetPoints(markerPoint);
    vtkNew<vtkSphereSource> ring;
    ring->SetRadius(PickedRadius * s.Diagonal);
    vtkNew<vtkGlyph3DMapper> markerMapper;
    markerMapper->SetInputData(s.Marker);
    markerMapper->SetSourceConnection(ring->GetOutputPort());
    markerMapper->ScalingOff();
    vtkNew<vtkActor> marker;
    marker->SetMapper(markerMapper);
    marker->GetProperty()->SetColor(1, 1, 1);
    marker->GetProperty()->SetOpacity(0.6);
    marker->SetVisibility(this->PickedRow >= 0);
    s.Scatter->AddActor(marker);
    s.Scatter->ResetCamera();
    vtkCamera* camera = s.Scatter->GetActiveCamera();
    camera->Azimuth(30);
    camera->Elevation(20);
    s.Scatter->ResetCamera();
    window->AddRenderer(s.Scatter);

    // The picked face and the legend.
    s.FacePanel->RemoveAllViewProps();
    s.FacePanel->SetViewport(ScatterWidth, FaceBottom, 1, 1);
    s.FacePanel->SetBackground(Background[0] * 0.8, Background[1] * 0.8, Background[2] * 0.8);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(s.Face);
    normals->SplittingOff();
    vtkNew<vtkPolyDataMapper> faceMapper;
    faceMapper->SetInputConnection(normals->GetOutputPort());
    faceMapper->ScalarVisibilityOff();
    s.FaceActor = vtkSmartPointer<vtkActor>::New();
    s.FaceActor->SetMapper(faceMapper);
    s.FaceActor->GetProperty()->SetColor(Skin[0], Skin[1], Skin[2]);
    s.FaceActor->SetVisibility(false);
    s.FacePanel->AddActor(s.FaceActor);
    s.Caption = vtkSmartPointer<vtkTextActor>::New();
    s.Caption->SetInput("click a point");
    s.Caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    s.Caption->GetPositionCoordinate()->SetValue(0.04, 0.96);
    s.Caption->GetTextProperty()->SetVerticalJustificationToTop();
    s.Caption->GetTextProperty()->SetFontSize(13);
    s.FacePanel->AddActor2D(s.Caption);
    window->AddRenderer(s.FacePanel);
    s.LegendPanel->RemoveAllViewProps();
    s.LegendPanel->SetViewport(ScatterWidth, 0, 1, FaceBottom);
    s.LegendPanel->SetBackground(Background[0], Background[1], Background[2]);
    vtkNew<vtkLegendBoxActor> legend;
    legend->SetNumberOfEntries(static_cast<int>(present.size()));
    vtkNew<vtkSphereSource> swatch;
    swatch->Update();
    for (std::size_t i = 0; i < present.size(); ++i)
    {
      const bool shown = this->HighlightPhoneme.empty() || present[i] == this->HighlightPhoneme;
      const auto c = figures::CategoryColour(static_cast<int>(i));
      double colour[3] = { c[0], c[1], c[2] };
      if (!shown)
      {
        colour[0] = Grey[0] / 255.0, colour[1] = Grey[1] / 255.0, colour[2] = Grey[2] / 255.0;
      }
      legend->SetEntry(static_cast<int>(i), swatch->GetOutput(), present[i].c_str(), colour);
    }
    legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPositionCoordinate()->SetValue(0.05, 0.05);
    legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPosition2Coordinate()->SetValue(0.9, 0.9);
    legend->BorderOff();
    s.LegendPanel->AddActor2D(legend);
    window->AddRenderer(s.LegendPanel);
    s.Built = true;
    if (this->PickedRow >= 0)
    {
      const int row = this->PickedRow;
      this->PickedRow = -1;
      this->Pick(row);
    }
    // The marker follows the picked row.
    marker->SetVisibility(this->PickedRow >= 0);
  }) != 0;
}

bool vtkManifoldInspector::Pick(int row)
{
  if (!this->Scene->Built && !this->Update())
  {
    return false;
  }
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    Internals& s = *this->Scene;
    if (row < 0 || row >= s.Coordinates.rows())
    {
      throw std::runtime_error("row " + std::to_string(row) + " is not one of the embedding's " +
        std::to_string(s.Coordinates.rows()));
    }
    this->PickedRow = row;
    s.Marker->GetPoints()->SetPoint(0, s.Coordinates(row, 0), s.Coordinates(row, 1), s.Coordinates(row, 2));
    s.Marker->GetPoints()->Modified();
    vtkPropCollection* props = s.Scatter->GetViewProps();
    props->InitTraversal();
    for (vtkProp* p = props->GetNextProp(); p; p = props->GetNextProp())
    {
      p->SetVisibility(true);
    }
    char text[256];
    std::snprintf(text, sizeof(text), "row %d: %s at %.3f s\n%s", row, s.Sequences[static_cast<std::size_t>(row)].c_str(),
      s.Times[static_cast<std::size_t>(row)], s.Phonemes[static_cast<std::size_t>(row)].c_str());
    s.Caption->SetInput(text);
    if (s.Model && s.Coefficients)
    {
      s.Reconstruction->SetModelConnection(s.Model);
      s.Reconstruction->SetCoefficientsConnection(s.Coefficients);
      s.Reconstruction->SetSequenceId(s.Sequences[static_cast<std::size_t>(row)].c_str());
      articulate::QuietMessages(s.Reconstruction);
      s.Reconstruction->UpdateTimeStep(s.Times[static_cast<std::size_t>(row)]);
      if (*s.Reconstruction->GetErrorMessage())
      {
        throw std::runtime_error(s.Reconstruction->GetErrorMessage());
      }
      s.Face->ShallowCopy(s.Reconstruction->GetOutput());
      s.FaceActor->SetVisibility(true);
      double bounds[6];
      s.Face->GetBounds(bounds);
      const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
        0.5 * (bounds[4] + bounds[5]) };
      vtkCamera* camera = s.FacePanel->GetActiveCamera();
      camera->SetFocalPoint(centre);
      // The whole face in the panel, however its width compares with its height.
      const int* pixels = s.FacePanel->GetSize();
      const double aspect = pixels[1] > 0 ? static_cast<double>(pixels[0]) / pixels[1] : 1.0;
      const double extent = std::max(bounds[3] - bounds[2], (bounds[1] - bounds[0]) / aspect);
      camera->SetPosition(centre[0], centre[1], centre[2] - CameraDistanceInHeights * extent);
      camera->SetViewUp(0, -1, 0);
      camera->SetViewAngle(18);
      s.FacePanel->ResetCameraClippingRange();
    }
  }) != 0;
}

bool vtkManifoldInspector::Screenshot(const char* fileName)
{
  if (!this->Scene->Built && !this->Update())
  {
    return false;
  }
  return articulate::RunReportingErrors(this, this->ErrorMessage,
           [&] { articulate::figures::SaveWindow(this->GetRenderWindow(), fileName ? fileName : ""); }) != 0;
}

void vtkManifoldInspector::Start()
{
  if (!this->Scene->Built && !this->Update())
  {
    return;
  }
  vtkRenderWindow* window = this->GetRenderWindow();
  window->SetOffScreenRendering(0);
  window->SetWindowName("Articulate: the viseme manifold");
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkPointPicker> picker;
  interactor->SetPicker(picker);
  interactor->SetRenderWindow(window);
  interactor->Initialize();
  vtkNew<vtkCallbackCommand> click;
  click->SetClientData(this);
  click->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* self = static_cast<vtkManifoldInspector*>(client);
    auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
    int* position = interactor->GetEventPosition();
    // The nearest point to the click, in the scatter's screen coordinates.
    vtkRenderer* scatter = self->Scene->Scatter;
    double best = 1e300;
    int row = -1;
    for (Eigen::Index r = 0; r < self->Scene->Coordinates.rows(); ++r)
    {
      scatter->SetWorldPoint(self->Scene->Coordinates(r, 0), self->Scene->Coordinates(r, 1), self->Scene->Coordinates(r, 2), 1.0);
      scatter->WorldToDisplay();
      double* d = scatter->GetDisplayPoint();
      const double distance = std::pow(d[0] - position[0], 2) + std::pow(d[1] - position[1], 2);
      if (distance < best)
      {
        best = distance;
        row = static_cast<int>(r);
      }
    }
    if (row >= 0 && best < 400.0) // within 20 pixels
    {
      self->Pick(row);
      interactor->Render();
    }
  });
  interactor->AddObserver(vtkCommand::RightButtonPressEvent, click);
  interactor->AddObserver(vtkCommand::LeftButtonDoubleClickEvent, click);
  window->Render();
  interactor->Start();
}

void vtkManifoldInspector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ColumnPrefix: " << this->ColumnPrefix << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " " << this->Dimensions[2] << "\n";
  os << indent << "HighlightPhoneme: " << this->HighlightPhoneme << "\n";
}
