#include "vtkAnimationSource.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateTimeSteps.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCoefficientTableReader.h"
#include "vtkDelimitedTableReader.h"
#include "vtkInformation.h"
#include "vtkModelReconstruction.h"
#include "vtkMorphableModelReader.h"
#include "vtkObjectFactory.h"
#include "vtkPhonemeSegmentFormats.h"
#include "vtkPhonemeSegmentTable.h"
#include "vtkSessionSyncFile.h"
#include "vtkSpeechAudio.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkSubdivisionSurfaceFilter.h"
#include "vtkTable.h"

#include <sys/stat.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkAnimationSource);

namespace
{
bool Exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

std::string Trimmed(std::string path)
{
  while (path.size() > 1 && path.back() == '/')
  {
    path.pop_back();
  }
  return path;
}

std::string Parent(const std::string& path)
{
  const std::string p = Trimmed(path);
  const std::size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : p.substr(0, slash);
}

std::string BaseName(const std::string& path)
{
  const std::string p = Trimmed(path);
  const std::size_t slash = p.rfind('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

void Check(const std::string& error)
{
  if (!error.empty())
  {
    throw std::runtime_error(error);
  }
}
} // namespace

vtkAnimationSource::vtkAnimationSource() = default;
vtkAnimationSource::~vtkAnimationSource() = default;

bool vtkAnimationSource::Resolve()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->Source.empty())
    {
      throw std::runtime_error("vtkAnimationSource: no Source (an animation folder or CORPUS/registered/<id>)");
    }
    this->ModelFolder = this->ModelDirectory;
    this->SequenceId.clear();
    this->PhonemesFile.clear();
    this->AudioFile.clear();
    this->Segments = nullptr;
    if (Exists(layout::AnimationTrajectory(this->Source)))
    {
      this->SourceKind = "animation";
      if (this->ModelFolder.empty())
      {
        this->ModelFolder = layout::ModelFolder(Parent(this->Source));
        if (!Exists(layout::ModelMesh(this->ModelFolder)))
        {
          throw std::runtime_error(this->Source + ": no model beside the animation (" + this->ModelFolder +
            "): say which model it was made with (ModelDirectory, --model)");
        }
      }
      this->CoefficientsFile = layout::AnimationTrajectory(this->Source);
      this->PhonemesFile = Exists(layout::AnimationPhonemes(this->Source)) ? layout::AnimationPhonemes(this->Source) : "";
      this->AudioFile = Exists(layout::AnimationAudio(this->Source)) ? layout::AnimationAudio(this->Source) : "";
      auto reader = vtkSmartPointer<vtkDelimitedTableReader>::New();
      reader->SetFileName(this->CoefficientsFile.c_str());
      reader->NumericOnlyOn();
      this->Coefficients = reader;
    }
    else if (Exists(this->Source + "/frames.pvd") && BaseName(Parent(this->Source)) == "registered")
    {
      this->SourceKind = "recording";
      const std::string corpus = Parent(Parent(this->Source));
      this->SequenceId = BaseName(this->Source);
      if (this->ModelFolder.empty())
      {
        this->ModelFolder = layout::ModelFolder(corpus);
      }
      this->CoefficientsFile = layout::Coefficients(this->ModelFolder);
      if (!Exists(this->CoefficientsFile))
      {
        throw std::runtime_error(this->CoefficientsFile +
          ": no coefficient table: the sequence is played through the model (run articulate model first)");
      }
      if (Exists(layout::SequenceSync(corpus, this->SequenceId)))
      {
        if (Exists(layout::SequencePhonemes(corpus, this->SequenceId)))
        {
          this->PhonemesFile = layout::SequencePhonemes(corpus, this->SequenceId);
        }
        if (Exists(layout::SequenceAudio(corpus, this->SequenceId)))
        {
          this->AudioFile = layout::SequenceAudio(corpus, this->SequenceId);
        }
      }
      auto reader = vtkSmartPointer<vtkCoefficientTableReader>::New();
      reader->SetFileName(this->CoefficientsFile.c_str());
      this->Coefficients = reader;
    }
    else
    {
      throw std::runtime_error(this->Source + ": neither an animation folder (trajectory.tsv) nor a registered "
                                              "sequence (CORPUS/registered/<id>/frames.pvd)");
    }

