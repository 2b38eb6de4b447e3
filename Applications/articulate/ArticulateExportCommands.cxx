#include "ArticulateExportCommands.h"

#include "ArticulateProgress.h"

#include "vtkAnimationExport.h"
#include "vtkMeshSequenceWriter.h"
#include "vtkNew.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
struct ExportOptions
{
  std::string Source;
  std::string Model;
  std::string Sequence;
  std::string GLB;
  std::string Video;
  std::string Cues;
  std::string Meshes;
  std::string HTML;
  std::string Curves;
  std::string Size = "640x480";
  double Rate = 25.0;
  int Components = 0;
  int Subdivide = 0;
  std::string MeshFormat = "vtp";
  bool Force = false;
};

void RunExport(const ExportOptions& o)
{
  int width = 0, height = 0;
  ParseSize(o.Size, width, height);
  if (o.MeshFormat != "vtp" && o.MeshFormat != "ply" && o.MeshFormat != "obj")
  {
    throw CommandError("--mesh-format '" + o.MeshFormat + "' is not vtp, ply or obj");
  }
  vtkNew<vtkAnimationExport> exporter;
  exporter->SetSource(o.Source.c_str());
  exporter->SetModelDirectory(o.Model.c_str());
  exporter->SetSequence(o.Sequence.c_str());
  exporter->SetGLBFile(o.GLB.c_str());
  exporter->SetVideoFile(o.Video.c_str());
  exporter->SetCuesFile(o.Cues.c_str());
  exporter->SetMeshDirectory(o.Meshes.c_str());
  exporter->SetHTMLFile(o.HTML.c_str());
  exporter->SetCurvesFile(o.Curves.c_str());
  exporter->SetFramesPerSecond(o.Rate);
  exporter->SetWidth(width);
  exporter->SetHeight(height);
  exporter->SetNumberOfComponents(o.Components);
  exporter->SetSubdivisions(o.Subdivide);
  exporter->SetMeshFormat(o.MeshFormat == "ply" ? vtkMeshSequenceWriter::PLY
      : o.MeshFormat == "obj"                  ? vtkMeshSequenceWriter::OBJ
                                               : vtkMeshSequenceWriter::VTP);
  exporter->SetForce(o.Force);
  ObserveErrors(exporter);
  ProgressReporter progress("export");
  progress.Observe(exporter);
  const bool ok = exporter->Run();
  progress.Finish();
  if (!ok)
  {
    throw CommandError(exporter->GetErrorMessage());
  }
  Say("[export] " + std::string(exporter->GetSourceKind()) + " " + o.Source + ": " + Fixed(exporter->GetDuration(), 2) +
    " s" + (exporter->GetHasAudio() ? " with audio" : " without audio"));
  if (!o.GLB.empty())
  {
    Say("[export] " + o.GLB + ": glTF 2.0, " + std::to_string(exporter->GetNumberOfTargets()) + " morph targets, " +
      std::to_string(exporter->GetNumberOfKeyframes()) + " keyframes" +
      (exporter->GetHasEyes() ? " (the speech, expressions and blinks; the gaze is in the meshes and the video only)" : ""));
  }
  if (!o.Cues.empty())
  {
    Say("[export] " + o.Cues + ": " + std::to_string(exporter->GetNumberOfCues()) + " mouth cues (Rhubarb A-H, X)");
  }
  if (!o.Meshes.empty())
  {
    Say("[export] " + o.Meshes + (o.MeshFormat == "vtp" ? "/frames.pvd: " : "/frames.tsv: ") +
      std::to_string(exporter->GetNumberOfMeshes()) + " meshes" + (o.MeshFormat == "vtp" ? "" : " (." + o.MeshFormat + ")"));
  }
  if (!o.Curves.empty())
  {
    Say("[export] " + o.Curves + ": ARKit blendshape curves, " + std::to_string(exporter->GetNumberOfCurveFrames()) +
      " frames at " + Fixed(o.Rate, 0) + " fps");
  }
  if (!o.HTML.empty())
  {
    Say("[export] " + o.HTML + ": a page that plays it in a browser (" +
      Fixed(exporter->GetPageSize() / 1048576.0, 1) + " MB, three.js, the .glb and the audio inside)");
  }
  if (!o.Video.empty())
  {
    Say("[export] " + o.Video + ": " + std::to_string(exporter->GetNumberOfVideoFrames()) + " frames at " +
      Fixed(o.Rate, 0) + " fps, " + o.Size + (exporter->GetHasAudio() ? ", H.264 + AAC" : ", H.264"));
  }
}
} // namespace

void RunExportDemo(const std::string& animation, const std::string& out)
{
  MakeDirectories(out);
  ExportOptions o;
  o.Source = animation;
  o.GLB = out + "/animation.glb";
  o.Cues = out + "/cues.json";
  o.HTML = out + "/animation.html";
  o.Curves = out + "/blendshapes.csv";
  // The video needs a display to render into (Xvfb where there is none).
  if (std::getenv("DISPLAY"))
  {
    o.Video = out + "/animation.mp4";
  }
  RunExport(o);
  if (o.Video.empty())
  {
    Say("[export] no X display: the video is not made (run under xvfb-run)");
  }
}

void AddExportCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<ExportOptions>();
  auto* e = app.add_subcommand("export",
    "An animation (articulate synthesize) or a registered sequence (CORPUS/registered/<id>) as a glTF morph-target "
    "animation, an MP4 with its audio, mouth cues, a browser page and meshes");
  e->add_option("source", o->Source, "Animation folder, or CORPUS/registered/<id>")->required();
  e->add_option("--sequence", o->Sequence, "The sequence of a corpus or model folder (default: the first)");
  e->add_option("--model", o->Model, "Model folder (default: the model beside the animation, CORPUS/model)");
  e->add_option("--glb", o->GLB, "glTF 2.0 binary: the mean face, the components as morph targets, the weights animated");
  e->add_option("--video", o->Video, "MP4 (H.264 + AAC) of the face with its audio (needs an X display: xvfb-run)");
  e->add_option("--cues", o->Cues, "Mouth cues, Rhubarb Lip Sync's shapes: .json (its JSON) or .tsv");
  e->add_option("--meshes", o->Meshes, "Folder for frames.pvd and frames/ (ParaView)");
  e->add_option("--curves", o->Curves,
    "ARKit blendshape curves (jawOpen, mouthPucker, ...) from the lips and jaw: .csv (Live Link Face) or .json");
  e->add_option("--html", o->HTML, "One self-contained page that plays the animation with its sound in a browser");
  e->add_option("--fps", o->Rate, "Video frames per second")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  e->add_option("--size", o->Size, "Video size WIDTHxHEIGHT")->capture_default_str();
  e->add_option("--components", o->Components, "Morph targets in the .glb (0: all the model's components)")
    ->capture_default_str()->check(CLI::Range(0, 1000));
  e->add_option("--subdivide", o->Subdivide,
    "Levels of smooth subdivision of the model first (OpenSubdiv: Loop on triangles, Catmull-Clark on quads)")
    ->capture_default_str()->check(CLI::Range(0, 4));
  e->add_option("--mesh-format", o->MeshFormat, "vtp (with frames.pvd), ply or obj (with frames.tsv)")->capture_default_str();
  e->add_flag("--force", o->Force, "Replace a mesh folder that articulate did not write");
  commands.push_back({ e, [o] { RunExport(*o); } });
}
} // namespace cli
} // namespace articulate
