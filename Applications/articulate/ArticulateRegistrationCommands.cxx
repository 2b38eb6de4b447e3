#include "ArticulateRegistrationCommands.h"

#include "ArticulateModelFiles.h"

#include "ArticulateProgress.h"

#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "RegistrationQuality.h"
#include "RegistrationSummary.h"
#include "vtkCorpusRegistration.h"
#include "vtkFlowFieldWriter.h"
#include "vtkImageData.h"
#include "vtkMapImageReader.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkOpticalFlow.h"
#include "vtkPointData.h"
#include "vtkRegistrationAccuracy.h"
#include "vtkSmartPointer.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
// The defaults are vtkOpticalFlow's (see FlowDefaults).
struct FlowOptions
{
  std::string A, B, Out, Channels;
  int Levels = 0, Window = 0, Iterations = 0, FinestIterations = 0, Sweeps = 0;
  double Contrast = 0.0, Smoothness = -1.0;
  bool Laplacian = false;
  std::string Form = "automatic";
  bool IterationsGiven = false, FinestIterationsGiven = false, ContrastGiven = false;
};

FlowOptions FlowDefaults()
{
  vtkNew<vtkOpticalFlow> flow;
  FlowOptions o;
  o.Levels = flow->GetPyramidLevels();
  o.Window = flow->GetWindowSize();
  o.Iterations = flow->GetIterations();
  o.FinestIterations = flow->GetFinestIterations();
  o.Sweeps = flow->GetRelaxationSweeps();
  o.Contrast = flow->GetMinimumContrast();
  o.Laplacian = flow->GetPyramidType() == vtkOpticalFlow::LAPLACIAN;
  return o;
}

void RunFlow(const FlowOptions& o)
{
  if (!vtkFlowFieldWriter::IsFlowFileName(o.Out))
  {
    throw CommandError("--out '" + o.Out + "': give a .flo (Middlebury) or .vti (flow field) file");
  }
  CheckOutputAgainstInputs(o.Out, { o.A, o.B });
  vtkNew<vtkMapImageReader> a, b;
  for (vtkMapImageReader* reader : { a.Get(), b.Get() })
  {
    ObserveErrors(reader);
    reader->SetFileName((reader == a.Get() ? o.A : o.B).c_str());
    reader->Update();
    if (*reader->GetErrorMessage())
    {
      throw CommandError(reader->GetErrorMessage());
    }
  }
  vtkNew<vtkOpticalFlow> flow;
  ObserveErrors(flow);
  flow->SetInputConnection(0, a->GetOutputPort());
  flow->SetInputConnection(1, b->GetOutputPort());
  std::stringstream channels(o.Channels);
  for (std::string name; std::getline(channels, name, ',');)
  {
    flow->AddChannel(name.c_str());
  }
  if (o.Form == "map")
  {
    flow->SetToMapForm();
  }
  else if (o.Form == "thesis")
  {
    flow->SetToThesisForm();
  }
  else if (o.Form == "photograph")
  {
    flow->SetToPhotographForm();
  }
  flow->SetPyramidLevels(o.Levels);
  flow->SetWindowSize(o.Window);
  if (o.IterationsGiven)
  {
    flow->SetIterations(o.Iterations);
  }
  if (o.FinestIterationsGiven)
  {
    flow->SetFinestIterations(o.FinestIterations);
  }
  flow->SetRelaxationSweeps(o.Sweeps);
  if (o.ContrastGiven)
  {
    flow->SetMinimumContrast(o.Contrast);
  }
  if (o.Smoothness >= 0)
  {
    flow->SetSmoothness(o.Smoothness);
  }
  flow->SetPyramidType(o.Laplacian ? vtkOpticalFlow::LAPLACIAN : vtkOpticalFlow::GAUSSIAN);
  vtkNew<vtkFlowFieldWriter> writer;
  ObserveErrors(writer);
  writer->SetInputConnection(flow->GetOutputPort());
  writer->SetFileName(o.Out.c_str());
  if (!writer->Write())
  {
    throw CommandError(*flow->GetErrorMessage() ? std::string(o.A) + ", " + o.B + ": " + flow->GetErrorMessage()
                                                : std::string(writer->GetErrorMessage()));
  }
  const int* size = flow->GetOutput()->GetDimensions();
  char line[256];
  std::snprintf(line, sizeof(line), "[flow] %dx%d, mean displacement %.2f px, %.0f%% of the vectors reliable -> %s", size[0],
    size[1], flow->GetMeanDisplacement(), 100.0 * flow->GetReliableFraction(), o.Out.c_str());
  Say(line);
}

struct RegisterOptions
{
  std::string Corpus, Reference, Mode = "multistage", MapSize = "256x256";
  int Levels = 0;
  bool Mpi = false;
  bool Icp = false;
  bool Crop = false;
  int Jobs = 1;
};

