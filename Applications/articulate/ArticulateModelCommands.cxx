#include "ArticulateModelCommands.h"

#include "ArticulateProgress.h"

#include "vtkCorpusModel.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMPIController.h"
#include "vtkModelFigureWriter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
struct ModelOptions
{
  std::string Corpus;
  std::string Out;
  int Components = 50;
  std::string Region = "mouth";
  int TrainEvery = 1;
  std::string Method = "automatic";
  double MemoryLimit = -1.0; // MB; below 0: vtkCorpusModel's default
  bool Force = false;
  bool Mpi = false;
  int Jobs = 0;
  std::string CommandLine;
};

// MPI for the length of a command (Finalize however it ends).
struct MPISession
{
  vtkSmartPointer<vtkMPIController> Controller;
  int Rank = 0;
  explicit MPISession(bool wanted)
  {
    if (wanted)
    {
      this->Controller = vtkSmartPointer<vtkMPIController>::New();
      this->Controller->Initialize(nullptr, nullptr, 0);
      this->Rank = this->Controller->GetLocalProcessId();
    }
  }
  ~MPISession()
  {
    if (this->Controller)
    {
      this->Controller->Finalize();
    }
  }
};

double RunModel(const ModelOptions& o)
{
  const int method = vtkCorpusModel::GetMethodFromName(o.Method);
  if (method < 0)
  {
    throw CommandError("--method '" + o.Method + "' is not automatic, gram, randomized or streamed");
  }
  if (o.Region != "mouth" && o.Region != "face" && !Exists(o.Region))
  {
    throw CommandError("--region '" + o.Region + "' is not mouth, face or a .vtp with a Region point array");
  }
  MPISession mpi(o.Mpi);
  if (o.Jobs > 0)
  {
    vtkSMPTools::Initialize(o.Jobs); // the weighted PCA's products
  }
  vtkNew<vtkCorpusModel> model;
  model->SetCorpus(o.Corpus.c_str());
  model->SetOutputDirectory(o.Out.c_str());
  model->SetNumberOfComponents(o.Components);
  model->SetRegion(o.Region.c_str());
  model->SetTrainEvery(o.TrainEvery);
  model->SetMethod(method);
  if (o.MemoryLimit >= 0)
  {
    model->SetMemoryLimit(o.MemoryLimit);
  }
  model->SetForce(o.Force);
  model->SetCommandLine(o.CommandLine.c_str());
  model->SetController(mpi.Controller);
  ObserveErrors(model);
  ProgressReporter progress("model of " + o.Corpus);
  progress.Observe(model);
  const bool ok = model->Run();
  progress.Finish();
  if (!ok)
  {
    throw CommandError(model->GetErrorMessage());
  }
  if (mpi.Rank != 0)
  {
    return 0.0;
  }
  for (int i = 0; i < model->GetNumberOfLeftOutSequences(); ++i)
  {
    Say(std::string("[model] ") + model->GetLeftOutSequence(i) + ": every frame is flagged by the registration; left out");
  }
  const std::string out = model->GetWrittenDirectory();
  vtkFieldData* field = model->GetModel()->GetFieldData();
  vtkDataArray* variances = field->GetArray("Variances");
  const vtkIdType shown = std::min<vtkIdType>(10, variances->GetNumberOfTuples());
  double held = 0.0;
  for (vtkIdType k = 0; k < shown; ++k)
  {
    held += variances->GetTuple1(k);
  }
  Say("[model] " + std::to_string(o.Components) + " components from " + std::to_string(model->GetNumberOfTrainingFrames()) +
    " frames of " + std::to_string(model->GetNumberOfSequences()) + " sequences" +
    (o.Mpi ? " on " + std::to_string(mpi.Controller->GetNumberOfProcesses()) + " ranks" : std::string()) + " (" +
    std::to_string(model->GetNumberOfFlaggedFrames()) + " flagged frames left out; " +
    (std::string(model->GetUsedMethod()) == "gram" ? std::string("Gram") : model->GetUsedMethod()) + " SVD), region " + o.Region + ": " +
    std::to_string(model->GetNumberOfRegionVertices()) + " of " + std::to_string(model->GetModel()->GetNumberOfPoints()) +
    " vertices; the first " + std::to_string(shown) + " components hold " +
    std::to_string(static_cast<int>(std::round(100.0 * held / field->GetArray("TotalVariance")->GetTuple1(0)))) +
    " % of its variance");
  if (auto* names = vtkStringArray::SafeDownCast(field->GetAbstractArray("ExpressionNames")))
  {
    std::string list;
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
    {
      list += (i ? ", " : "") + names->GetValue(i) + " (peak at frame " +
        std::to_string(static_cast<int>(field->GetArray("ExpressionPeakFrames")->GetTuple1(i))) + ", " +
        Fixed(field->GetArray("ExpressionRMS")->GetTuple1(i), 2) + " mm RMS)";
    }
    if (!list.empty())
    {
      Say("[model] expression vectors: " + list);
    }
  }
  Say(model->GetNumberOfBlinks() > 0
      ? "[model] eyelid motion from " + std::to_string(model->GetNumberOfBlinks()) + " recorded blinks over " +
        std::to_string(model->GetNumberOfEyeVertices()) + " vertices of the eyes (thesis 12.2): synthesized faces blink and look around"
      : std::string("[model] no recorded blink (no frame flagged for closed eyes): synthesized faces keep their eyes still"));
  // The figures of thesis Figs 8.7-8.8, where VTK can open a window.
  const char* display = std::getenv("DISPLAY");
  if (display && *display)
  {
    vtkNew<vtkModelFigureWriter> figures;
    figures->SetInputData(model->GetModel());
    figures->SetDirectory(out.c_str());
    ObserveErrors(figures);
    if (!figures->Write())
    {
      throw CommandError(figures->GetErrorMessage());
    }
    Say("[model] figures: " + out + "/components.png (the mean and +-3 sigma along the first 4 components), " + out +
      "/variance.png");
  }
  else
  {
    Say("[model] no X display: the figures are not drawn (run under xvfb-run)");
  }
  Say("[model] " + std::to_string(model->GetNumberOfProjectedFrames()) + " frames projected to " + out +
    "/coefficients.tsv" + (model->GetHasLabels() ? " with their labels" : " (no labels.tsv: phonemes left empty)") +
    "; reconstruction RMS over the region " + Fixed(model->GetMeanResidual(), 4) + " mm");
  return model->GetMeanResidual();
}
} // namespace

