#include "vtkCorpusAnalysis.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "ArticulateJSON.h"
#include "LocallyLinearEmbedding.h"
#include "vtkCoefficientTableReader.h"
#include "vtkDelimitedTableWriter.h"
#include "vtkDirectedGraph.h"
#include "vtkHomogeneousSubsampler.h"
#include "vtkLipTrajectories.h"
#include "vtkLLEEmbedding.h"
#include "vtkMorphableModelReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSubstitutionGraph.h"
#include "vtkSubstitutionGraphWriter.h"
#include "vtkTable.h"
#include "vtkVisemeGroupingComparison.h"
#include "vtkVisemeStarAnalysis.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <memory>
#include <stdexcept>

vtkStandardNewMacro(vtkCorpusAnalysis);

vtkCorpusAnalysis::vtkCorpusAnalysis() = default;
vtkCorpusAnalysis::~vtkCorpusAnalysis() = default;

vtkTable* vtkCorpusAnalysis::GetEmbedding()
{
  return this->Embedding;
}
vtkTable* vtkCorpusAnalysis::GetReductionCurve()
{
  return this->ReductionCurve;
}
vtkTable* vtkCorpusAnalysis::GetBranches()
{
  return this->BranchTable;
}
vtkTable* vtkCorpusAnalysis::GetVisemeTable()
{
  return this->VisemeTable;
}
vtkTable* vtkCorpusAnalysis::GetComparison()
{
  return this->Comparison;
}
vtkDirectedGraph* vtkCorpusAnalysis::GetSubstitutionGraph()
{
  return this->Graph;
}

namespace
{
/// An inner object's failure as the run's one error.
void Check(const char* message)
{
  if (message && *message)
  {
    throw std::runtime_error(message);
  }
}

template <typename Writer>
void WriteTable(vtkAlgorithmOutput* port, const std::string& file)
{
  vtkNew<Writer> writer;
  writer->SetInputConnection(port);
  writer->SetFileName(file.c_str());
  articulate::QuietMessages(writer);
  if (!writer->Write())
  {
    throw std::runtime_error(writer->GetErrorMessage());
  }
}

template <typename T>
vtkSmartPointer<T> Copy(T* data)
{
  auto copy = vtkSmartPointer<T>::New();
  copy->ShallowCopy(data);
  return copy;
}
} // namespace

