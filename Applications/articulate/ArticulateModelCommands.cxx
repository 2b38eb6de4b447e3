#include "ArticulateModelCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateCorpusLayout.h"
#include "ArticulateFrameLabels.h"
#include "RegistrationSummary.h"
#include "vtkArticulateArrayNames.h"
#include "vtkArticulateAtomicFile.h"
#include "vtkCoefficientTableWriter.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkExpressionVectors.h"
#include "vtkModelFigureWriter.h"
#include "vtkFieldData.h"
#include "vtkMPIController.h"
#include "vtkModelProjection.h"
#include "vtkMorphableModelWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRegisteredMeshReader.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkWeightedPCA.h"
#include "vtkXMLPolyDataReader.h"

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
  std::string Method;
  bool Force = false;
  bool Mpi = false;
  int Jobs = 0;
  std::string CommandLine;
};

// MPI for the length of a command (Finalize however it ends).
struct MPISession
{
  vtkSmartPointer<vtkMPIController> Controller;
  int Rank = 0, Ranks = 1;
  explicit MPISession(bool wanted)
  {
    if (wanted)
    {
      this->Controller = vtkSmartPointer<vtkMPIController>::New();
      this->Controller->Initialize(nullptr, nullptr, 0);
      this->Rank = this->Controller->GetLocalProcessId();
      this->Ranks = this->Controller->GetNumberOfProcesses();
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

// Each speech sequence's registered meshes, the registration's reference
// first (its first frame is the reference grid the model is drawn on); the
// registered expression sequences in `expressions`.
std::vector<std::string> SpeechSequences(
  const std::string& corpus, const RegistrationSummary& registration, std::vector<std::string>& expressions)
{
  vtkNew<vtkCorpusManifest> manifest;
  if (!manifest->Read(layout::Manifest(corpus)))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  std::vector<std::string> ids;
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    const std::string id = manifest->GetSequenceId(i);
    // Expressions are kept out of the articulation model; they become
    // expression vectors beside it (thesis 8.5).
    if (manifest->GetSequenceKind(i) == "expression")
    {
      if (registration.Find(id) && Exists(layout::RegisteredFrames(corpus, id)))
      {
        expressions.push_back(id);
      }
      continue;
    }
    if (!registration.Find(id) || !Exists(layout::RegisteredFrames(corpus, id)))
    {
      throw CommandError(layout::RegisteredFrames(corpus, id) + ": sequence " + id +
        " is not registered (articulate register " + corpus + " first)");
    }
    ids.insert(id == registration.ReferenceSequence ? ids.begin() : ids.end(), id);
  }
  if (ids.empty())
  {
    throw CommandError(corpus + ": no speech sequence to model");
  }
  return ids;
}

// `--region FILE`: a mesh of the reference grid (a model.vtp, say) whose
// point array `Region` holds the weights.
vtkSmartPointer<vtkDataArray> ReadRegionFile(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!Exists(file) || !reader->CanReadFile(file.c_str()))
  {
    throw CommandError("--region '" + file + "' is not mouth, face or a .vtp with a Region point array");
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkDataArray* region = reader->GetOutput()->GetPointData()->GetArray(names::Region);
  if (!region)
  {
    throw CommandError(file + ": no point array 'Region' (per-vertex weights of the model's region)");
  }
  return region;
}

// A reader's own message says best what went wrong in the filters after it.
void ThrowReaderErrors(const std::vector<vtkSmartPointer<vtkRegisteredMeshReader>>& readers)
{
  for (const auto& reader : readers)
  {
    if (*reader->GetErrorMessage())
    {
      throw CommandError(reader->GetErrorMessage());
    }
  }
}

struct ModelSummary
{
  double Residual = 0.0;
};

ModelSummary RunModel(const ModelOptions& o)
{
  MPISession mpi(o.Mpi);
  // The kernel's products run on vtkSMPTools threads: as many as asked.
  if (o.Jobs > 0)
  {
    vtkSMPTools::Initialize(o.Jobs);
  }
  const RegistrationSummary registration = ReadRegistrationSummary(layout::RegistrationSummary(o.Corpus));
  std::vector<std::string> expressionIds;
  const std::vector<std::string> ids = SpeechSequences(o.Corpus, registration, expressionIds);
  const std::string out = o.Out.empty() ? layout::ModelFolder(o.Corpus) : o.Out;
  CheckReplaceableFolder(out, o.Force);
  if (o.Method != "" && o.Method != "gram" && o.Method != "randomized")
  {
    throw CommandError("--method '" + o.Method + "' is not gram or randomized");
  }

  // The sequences, their labels where `articulate label` made them.
  std::vector<vtkSmartPointer<vtkRegisteredMeshReader>> readers;
  std::vector<vtkSmartPointer<vtkTable>> labels;
  std::vector<std::string> used; // the sequences with frames to use
  long frames = 0, flagged = 0;
  for (const std::string& id : ids)
  {
    auto reader = vtkSmartPointer<vtkRegisteredMeshReader>::New();
    reader->SetFileName(layout::RegisteredFrames(o.Corpus, id).c_str());
    ObserveErrors(reader);
    reader->UpdateInformation();
    if (*reader->GetErrorMessage())
    {
      throw CommandError(reader->GetErrorMessage());
    }
    frames += reader->GetNumberOfFrames();
    flagged += reader->GetNumberOfFlaggedFrames();
    if (reader->GetNumberOfFrames() == 0)
    {
      Say("[model] " + id + ": every one of its " + std::to_string(reader->GetNumberOfSequenceFrames()) +
        " frames is flagged by the registration; left out");
      continue;
    }
    used.push_back(id);
    readers.push_back(reader);
    if (Exists(layout::Labels(o.Corpus, id)))
    {
      labels.push_back(vtkSmartPointer<vtkTable>::New());
      ReadFrameLabels(layout::Labels(o.Corpus, id), labels.back());
    }
  }
  if (used.empty())
  {
    throw CommandError(o.Corpus + ": every frame of every sequence is flagged by the registration: no frame to model");
  }
  if (!labels.empty() && labels.size() != used.size())
  {
    throw CommandError(o.Corpus + ": some sequences have labels.tsv and others not (articulate label " + o.Corpus + ")");
  }

  // With --mpi, rank r trains on its share of the sequences (in order: the
  // model is the one process's); rank 0 then projects and writes.
  if (mpi.Ranks > static_cast<int>(used.size()))
  {
    throw CommandError(std::to_string(mpi.Ranks) + " ranks for " + std::to_string(used.size()) +
      " sequences: run at most one rank per sequence");
  }
  const std::size_t firstLocal = used.size() * static_cast<std::size_t>(mpi.Rank) / static_cast<std::size_t>(mpi.Ranks);
  const std::size_t endLocal = used.size() * static_cast<std::size_t>(mpi.Rank + 1) / static_cast<std::size_t>(mpi.Ranks);
  vtkNew<vtkWeightedPCA> pca;
  pca->SetController(mpi.Controller);
  for (std::size_t i = firstLocal; i < endLocal; ++i)
  {
    pca->AddInputConnection(readers[i]->GetOutputPort());
    if (!labels.empty())
    {
      pca->AddLabelsData(labels[i]);
    }
  }
  pca->SetNumberOfComponents(o.Components);
  pca->SetTrainEvery(o.TrainEvery);
  // The exact Gram path while its m x m matrix is small; the randomized SVD
  // beyond (BENCHMARKS.md: Model, where the two cross).
  const long training = frames / std::max(1, o.TrainEvery);
  const bool randomized = o.Method == "randomized" || (o.Method.empty() && training > 1000);
  pca->SetMethod(randomized ? vtkWeightedPCA::RANDOMIZED : vtkWeightedPCA::GRAM);
  if (o.Region == "face")
  {
    pca->SetRegionToFace();
  }
  else if (o.Region != "mouth")
  {
    pca->SetRegionToWeights();
    pca->SetRegionWeights(ReadRegionFile(o.Region));
  }
  ObserveErrors(pca);
  ProgressReporter progress("model of " + std::to_string(training) + " frames");
  progress.Observe(pca);
  pca->Update();
  progress.Finish();
  ThrowReaderErrors(readers);
  if (*pca->GetErrorMessage())
  {
    throw CommandError(o.Corpus + ": " + pca->GetErrorMessage());
  }
  if (mpi.Rank != 0)
  {
    return {};
  }

  // The expression sequences' vectors, stored with the model (thesis 8.5):
  // `expression-happiness` is the expression `happiness`.
  vtkNew<vtkExpressionVectors> expressions;
  expressions->SetModelConnection(pca->GetOutputPort());
  std::vector<vtkSmartPointer<vtkRegisteredMeshReader>> expressionReaders;
  for (const std::string& id : expressionIds)
  {
    auto reader = vtkSmartPointer<vtkRegisteredMeshReader>::New();
    reader->SetFileName(layout::RegisteredFrames(o.Corpus, id).c_str());
    ObserveErrors(reader);
    expressionReaders.push_back(reader);
    const std::string prefix = "expression-";
    const std::string name = id.compare(0, prefix.size(), prefix) == 0 ? id.substr(prefix.size()) : id;
    expressions->AddExpression(reader->GetOutputPort(), name.c_str());
  }
  ObserveErrors(expressions);
  expressions->Update();
  ThrowReaderErrors(expressionReaders);
  if (*expressions->GetErrorMessage())
  {
    throw CommandError(expressions->GetErrorMessage());
  }

  TemporaryFolder folder(out, "articulate model");
  vtkNew<vtkMorphableModelWriter> writer;
  writer->SetInputConnection(expressions->GetOutputPort());
  writer->SetFileName(layout::ModelMesh(folder.GetPath()).c_str());
  writer->SetRegionDescription(o.Region.c_str());
  writer->SetCorpus(o.Corpus.c_str());
  writer->SetCommandLine(o.CommandLine.c_str());
  writer->SetMethodDescription(randomized ? "randomized" : "gram");
  ObserveErrors(writer);
  if (!writer->Write())
  {
    throw CommandError(writer->GetErrorMessage());
  }

  // The whole corpus projected: the coefficient table.
  vtkNew<vtkModelProjection> projection;
  projection->SetModelConnection(pca->GetOutputPort());
  for (std::size_t i = 0; i < readers.size(); ++i)
  {
    projection->AddSequenceConnection(readers[i]->GetOutputPort());
    if (!labels.empty())
    {
      projection->AddLabelsData(labels[i]);
    }
  }
  ObserveErrors(projection);
  ProgressReporter projecting("projecting " + std::to_string(frames) + " frames");
  projecting.Observe(projection);
  projection->Update();
  projecting.Finish();
  ThrowReaderErrors(readers);
  if (*projection->GetErrorMessage())
  {
    throw CommandError(projection->GetErrorMessage());
  }
  vtkNew<vtkCoefficientTableWriter> table;
  table->SetInputConnection(projection->GetOutputPort());
  table->SetFileName(layout::Coefficients(folder.GetPath()).c_str());
  ObserveErrors(table);
  if (!table->Write())
  {
    throw CommandError(table->GetErrorMessage());
  }
  // The figures of thesis Figs 8.7-8.8 where VTK can open a window.
  bool drawn = false;
  if (const char* display = std::getenv("DISPLAY"))
  {
    if (*display)
    {
      vtkNew<vtkModelFigureWriter> figures;
      figures->SetInputConnection(pca->GetOutputPort());
      figures->SetDirectory(folder.GetPath().c_str());
      ObserveErrors(figures);
      if (!figures->Write())
      {
        throw CommandError(figures->GetErrorMessage());
      }
      drawn = true;
    }
  }
  folder.Commit();

  vtkDataArray* variances = pca->GetOutput()->GetFieldData()->GetArray("Variances");
  vtkDataArray* total = pca->GetOutput()->GetFieldData()->GetArray("TotalVariance");
  vtkDataArray* region = pca->GetOutput()->GetPointData()->GetArray(names::Region);
  const vtkIdType shown = std::min<vtkIdType>(10, variances->GetNumberOfTuples());
  double first = 0.0;
  long inRegion = 0;
  for (vtkIdType k = 0; k < shown; ++k)
  {
    first += variances->GetTuple1(k);
  }
  for (vtkIdType v = 0; v < region->GetNumberOfTuples(); ++v)
  {
    inRegion += region->GetTuple1(v) > 0;
  }
  Say("[model] " + std::to_string(o.Components) + " components from " + std::to_string(pca->GetNumberOfTrainingFrames()) +
    " frames of " + std::to_string(used.size()) + " sequences" +
    (mpi.Ranks > 1 ? " on " + std::to_string(mpi.Ranks) + " ranks" : std::string()) + " (" + std::to_string(flagged) +
    " flagged frames left out; " +
    (randomized ? "randomized" : "Gram") + " SVD), region " + o.Region + ": " + std::to_string(inRegion) + " of " +
    std::to_string(region->GetNumberOfTuples()) + " vertices; the first " + std::to_string(shown) + " components hold " +
    std::to_string(static_cast<int>(std::round(100.0 * first / total->GetTuple1(0)))) + " % of its variance");
  if (!expressionIds.empty())
  {
    vtkFieldData* field = expressions->GetOutput()->GetFieldData();
    auto* names = vtkStringArray::SafeDownCast(field->GetAbstractArray("ExpressionNames"));
    std::string list;
    for (vtkIdType i = 0; names && i < names->GetNumberOfValues(); ++i)
    {
      list += (i ? ", " : "") + names->GetValue(i) + " (peak at frame " +
        std::to_string(static_cast<int>(field->GetArray("ExpressionPeakFrames")->GetTuple1(i))) + ", " +
        std::to_string(field->GetArray("ExpressionRMS")->GetTuple1(i)).substr(0, 4) + " mm RMS)";
    }
    Say("[model] expression vectors: " + list);
  }
  Say(drawn ? "[model] figures: " + out + "/components.png (the mean and +-3 sigma along the first 4 components), " + out +
        "/variance.png"
             : std::string("[model] no X display: the figures are not drawn (run under xvfb-run)"));
  Say("[model] " + std::to_string(frames) + " frames projected to " + layout::Coefficients(out) +
    (labels.empty() ? " (no labels.tsv: phonemes left empty)" : " with their labels") +
    "; reconstruction RMS over the region " + std::to_string(projection->GetMeanResidual()).substr(0, 6) + " mm");
  return { projection->GetMeanResidual() };
}
} // namespace

double RunModelCorpus(const std::string& corpus, int components)
{
  ModelOptions o;
  o.Corpus = corpus;
  o.Components = components;
  o.CommandLine = "articulate demo";
  return RunModel(o).Residual;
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
  m->add_option("--method", o->Method, "gram (exact) or randomized SVD (default: gram up to 1000 training frames)");
  m->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
  m->add_option("--jobs", o->Jobs, "Threads of the weighted PCA's products (vtkSMPTools; default: every core)")
    ->check(CLI::Range(1, 256));
  m->add_flag("--mpi", o->Mpi, "Share the sequences among the ranks of mpirun (vtkMPIController); rank 0 writes the model");
  commands.push_back({ m, [o, m] {
    ModelOptions options = *o;
    options.CommandLine = "articulate model " + o->Corpus;
    RunModel(options);
  } });
}
} // namespace cli
} // namespace articulate
