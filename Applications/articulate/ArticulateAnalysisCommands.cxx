#include "ArticulateAnalysisCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateAtomicFile.h"
#include "vtkAnalysisFigureWriter.h"
#include "vtkCorpusAnalysis.h"
#include "vtkDelimitedTableReader.h"
#include "vtkDelimitedTableWriter.h"
#include "vtkDirectedGraph.h"
#include "vtkLLEEmbedding.h"
#include "vtkNew.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
struct AnalyzeOptions
{
  std::string Corpus;
  std::string Out;
  std::string Model;
  int Neighbors = 6;
  int Dimensions = 6;
  double Regularization = 1e-3;
  std::string Threshold = "auto";
  int Quantization = 6;
  std::vector<long long> Tips;
  int LipVertices = 9;
  int LipDimensions = 8;
  std::vector<int> FigureDimensions{ 1, 2, 3 };
  bool Force = false;
  std::string CommandLine;
};

double ParseThreshold(const std::string& text)
{
  if (text == "auto")
  {
    return -1.0;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value < 0.0)
  {
    throw CommandError("--threshold '" + text + "' is not auto or a number >= 0");
  }
  return value;
}

void RunAnalyze(const AnalyzeOptions& o)
{
  vtkNew<vtkCorpusAnalysis> analysis;
  analysis->SetCorpus(o.Corpus.c_str());
  analysis->SetOutputDirectory(o.Out.c_str());
  analysis->SetModelDirectory(o.Model.c_str());
  analysis->SetNumberOfNeighbors(o.Neighbors);
  analysis->SetNumberOfDimensions(o.Dimensions);
  analysis->SetRegularization(o.Regularization);
  analysis->SetThreshold(ParseThreshold(o.Threshold));
  analysis->SetQuantization(o.Quantization);
  analysis->SetNumberOfLipVertices(o.LipVertices);
  analysis->SetLipDimensions(o.LipDimensions);
  for (const long long tip : o.Tips)
  {
    analysis->AddTip(static_cast<vtkIdType>(tip));
  }
  analysis->SetForce(o.Force);
  analysis->SetCommandLine(o.CommandLine.c_str());
  ObserveErrors(analysis);
  ProgressReporter progress("analysis of " + o.Corpus);
  progress.Observe(analysis);
  const bool ok = analysis->Run();
  progress.Finish();
  if (!ok)
  {
    throw CommandError(analysis->GetErrorMessage());
  }
  const std::string out = analysis->GetWrittenDirectory();
  Say("[analyze] " + std::to_string(analysis->GetNumberOfFrames()) + " frames of speech, " +
    std::to_string(o.LipVertices) + " lip vertices denoised to " + std::to_string(o.LipDimensions) + " dimensions (" +
    Fixed(100.0 * analysis->GetLipVarianceShare(), 1) + " % of their variance); " +
    std::to_string(analysis->GetNumberOfRetainedFrames()) + " kept by the homogeneous subsampling at k = " +
    Fixed(analysis->GetUsedThreshold(), 4) + (o.Threshold == "auto" ? " (the reduction curve's knee)" : "") +
    "; LLE with " + std::to_string(o.Neighbors) + " neighbours in " + std::to_string(o.Dimensions) + " dimensions (" +
    analysis->GetUsedSolver() + " eigensolver)");
  if (*analysis->GetNeighborGraphNote())
  {
    Say(std::string("[analyze] LLE: ") + analysis->GetNeighborGraphNote());
  }
  vtkTable* branches = analysis->GetBranches();
  std::string tips;
  for (vtkIdType b = 0; b < branches->GetNumberOfRows(); ++b)
  {
    tips += (b ? ", " : "") + branches->GetValueByName(b, "TipPhoneme").ToString() + " (row " +
      branches->GetValueByName(b, "TipRow").ToString() + ")";
  }
  Say("[analyze] a star of " + std::to_string(analysis->GetNumberOfBranches()) + " branches, tips: " + tips);
  Say("[analyze] viseme codes (thesis Table 10.1, Q = " + std::to_string(o.Quantization) + "):");
  std::istringstream table(vtkCorpusAnalysis::FormatVisemeTable(analysis->GetVisemeTable()));
  for (std::string line; std::getline(table, line);)
  {
    Say("  " + line);
  }
  vtkTable* comparison = analysis->GetComparison();
  int matches = 0, compared = 0;
  for (vtkIdType r = 0; r < comparison->GetNumberOfRows(); ++r)
  {
    if (comparison->GetValueByName(r, "LargestDistance").ToInt() >= 0)
    {
      ++compared;
      matches += comparison->GetValueByName(r, "Matches").ToInt();
    }
  }
  Say("[analyze] the literature's consonant groups (Table 12.1): " + std::to_string(matches) + " of " +
    std::to_string(compared) + " groups with samples have codes within 1 of each other (" + out + "/comparison.tsv)");
  // The figures of thesis Figs 10.4, 10.5 and 10.8, where VTK can open a window.
  const char* display = std::getenv("DISPLAY");
  if (display && *display)
  {
    vtkNew<vtkAnalysisFigureWriter> figures;
    figures->SetInputData(analysis->GetEmbedding());
    figures->SetInputData(1, analysis->GetReductionCurve());
    figures->SetThreshold(analysis->GetUsedThreshold());
    figures->SetDimensions(o.FigureDimensions[0], o.FigureDimensions[1], o.FigureDimensions[2]);
    figures->SetDirectory(out.c_str());
    ObserveErrors(figures);
    if (!figures->Write())
    {
      throw CommandError(figures->GetErrorMessage());
    }
    Say("[analyze] figures: " + out + "/reduction.png (Fig. 10.4), " + out + "/embedding.png (LLE " +
      std::to_string(o.FigureDimensions[0]) + ", " + std::to_string(o.FigureDimensions[1]) + ", " +
      std::to_string(o.FigureDimensions[2]) + ", visemes coloured), " +
      out + "/branches.png (Fig. 10.8)");
  }
  else
  {
    Say("[analyze] no X display: the figures are not drawn (run under xvfb-run)");
  }
  Say("[analyze] substitution graph: " + std::to_string(analysis->GetSubstitutionGraph()->GetNumberOfVertices()) +
    " codes, " + std::to_string(analysis->GetSubstitutionGraph()->GetNumberOfEdges()) + " substitutions (" + out +
    "/substitution.dot, .json); written to " + out);
}