bool vtkCorpusAnalysis::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->Corpus.empty())
    {
      throw std::runtime_error("vtkCorpusAnalysis: no Corpus");
    }
    const std::string modelFolder = this->ModelDirectory.empty() ? layout::ModelFolder(this->Corpus) : this->ModelDirectory;
    const std::string out = this->OutputDirectory.empty() ? layout::AnalysisFolder(this->Corpus) : this->OutputDirectory;
    const std::string modelFile = layout::ModelMesh(modelFolder);
    const std::string coefficientFile = layout::Coefficients(modelFolder);
    for (const std::string& file : { modelFile, coefficientFile })
    {
      if (!std::ifstream(file))
      {
        throw std::runtime_error(file + ": not found (make the model first: articulate model " + this->Corpus + ")");
      }
    }
    lle::Parameters parameters; // refused before any work
    parameters.Neighbors = this->NumberOfNeighbors;
    parameters.Dimensions = this->NumberOfDimensions;
    lle::CheckParameters(parameters);
    CheckReplaceableFolder(out, this->Force);
    CheckOutputAgainstInputs(out, { modelFolder, layout::Manifest(this->Corpus) });
    const CorpusLock lock(this->Corpus, "analyze"); // one run at a time writes into a corpus

    vtkNew<vtkMorphableModelReader> model;
    model->SetFileName(modelFile.c_str());
    QuietMessages(model);
    vtkNew<vtkCoefficientTableReader> coefficients;
    coefficients->SetFileName(coefficientFile.c_str());
    QuietMessages(coefficients);

    vtkNew<vtkLipTrajectories> lips;
    lips->SetInputConnection(coefficients->GetOutputPort());
    lips->SetModelConnection(model->GetOutputPort());
    lips->SetNumberOfVertices(this->NumberOfLipVertices);
    lips->SetNumberOfDimensions(this->LipDimensions);
    QuietMessages(lips);

    vtkNew<vtkHomogeneousSubsampler> subsampler;
    subsampler->SetInputConnection(lips->GetOutputPort());
    subsampler->SetInputColumnPrefix(names::LipPrefix);
    subsampler->SetThreshold(this->Threshold);
    QuietMessages(subsampler);
    ForwardProgress(this, subsampler, 0.0, 0.3);

    vtkNew<vtkLLEEmbedding> lle;
    lle->SetInputConnection(subsampler->GetOutputPort(0));
    lle->SetInputColumnPrefix(names::LipPrefix);
    lle->SetEmbeddedColumn(names::Retained);
    lle->SetNumberOfNeighbors(this->NumberOfNeighbors);
    lle->SetNumberOfDimensions(this->NumberOfDimensions);
    lle->SetRegularization(this->Regularization);
    QuietMessages(lle);
    ForwardProgress(this, lle, 0.3, 0.9);

    vtkNew<vtkVisemeStarAnalysis> star;
    star->SetInputConnection(lle->GetOutputPort());
    star->SetQuantization(this->Quantization);
    for (const vtkIdType tip : this->Tips)
    {
      star->AddTip(tip);
    }
    QuietMessages(star);
    star->Update();
    for (const char* message : { model->GetErrorMessage(), coefficients->GetErrorMessage(), lips->GetErrorMessage(),
           subsampler->GetErrorMessage(), lle->GetErrorMessage(), star->GetErrorMessage() })
    {
      Check(message);
    }

    vtkNew<vtkSubstitutionGraph> graph;
    graph->SetInputConnection(star->GetOutputPort(0));
    QuietMessages(graph);
    graph->Update();
    Check(graph->GetErrorMessage());
    vtkNew<vtkVisemeGroupingComparison> comparison;
    comparison->SetInputConnection(star->GetOutputPort(0));
    QuietMessages(comparison);
    comparison->Update();
    Check(comparison->GetErrorMessage());

    TemporaryFolder folder(out, "vtkCorpusAnalysis", this->Force);
    const std::string path = folder.GetPath();
    WriteTable<vtkDelimitedTableWriter>(star->GetOutputPort(2), layout::Embedding(path));
    WriteTable<vtkDelimitedTableWriter>(subsampler->GetOutputPort(1), layout::ReductionCurve(path));
    WriteTable<vtkDelimitedTableWriter>(star->GetOutputPort(1), layout::Branches(path));
    WriteTable<vtkDelimitedTableWriter>(star->GetOutputPort(0), layout::VisemeTable(path));
    WriteTable<vtkDelimitedTableWriter>(comparison->GetOutputPort(), layout::GroupingComparison(path));
    WriteTable<vtkSubstitutionGraphWriter>(graph->GetOutputPort(), layout::SubstitutionGraph(path, "dot"));
    WriteTable<vtkSubstitutionGraphWriter>(graph->GetOutputPort(), layout::SubstitutionGraph(path, "json"));

    json::Value summary;
    json::Value vertices = json::Value::array();
    for (int i = 0; i < lips->GetNumberOfUsedVertices(); ++i)
    {
      vertices.push_back(lips->GetUsedVertex(i));
    }
    json::Value eigenvalues = json::Value::array();
    for (int i = 0; i < lle->GetNumberOfEigenvalues(); ++i)
    {
      eigenvalues.push_back(lle->GetEigenvalue(i));
    }
    summary["lips"] = { { "vertices", vertices }, { "dimensions", this->LipDimensions },
      { "variance_share", lips->GetKeptVarianceShare() } };
    summary["subsampling"] = { { "threshold", subsampler->GetUsedThreshold() },
      { "automatic", this->Threshold < 0.0 }, { "frames", lips->GetOutput()->GetNumberOfRows() },
      { "retained", subsampler->GetNumberOfRetainedRows() } };
    summary["lle"] = { { "neighbors", this->NumberOfNeighbors }, { "dimensions", this->NumberOfDimensions },
      { "regularization", this->Regularization }, { "solver", lle->GetUsedSolver() }, { "eigenvalues", eigenvalues },
      { "neighbor_graph_components", lle->GetNeighborGraphComponents() },
      { "joining_edges", lle->GetNumberOfJoiningEdges() },
      { "closed_neighbor_classes", lle->GetNumberOfClosedNeighborClasses() },
      { "symmetric_neighborhoods", lle->GetSymmetricNeighborhoods() } };
    summary["star"] = { { "branches", star->GetNumberOfBranches() }, { "quantization", this->Quantization },
      { "tips_given", !this->Tips.empty() } };
    summary["provenance"] = { { "corpus", this->Corpus }, { "model", modelFolder }, { "command_line", this->CommandLine },
      { "toolkit", std::string("articulate ") + ARTICULATE_VERSION } };
    json::WriteFile(layout::AnalysisSummary(path), summary);
    folder.Commit();

    this->Embedding = Copy(star->GetOutput(2));
    this->ReductionCurve = Copy(subsampler->GetOutput(1));
    this->BranchTable = Copy(star->GetOutput(1));
    this->VisemeTable = Copy(star->GetOutput(0));
    this->Comparison = Copy(comparison->GetOutput());
    this->Graph = Copy(graph->GetOutput());
    this->Frames = lips->GetOutput()->GetNumberOfRows();
    this->RetainedFrames = subsampler->GetNumberOfRetainedRows();
    this->UsedThreshold = subsampler->GetUsedThreshold();
    this->LipVarianceShare = lips->GetKeptVarianceShare();
    this->Branches = star->GetNumberOfBranches();
    this->UsedSolver = lle->GetUsedSolver();
    this->NeighborGraphNote = lle->GetNeighborGraphNote();
    this->WrittenDirectory = out;
  }) != 0;
}

