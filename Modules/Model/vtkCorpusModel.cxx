#include "vtkCorpusModel.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "ArticulateFrameLabels.h"
#include "ArticulateNameIndex.h"
#include "ArticulateProvenance.h"
#include "RegistrationQuality.h"
#include "RegistrationSummary.h"
#include "vtkCallbackCommand.h"
#include "vtkCoefficientTableWriter.h"
#include "vtkCommand.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkExpressionVectors.h"
#include "vtkEyelidMotion.h"
#include "vtkIntArray.h"
#include "vtkModelProjection.h"
#include "vtkMorphableModelWriter.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRegisteredMeshReader.h"
#include "vtkTable.h"
#include "vtkWeightedPCA.h"
#include "vtkXMLPolyDataReader.h"

#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>

vtkStandardNewMacro(vtkCorpusModel);

namespace
{
bool Exists(const std::string& file)
{
  return static_cast<bool>(std::ifstream(file));
}

// A reader's own message says best what went wrong in the filters after it.
void ThrowReaderErrors(const std::vector<vtkSmartPointer<vtkRegisteredMeshReader>>& readers)
{
  for (const auto& reader : readers)
  {
    if (*reader->GetErrorMessage())
    {
      throw std::runtime_error(reader->GetErrorMessage());
    }
  }
}

// `Region` as a file: a mesh of the reference grid whose point array `Region`
// holds the weights.
vtkSmartPointer<vtkDataArray> ReadRegionFile(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  if (!Exists(file) || !reader->CanReadFile(file.c_str()))
  {
    throw std::runtime_error("region '" + file + "' is not mouth, face or a .vtp with a Region point array");
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkDataArray* region = reader->GetOutput()->GetPointData()->GetArray(articulate::names::Region);
  if (!region)
  {
    throw std::runtime_error(file + ": no point array 'Region' (per-vertex weights of the model's region)");
  }
  return region;
}
} // namespace

vtkCorpusModel::vtkCorpusModel() = default;
vtkCorpusModel::~vtkCorpusModel() = default;

void vtkCorpusModel::SetController(vtkMultiProcessController* controller)
{
  if (this->Controller != controller)
  {
    this->Controller = controller;
    this->Modified();
  }
}

vtkMultiProcessController* vtkCorpusModel::GetController()
{
  return this->Controller;
}

vtkPolyData* vtkCorpusModel::GetModel()
{
  return this->Model;
}

vtkTable* vtkCorpusModel::GetCoefficients()
{
  return this->Coefficients;
}

namespace
{
// Every registered sequence is as registration.json (the last complete
// register run) says, and no older than the scans it was made from: a
// register run cut short leaves sequences of another map size or reference
// beside the old summary, and a sequence preprocessed or decoded again
// leaves its meshes stale. So are labels older than their recording.
void CheckRegisteredSequences(const std::string& corpus, const articulate::RegistrationSummary& registration,
  const std::vector<std::string>& ids, const std::vector<std::string>& expressionIds)
{
  using namespace articulate;
  for (const auto* list : { &ids, &expressionIds })
  {
    for (const std::string& id : *list)
    {
      const std::string folder = layout::RegisteredSequenceFolder(corpus, id);
      Provenance made;
      if (!ReadProvenance(folder, made))
      {
        continue; // registered by an earlier version
      }
      const json::Value& s = made.Settings;
      const bool sameMap = s.value("map_size", json::Value::array()) ==
        json::Value::array({ registration.MapSize[0], registration.MapSize[1] });
      const bool sameReference = s.value("reference_sequence", "") == registration.ReferenceSequence &&
        s.value("reference_frame", -1) == registration.ReferenceFrame;
      if (!sameMap || !sameReference || s.value("mode", "") != registration.Mode)
      {
        throw std::runtime_error(folder + ": registered with a " + s.value("map_size", json::Value::array()).dump() +
          " map to " + s.value("reference_sequence", std::string("?")) + ":" +
          std::to_string(s.value("reference_frame", -1)) + " (" + s.value("mode", std::string("?")) + "), but " +
          layout::RegistrationSummary(corpus) + " says [" + std::to_string(registration.MapSize[0]) + "," +
          std::to_string(registration.MapSize[1]) + "] to " + registration.ReferenceSequence + ":" +
          std::to_string(registration.ReferenceFrame) + " (" + registration.Mode +
          "): a register run was cut short; run articulate register " + corpus + " again");
      }
      CheckInputsUnchanged(corpus, made, folder);
    }
  }
  // Labels made from a recording that has changed since (recorded, decoded
  // or simulated again) would label other frames.
  for (const std::string& id : ids)
  {
    Provenance labelled;
    if (ReadProvenance(layout::SequenceFolder(corpus, id), labelled, layout::LabelsProvenanceName()))
    {
      CheckInputsUnchanged(corpus, labelled, layout::Labels(corpus, id));
    }
  }
}
} // namespace

namespace
{
// The sequences a model is made from: the speech sequences, the
// registration's reference first (its first frame is the grid the model is
// drawn on); the expression sequences apart: they are kept out of the model
// and become expression vectors beside it (thesis 8.5).
struct ModelledSequences
{
  std::vector<std::string> Speech, Expressions;
};

ModelledSequences SelectSequences(
  const std::string& corpus, vtkCorpusManifest* manifest, const articulate::RegistrationSummary& registration)
{
  using namespace articulate;
  ModelledSequences s;
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    const std::string id = manifest->GetSequenceId(i);
    const bool registered = registration.Find(id) && Exists(layout::RegisteredFrames(corpus, id));
    if (manifest->GetSequenceKind(i) == "expression")
    {
      if (registered)
      {
        s.Expressions.push_back(id);
      }
      continue;
    }
    if (!registered)
    {
      throw std::runtime_error(layout::RegisteredFrames(corpus, id) + ": sequence " + id +
        " is not registered (articulate register " + corpus + " first)");
    }
    s.Speech.insert(id == registration.ReferenceSequence ? s.Speech.begin() : s.Speech.end(), id);
  }
  if (s.Speech.empty())
  {
    throw std::runtime_error(corpus + ": no speech sequence to model");
  }
  return s;
}

// The model folder may not be, or hold, what it is made from.
void CheckModelOutput(const std::string& out, const std::string& corpus, const ModelledSequences& s)
{
  using namespace articulate;
  std::vector<std::string> inputs{ layout::Manifest(corpus), layout::RegistrationSummary(corpus) };
  for (const std::string& id : s.Speech)
  {
    inputs.push_back(FolderOfFile(layout::RegisteredFrames(corpus, id)));
    inputs.push_back(layout::Labels(corpus, id));
  }
  for (const std::string& id : s.Expressions)
  {
    inputs.push_back(FolderOfFile(layout::RegisteredFrames(corpus, id)));
  }
  CheckOutputAgainstInputs(out, inputs);
}

// The speech sequences with frames to learn from (a sequence whose every
// frame the registration flagged is left out), and their labels.
struct OpenedSequences
{
  std::vector<vtkSmartPointer<vtkRegisteredMeshReader>> Readers;
  std::vector<vtkSmartPointer<vtkTable>> Labels;
  std::vector<std::string> Used, LeftOut;
  long FlaggedFrames = 0, ProjectedFrames = 0;
};

OpenedSequences OpenSequences(const std::string& corpus, const std::vector<std::string>& ids)
{
  using namespace articulate;
  OpenedSequences o;
  for (const std::string& id : ids)
  {
    auto reader = vtkSmartPointer<vtkRegisteredMeshReader>::New();
    reader->SetFileName(layout::RegisteredFrames(corpus, id).c_str());
    QuietMessages(reader);
    reader->UpdateInformation();
    ThrowReaderErrors({ reader });
    o.FlaggedFrames += reader->GetNumberOfFlaggedFrames();
    if (reader->GetNumberOfFrames() == 0)
    {
      o.LeftOut.push_back(id);
      continue;
    }
    o.ProjectedFrames += reader->GetNumberOfFrames();
    o.Used.push_back(id);
    o.Readers.push_back(reader);
    if (Exists(layout::Labels(corpus, id)))
    {
      o.Labels.push_back(vtkSmartPointer<vtkTable>::New());
      ReadFrameLabels(layout::Labels(corpus, id), o.Labels.back());
    }
  }
  if (o.Used.empty())
  {
    throw std::runtime_error(corpus + ": every frame of every sequence is flagged by the registration: no frame to model");
  }
  if (!o.Labels.empty() && o.Labels.size() != o.Used.size())
  {
    throw std::runtime_error(corpus + ": some sequences have labels.tsv and others not (articulate label " + corpus + ")");
  }
  return o;
}

// The model's expression vectors from the expression sequences (named
// without their "expression-" prefix).
void AddExpressions(vtkExpressionVectors* expressions, const std::string& corpus, const std::vector<std::string>& ids,
  std::vector<vtkSmartPointer<vtkRegisteredMeshReader>>& readers)
{
  for (const std::string& id : ids)
  {
    auto reader = vtkSmartPointer<vtkRegisteredMeshReader>::New();
    reader->SetFileName(articulate::layout::RegisteredFrames(corpus, id).c_str());
    articulate::QuietMessages(reader);
    readers.push_back(reader);
    const std::string prefix = "expression-";
    const std::string name = id.compare(0, prefix.size(), prefix) == 0 ? id.substr(prefix.size()) : id;
    expressions->AddExpression(reader->GetOutputPort(), name.c_str());
  }
}
} // namespace

