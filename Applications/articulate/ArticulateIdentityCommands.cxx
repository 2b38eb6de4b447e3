#include "ArticulateIdentityCommands.h"

#include "ArticulateModelFiles.h"
#include "ArticulateProgress.h"

#include "ArticulateCorpusLayout.h"
#include "IdentityFit.h"
#include "ModelFolder.h"

#include "ArticulateAtomicFile.h"
#include "vtkFaceMeshReader.h"
#include "vtkHeadCompletion.h"
#include "vtkIdentityModel.h"
#include "vtkIdentityTransfer.h"
#include "vtkMorphableModelReader.h"
#include "vtkMorphableModelWriter.h"
#include "vtkNew.h"
#include "vtkSimulatedHeads.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
struct HeadsOptions
{
  std::string Out;
  int Count = 20;
  unsigned Seed = 1000;
  bool Force = false;
};

void RunHeads(const HeadsOptions& o)
{
  vtkNew<vtkSimulatedHeads> heads;
  ObserveErrors(heads);
  heads->SetOutputDirectory(o.Out.c_str());
  heads->SetNumberOfHeads(o.Count);
  heads->SetSeed(o.Seed);
  heads->SetForce(o.Force);
  ProgressReporter progress("drawing " + std::to_string(o.Count) + " heads");
  progress.Observe(heads);
  const bool ok = heads->Write();
  progress.Finish();
  if (!ok)
  {
    throw CommandError(heads->GetErrorMessage());
  }
  Say("[heads] " + std::to_string(o.Count) + " neutral heads of people drawn with seeds " + std::to_string(o.Seed) +
    ".." + std::to_string(o.Seed + static_cast<unsigned>(o.Count) - 1) + " in " + o.Out +
    " (head-NNN.vtp in correspondence, their face shapes, landmarks.json)");
}

struct IdentityModelOptions
{
  std::vector<std::string> Faces;
  std::string Out;
  std::string Landmarks;
  int Components = 0;
};

void RunIdentityModel(const IdentityModelOptions& o)
{
  if (!HasExtension(o.Out, ".vtp"))
  {
    throw CommandError("--out '" + o.Out + "' is not a .vtp file (the identity model and its .json side file)");
  }
  std::vector<std::string> inputs = o.Faces;
  inputs.push_back(o.Landmarks);
  CheckOutputAgainstInputs(o.Out, inputs);
  CheckOutputAgainstInputs(layout::ModelSideFile(o.Out), inputs);
  vtkNew<vtkIdentityModel> model;
  ObserveErrors(model);
  model->SetLandmarksFileName(o.Landmarks.c_str());
  model->SetNumberOfComponents(o.Components);
  for (const std::string& face : o.Faces)
  {
    model->AddInputConnection(ReadFace(face)->GetOutputPort());
  }
  model->Update();
  if (*model->GetErrorMessage())
  {
    throw CommandError(model->GetErrorMessage());
  }
  WriteModel(model, o.Out, "identity", "articulate identity-model");
  vtkPolyData* out = model->GetOutput();
  Say("[identity-model] " + std::to_string(out->GetPointData()->GetNumberOfArrays() - 1) + " components of " +
    std::to_string(o.Faces.size()) + " heads (" + std::to_string(out->GetNumberOfPoints()) + " vertices) in " + o.Out);
}

struct IdentityOptions
{
  std::string Model;
  std::string Face;
  std::string FaceLandmarks;
  bool InCorrespondence = false;
  std::string Coefficients;
  std::string IdentityModel;
  std::string ModelLandmarks;
  std::string Method = "local-frames";
  std::string Mapping = "closest";
  std::string Out;
  bool Force = false;
};