struct LLEOptions
{
  std::string Input;
  std::string Output;
  int Neighbors = 6;
  int Dimensions = 2;
  double Regularization = 1e-3;
  std::string Solver = "auto";
  std::string Neighborhoods = "auto";
};

void RunLLE(const LLEOptions& o)
{
  if (o.Solver != "auto" && o.Solver != "dense" && o.Solver != "shift-invert")
  {
    throw CommandError("--solver '" + o.Solver + "' is not auto, dense or shift-invert");
  }
  if (o.Neighborhoods != "auto" && o.Neighborhoods != "nearest" && o.Neighborhoods != "symmetric")
  {
    throw CommandError("--neighborhoods '" + o.Neighborhoods + "' is not auto, nearest or symmetric");
  }
  CheckOutputAgainstInputs(o.Output, { o.Input });
  vtkNew<vtkDelimitedTableReader> reader;
  reader->SetFileName(o.Input.c_str());
  reader->NumericOnlyOn();
  ObserveErrors(reader);
  vtkNew<vtkLLEEmbedding> lle;
  lle->SetInputConnection(reader->GetOutputPort());
  lle->SetNumberOfNeighbors(o.Neighbors);
  lle->SetNumberOfDimensions(o.Dimensions);
  lle->SetRegularization(o.Regularization);
  lle->SetEigenSolver(o.Solver == "dense" ? vtkLLEEmbedding::DENSE
      : o.Solver == "shift-invert"        ? vtkLLEEmbedding::SHIFT_INVERT
                                          : vtkLLEEmbedding::AUTOMATIC);
  lle->SetNeighborhood(o.Neighborhoods == "nearest" ? vtkLLEEmbedding::NEAREST_NEIGHBORHOODS
      : o.Neighborhoods == "symmetric"             ? vtkLLEEmbedding::SYMMETRIC_NEIGHBORHOODS
                                                   : vtkLLEEmbedding::AUTOMATIC_NEIGHBORHOODS);
  lle->AppendInputOff();
  ObserveErrors(lle);
  ProgressReporter progress("LLE of " + o.Input);
  progress.Observe(lle);
  lle->Update();
  progress.Finish();
  if (*reader->GetErrorMessage())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  if (*lle->GetErrorMessage())
  {
    throw CommandError(lle->GetErrorMessage());
  }
  vtkNew<vtkDelimitedTableWriter> writer;
  writer->SetInputConnection(lle->GetOutputPort());
  writer->SetFileName(o.Output.c_str());
  ObserveErrors(writer);
  if (!writer->Write())
  {
    throw CommandError(writer->GetErrorMessage());
  }
  std::string eigenvalues;
  for (int i = 0; i < lle->GetNumberOfEigenvalues(); ++i)
  {
    char text[32];
    std::snprintf(text, sizeof(text), "%s%.3g", i ? " " : "", lle->GetEigenvalue(i));
    eigenvalues += text;
  }
  Say("[lle] " + std::to_string(lle->GetNumberOfEmbeddedRows()) + " points, " + std::to_string(o.Neighbors) +
    " neighbours, " + std::to_string(o.Dimensions) + " dimensions (" + lle->GetUsedSolver() + "), eigenvalues " +
    eigenvalues + "; written to " + o.Output);
  if (*lle->GetNeighborGraphNote())
  {
    Say(std::string("[lle] warning: ") + lle->GetNeighborGraphNote());
  }
}
} // namespace