bool vtkCorpusModel::Run()
{
  this->Model = nullptr;
  this->Coefficients = nullptr;
  this->TrainingFrames = this->FlaggedFrames = this->ProjectedFrames = this->RegionVertices = 0;
  this->Blinks = this->EyeVertices = 0;
  this->MeanResidual = 0.0;
  this->HasLabels = false;
  this->Used.clear();
  this->LeftOut.clear();
  this->WrittenDirectory.clear();
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string& corpus = this->Corpus;
    const RegistrationSummary registration = ReadRegistrationSummary(layout::RegistrationSummary(corpus));
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(layout::Manifest(corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    // One run at a time writes into a corpus: rank 0 holds the lock for all.
    const bool shared = this->Controller && this->Controller->GetNumberOfProcesses() > 1;
    const auto lock = LockOnFirstRank(corpus, "model", shared ? this->Controller->GetLocalProcessId() : 0,
      shared ? std::function<void(int&)>([this](int& locked) { this->Controller->Broadcast(&locked, 1, 0); }) : nullptr);
    const ModelledSequences sequences = SelectSequences(corpus, manifest, registration);
    const std::string out = this->OutputDirectory.empty() ? layout::ModelFolder(corpus) : this->OutputDirectory;
    CheckReplaceableFolder(out, this->Force);
    CheckModelOutput(out, corpus, sequences);
    CheckRegisteredSequences(corpus, registration, sequences.Speech, sequences.Expressions);
    const OpenedSequences opened = OpenSequences(corpus, sequences.Speech);
    this->FlaggedFrames = opened.FlaggedFrames;
    this->ProjectedFrames = opened.ProjectedFrames;
    this->Used = opened.Used;
    this->LeftOut = opened.LeftOut;
    this->HasLabels = !opened.Labels.empty();

    // The weighted PCA (thesis 8.3, Eqs 8.11-8.13) of rank r's share of the
    // sequences, in order.
    const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
    const int ranks = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
    if (ranks > static_cast<int>(this->Used.size()))
    {
      throw std::runtime_error(std::to_string(ranks) + " ranks for " + std::to_string(this->Used.size()) +
        " sequences: run at most one rank per sequence");
    }
    const std::size_t first = this->Used.size() * static_cast<std::size_t>(rank) / static_cast<std::size_t>(ranks);
    const std::size_t end = this->Used.size() * static_cast<std::size_t>(rank + 1) / static_cast<std::size_t>(ranks);
    vtkNew<vtkWeightedPCA> pca;
    pca->SetController(this->Controller);
    for (std::size_t i = first; i < end; ++i)
    {
      pca->AddInputConnection(opened.Readers[i]->GetOutputPort());
      if (this->HasLabels)
      {
        pca->AddLabelsData(opened.Labels[i]);
      }
    }
    pca->SetNumberOfComponents(this->NumberOfComponents);
    pca->SetTrainEvery(this->TrainEvery);
    const long training = this->ProjectedFrames / this->TrainEvery;
    const bool randomized = this->Method == RANDOMIZED || (this->Method == AUTOMATIC && training > GramLimit);
    pca->SetMethod(this->Method == STREAMED ? vtkWeightedPCA::STREAMED
        : randomized                        ? vtkWeightedPCA::RANDOMIZED
                                            : vtkWeightedPCA::GRAM);
    pca->SetMemoryLimit(this->MemoryLimit);
    if (this->Region == "face")
    {
      pca->SetRegionToFace();
    }
    else if (this->Region != "mouth")
    {
      pca->SetRegionToWeights();
      pca->SetRegionWeights(ReadRegionFile(this->Region));
    }
    QuietMessages(pca);
    ForwardProgress(this, pca, 0.0, 0.8);
    pca->Update();
    ThrowReaderErrors(opened.Readers);
    if (*pca->GetErrorMessage())
    {
      throw std::runtime_error(corpus + ": " + pca->GetErrorMessage());
    }
    this->TrainingFrames = pca->GetNumberOfTrainingFrames();
    this->UsedMethod = pca->GetStreamed() ? "streamed" : pca->GetMethod() == vtkWeightedPCA::GRAM ? "gram" : "randomized";
    vtkDataArray* region = pca->GetOutput()->GetPointData()->GetArray(names::Region);
    for (vtkIdType v = 0; region && v < region->GetNumberOfTuples(); ++v)
    {
      this->RegionVertices += region->GetTuple1(v) > 0;
    }
    if (rank != 0)
    {
      return;
    }
    ClosedEyeFrames closedEyes;
    for (const std::string& id : opened.Used)
    {
      closedEyes.emplace_back(id, std::vector<int>());
      for (const auto& flag : registration.Find(id)->Flagged)
      {
        if (IsClosedEyesProblem(flag.second))
        {
          closedEyes.back().second.push_back(flag.first);
        }
      }
    }
    this->WriteModelFolder(pca, opened.Readers, opened.Labels, sequences.Expressions, closedEyes, out);
  }) != 0;
}