void RunRegister(const RegisterOptions& o)
{
  vtkNew<vtkCorpusRegistration> registration;
  ObserveErrors(registration);
  registration->SetCorpus(o.Corpus.c_str());
  if (!registration->SetModeByName(o.Mode))
  {
    throw CommandError("--mode '" + o.Mode + "' is not multistage, literal, absolute or relative");
  }
  int size[2];
  ParseSize(o.MapSize, size[0], size[1], "--map");
  registration->SetMapSize(size);
  if (!o.Reference.empty())
  {
    // ID:FRAME, or ID alone (its frame 0).
    const std::size_t colon = o.Reference.rfind(':');
    registration->SetReferenceSequence(o.Reference.substr(0, colon).c_str());
    if (colon != std::string::npos)
    {
      try
      {
        registration->SetReferenceFrame(std::stoi(o.Reference.substr(colon + 1)));
      }
      catch (const std::exception&)
      {
        throw CommandError("--reference '" + o.Reference + "' is not ID:FRAME");
      }
    }
  }
  registration->SetPyramidLevels(o.Levels);
  registration->SetCrop(o.Crop);
  registration->SetRefineWithICP(o.Icp);
  registration->SetNumberOfThreads(o.Jobs);
  vtkSmartPointer<vtkMPIController> mpi;
  if (o.Mpi)
  {
    mpi = vtkSmartPointer<vtkMPIController>::New();
    mpi->Initialize(nullptr, nullptr, 0);
    registration->SetController(mpi);
  }
  ProgressReporter progress("registering " + o.Corpus);
  progress.Observe(registration);
  const bool ok = registration->Run();
  progress.Finish();
  if (mpi)
  {
    mpi->Finalize();
  }
  if (!ok)
  {
    throw CommandError(registration->GetErrorMessage());
  }
  ReportStageMessages(registration, "register");
  if (o.Crop)
  {
    Verbose("[register] common mask: " + std::to_string(registration->GetNumberOfCommonCells()) + " map cells");
  }
  const RegistrationSummary& summary = registration->GetSummary();
  for (const RegisteredSequenceSummary& sequence : summary.Sequences)
  {
    // One line per kind of problem, not one per frame (-v lists each frame).
    std::map<std::string, std::vector<int>> kinds;
    for (const auto& flagged : sequence.Flagged)
    {
      Verbose("[register] " + sequence.Id + ": frame " + std::to_string(flagged.first) + " flagged: " + flagged.second);
      kinds[ProblemKind(flagged.second)].push_back(flagged.first);
    }
    for (const auto& kind : kinds)
    {
      Say("[register] " + sequence.Id + ": " + std::to_string(kind.second.size()) + " frame" +
        (kind.second.size() > 1 ? "s" : "") + " flagged (" + FrameRanges(kind.second) + "): " + kind.first);
    }
  }
  if (!summary.Sequences.empty())
  {
    const int ranks = registration->GetNumberOfProcesses();
    Say("[register] " + std::to_string(summary.Sequences.size()) + " sequences to registered/<id>/frames.pvd (reference " +
      summary.ReferenceSequence + " frame " + std::to_string(summary.ReferenceFrame) + ", " + summary.Mode + ")" +
      (ranks > 1 ? " on " + std::to_string(ranks) + " ranks" : ""));
  }
}
} // namespace

void RunRegisterDemo(const std::string& corpus, const std::string& mapSize)
{
  RunRegisterCorpus(corpus, mapSize);
  vtkNew<vtkRegistrationAccuracy> accuracy;
  accuracy->SetCorpus(corpus.c_str());
  ObserveErrors(accuracy);
  if (!accuracy->Run())
  {
    throw CommandError(accuracy->GetErrorMessage());
  }
  Say("[register] against the truth: " + Fixed(accuracy->GetRMS(), 2) + " mm RMS over the face (every " +
    std::to_string(accuracy->GetFrameStep()) + "th frame, " + Fixed(100 * accuracy->GetSeen(), 0) +
    " % of the vertex-frames seen by the truth)");
}

void ReportRegistrationOverRegion(const std::string& corpus)
{
  auto model = ReadModel(layout::ModelFolder(corpus), "the corpus's model");
  vtkNew<vtkRegistrationAccuracy> accuracy;
  accuracy->SetCorpus(corpus.c_str());
  accuracy->SetVertexWeights(model->GetOutput()->GetPointData()->GetArray(names::Region));
  ObserveErrors(accuracy);
  if (!accuracy->Run())
  {
    throw CommandError(accuracy->GetErrorMessage());
  }
  Say("[model] the registration over the model's mouth region is " + Fixed(accuracy->GetRMS(), 2) +
    " mm from the truth: what the model and the synthesis inherit");
}

