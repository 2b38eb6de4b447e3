#include "vtkAnimationExport.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateCorpusLayout.h"
#include "vtkAnimationPageWriter.h"
#include "vtkAnimationVideoWriter.h"
#include "vtkBlendshapeCurveWriter.h"
#include "vtkBlendshapeCurves.h"
#include "vtkArticulateAtomicFile.h"
#include "vtkCoefficientTableReader.h"
#include "vtkDelimitedTableReader.h"
#include "vtkGLTFAnimationWriter.h"
#include "vtkInformation.h"
#include "vtkMeshSequenceWriter.h"
#include "vtkModelReconstruction.h"
#include "vtkMorphableModelReader.h"
#include "vtkMouthCueWriter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeSegmentFormats.h"
#include "vtkPhonemeSegmentTable.h"
#include "vtkSessionSyncFile.h"
#include "vtkSmartPointer.h"
#include "vtkSpeechAudio.h"
#include "vtkSubdivisionSurfaceFilter.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTableAlgorithm.h"
#include "vtkTrivialProducer.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkAnimationExport);

namespace
{
bool Exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

std::string Parent(const std::string& path)
{
  std::string p = path;
  while (p.size() > 1 && p.back() == '/')
  {
    p.pop_back();
  }
  const std::size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : p.substr(0, slash);
}

std::string BaseName(const std::string& path)
{
  std::string p = path;
  while (p.size() > 1 && p.back() == '/')
  {
    p.pop_back();
  }
  const std::size_t slash = p.rfind('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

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

void Check(const std::string& error)
{
  if (!error.empty())
  {
    throw std::runtime_error(error);
  }
}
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

    // What the source is, and where its inputs are.
    std::string modelFolder = this->ModelDirectory;
    std::string coefficientsFile, phonemesFile, audioFile, sequence;
    double audioOffset = 0.0; // audio time at the animation's first frame
    vtkSmartPointer<vtkTableAlgorithm> coefficients;
    if (Exists(layout::AnimationTrajectory(this->Source)))
    {
      this->SourceKind = "animation";
      if (modelFolder.empty())
      {
        modelFolder = layout::ModelFolder(Parent(this->Source));
        if (!Exists(layout::ModelMesh(modelFolder)))
        {
          throw std::runtime_error(this->Source + ": no model beside the animation (" + modelFolder +
            "): say which model it was made with (ModelDirectory, --model)");
        }
      }
      coefficientsFile = layout::AnimationTrajectory(this->Source);
      phonemesFile = layout::AnimationPhonemes(this->Source);
      audioFile = Exists(layout::AnimationAudio(this->Source)) ? layout::AnimationAudio(this->Source) : "";
      auto reader = vtkSmartPointer<vtkDelimitedTableReader>::New();
      reader->SetFileName(coefficientsFile.c_str());
      reader->NumericOnlyOn();
      coefficients = reader;
    }
    else if (Exists(this->Source + "/frames.pvd") && BaseName(Parent(this->Source)) == "registered")
    {
      this->SourceKind = "recording";
      const std::string corpus = Parent(Parent(this->Source));
      sequence = BaseName(this->Source);
      if (modelFolder.empty())
      {
        modelFolder = layout::ModelFolder(corpus);
      }
      coefficientsFile = layout::Coefficients(modelFolder);
      if (!Exists(coefficientsFile))
      {
        throw std::runtime_error(coefficientsFile + ": no coefficient table: the sequence is played through the model "
                                                    "(run articulate model first)");
      }
      if (Exists(layout::SequenceSync(corpus, sequence)))
      {
        phonemesFile = layout::SequencePhonemes(corpus, sequence);
        audioFile = layout::SequenceAudio(corpus, sequence);
      }
      auto reader = vtkSmartPointer<vtkCoefficientTableReader>::New();
      reader->SetFileName(coefficientsFile.c_str());
      coefficients = reader;
    }
    else
    {
      throw std::runtime_error(this->Source + ": neither an animation folder (trajectory.tsv) nor a registered "
                                              "sequence (CORPUS/registered/<id>/frames.pvd)");
    }
    for (const std::string& output : outputs)
    {
      if (output.empty())
      {
        continue;
      }
      CheckOutputAgainstInputs(
        output, { this->Source, modelFolder, coefficientsFile, phonemesFile, audioFile });
    }

    // Files go into folders that may not exist yet (as mesh folders do).
    for (const std::string& file : { this->GLBFile, this->VideoFile, this->CuesFile, this->HTMLFile, this->CurvesFile })
    {
      if (!file.empty())
      {
        MakeDirectories(Parent(file));
      }
    }

    // The pipeline: the model, the trajectory, the faces.
    vtkNew<vtkMorphableModelReader> model;
    model->SetFileName(layout::ModelMesh(modelFolder).c_str());
    QuietMessages(model);
    model->Update();
    Check(model->GetErrorMessage());
    vtkNew<vtkSubdivisionSurfaceFilter> smooth;
    smooth->SetInputConnection(model->GetOutputPort());
    smooth->SetLevels(this->Subdivisions);
    QuietMessages(smooth);
    smooth->Update();
    Check(smooth->GetErrorMessage());
    QuietMessages(coefficients);
    coefficients->Update();
    vtkTable* table = coefficients->GetOutput();
    if (!table || table->GetNumberOfRows() == 0)
    {
      throw std::runtime_error(coefficientsFile + ": no rows to export");
    }
    vtkNew<vtkModelReconstruction> faces;
    faces->SetModelConnection(smooth->GetOutputPort());
    faces->SetCoefficientsConnection(coefficients->GetOutputPort());
    faces->SetSequenceId(sequence.c_str());
    QuietMessages(faces);
    faces->UpdateInformation();
    Check(faces->GetErrorMessage());
    vtkInformation* facesInfo = faces->GetOutputInformation(0);
    const int steps = facesInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* stepTimes = facesInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    if (steps < 1)
    {
      throw std::runtime_error(coefficientsFile + ": no frames" + (sequence.empty() ? "" : " of sequence " + sequence));
    }
    const double first = stepTimes[0];
    const double last = stepTimes[steps - 1];
    // The last frame lasts one sample period, as each before it.
    const double period = steps > 1 ? (last - first) / (steps - 1) : 1.0 / this->FramesPerSecond;
    double duration = 0.0;

    if (this->SourceKind == "recording" && !audioFile.empty())
    {
      audioOffset = ReadSessionSync(layout::SequenceSync(Parent(Parent(this->Source)), sequence)).AudioTime(first);
    }
    this->HasAudio = !audioFile.empty() && Exists(audioFile);
    if (!this->HasAudio)
    {
      audioFile.clear();
    }
    const double framesLength = last - first + period;
    duration = framesLength;
    if (this->HasAudio && this->SourceKind == "animation")
    {
      duration = std::max(framesLength, ReadAudio(audioFile).GetDuration() - audioOffset);
    }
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
      glb->SetModelConnection(smooth->GetOutputPort());
      glb->SetCoefficientsConnection(coefficients->GetOutputPort());
      glb->SetSequenceId(sequence.c_str());
      glb->SetNumberOfComponents(this->NumberOfComponents);
      glb->SetDuration(duration);
      glb->SetFileName(glbFile.c_str());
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
      page->SetTitle(("Articulate: " + BaseName(this->Source)).c_str());
      QuietMessages(page);
      if (!page->Write())
      {
        throw std::runtime_error(page->GetErrorMessage());
      }
      this->PageSize = page->GetSize();
    }
    if (!this->CuesFile.empty())
    {
      if (phonemesFile.empty() || !Exists(phonemesFile))
      {
        throw std::runtime_error(this->CuesFile + ": no phoneme segments for " + this->Source +
          " (label the corpus first: articulate label)");
      }
      // The segments in the animation's time: 0 at its first frame.
      std::vector<PhonemeSegment> segments = ReadSegmentFile(phonemesFile);
      const double shift = this->SourceKind == "recording" ? audioOffset : first;
      for (PhonemeSegment& s : segments)
      {
        s.Start -= shift;
        s.End -= shift;
      }
      vtkNew<vtkTable> segmentTable;
      SegmentsToTable(segments, segmentTable);
      vtkNew<vtkTrivialProducer> segmentSource;
      segmentSource->SetOutput(segmentTable);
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
      curves->SetInputConnection(faces->GetOutputPort());
      curves->SetFramesPerSecond(this->FramesPerSecond);
      QuietMessages(curves);
      span(curves);
      vtkNew<vtkBlendshapeCurveWriter> writer;
      writer->SetInputConnection(curves->GetOutputPort());
      writer->SetFileName(this->CurvesFile.c_str());
      writer->SetFramesPerSecond(this->FramesPerSecond);
      QuietMessages(writer);
      const bool written = writer->Write();
      Check(curves->GetErrorMessage());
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
      meshes->SetInputConnection(faces->GetOutputPort());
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
      video->SetInputConnection(faces->GetOutputPort());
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