void RunAnalyzeCorpus(const std::string& corpus)
{
  AnalyzeOptions o;
  o.Corpus = corpus;
  o.CommandLine = "articulate demo";
  RunAnalyze(o);
}

void AddAnalysisCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<AnalyzeOptions>();
  auto* a = app.add_subcommand("analyze",
    "The nonlinear analysis of visemes (thesis chapter 10): lip trajectories, homogeneous subsampling, LLE, the "
    "star's branches, every phoneme's viseme code and the substitution graph, in CORPUS/analysis");
  a->add_option("corpus", o->Corpus, "Corpus folder with a model (articulate model)")->required();
  a->add_option("-o,--out", o->Out, "Analysis folder (default: CORPUS/analysis)");
  a->add_option("--model", o->Model, "Model folder (default: CORPUS/model)");
  a->add_option("--neighbors", o->Neighbors, "LLE neighbours k (thesis: 6)")->capture_default_str()->check(CLI::Range(1, 1000));
  a->add_option("--dims", o->Dimensions, "LLE dimensions d, at most k (thesis: 6)")->capture_default_str()->check(CLI::Range(1, 1000));
  a->add_option("--reg", o->Regularization, "LLE regularization, relative to the local Gram matrix's trace")
    ->capture_default_str()->check(FiniteNumber(0.0));
  a->add_option("--threshold", o->Threshold, "Subsampling distance k, or auto (the reduction curve's knee)")->capture_default_str();
  a->add_option("--quantization", o->Quantization, "Q, the largest digit of a code (thesis: 6)")->capture_default_str()->check(CLI::Range(1, 9));
  a->add_option("--tips", o->Tips, "Branch tips as rows of analysis/embedding.tsv (default: found)")->delimiter(',')
    ->check(CLI::Range(0LL, 1000000000LL));
  a->add_option("--lip-vertices", o->LipVertices, "Lip vertices picked from the model's region (thesis: 9)")
    ->capture_default_str()->check(CLI::Range(1, 1000));
  a->add_option("--lip-dims", o->LipDimensions, "Dimensions kept by the lips' denoising PCA (thesis: 8)")
    ->capture_default_str()->check(CLI::Range(1, 3000));
  a->add_option("--figure-dims", o->FigureDimensions, "The three LLE dimensions of embedding.png (the thesis showed 1,2,4)")
    ->delimiter(',')->expected(3)->check(CLI::Range(1, 1000));
  a->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
  commands.push_back({ a, [o] {
    AnalyzeOptions options = *o;
    options.CommandLine = "articulate analyze " + o->Corpus;
    RunAnalyze(options);
  } });

  auto l = std::make_shared<LLEOptions>();
  auto* e = app.add_subcommand("lle",
    "Locally Linear Embedding (thesis 6.3) of any point set: one row a point, numeric columns (CSV or TSV, a header "
    "row allowed); writes the coordinates LLE01...LLEd");
  e->add_option("input", l->Input, "Points (.csv, or tab-separated)")->required();
  e->add_option("-o,--out", l->Output, "Embedding (.csv, or tab-separated)")->required();
  e->add_option("--neighbors", l->Neighbors, "Neighbours k")->capture_default_str()->check(CLI::Range(1, 1000));
  e->add_option("--dims", l->Dimensions, "Dimensions d, at most k")->capture_default_str()->check(CLI::Range(1, 1000));
  e->add_option("--reg", l->Regularization, "Regularization, relative to the local Gram matrix's trace")
    ->capture_default_str()->check(FiniteNumber(0.0));
  e->add_option("--solver", l->Solver, "auto (dense up to 200 points), dense or shift-invert")->capture_default_str();
  e->add_option("--neighborhoods", l->Neighborhoods,
     "auto (the k nearest, made symmetric where groups of points are each other's nearest), nearest or symmetric")
    ->capture_default_str();
  commands.push_back({ e, [l] { RunLLE(*l); } });
}
} // namespace cli
} // namespace articulate
