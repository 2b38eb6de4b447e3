#include "vtkAnimationExport.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "vtkAnimationPageWriter.h"
#include "vtkAnimationSource.h"
#include "vtkAnimationVideoWriter.h"
#include "vtkBlendshapeCurves.h"
#include "vtkBlendshapeCurveWriter.h"
#include "vtkGLTFAnimationWriter.h"
#include "vtkMeshSequenceWriter.h"
#include "vtkMouthCueWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"


#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkAnimationExport);

namespace
{


/// A file of ours that is removed when the scope ends, however it ends.
struct RemovedOnExit
{
  std::string Path;
  ~RemovedOnExit()
  {
    if (!this->Path.empty())
    {
      std::remove(this->Path.c_str());
    }
  }
};

} // namespace

bool vtkAnimationExport::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->Source.empty())
    {
      throw std::runtime_error("vtkAnimationExport: no Source (an animation folder or CORPUS/registered/<id>)");
    }
    const std::vector<std::string> outputs{ this->GLBFile, this->VideoFile, this->CuesFile, this->MeshDirectory,
      this->HTMLFile, this->CurvesFile };
    if (std::all_of(outputs.begin(), outputs.end(), [](const std::string& o) { return o.empty(); }))
    {
      throw std::runtime_error(
        this->Source + ": nothing to export (no .glb, video, cues, curves, page or mesh folder asked for)");
    }

    // What the source is, its pipeline, its phonemes and audio.
    vtkNew<vtkAnimationSource> source;
    source->SetSource(this->Source.c_str());
    source->SetModelDirectory(this->ModelDirectory.c_str());
    source->SetSequence(this->Sequence.c_str());
    source->SetSubdivisions(this->Subdivisions);
    QuietMessages(source);
    if (!source->Resolve())
    {
      throw std::runtime_error(source->GetErrorMessage());
    }
    std::vector<std::string> inputs;
    for (int i = 0; i < source->GetNumberOfInputs(); ++i)
    {
      inputs.push_back(source->GetInputs(i));
    }
    for (const std::string& output : outputs)
    {
      if (!output.empty())
      {
        CheckOutputAgainstInputs(output, inputs);
      }
    }
    // Files go into folders that may not exist yet (as mesh folders do).
    for (const std::string& file : { this->GLBFile, this->VideoFile, this->CuesFile, this->HTMLFile, this->CurvesFile })
    {
      if (!file.empty())
      {
        MakeDirectories(articulate::ParentFolder(file));
      }
    }
    this->SourceKind = source->GetSourceKind();
    const std::string sequence = source->GetSequenceId();
    const std::string audioFile = source->GetAudioFile();
    const double audioOffset = source->GetAudioOffset();
    const double duration = source->GetDuration();
    this->HasAudio = !audioFile.empty();
    this->HasEyes = *source->GetEyesFile() != '\0';
    this->Duration = duration;

    const int parts = static_cast<int>(!this->GLBFile.empty() || !this->HTMLFile.empty()) +
      static_cast<int>(!this->VideoFile.empty()) + static_cast<int>(!this->CuesFile.empty()) +
      static_cast<int>(!this->MeshDirectory.empty()) + static_cast<int>(!this->CurvesFile.empty());
    int done = 0;
    auto span = [&](vtkAlgorithm* inner) {
      ForwardProgress(this, inner, static_cast<double>(done) / parts, static_cast<double>(done + 1) / parts);
    };

    // The page plays a .glb: the one asked for, or one made for it alone.
    RemovedOnExit pageGLB;
    if (this->GLBFile.empty() && !this->HTMLFile.empty())
    {
      // A hidden name of the page's folder, unique to this process.
      pageGLB.Path = AtomicFile(this->HTMLFile).GetTemporaryPath() + ".glb";
    }
    const std::string glbFile = pageGLB.Path.empty() ? this->GLBFile : pageGLB.Path;
    if (!glbFile.empty())
    {
      vtkNew<vtkGLTFAnimationWriter> glb;
      glb->SetModelConnection(source->GetModelPort());
      glb->SetCoefficientsConnection(source->GetCoefficientsPort());
      glb->SetSequenceId(sequence.c_str());
      glb->SetNumberOfComponents(this->NumberOfComponents);
      glb->SetDuration(duration);
      glb->SetFileName(glbFile.c_str());
      for (int k = 0; k < source->GetNumberOfExpressionKeyframes(); ++k)
      {
        glb->AddExpressionKeyframe(source->GetExpressionKeyframeName(k).c_str(), source->GetExpressionKeyframeTime(k),
          source->GetExpressionKeyframeWeight(k));
      }
      for (int k = 0; k < source->GetNumberOfBlinks(); ++k)
      {
        glb->AddBlink(source->GetBlink(k));
      }
      QuietMessages(glb);
      if (!glb->Write())
      {
        throw std::runtime_error(glb->GetErrorMessage());
      }
      this->NumberOfTargets = glb->GetNumberOfTargets();
      this->NumberOfKeyframes = glb->GetNumberOfKeyframes();
      ++done;
    }
    if (!this->HTMLFile.empty())
    {
      vtkNew<vtkAnimationPageWriter> page;
      page->SetFileName(this->HTMLFile.c_str());
      page->SetGLBFile(glbFile.c_str());
      page->SetAudioFile(audioFile.c_str());
      page->SetTitle(("Articulate: " + articulate::LastPathPart(this->Source)).c_str());
      QuietMessages(page);
      if (!page->Write())
      {
        throw std::runtime_error(page->GetErrorMessage());
      }
      this->PageSize = page->GetSize();
    }
    if (!this->CuesFile.empty())
    {
      if (!source->GetSegments())
      {
        throw std::runtime_error(this->CuesFile + ": no phoneme segments for " + this->Source +
          " (label the corpus first: articulate label)");
      }
      vtkNew<vtkTrivialProducer> segmentSource;
      segmentSource->SetOutput(source->GetSegments());
      vtkNew<vtkMouthCueWriter> cues;
      cues->SetInputConnection(segmentSource->GetOutputPort());
      cues->SetFileName(this->CuesFile.c_str());
      cues->SetDuration(duration);
      cues->SetSoundFile(audioFile.c_str());
      cues->SetShortestCue(1.0 / this->FramesPerSecond);
      QuietMessages(cues);
      if (!cues->Write())
      {
        throw std::runtime_error(cues->GetErrorMessage());
      }
      this->NumberOfCues = cues->GetNumberOfCues();
      ++done;
    }
    if (!this->CurvesFile.empty())
    {
      vtkNew<vtkBlendshapeCurves> curves;
      curves->SetInputConnection(source->GetFacesPort());
      curves->SetFramesPerSecond(this->FramesPerSecond);
      QuietMessages(curves);
      span(curves);
      vtkNew<vtkBlendshapeCurveWriter> writer;
      writer->SetInputConnection(curves->GetOutputPort());
      writer->SetFileName(this->CurvesFile.c_str());
      writer->SetFramesPerSecond(this->FramesPerSecond);
      QuietMessages(writer);
      const bool written = writer->Write();
      if (*curves->GetErrorMessage())
      {
        throw std::runtime_error(curves->GetErrorMessage());
      }
      if (!written)
      {
        throw std::runtime_error(writer->GetErrorMessage());
      }
      this->NumberOfCurveFrames = static_cast<int>(curves->GetOutput()->GetNumberOfRows());
      ++done;
    }
    if (!this->MeshDirectory.empty())
    {
      vtkNew<vtkMeshSequenceWriter> meshes;
      meshes->SetInputConnection(source->GetFacesPort());
      meshes->SetDirectory(this->MeshDirectory.c_str());
      meshes->SetForce(this->Force);
      meshes->SetFormat(this->MeshFormat);
      QuietMessages(meshes);
      span(meshes);
      if (!meshes->Write())
      {
        throw std::runtime_error(meshes->GetErrorMessage());
      }
      this->NumberOfMeshes = meshes->GetNumberOfFrames();
      ++done;
    }
    if (!this->VideoFile.empty())
    {
      vtkNew<vtkAnimationVideoWriter> video;
      video->SetInputConnection(source->GetFacesPort());
      video->SetFileName(this->VideoFile.c_str());
      video->SetAudioFile(audioFile.c_str());
      video->SetAudioOffset(audioOffset);
      video->SetFramesPerSecond(this->FramesPerSecond);
      video->SetDuration(duration);
      video->SetWidth(this->Width);
      video->SetHeight(this->Height);
      QuietMessages(video);
      span(video);
      if (!video->Write())
      {
        throw std::runtime_error(video->GetErrorMessage());
      }
      this->NumberOfVideoFrames = video->GetNumberOfFrames();
      ++done;
    }
  }) != 0;
}

void vtkAnimationExport::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Source: " << this->Source << "\n";
  os << indent << "ModelDirectory: " << this->ModelDirectory << "\n";
  os << indent << "GLBFile: " << this->GLBFile << "\n";
  os << indent << "VideoFile: " << this->VideoFile << "\n";
  os << indent << "CuesFile: " << this->CuesFile << "\n";
  os << indent << "MeshDirectory: " << this->MeshDirectory << "\n";
  os << indent << "HTMLFile: " << this->HTMLFile << "\n";
  os << indent << "CurvesFile: " << this->CurvesFile << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
  os << indent << "MeshFormat: " << this->MeshFormat << "\n";
  os << indent << "Force: " << this->Force << "\n";
}
