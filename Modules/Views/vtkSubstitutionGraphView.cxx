#include "vtkSubstitutionGraphView.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateFigureFiles.h"
#include "vtkAbstractArray.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCircularLayoutStrategy.h"
#include "vtkDataSetAttributes.h"
#include "vtkDirectedGraph.h"
#include "vtkGraphLayoutView.h"
#include "vtkMutableDirectedGraph.h"
#include "vtkObjectFactory.h"
#include "vtkRenderedGraphRepresentation.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkStringArray.h"
#include "vtkTextProperty.h"
#include "vtkViewTheme.h"

#include <algorithm>
#include <sstream>
#include <numeric>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkSubstitutionGraphView);

namespace
{
// Phonemes per label line: a long cluster (PIT) wraps.
constexpr int PhonemesPerLine = 6;
// The graph's arrays.
constexpr const char* CostArray = "Cost";
constexpr const char* PhonemesArray = "Phonemes";
constexpr const char* LabelArray = "Label";
constexpr const char* CostLabelArray = "CostLabel";
} // namespace

struct vtkSubstitutionGraphView::Internals
{
  vtkSmartPointer<vtkAlgorithmOutput> Port;
  vtkNew<vtkGraphLayoutView> View;
  vtkNew<vtkDirectedGraph> Graph;
  bool Built = false;
};

vtkSubstitutionGraphView::vtkSubstitutionGraphView()
  : Scene(new Internals)
{
}

vtkSubstitutionGraphView::~vtkSubstitutionGraphView() = default;

void vtkSubstitutionGraphView::SetGraphConnection(vtkAlgorithmOutput* port)
{
  this->Scene->Port = port;
  this->Scene->Built = false;
  this->Modified();
}

vtkRenderWindow* vtkSubstitutionGraphView::GetRenderWindow()
{
  return this->Scene->View->GetRenderWindow();
}