    this->Model = vtkSmartPointer<vtkMorphableModelReader>::New();
    this->Model->SetFileName(layout::ModelMesh(this->ModelFolder).c_str());
    QuietMessages(this->Model);
    this->Model->Update();
    Check(this->Model->GetErrorMessage());
    this->Smooth = vtkSmartPointer<vtkSubdivisionSurfaceFilter>::New();
    this->Smooth->SetInputConnection(this->Model->GetOutputPort());
    this->Smooth->SetLevels(this->Subdivisions);
    QuietMessages(this->Smooth);
    this->Smooth->Update();
    Check(this->Smooth->GetErrorMessage());
    QuietMessages(this->Coefficients);
    this->Coefficients->Update();
    vtkTable* table = this->Coefficients->GetOutput();
    if (!table || table->GetNumberOfRows() == 0)
    {
      throw std::runtime_error(this->CoefficientsFile + ": no rows to play");
    }
    this->Faces = vtkSmartPointer<vtkModelReconstruction>::New();
    this->Faces->SetModelConnection(this->Smooth->GetOutputPort());
    this->Faces->SetCoefficientsConnection(this->Coefficients->GetOutputPort());
    this->Faces->SetSequenceId(this->SequenceId.c_str());
    QuietMessages(this->Faces);
    this->Faces->UpdateInformation();
    Check(this->Faces->GetErrorMessage());
    const std::vector<double> times = TimeStepsOf(this->Faces->GetOutputPort());
    if (times.empty())
    {
      throw std::runtime_error(this->CoefficientsFile + ": no frames" +
        (this->SequenceId.empty() ? "" : " of sequence " + this->SequenceId));
    }
    this->FirstTime = times.front();
    // The last frame lasts one sample period, as each before it.
    this->SamplePeriod = SamplePeriodOf(times, 0.04);
    this->Duration = times.back() - times.front() + this->SamplePeriod;
    this->AudioOffset = 0.0;
    if (this->SourceKind == "recording" && !this->AudioFile.empty())
    {
      this->AudioOffset =
        ReadSessionSync(layout::SequenceSync(Parent(Parent(this->Source)), this->SequenceId)).AudioTime(this->FirstTime);
    }
    else if (!this->AudioFile.empty())
    {
      this->Duration = std::max(this->Duration, ReadAudio(this->AudioFile).GetDuration());
    }
    if (!this->PhonemesFile.empty())
    {
      // The segments in the animation's time: 0 at its first frame.
      std::vector<PhonemeSegment> segments = ReadSegmentFile(this->PhonemesFile);
      const double shift = this->SourceKind == "recording" ? this->AudioOffset : this->FirstTime;
      for (PhonemeSegment& s : segments)
      {
        s.Start -= shift;
        s.End -= shift;
      }
      this->Segments = vtkSmartPointer<vtkTable>::New();
      SegmentsToTable(segments, this->Segments);
    }
  }) != 0;
}

vtkAlgorithmOutput* vtkAnimationSource::GetModelPort()
{
  return this->Smooth ? this->Smooth->GetOutputPort() : nullptr;
}

vtkAlgorithmOutput* vtkAnimationSource::GetCoefficientsPort()
{
  return this->Coefficients ? this->Coefficients->GetOutputPort() : nullptr;
}

vtkAlgorithmOutput* vtkAnimationSource::GetFacesPort()
{
  return this->Faces ? this->Faces->GetOutputPort() : nullptr;
}

vtkAlgorithm* vtkAnimationSource::GetFaces()
{
  return this->Faces;
}

vtkTable* vtkAnimationSource::GetSegments()
{
  return this->Segments;
}

int vtkAnimationSource::GetNumberOfInputs() const
{
  return 5;
}

std::string vtkAnimationSource::GetInputs(int i) const
{
  const std::string inputs[] = { this->Source, this->ModelFolder, this->CoefficientsFile, this->PhonemesFile,
    this->AudioFile };
  return i >= 0 && i < 5 ? inputs[i] : std::string();
}

void vtkAnimationSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Source: " << this->Source << "\n";
  os << indent << "ModelDirectory: " << this->ModelDirectory << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
}