void RunIdentity(const IdentityOptions& o)
{
  if (o.Face.empty() == o.Coefficients.empty())
  {
    throw CommandError("give the novel person as --face MESH or as --coefficients FILE (one of them)");
  }
  if (o.Method != "naive" && o.Method != "local-frames")
  {
    throw CommandError("--method '" + o.Method + "' is not naive or local-frames");
  }
  if (o.Mapping != "closest" && o.Mapping != "flow")
  {
    throw CommandError("--mapping '" + o.Mapping + "' is not closest or flow");
  }
  CheckOutputAgainstInputs(o.Out,
    { o.Model, ModelMeshOf(o.Model), o.Face, o.FaceLandmarks, o.Coefficients, o.IdentityModel, o.ModelLandmarks });
  TemporaryFolder output(o.Out, "articulate identity", o.Force);
  auto model = ReadModel(o.Model, "the viseme model");
  auto identity = ReadModel(o.IdentityModel, "the identity model");
  vtkNew<vtkIdentityTransfer> transfer;
  ObserveErrors(transfer);
  transfer->SetInputConnection(0, model->GetOutputPort());
  transfer->SetInputConnection(1, identity->GetOutputPort());
  if (!o.Face.empty())
  {
    transfer->SetInputConnection(2, ReadFace(o.Face)->GetOutputPort());
    transfer->SetFaceLandmarksFileName(o.FaceLandmarks.c_str());
    transfer->SetFaceInCorrespondence(o.InCorrespondence);
  }
  else
  {
    try
    {
      const Eigen::VectorXd c = ReadIdentityCoefficients(o.Coefficients);
      transfer->SetIdentityCoefficients(std::vector<double>(c.data(), c.data() + c.size()));
    }
    catch (const std::exception& e)
    {
      throw CommandError(e.what());
    }
  }
  transfer->SetModelLandmarksFileName(o.ModelLandmarks.c_str());
  transfer->SetNeutralCoefficients(NeutralOf(o.Model, model->GetNumberOfComponents()));
  transfer->SetMethod(o.Method == "naive" ? vtkIdentityTransfer::NAIVE : vtkIdentityTransfer::LOCAL_FRAMES);
  transfer->SetMapping(o.Mapping == "flow" ? vtkIdentityTransfer::CYLINDRICAL_FLOW : vtkIdentityTransfer::CLOSEST_POINTS);
  transfer->Update();
  if (*transfer->GetErrorMessage())
  {
    throw CommandError(transfer->GetErrorMessage());
  }
  WriteModel(transfer, layout::ModelMesh(output.GetPath()), model->GetRegionDescription(),
    "articulate identity " + o.Model);
  WritePolyData(transfer->GetOutput(1), output.GetPath() + "/neutral.vtp");
  const auto& c = transfer->GetFaceCoefficients();
  WriteIdentityCoefficients(output.GetPath() + "/identity-coefficients.txt",
    Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size())));
  CopyModelCoefficients(o.Model, output.GetPath());
  output.Commit();
  if (transfer->GetFaceIsFar())
  {
    Say("[identity] warning: the novel person lies far outside the identity model (Mahalanobis distance " +
      Fixed(transfer->GetFaceMahalanobis(), 2) + "): the face is extrapolated");
  }
  Say("[identity] the viseme model's neutral face fitted into the identity model: " +
    Fixed(transfer->GetVisemeFitRMS(), 3) + " mm RMS over " +
    std::to_string(static_cast<int>(100 * transfer->GetVisemeMappedFraction() + 0.5)) + " % of its vertices");
  Say("[identity] novel person at Mahalanobis distance " + Fixed(transfer->GetFaceMahalanobis(), 2) +
    (o.Face.empty() || o.InCorrespondence ? std::string()
                                          : " (its face fitted to " + Fixed(transfer->GetFaceFitRMS(), 3) + " mm RMS)"));
  Say("[identity] " + o.Method + " transfer: the model in " + o.Out + " (model.vtp, neutral.vtp, " +
    "identity-coefficients.txt" + (Exists(layout::Coefficients(o.Out)) ? ", coefficients.tsv" : "") +
    "); every animation of the viseme model plays on it");
}

struct CompleteOptions
{
  std::string Model;
  std::string IdentityModel;
  std::string ModelLandmarks;
  double BorderWidth = 10.0;
  double BackBlend = 0.0;
  std::string Out;
  bool Force = false;
};

void RunComplete(const CompleteOptions& o)
{
  CheckOutputAgainstInputs(o.Out, { o.Model, ModelMeshOf(o.Model), o.IdentityModel, o.ModelLandmarks });
  TemporaryFolder output(o.Out, "articulate complete", o.Force);
  auto model = ReadModel(o.Model, "the viseme model");
  auto identity = ReadModel(o.IdentityModel, "the identity model");
  vtkNew<vtkHeadCompletion> completion;
  ObserveErrors(completion);
  completion->SetInputConnection(0, model->GetOutputPort());
  completion->SetInputConnection(1, identity->GetOutputPort());
  completion->SetModelLandmarksFileName(o.ModelLandmarks.c_str());
  completion->SetNeutralCoefficients(NeutralOf(o.Model, model->GetNumberOfComponents()));
  completion->SetBorderWidth(o.BorderWidth);
  completion->SetBackBlendDistance(o.BackBlend);
  completion->Update();
  if (*completion->GetErrorMessage())
  {
    throw CommandError(completion->GetErrorMessage());
  }
  WriteModel(completion, layout::ModelMesh(output.GetPath()), model->GetRegionDescription(),
    "articulate complete " + o.Model);
  CopyModelCoefficients(o.Model, output.GetPath());
  output.Commit();
  Say("[complete] the face fitted into the identity model to " + Fixed(completion->GetFitRMS(), 3) + " mm RMS; " +
    std::to_string(static_cast<int>(100 * completion->GetFaceFraction() + 0.5)) + " % of the head's " +
    std::to_string(completion->GetOutput()->GetNumberOfPoints()) + " vertices from the face, the rest completed; " +
    "the whole-head model in " + o.Out);
}
} // namespace