void vtkCorpusModel::WriteModelFolder(vtkWeightedPCA* pca,
  const std::vector<vtkSmartPointer<vtkRegisteredMeshReader>>& readers,
  const std::vector<vtkSmartPointer<vtkTable>>& labels, const std::vector<std::string>& expressionIds,
  const ClosedEyeFrames& closedEyes, const std::string& out)
{
  using namespace articulate;
  const std::string& corpus = this->Corpus;
  vtkNew<vtkExpressionVectors> expressions;
  expressions->SetModelConnection(pca->GetOutputPort());
  std::vector<vtkSmartPointer<vtkRegisteredMeshReader>> expressionReaders;
  AddExpressions(expressions, corpus, expressionIds, expressionReaders);
  QuietMessages(expressions);
  expressions->Update();
  ThrowReaderErrors(expressionReaders);
  if (*expressions->GetErrorMessage())
  {
    throw std::runtime_error(expressions->GetErrorMessage());
  }

  // The lids of the recorded blinks (thesis 12.2): every frame of the
  // sequences with closed eyes, flagged ones included.
  vtkNew<vtkEyelidMotion> eyelids;
  eyelids->SetModelConnection(expressions->GetOutputPort());
  std::vector<vtkSmartPointer<vtkRegisteredMeshReader>> blinkReaders;
  for (const auto& sequence : closedEyes)
  {
    if (sequence.second.empty())
    {
      continue;
    }
    auto reader = vtkSmartPointer<vtkRegisteredMeshReader>::New();
    reader->SetFileName(layout::RegisteredFrames(corpus, sequence.first).c_str());
    reader->SkipFlaggedFramesOff();
    QuietMessages(reader);
    blinkReaders.push_back(reader);
    vtkNew<vtkIntArray> frames;
    for (int f : sequence.second)
    {
      frames->InsertNextValue(f);
    }
    eyelids->AddSequence(reader->GetOutputPort(), frames);
  }
  QuietMessages(eyelids);
  eyelids->Update();
  ThrowReaderErrors(blinkReaders);
  if (*eyelids->GetErrorMessage())
  {
    throw std::runtime_error(corpus + ": the eyelid motion: " + eyelids->GetErrorMessage());
  }
  this->Blinks = eyelids->GetNumberOfBlinks();
  this->EyeVertices = eyelids->GetNumberOfOpeningVertices();

  TemporaryFolder folder(out, "vtkCorpusModel", this->Force);
  vtkNew<vtkMorphableModelWriter> writer;
  writer->SetInputConnection(eyelids->GetOutputPort());
  writer->SetFileName(layout::ModelMesh(folder.GetPath()).c_str());
  writer->SetRegionDescription(this->Region.c_str());
  writer->SetCorpus(corpus.c_str());
  writer->SetCommandLine(this->CommandLine.c_str());
  writer->SetMethodDescription(this->UsedMethod.c_str());
  QuietMessages(writer);
  if (!writer->Write())
  {
    throw std::runtime_error(writer->GetErrorMessage());
  }

  // The whole corpus projected (Eq. 8.14): the coefficient table.
  vtkNew<vtkModelProjection> projection;
  projection->SetModelConnection(pca->GetOutputPort());
  for (std::size_t i = 0; i < readers.size(); ++i)
  {
    projection->AddSequenceConnection(readers[i]->GetOutputPort());
    if (this->HasLabels)
    {
      projection->AddLabelsData(labels[i]);
    }
  }
  QuietMessages(projection);
  ForwardProgress(this, projection, 0.8, 1.0);
  projection->Update();
  ThrowReaderErrors(readers);
  if (*projection->GetErrorMessage())
  {
    throw std::runtime_error(projection->GetErrorMessage());
  }
  vtkNew<vtkCoefficientTableWriter> table;
  table->SetInputConnection(projection->GetOutputPort());
  table->SetFileName(layout::Coefficients(folder.GetPath()).c_str());
  QuietMessages(table);
  if (!table->Write())
  {
    throw std::runtime_error(table->GetErrorMessage());
  }
  folder.Commit();
  this->WrittenDirectory = out;
  this->MeanResidual = projection->GetMeanResidual();
  this->Model = vtkSmartPointer<vtkPolyData>::New();
  this->Model->ShallowCopy(eyelids->GetOutput());
  this->Coefficients = vtkSmartPointer<vtkTable>::New();
  this->Coefficients->ShallowCopy(projection->GetOutput());
}

int vtkCorpusModel::GetMethodFromName(const std::string& name)
{
  static const char* const names[] = { "automatic", "gram", "randomized", "streamed" }; // AUTOMATIC ... STREAMED
  return articulate::NameIndex(name, names);
}

void vtkCorpusModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDirectory: " << this->OutputDirectory << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "TrainEvery: " << this->TrainEvery << "\n";
  os << indent << "Region: " << this->Region << "\n";
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << " MB\n";
  os << indent << "Force: " << this->Force << "\n";
}
