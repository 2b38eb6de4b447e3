#include "ArticulateViewCommands.h"

#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "vtkAlgorithmOutput.h"
#include "vtkAnimationSource.h"
#include "vtkCoefficientCurvesView.h"
#include "vtkCoefficientTableReader.h"
#include "vtkDelimitedTableReader.h"
#include "vtkManifoldInspector.h"
#include "vtkMeshInspector.h"
#include "vtkMorphableModelReader.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkSubstitutionGraph.h"
#include "vtkSubstitutionGraphView.h"
#include "vtkTable.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
struct ViewOptions
{
  std::string Source;
  std::string Compare;
  std::string Model;
  std::string Sequence;
  std::string Screenshot;
  std::string Size = "960x640";
  std::string Dimensions = "1,2,3";
  std::string Highlight;
  bool Graph = false;
  bool Chart = false;
  int Component = 1;
  double Time = 0.0;
};

vtkSmartPointer<vtkAnimationSource> Resolved(const std::string& source, const std::string& model, const std::string& sequence)
{
  auto resolved = vtkSmartPointer<vtkAnimationSource>::New();
  resolved->SetSource(source.c_str());
  resolved->SetModelDirectory(model.c_str());
  resolved->SetSequence(sequence.c_str());
  ObserveErrors(resolved);
  if (!resolved->Resolve())
  {
    throw CommandError(resolved->GetErrorMessage());
  }
  return resolved;
}

void RunView(ViewOptions o)
{
  int width = 0, height = 0;
  ParseSize(o.Size, width, height);
  if (o.Screenshot.empty() && !std::getenv("DISPLAY"))
  {
    throw CommandError("no X display to open the window on (run it under xvfb-run with --screenshot F.png)");
  }
  if (o.Graph)
  {
    // An analysis folder's substitution graph, from its viseme table.
    if (!Exists(layout::VisemeTable(o.Source)))
    {
      throw CommandError(o.Source + ": no " + layout::VisemeTable(o.Source) + " (an analysis folder: articulate analyze)");
    }
    vtkNew<vtkDelimitedTableReader> visemes;
    visemes->SetFileName(layout::VisemeTable(o.Source).c_str());
    visemes->AddTextColumn(names::Code);
    visemes->AddTextColumn(names::Phoneme);
    vtkNew<vtkSubstitutionGraph> graph;
    graph->SetInputConnection(visemes->GetOutputPort());
    vtkNew<vtkSubstitutionGraphView> view;
    view->SetGraphConnection(graph->GetOutputPort());
    view->SetSize(width, height);
    ObserveErrors(view);
    const bool ok = o.Screenshot.empty() ? view->Update() : view->Screenshot(o.Screenshot.c_str());
    if (!ok)
    {
      throw CommandError(*visemes->GetErrorMessage() ? visemes->GetErrorMessage() : view->GetErrorMessage());
    }
    if (!o.Screenshot.empty())
    {
      Say("[view] the substitution graph of " + o.Source + " to " + o.Screenshot);
      return;
    }
    view->Start();
    return;
  }
  if (Exists(layout::Embedding(o.Source)))
  {
    // An analysis folder: the viseme manifold.
    int dims[3] = { 0, 0, 0 };
    char comma1 = 0, comma2 = 0;
    std::istringstream in(o.Dimensions);
    if (!(in >> dims[0] >> comma1 >> dims[1] >> comma2 >> dims[2]) || comma1 != ',' || comma2 != ',')
    {
      throw CommandError("--dims '" + o.Dimensions + "' is not three numbers I,J,K");
    }
    const std::string model = o.Model.empty() ? layout::ModelFolder(ParentFolder(o.Source)) : o.Model;
    vtkNew<vtkDelimitedTableReader> embedding;
    embedding->SetFileName(layout::Embedding(o.Source).c_str());
    ObserveErrors(embedding);
    embedding->Update();
    if (*embedding->GetErrorMessage())
    {
      throw CommandError(embedding->GetErrorMessage());
    }
    vtkNew<vtkManifoldInspector> view;
    view->SetEmbedding(embedding->GetOutput());
    vtkNew<vtkMorphableModelReader> modelReader;
    vtkNew<vtkCoefficientTableReader> coefficients;
    if (Exists(layout::ModelMesh(model)) && Exists(layout::Coefficients(model)))
    {
      modelReader->SetFileName(layout::ModelMesh(model).c_str());
      coefficients->SetFileName(layout::Coefficients(model).c_str());
      view->SetModelConnection(modelReader->GetOutputPort());
      view->SetCoefficientsConnection(coefficients->GetOutputPort());
    }
    view->SetDimensions(dims);
    view->SetHighlightPhoneme(o.Highlight.c_str());
    view->SetSize(width, height);
    ObserveErrors(view);
    if (!view->Update())
    {
      throw CommandError(view->GetErrorMessage());
    }
    if (!o.Screenshot.empty())
    {
      if (!view->Screenshot(o.Screenshot.c_str()))
      {
        throw CommandError(view->GetErrorMessage());
      }
      Say("[view] the manifold of " + o.Source + " to " + o.Screenshot);
      return;
    }
    view->Start();
    return;
  }

  // An animation, a registered sequence, a corpus or a model: the mesh inspector.
  vtkSmartPointer<vtkAnimationSource> played = Resolved(o.Source, o.Model, o.Sequence);
  const std::string source = played->GetPlayedFolder();
  vtkSmartPointer<vtkAnimationSource> compared;
  if (o.Chart)
  {
    // One coefficient of each over time (thesis Fig. 13.1).
    vtkNew<vtkCoefficientCurvesView> chart;
    auto add = [&chart](vtkAnimationSource* s, const std::string& name) {
      s->GetCoefficientsPort()->GetProducer()->Update();
      chart->AddTrajectory(vtkTable::SafeDownCast(s->GetCoefficientsPort()->GetProducer()->GetOutputDataObject(0)),
        s->GetSequenceId(), name.c_str());
    };
    add(played, source);
    if (!o.Compare.empty())
    {
      compared = Resolved(o.Compare, o.Model, o.Sequence);
      add(compared, compared->GetPlayedFolder());
    }
    chart->SetComponent(o.Component);
    chart->SetSize(width, height);
    ObserveErrors(chart);
    const bool ok = o.Screenshot.empty() ? chart->Update() : chart->Screenshot(o.Screenshot.c_str());
    if (!ok)
    {
      throw CommandError(chart->GetErrorMessage());
    }
    if (!o.Screenshot.empty())
    {
      Say("[view] a" + std::to_string(o.Component) + " of " + source + (o.Compare.empty() ? "" : " and " + o.Compare) +
        " to " + o.Screenshot);
      return;
    }
    chart->Start();
    return;
  }
  vtkNew<vtkMeshInspector> view;
  view->SetMeshConnection(played->GetFacesPort());
  view->SetTitle(source.c_str());
  if (!o.Compare.empty())
  {
    compared = Resolved(o.Compare, o.Model, o.Sequence);
    view->SetComparisonConnection(compared->GetFacesPort());
    view->SetComparisonTitle(compared->GetPlayedFolder());
  }
  if (played->GetSegments())
  {
    view->SetSegments(played->GetSegments());
  }
  if (*played->GetAudioFile())
  {
    view->SetAudioFile(played->GetAudioFile());
    view->SetAudioOffset(played->GetAudioOffset());
  }
  view->SetSize(width, height);
  ObserveErrors(view);
  if (!view->SetTime(o.Time))
  {
    throw CommandError(view->GetErrorMessage());
  }
  if (!o.Screenshot.empty())
  {
    if (!view->Screenshot(o.Screenshot.c_str()))
    {
      throw CommandError(view->GetErrorMessage());
    }
    Say("[view] " + std::string(played->GetSourceKind()) + " " + source + " at " + Fixed(view->GetTime(), 2) + " of " +
      Fixed(view->GetDuration(), 2) + " s to " + o.Screenshot);
    return;
  }
  view->Start();
}
} // namespace

void AddViewCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<ViewOptions>();
  auto* v = app.add_subcommand("view",
    "The inspection window that fits: an animation, a registered sequence, a corpus or a model (the faces over the "
    "audio and phonemes, thesis Fig. 8.9) or an analysis folder (the viseme manifold, Fig. 10.6)");
  v->add_option("source", o->Source, "Animation folder, CORPUS/registered/<id>, CORPUS, CORPUS/model or CORPUS/analysis")
    ->required();
  v->add_option("--compare", o->Compare, "A second animation or sequence shown beside the first");
  v->add_option("--model", o->Model, "Model folder (default: beside the animation, CORPUS/model)");
  v->add_option("--sequence", o->Sequence, "The sequence of a corpus or model to play (default: the first)");
  v->add_option("--screenshot", o->Screenshot, "Write the window to a PNG instead of opening it (scripts, tests)");
  v->add_option("--time", o->Time, "The time shown first (s)")->capture_default_str()->check(FiniteNumber(0.0));
  v->add_option("--size", o->Size, "Window size WIDTHxHEIGHT")->capture_default_str();
  v->add_option("--dims", o->Dimensions, "The manifold's three LLE dimensions I,J,K (1-based)")->capture_default_str();
  v->add_option("--highlight", o->Highlight, "The manifold: this phoneme in colour, the others grey");
  v->add_flag("--chart", o->Chart, "One coefficient over time (with --compare: of both; thesis Fig. 13.1) instead of the faces");
  v->add_option("--component", o->Component, "The coefficient of --chart (1-based)")->capture_default_str()->check(CLI::Range(1, 1000));
  v->add_flag("--graph", o->Graph, "An analysis folder's substitution graph (thesis Fig. 10.10) instead of its manifold");
  commands.push_back({ v, [o] { RunView(*o); } });
}
} // namespace cli
} // namespace articulate
