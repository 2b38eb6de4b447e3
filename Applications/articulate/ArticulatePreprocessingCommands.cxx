#include "ArticulatePreprocessingCommands.h"

#include "ArticulateProgress.h"

#include "vtkCorpusPreprocessing.h"
#include "vtkHoleFillFilter.h"
#include "vtkMouthCavityFilter.h"
#include "vtkNew.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
struct PreprocessOptions
{
  std::string Corpus;
  std::string Roi;
  std::string Edges = "depth";
  double DepthJump = 3.0;
  double CavityDepth = 8.0;
  // The toolkit's defaults (the help shows them).
  double MaximumFringeResidual = vtkNew<vtkCorpusPreprocessing>()->GetMaximumFringeResidual();
  double MinimumRelativeModulation = vtkNew<vtkCorpusPreprocessing>()->GetMinimumRelativeModulation();
  long MaximumHole = 5000;
  std::string HoleFill = "biharmonic";
  bool NoMouth = false, NoHoles = false, NoStripes = false;
};

void RunPreprocess(const PreprocessOptions& o)
{
  int roi[4] = { 0, -1, 0, -1 };
  if (!o.Roi.empty())
  {
    std::istringstream in(o.Roi);
    char c1 = 0, c2 = 0, c3 = 0;
    if (!(in >> roi[0] >> c1 >> roi[1] >> c2 >> roi[2] >> c3 >> roi[3]) || c1 != ',' || c2 != ',' || c3 != ',' ||
      roi[1] < roi[0] || roi[3] < roi[2] || roi[0] < 0 || roi[2] < 0)
    {
      throw CommandError("--roi '" + o.Roi + "' is not I0,I1,J0,J1 (pixel columns and rows, I0 <= I1, J0 <= J1)");
    }
  }
  if (o.Edges != "depth" && o.Edges != "texture")
  {
    throw CommandError("--edges '" + o.Edges + "' is not depth or texture");
  }
  const int holeFill = vtkHoleFillFilter::GetMethodFromName(o.HoleFill);
  if (holeFill < 0)
  {
    throw CommandError("--hole-fill '" + o.HoleFill + "' is not biharmonic or derivative-smoothing");
  }
  vtkNew<vtkCorpusPreprocessing> preprocessing;
  preprocessing->SetCorpus(o.Corpus.c_str());
  preprocessing->SetRegionOfInterest(roi);
  preprocessing->SetEdgeMode(o.Edges == "depth" ? vtkMouthCavityFilter::EDGES_DEPTH : vtkMouthCavityFilter::EDGES_TEXTURE);
  preprocessing->SetDepthJump(o.DepthJump);
  preprocessing->SetCavityDepth(o.CavityDepth);
  preprocessing->SetMaximumFringeResidual(o.MaximumFringeResidual);
  preprocessing->SetMinimumRelativeModulation(o.MinimumRelativeModulation);
  preprocessing->SetMaximumHoleSize(o.MaximumHole);
  preprocessing->SetHoleFillMethod(holeFill);
  preprocessing->SetMouthRemoval(!o.NoMouth);
  preprocessing->SetHoleFilling(!o.NoHoles);
  preprocessing->SetStripeSmoothing(!o.NoStripes);
  ObserveErrors(preprocessing);
  ProgressReporter progress("preprocessing " + o.Corpus);
  progress.Observe(preprocessing);
  const bool ok = preprocessing->Run();
  progress.Finish();
  ReportStageMessages(preprocessing, "preprocess");
  if (!ok)
  {
    throw CommandError(preprocessing->GetErrorMessage());
  }
  Say("[preprocess] " + std::to_string(preprocessing->GetNumberOfSequences()) +
    " sequences to preprocessed/<id>/scans.pvd (teeth and tongue removed" + std::string(o.NoHoles ? "" : ", holes filled") +
    std::string(o.NoStripes ? "" : ", stripes smoothed") + ")");
}
} // namespace

void RunPreprocessCorpus(const std::string& corpus)
{
  PreprocessOptions o;
  o.Corpus = corpus;
  RunPreprocess(o);
}

void AddPreprocessingCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<PreprocessOptions>();
  auto* p = app.add_subcommand("preprocess",
    "Clean every scan sequence of a corpus (thesis 7.2-7.3): teeth and tongue removed and the mouth closed with a "
    "concave surface, holes filled, the fringes' residue smoothed; to preprocessed/<id>/scans.pvd");
  p->add_option("corpus", o->Corpus, "Corpus folder (corpus.json, sequences/<id>/scans.pvd)")->required();
  p->add_option("--roi", o->Roi, "I0,I1,J0,J1: the mouth's region for every sequence (default: found from the lipstick)");
  p->add_option("--edges", o->Edges, "depth (depth jumps) or texture (white lipstick) edges for the mouth")
    ->capture_default_str();
  p->add_option("--depth-jump", o->DepthJump, "mm between neighbours that makes an edge")->capture_default_str()
    ->check(FiniteNumber(0.0, true));
  p->add_option("--cavity-depth", o->CavityDepth, "mm of the mouth's concave surface")->capture_default_str()
    ->check(FiniteNumber(0.0));
  p->add_option("--max-fringe-residual", o->MaximumFringeResidual,
     "decoded frames: a mouth pixel whose fringe residual (the second harmonic over the fringe) is larger is "
     "removed (0: off)")
    ->capture_default_str()
    ->check(FiniteNumber(0.0))
    ->check(CLI::Range(0.0, 10.0));
  p->add_option("--min-relative-modulation", o->MinimumRelativeModulation,
     "decoded frames: a mouth pixel whose modulation is under this share of the mouth region's median is removed "
     "(0: off)")
    ->capture_default_str()
    ->check(FiniteNumber(0.0))
    ->check(CLI::Range(0.0, 1.0));
  p->add_option("--max-hole", o->MaximumHole, "largest hole filled, pixels (0: any)")->capture_default_str()
    ->check(CLI::Range(0, 1000000000));
  p->add_option("--hole-fill", o->HoleFill,
    "biharmonic (least curvature, robust border) or derivative-smoothing (the thesis's 7.2)")->capture_default_str();
  p->add_flag("--no-mouth", o->NoMouth, "Leave the inside of the mouth as it is");
  p->add_flag("--no-holes", o->NoHoles, "Do not fill holes");
  p->add_flag("--no-stripes", o->NoStripes, "Do not smooth the fringes' residue");
  commands.push_back({ p, [o] { RunPreprocess(*o); } });
}
} // namespace cli
} // namespace articulate