double RunModelCorpus(const std::string& corpus, int components)
{
  ModelOptions o;
  o.Corpus = corpus;
  o.Components = components;
  o.CommandLine = "articulate demo";
  return RunModel(o);
}

void AddModelCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<ModelOptions>();
  auto* m = app.add_subcommand("model",
    "Learn the morphable model of articulation from a registered corpus (thesis 8.4): weighted PCA over the mouth, "
    "the model files and every frame projected into model/coefficients.tsv");
  m->add_option("corpus", o->Corpus, "Corpus folder (registered/<id>/frames.pvd, sequences/<id>/labels.tsv)")->required();
  m->add_option("-o,--out", o->Out, "Model folder (default: CORPUS/model)");
  m->add_option("--components", o->Components, "Components kept (thesis: 50)")->capture_default_str()->check(CLI::Range(1, 10000));
  m->add_option("--region", o->Region,
    "mouth (the lips and jaw, found from their motion), face (plain PCA) or a .vtp with per-vertex Region weights")
    ->capture_default_str();
  m->add_option("--train-every", o->TrainEvery, "Train on every n-th frame (thesis: 10)")->capture_default_str()->check(CLI::Range(1, 100000));
  vtkNew<vtkCorpusModel> defaults;
  m->add_option("--method", o->Method,
     "automatic, gram (exact), randomized, or streamed (randomized, the frames read again on every pass; memory "
     "independent of the corpus's length); automatic: gram up to " + std::to_string(vtkCorpusModel::GramLimit) +
       " training frames, then randomized, streamed beyond --memory")
    ->capture_default_str();
  m->add_option("--memory", o->MemoryLimit,
     "MB the training frames may take in memory before automatic or randomized streams them (default " +
       Fixed(defaults->GetMemoryLimit(), 0) + "; 0: no limit)")
    ->check(CLI::Range(0.0, 1e9));
  m->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
  m->add_option("--jobs", o->Jobs, "Threads of the weighted PCA's products (vtkSMPTools; default: every core)")
    ->check(CLI::Range(1, 256));
  m->add_flag("--mpi", o->Mpi, "Share the sequences among the ranks of mpirun (vtkMPIController); rank 0 writes the model");
  commands.push_back({ m, [o] {
    ModelOptions options = *o;
    options.CommandLine = "articulate model " + o->Corpus;
    RunModel(options);
  } });
}
} // namespace cli
} // namespace articulate