std::string vtkCorpusAnalysis::FormatVisemeTable(vtkTable* visemes, int columns)
{
  using namespace articulate;
  const auto phonemes = tables::TextColumn(visemes, names::Phoneme);
  const auto codes = tables::TextColumn(visemes, names::Code);
  std::map<std::string, std::string> byCode;
  for (std::size_t r = 0; r < codes.size(); ++r)
  {
    std::string& members = byCode[codes[r]];
    members += (members.empty() ? "" : ", ") + phonemes[r];
  }
  std::size_t widest = 0;
  for (const auto& entry : byCode)
  {
    widest = std::max(widest, entry.second.size());
  }
  std::ostringstream out;
  int column = 0;
  for (const auto& entry : byCode)
  {
    out << std::left << std::setw(static_cast<int>(std::min<std::size_t>(widest, 24)) + 2) << entry.second
        << std::setw(static_cast<int>(entry.first.size()) + 4) << entry.first;
    if (++column % std::max(1, columns) == 0)
    {
      out << "\n";
    }
  }
  if (column % std::max(1, columns) != 0)
  {
    out << "\n";
  }
  return out.str();
}

void vtkCorpusAnalysis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelDirectory: " << this->ModelDirectory << "\n";
  os << indent << "OutputDirectory: " << this->OutputDirectory << "\n";
  os << indent << "NumberOfLipVertices: " << this->NumberOfLipVertices << "\n";
  os << indent << "LipDimensions: " << this->LipDimensions << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "NumberOfDimensions: " << this->NumberOfDimensions << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "Quantization: " << this->Quantization << "\n";
  os << indent << "Force: " << this->Force << "\n";
}