void RunRegisterCorpus(const std::string& corpus, const std::string& mapSize)
{
  RegisterOptions o;
  o.Corpus = corpus;
  o.MapSize = mapSize;
  RunRegister(o);
}

void AddRegistrationCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<FlowOptions>(FlowDefaults());
  auto* f = app.add_subcommand("flow",
    "Optical flow between two images or cylindrical maps (thesis 4.1, 8.2): where each pixel of A is found in B, "
    "as a Middlebury .flo (or a .vti flow field)");
  f->add_option("a", o->A, "The first image or map (.vti, PNG, JPEG, TIFF, PNM)")->required();
  f->add_option("b", o->B, "The second, of the same size")->required();
  f->add_option("-o,--out", o->Out, "Output .flo or .vti")->required();
  f->add_option("--channels", o->Channels,
    "Point arrays to match, comma-separated (default: Radius,Texture of a map, else the image's scalars)");
  f->add_option("--levels", o->Levels, "Pyramid levels (0: automatic, the coarsest at least 32 pixels)")->capture_default_str()->check(CLI::Range(0, 8));
  f->add_flag("--laplacian", o->Laplacian, "Laplacian pyramid (sharp features lead; default Gaussian)");
  f->add_option("--window", o->Window, "Least-squares window, odd")->capture_default_str()->check(CLI::Range(3, 101));
  f->add_option("--form", o->Form,
     "automatic: map for a map (Radius and Texture), photograph for an image; map: the combined local-global flow; "
     "thesis: each window alone, the unreliable relaxed (thesis 4.1); photograph: for photographs (gradient "
     "constancy, weaker smoothness)")
    ->capture_default_str()->check(CLI::IsMember({ "automatic", "map", "thesis", "photograph" }));
  f->add_option("--smoothness", o->Smoothness, "The flow's smoothness against the data (default: the form's; 0: local)")
    ->check(FiniteNumber(0.0));
  auto* iterations = f->add_option("--iterations", o->Iterations, "Warping iterations per level")->capture_default_str()->check(CLI::Range(1, 100));
  auto* finestIterations = f->add_option("--finest-iterations", o->FinestIterations,
    "Warping iterations on the finest level after coarser ones (0: --iterations)")->capture_default_str()->check(CLI::Range(0, 100));
  f->add_option("--relaxation", o->Sweeps, "Relaxation sweeps after each level")->capture_default_str()
    ->check(CLI::Range(0, 100000));
  auto* contrast = f->add_option("--contrast", o->Contrast, "Smallest contrast of a reliable vector")->capture_default_str()
    ->check(FiniteNumber(0.0));
  commands.push_back({ f, [o, iterations, finestIterations, contrast] {
                        o->IterationsGiven = iterations->count() > 0;
                        o->FinestIterationsGiven = finestIterations->count() > 0;
                        o->ContrastGiven = contrast->count() > 0;
                        RunFlow(*o);
                      } });

  auto r = std::make_shared<RegisterOptions>();
  auto* g = app.add_subcommand("register",
    "Register every sequence of a corpus to one reference frame (thesis 8.1-8.3): markers tracked, heads aligned, "
    "cylindrical maps, the multistage optical flow, registered meshes on the reference grid in registered/<id>/frames.pvd");
  g->add_option("corpus", r->Corpus, "Corpus folder (preprocessed/<id>/scans.pvd, else sequences/<id>/scans.pvd)")->required();
  g->add_option("--reference", r->Reference, "ID:FRAME of the reference frame (default: the first sequence's frame 0)");
  g->add_option("--mode", r->Mode, "multistage, literal (the thesis's literal Algorithm 4), absolute (one flow from the local reference) or relative (chained flows)")
    ->capture_default_str();
  g->add_option("--map", r->MapSize, "Cylindrical map cells, WxH")->capture_default_str();
  g->add_option("--levels", r->Levels, "Pyramid levels of the flows (0: automatic, the coarsest at least 32 cells)")->capture_default_str()->check(CLI::Range(0, 8));
  g->add_option("--jobs", r->Jobs, "Sequences registered at once (threads)")->capture_default_str()->check(CLI::Range(1, 64));
  g->add_flag("--crop", r->Crop, "Crop the maps to the corpus's common mask before the flows (thesis 8.2; a pass more over the scans)");
  g->add_flag("--icp", r->Icp, "Refine each head alignment by ICP (PCL) on the scans around the rigid markers");
  g->add_flag("--mpi", r->Mpi, "Distribute the sequences over the ranks of mpirun (vtkMPIController)");
  commands.push_back({ g, [r] { RunRegister(*r); } });
}
} // namespace cli
} // namespace articulate
