#include "vtkAnimationSource.h"

#include "ArticulateEyeSchedule.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateTimeSteps.h"
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "SessionSyncFile.h"
#include "SpeechAudio.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCoefficientTableReader.h"
#include "vtkCorpusManifest.h"
#include "vtkDelimitedTableReader.h"
#include "vtkInformation.h"
#include "vtkModelReconstruction.h"
#include "vtkMorphableModelReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkSubdivisionSurfaceFilter.h"
#include "vtkTable.h"
#include "vtkVariant.h"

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
    // A corpus, or its model folder, stands for one of its registered sequences.
    std::string source = this->Source;
    std::string corpusOf;
    if (Exists(layout::Manifest(source)))
    {
      corpusOf = source;
    }
    else if (Exists(layout::ModelMesh(source)) && Exists(layout::Manifest(ParentFolder(source))))
    {
      corpusOf = ParentFolder(source);
      if (this->ModelFolder.empty())
      {
        this->ModelFolder = source;
      }
    }
    if (!corpusOf.empty())
    {
      std::string id = this->Sequence;
      if (id.empty())
      {
        vtkNew<vtkCorpusManifest> manifest;
        if (!manifest->Read(layout::Manifest(corpusOf)) || manifest->GetNumberOfSequences() == 0)
        {
          throw std::runtime_error(*manifest->GetErrorMessage() ? manifest->GetErrorMessage()
                                                                 : corpusOf + ": no sequences to play");
        }
        id = manifest->GetSequenceId(0);
      }
      source = layout::RegisteredFolder(corpusOf) + "/" + id;
    }
    this->PlayedFolder = source;
    this->SequenceId.clear();
    this->PhonemesFile.clear();
    this->AudioFile.clear();
    this->ExpressionsFile.clear();
    this->EyesFile.clear();
    this->Blinks.clear();
    this->Keyframes.clear();
    this->Segments = nullptr;
    if (Exists(layout::AnimationTrajectory(source)))
    {
      this->SourceKind = "animation";
      if (this->ModelFolder.empty())
      {
        this->ModelFolder = layout::ModelFolder(ParentFolder(source));
        if (!Exists(layout::ModelMesh(this->ModelFolder)))
        {
          throw std::runtime_error(source + ": no model beside the animation (" + this->ModelFolder +
            "): say which model it was made with (ModelDirectory, --model)");
        }
      }
      this->CoefficientsFile = layout::AnimationTrajectory(source);
      this->PhonemesFile = Exists(layout::AnimationPhonemes(source)) ? layout::AnimationPhonemes(source) : "";
      this->AudioFile = Exists(layout::AnimationAudio(source)) ? layout::AnimationAudio(source) : "";
      this->ExpressionsFile = Exists(layout::AnimationExpressions(source)) ? layout::AnimationExpressions(source) : "";
      this->EyesFile = Exists(layout::AnimationEyes(source)) ? layout::AnimationEyes(source) : "";
      auto reader = vtkSmartPointer<vtkDelimitedTableReader>::New();
      reader->SetFileName(this->CoefficientsFile.c_str());
      reader->NumericOnlyOn();
      this->Coefficients = reader;
    }
    else if (Exists(source + "/frames.pvd") && LastPathPart(ParentFolder(source)) == "registered")
    {
      this->SourceKind = "recording";
      const std::string corpus = ParentFolder(ParentFolder(source));
      this->SequenceId = LastPathPart(source);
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
      throw std::runtime_error(source + ": neither an animation folder (trajectory.tsv) nor a registered "
                                              "sequence (CORPUS/registered/<id>/frames.pvd), a corpus or its model folder");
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
    if (!this->ExpressionsFile.empty())
    {
      // The expressions the synthesis keyed (vtkUtteranceSynthesis).
      vtkNew<vtkDelimitedTableReader> keyframes;
      keyframes->SetFileName(this->ExpressionsFile.c_str());
      keyframes->AddTextColumn("Expression");
      QuietMessages(keyframes);
      keyframes->Update();
      Check(keyframes->GetErrorMessage());
      vtkTable* k = keyframes->GetOutput();
      for (vtkIdType r = 0; r < k->GetNumberOfRows(); ++r)
      {
        this->Keyframes.push_back({ k->GetValueByName(r, "Expression").ToString(),
          k->GetValueByName(r, names::Time).ToDouble(), k->GetValueByName(r, "Weight").ToDouble() });
        this->Faces->AddExpressionKeyframe(this->Keyframes.back().Name.c_str(), this->Keyframes.back().Time,
          this->Keyframes.back().Weight);
      }
    }
    if (!this->EyesFile.empty())
    {
      // The eyes the synthesis moved (vtkUtteranceSynthesis).
      const EyeKeyframes eyes = ReadEyeKeyframes(this->EyesFile);
      this->Blinks = eyes.Blinks;
      for (const double b : eyes.Blinks)
      {
        this->Faces->AddBlink(b);
      }
      for (const GazeKeyframe& g : eyes.Gaze)
      {
        this->Faces->AddGazeKeyframe(g.Time, g.X, g.Y);
      }
    }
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
        ReadSessionSync(layout::SequenceSync(ParentFolder(ParentFolder(this->PlayedFolder)), this->SequenceId)).AudioTime(this->FirstTime);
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
  const std::string inputs[] = { this->PlayedFolder, this->ModelFolder, this->CoefficientsFile, this->PhonemesFile,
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