void AddIdentityCommands(CLI::App& app, std::vector<Command>& commands)
{
  {
    auto o = std::make_shared<HeadsOptions>();
    auto* c = app.add_subcommand("heads",
      "Simulate the neutral heads of people drawn at random, in correspondence (for articulate identity-model)");
    c->add_option("-o,--out", o->Out, "Folder to write (head-NNN.vtp, head-NNN.face-shape.json, landmarks.json)")
      ->required();
    c->add_option("--count", o->Count, "How many people")->capture_default_str()->check(CLI::Range(1, 100000));
    c->add_option("--seed", o->Seed, "Seed of the first person (the next ones count up)")->capture_default_str();
    c->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
    commands.push_back({ c, [o] { RunHeads(*o); } });
  }
  {
    auto o = std::make_shared<IdentityModelOptions>();
    auto* c = app.add_subcommand("identity-model",
      "Learn an identity model: PCA of many people's neutral heads in correspondence (thesis chapter 9)");
    c->add_option("faces", o->Faces, "The heads (.vtp, .ply, .obj), all with the same vertices")->required();
    c->add_option("-o,--out", o->Out, "The identity model (.vtp, with a .json side file)")->required();
    c->add_option("--landmarks", o->Landmarks,
      "The heads' landmark map (JSON; default: the first head's own, as articulate heads writes them)");
    c->add_option("--components", o->Components, "Components kept (default: as many as the heads span)")
      ->check(CLI::Range(1, 10000));
    commands.push_back({ c, [o] { RunIdentityModel(*o); } });
  }
  {
    auto o = std::make_shared<IdentityOptions>();
    auto* c = app.add_subcommand("identity",
      "Make another person speak: the viseme model moved onto a novel face (thesis 9.2, Eqs 9.1-9.6)");
    c->add_option("model", o->Model, "The viseme model (its folder, or model.vtp)")->required();
    c->add_option("--face", o->Face, "The novel person's face mesh (.vtp, .ply, .obj)");
    c->add_option("--landmarks", o->FaceLandmarks, "The landmark map of --face (default: the mesh's own)");
    c->add_flag("--in-correspondence", o->InCorrespondence,
      "--face has the identity model's vertices in its frame (a head of articulate heads)");
    c->add_option("--coefficients", o->Coefficients, "Or the novel person as identity-model coefficients (one a line)");
    c->add_option("--identity-model", o->IdentityModel, "The identity model (articulate identity-model)")->required();
    c->add_option("--model-landmarks", o->ModelLandmarks,
      "The viseme model's landmark map (JSON in its vertex ids; default: the model's own)");
    c->add_option("--method", o->Method,
      "local-frames (the articulation in proportion to the new face) or naive (the thesis: unchanged)")
      ->capture_default_str();
    c->add_option("--mapping", o->Mapping,
      "How the model's vertices find the fitted head: closest (points) or flow (the registration's flow between "
      "the two surfaces' cylindrical radius maps)")
      ->capture_default_str();
    c->add_option("-o,--out", o->Out, "The transferred model's folder")->required();
    c->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
    commands.push_back({ c, [o] { RunIdentity(*o); } });
  }
  {
    auto o = std::make_shared<CompleteOptions>();
    auto* c = app.add_subcommand("complete",
      "Complete the viseme model's partial face into a whole head from an identity model (thesis 9.1)");
    c->add_option("model", o->Model, "The viseme model (its folder, or model.vtp)")->required();
    c->add_option("--identity-model", o->IdentityModel, "The identity model (articulate identity-model)")->required();
    c->add_option("--model-landmarks", o->ModelLandmarks,
      "The viseme model's landmark map (JSON in its vertex ids; default: the model's own)");
    c->add_option("--border", o->BorderWidth, "Width of the blend from the face's border inwards (mm)")
      ->capture_default_str()->check(FiniteNumber(0.1));
    c->add_option("--back-blend", o->BackBlend,
      "Draw the head towards the identity model's mean over this distance from the face (mm; 0: off)")
      ->capture_default_str()->check(FiniteNumber(0.0));
    c->add_option("-o,--out", o->Out, "The completed model's folder")->required();
    c->add_flag("--force", o->Force, "Replace an output folder that articulate did not write");
    commands.push_back({ c, [o] { RunComplete(*o); } });
  }
}
} // namespace cli
} // namespace articulate
