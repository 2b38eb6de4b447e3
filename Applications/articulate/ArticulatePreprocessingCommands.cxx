#include "ArticulatePreprocessingCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "ArticulateProvenance.h"
#include "vtkArticulateAtomicFile.h"

#include "vtkHoleFillFilter.h"
#include "vtkMouthCavityFilter.h"
#include "vtkNew.h"
#include "vtkScanSequenceReader.h"
#include "vtkScanSequenceWriter.h"
#include "vtkStripeSmoothingFilter.h"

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
  long MaximumHole = 5000;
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
  int done = 0;
  const std::vector<std::string> ids = CorpusSequenceIds(o.Corpus);
  const CorpusLock lock(o.Corpus, "preprocess"); // one run at a time writes into a corpus
  // Every sequence's scans are there before any is cleaned: a later missing
  // one would otherwise fail the run after the earlier ones were done.
  for (const std::string& id : ids)
  {
    if (!Exists(layout::SequenceScans(o.Corpus, id)))
    {
      throw CommandError(layout::SequenceScans(o.Corpus, id) +
        ": no scan sequence (decode the camera images first: articulate decode " + o.Corpus + ")");
    }
  }
  // preprocessed/ is replaced as a whole once every sequence is done: a run
  // cut short leaves the old one whole, never a mix of the two.
  TemporaryFolder staged(o.Corpus + "/preprocessed", "articulate preprocess");
  const json::Value settings = { { "roi", { roi[0], roi[1], roi[2], roi[3] } }, { "edges", o.Edges },
    { "depth_jump_mm", o.DepthJump }, { "cavity_depth_mm", o.CavityDepth }, { "max_hole_pixels", o.MaximumHole },
    { "mouth", !o.NoMouth }, { "holes", !o.NoHoles }, { "stripes", !o.NoStripes } };
  for (const std::string& id : ids)
  {
    const std::string scans = layout::SequenceScans(o.Corpus, id);
    Provenance made;
    made.Stage = "preprocess";
    made.Inputs = RecordCollection(o.Corpus, "sequences/" + id + "/scans.pvd");
    made.Settings = settings;
    vtkNew<vtkScanSequenceReader> reader;
    ObserveErrors(reader);
    reader->SetFileName(scans.c_str());
    reader->UpdateInformation();
    if (!std::string(reader->GetErrorMessage()).empty())
    {
      throw CommandError(reader->GetErrorMessage());
    }
    // The thesis's order: the mouth emptied and closed with its concave
    // surface, then the other holes, then the fringes' residue.
    vtkAlgorithm* last = reader;
    vtkNew<vtkMouthCavityFilter> mouth;
    ObserveErrors(mouth);
    mouth->SetRegionOfInterest(roi);
    mouth->SetEdgeMode(o.Edges == "depth" ? vtkMouthCavityFilter::EDGES_DEPTH : vtkMouthCavityFilter::EDGES_TEXTURE);
    mouth->SetDepthJump(o.DepthJump);
    mouth->SetCavityDepth(o.CavityDepth);
    if (!o.NoMouth)
    {
      mouth->SetInputConnection(last->GetOutputPort());
      last = mouth;
    }
    vtkNew<vtkHoleFillFilter> holes;
    holes->SetMaximumHoleSize(o.MaximumHole);
    if (!o.NoHoles)
    {
      holes->SetInputConnection(last->GetOutputPort());
      last = holes;
    }
    vtkNew<vtkStripeSmoothingFilter> stripes;
    if (!o.NoStripes)
    {
      stripes->SetInputConnection(last->GetOutputPort());
      last = stripes;
    }
    const std::string folder = staged.GetPath() + "/" + id;
    MakeDirectories(folder);
    vtkNew<vtkScanSequenceWriter> writer;
    writer->SetInputConnection(last->GetOutputPort());
    writer->SetFileName((folder + "/scans.pvd").c_str());
    // A frame that cannot be read or cleaned is an error: leaving it out
    // would shift every later frame against the audio's labels.
    writer->AllowDroppedFramesOff();
    ProgressReporter progress("preprocessing " + id);
    progress.Observe(writer);
    const bool ok = writer->Write();
    progress.Finish();
    for (const char* failed : { mouth->GetErrorMessage(), holes->GetErrorMessage(), stripes->GetErrorMessage() })
    {
      if (*failed)
      {
        Say("[preprocess] " + id + ": " + failed);
      }
    }
    if (!ok)
    {
      throw CommandError(*reader->GetErrorMessage() ? reader->GetErrorMessage() : writer->GetErrorMessage());
    }
    for (const auto& d : writer->GetDroppedFrames())
    {
      Say("[preprocess] " + id + ": frame " + std::to_string(d.first) + " left out: " + d.second);
    }
    WriteProvenance(folder, made);
    const int* r = mouth->GetUsedRegionOfInterest();
    Verbose("[preprocess] " + id + ": mouth region " + std::to_string(r[0]) + "-" + std::to_string(r[1]) + " x " +
      std::to_string(r[2]) + "-" + std::to_string(r[3]));
    ++done;
  }
  staged.Commit();
  Say("[preprocess] " + std::to_string(done) + " sequences to preprocessed/<id>/scans.pvd (teeth and tongue removed" +
    std::string(o.NoHoles ? "" : ", holes filled") + std::string(o.NoStripes ? "" : ", stripes smoothed") + ")");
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
  p->add_option("--max-hole", o->MaximumHole, "largest hole filled, pixels (0: any)")->capture_default_str()
    ->check(CLI::Range(0, 1000000000));
  p->add_flag("--no-mouth", o->NoMouth, "Leave the inside of the mouth as it is");
  p->add_flag("--no-holes", o->NoHoles, "Do not fill holes");
  p->add_flag("--no-stripes", o->NoStripes, "Do not smooth the fringes' residue");
  commands.push_back({ p, [o] { RunPreprocess(*o); } });
}
} // namespace cli
} // namespace articulate