bool vtkSubstitutionGraphView::Update()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    Internals& s = *this->Scene;
    if (!s.Port)
    {
      throw std::runtime_error("vtkSubstitutionGraphView: no graph (SetGraphConnection)");
    }
    s.Port->GetProducer()->Update(s.Port->GetIndex());
    auto* graph = vtkDirectedGraph::SafeDownCast(s.Port->GetProducer()->GetOutputDataObject(s.Port->GetIndex()));
    if (!graph || graph->GetNumberOfVertices() == 0)
    {
      throw std::runtime_error("vtkSubstitutionGraphView: the input is not a substitution graph (no vertices)");
    }
    vtkAbstractArray* codes = graph->GetVertexData()->GetAbstractArray(names::Code);
    vtkAbstractArray* phonemes = graph->GetVertexData()->GetAbstractArray(PhonemesArray);
    vtkAbstractArray* costs = graph->GetEdgeData()->GetAbstractArray(CostArray);
    if (!codes || !phonemes || !costs)
    {
      throw std::runtime_error("vtkSubstitutionGraphView: the graph has no Code, Phonemes or Cost array");
    }
    // The vertices in the order of their codes, on the circle: the same drawing every time.
    std::vector<vtkIdType> order(static_cast<std::size_t>(graph->GetNumberOfVertices()));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) {
      return codes->GetVariantValue(a).ToString() < codes->GetVariantValue(b).ToString();
    });
    vtkNew<vtkStringArray> labels;
    labels->SetName(LabelArray);
    labels->SetNumberOfValues(graph->GetNumberOfVertices());
    for (vtkIdType v = 0; v < graph->GetNumberOfVertices(); ++v)
    {
      std::string text = codes->GetVariantValue(v).ToString();
      std::istringstream words(phonemes->GetVariantValue(v).ToString());
      int count = 0;
      for (std::string word; words >> word; ++count)
      {
        text += (count % PhonemesPerLine == 0 ? "\n" : " ") + word;
      }
      labels->SetValue(v, text);
    }
    vtkNew<vtkStringArray> costLabels;
    costLabels->SetName(CostLabelArray);
    costLabels->SetNumberOfValues(graph->GetNumberOfEdges());
    for (vtkIdType e = 0; e < graph->GetNumberOfEdges(); ++e)
    {
      costLabels->SetValue(e, costs->GetVariantValue(e).ToString());
    }
    // vtkCircularLayoutStrategy places the vertices in id order: give it ids in code order.
    vtkNew<vtkMutableDirectedGraph> ordered;
    std::vector<vtkIdType> place(order.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      place[static_cast<std::size_t>(order[i])] = ordered->AddVertex();
    }
    for (vtkIdType e = 0; e < graph->GetNumberOfEdges(); ++e)
    {
      ordered->AddEdge(place[static_cast<std::size_t>(graph->GetSourceVertex(e))],
        place[static_cast<std::size_t>(graph->GetTargetVertex(e))]);
    }
    vtkNew<vtkStringArray> orderedLabels;
    orderedLabels->SetName(LabelArray);
    orderedLabels->SetNumberOfValues(ordered->GetNumberOfVertices());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      orderedLabels->SetValue(place[i], labels->GetValue(static_cast<vtkIdType>(i)));
    }
    ordered->GetVertexData()->AddArray(orderedLabels);
    ordered->GetEdgeData()->AddArray(costLabels);
    if (!s.Graph->CheckedShallowCopy(ordered))
    {
      throw std::runtime_error("vtkSubstitutionGraphView: the substitution graph is not a directed graph");
    }

    vtkGraphLayoutView* view = s.View;
    vtkRenderWindow* window = view->GetRenderWindow();
    if (!s.Built)
    {
      window->SetOffScreenRendering(1);
    }
    window->SetSize(this->Size[0], this->Size[1]);
    view->RemoveAllRepresentations();
    view->AddRepresentationFromInput(s.Graph);
    vtkNew<vtkCircularLayoutStrategy> circle;
    view->SetLayoutStrategy(circle);
    view->SetVertexLabelArrayName(LabelArray);
    view->VertexLabelVisibilityOn();
    view->SetEdgeLabelArrayName(CostLabelArray);
    view->EdgeLabelVisibilityOn();
    view->SetVertexLabelFontSize(14);
    view->SetEdgeLabelFontSize(12);
    vtkNew<vtkViewTheme> theme;
    theme->SetBackgroundColor(0.12, 0.12, 0.14);
    theme->SetBackgroundColor2(0.12, 0.12, 0.14);
    theme->SetPointSize(12);
    theme->SetLineWidth(2);
    theme->SetPointColor(0.95, 0.6, 0.2);
    theme->SetCellColor(0.6, 0.7, 0.9);
    theme->SetCellOpacity(0.9);
    theme->GetPointTextProperty()->SetColor(0.95, 0.95, 0.95);
    theme->GetCellTextProperty()->SetColor(0.7, 0.8, 1.0);
    view->ApplyViewTheme(theme);
    view->ResetCamera();
    s.Built = true;
  }) != 0;
}

bool vtkSubstitutionGraphView::Screenshot(const char* fileName)
{
  if (!this->Scene->Built && !this->Update())
  {
    return false;
  }
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    this->Scene->View->Render();
    articulate::figures::SaveWindow(this->GetRenderWindow(), fileName ? fileName : "");
  }) != 0;
}

void vtkSubstitutionGraphView::Start()
{
  if (!this->Scene->Built && !this->Update())
  {
    return;
  }
  vtkRenderWindow* window = this->GetRenderWindow();
  window->SetOffScreenRendering(0);
  window->SetWindowName("Articulate: the substitution graph");
  this->Scene->View->ResetCamera();
  this->Scene->View->Render();
  this->Scene->View->GetInteractor()->Start();
}

void vtkSubstitutionGraphView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
}
