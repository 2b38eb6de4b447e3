#include "vtkCorpusRegistration.h"

#include "ArticulateProvenance.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateCorpusLock.h"
#include "ArticulateJSON.h"
#include "MarkerTable.h"
#include "MarkerTracking.h"
#include "vtkAlignedCylindricalMap.h"
#include "vtkCallbackCommand.h"
#include "vtkCommonMask.h"
#include "vtkCommunicator.h"
#include "vtkCorpusManifest.h"
#include "vtkCorrespondenceResampler.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMarkerTracker.h"
#include "vtkMeshSequenceWriter.h"
#include "vtkMultiProcessController.h"
#include "vtkMultistageFlow.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRegistrationQuality.h"
#include "vtkScanSequenceReader.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <functional>
#include <memory>
#include <stdexcept>

vtkStandardNewMacro(vtkCorpusRegistration);

namespace
{
const char* const ModeNames[] = { "multistage", "absolute", "relative", "literal" };

// The scans a sequence is registered from, relative to the corpus:
// preprocessed when they exist.
std::string ScansRelativeOf(const std::string& corpus, const std::string& id)
{
  const std::string preprocessed = "preprocessed/" + id + "/scans.pvd";
  if (std::filesystem::exists(corpus + "/" + preprocessed))
  {
    return preprocessed;
  }
  const std::string raw = "sequences/" + id + "/scans.pvd";
  if (!std::filesystem::exists(corpus + "/" + raw))
  {
    throw std::runtime_error(corpus + "/" + raw + ": no scan sequence (articulate decode " + corpus + " first)");
  }
  return raw;
}

std::string ScansOf(const std::string& corpus, const std::string& id)
{
  return corpus + "/" + ScansRelativeOf(corpus, id);
}

// Before any sequence is registered: every sequence has scans, all of them
// preprocessed or none (a preprocess cut short would otherwise mix cleaned
// and raw scans silently), and no preprocessed sequence is older than the
// scans it was made from (a sequence decoded or simulated again).
void CheckScanInputs(const std::string& corpus, const std::vector<std::string>& ids)
{
  std::vector<std::string> preprocessed, raw;
  for (const std::string& id : ids)
  {
    (ScansRelativeOf(corpus, id).compare(0, 13, "preprocessed/") == 0 ? preprocessed : raw).push_back(id);
  }
  if (!preprocessed.empty() && !raw.empty())
  {
    throw std::runtime_error(corpus + "/preprocessed: holds sequence " + preprocessed.front() + " but not " +
      raw.front() + " (a preprocess run cut short?): run articulate preprocess " + corpus +
      " again, or remove preprocessed/ to register the raw scans");
  }
  for (const std::string& id : preprocessed)
  {
    articulate::Provenance made;
    const std::string folder = articulate::layout::PreprocessedFolder(corpus, id);
    if (articulate::ReadProvenance(folder, made))
    {
      articulate::CheckInputsUnchanged(corpus, made, folder);
    }
  }
}

// The first message of the inner objects that failed.
std::string FirstError(std::initializer_list<const char*> messages, const std::string& otherwise)
{
  for (const char* m : messages)
  {
    if (m && *m)
    {
      return m;
    }
  }
  return otherwise;
}

articulate::json::Value ToJSON(std::size_t index, const articulate::RegisteredSequenceSummary& s)
{
  articulate::json::Value flagged = articulate::json::Value::array();
  for (const auto& f : s.Flagged)
  {
    flagged.push_back({ f.first, f.second });
  }
  articulate::json::Value coverage = articulate::json::Value::array();
  for (const auto& c : s.EyeCoverage)
  {
    coverage.push_back({ c.first, c.second });
  }
  return { { "index", index }, { "id", s.Id }, { "frames", s.Frames }, { "valid", s.MeanValidFraction },
    { "residual", s.MeanAlignmentResidual }, { "flagged", flagged }, { "eye_coverage", coverage },
    { "closed_eye_threshold", s.ClosedEyeShare } };
}

articulate::RegisteredSequenceSummary FromJSON(const articulate::json::Value& v)
{
  articulate::RegisteredSequenceSummary s;
  s.Id = v.at("id").get<std::string>();
  s.Frames = v.at("frames").get<int>();
  s.MeanValidFraction = v.at("valid").get<double>();
  s.MeanAlignmentResidual = v.at("residual").get<double>();
  for (const auto& f : v.at("flagged"))
  {
    s.Flagged[f.at(0).get<int>()] = f.at(1).get<std::string>();
  }
  for (const auto& c : v.at("eye_coverage"))
  {
    s.EyeCoverage[c.at(0).get<int>()] = c.at(1).get<double>();
  }
  s.ClosedEyeShare = v.at("closed_eye_threshold").get<double>();
  return s;
}
} // namespace

/// The reference frame and what every sequence's pipeline takes from it.
struct vtkCorpusRegistration::Reference
{
  std::string Id;
  int Frame = 0;
  vtkSmartPointer<vtkTable> Markers;      ///< as tracked
  vtkSmartPointer<vtkTable> NamedMarkers; ///< in the alignment's form
  vtkSmartPointer<vtkImageData> Map;      ///< f_ref (cropped with Crop)
  vtkSmartPointer<vtkImageData> Scan;     ///< for ICP
  vtkSmartPointer<vtkImageData> Mask;     ///< the common mask of the maps (Crop), else null
  double AxisOrigin[3] = { 0, 0, 0 };
  double HeightRange[2] = { 0, 0 };
  std::map<std::string, Sequence>* Tracked = nullptr;
};

/// A sequence's tracked markers and their ids in the reference's.
struct vtkCorpusRegistration::Sequence
{
  vtkSmartPointer<vtkTable> Markers;
  std::vector<int> Ids;
};

namespace
{
vtkSmartPointer<vtkTable> TrackMarkers(const std::string& scans, const std::string& id, std::string& note)
{
  vtkNew<vtkScanSequenceReader> reader;
  reader->SetFileName(scans.c_str());
  vtkNew<vtkMarkerTracker> tracker;
  articulate::QuietMessages(reader);
  articulate::QuietMessages(tracker);
  tracker->SetInputConnection(reader->GetOutputPort());
  tracker->Update();
  if (*reader->GetErrorMessage() || *tracker->GetErrorMessage())
  {
    throw std::runtime_error(id + ": " + FirstError({ reader->GetErrorMessage(), tracker->GetErrorMessage() }, ""));
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->DeepCopy(tracker->GetOutput());
  note = id + ": " + std::to_string(tracker->GetNumberOfMarkers()) + " markers, " +
    std::to_string(tracker->GetNumberOfLostPositions()) + " marker-frames lost";
  return table;
}
} // namespace

vtkCorpusRegistration::vtkCorpusRegistration() = default;
vtkCorpusRegistration::~vtkCorpusRegistration() = default;

void vtkCorpusRegistration::SetController(vtkMultiProcessController* controller)
{
  if (this->Controller != controller)
  {
    this->Controller = controller;
    this->Modified();
  }
}

vtkMultiProcessController* vtkCorpusRegistration::GetController()
{
  return this->Controller;
}

bool vtkCorpusRegistration::SetModeByName(const std::string& name)
{
  for (int m = 0; m < 4; ++m)
  {
    if (name == ModeNames[m])
    {
      this->SetMode(m);
      return true;
    }
  }
  return false;
}

std::string vtkCorpusRegistration::GetModeName() const
{
  return ModeNames[this->Mode];
}

void vtkCorpusRegistration::Note(const std::string& note)
{
  std::lock_guard<std::mutex> guard(this->Lock);
  this->Notes.push_back(note);
}

void vtkCorpusRegistration::ReportFrames(int frames)
{
  std::lock_guard<std::mutex> guard(this->Lock);
  this->FramesDone += frames;
  double fraction = this->FramesTotal > 0 ? std::min(1.0, static_cast<double>(this->FramesDone) / this->FramesTotal) : 1.0;
  this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
}

void vtkCorpusRegistration::PrepareReference(Reference& ref, const std::vector<std::string>& ids)
{
  ref.Id = this->ReferenceSequence.empty() ? ids.front() : this->ReferenceSequence;
  ref.Frame = this->ReferenceFrame;
  if (std::find(ids.begin(), ids.end(), ref.Id) == ids.end())
  {
    throw std::runtime_error("the reference: no sequence '" + ref.Id + "' in " + articulate::layout::Manifest(this->Corpus));
  }
  const std::string scans = ScansOf(this->Corpus, ref.Id);
  std::string note;
  ref.Markers = TrackMarkers(scans, ref.Id, note);
  this->Note(note);
  ref.NamedMarkers = articulate::RenameMarkers(ref.Markers, {});
  vtkNew<vtkScanSequenceReader> reader;
  articulate::QuietMessages(reader);
  reader->SetFileName(scans.c_str());
  reader->UpdateInformation();
  if (ref.Frame >= reader->GetNumberOfFrames())
  {
    throw std::runtime_error("the reference: " + ref.Id + " has no frame " + std::to_string(ref.Frame));
  }
  // f_ref around its own fitted axis.
  vtkNew<vtkAlignedCylindricalMap> map;
  articulate::QuietMessages(map);
  map->SetInputConnection(reader->GetOutputPort());
  map->SetMarkersData(ref.NamedMarkers);
  map->SetReferenceMarkersData(ref.NamedMarkers);
  map->SetReferenceFrame(ref.Frame);
  map->SetMapSize(this->MapSize);
  map->UpdateTimeStep(reader->GetFrameTime(ref.Frame));
  vtkImageData* produced = map->GetOutput();
  auto* problem = vtkStringArray::SafeDownCast(produced->GetFieldData()->GetAbstractArray(articulate::names::RegistrationProblem));
  if (*map->GetErrorMessage() || *reader->GetErrorMessage() || problem)
  {
    throw std::runtime_error(ref.Id + " frame " + std::to_string(ref.Frame) + " cannot be the reference: " +
      FirstError({ reader->GetErrorMessage(), map->GetErrorMessage() }, problem ? problem->GetValue(0) : ""));
  }
  ref.Map = vtkSmartPointer<vtkImageData>::New();
  ref.Map->DeepCopy(produced);
  ref.Scan = vtkSmartPointer<vtkImageData>::New();
  ref.Scan->DeepCopy(reader->GetOutput());
  vtkDataArray* origin = ref.Map->GetFieldData()->GetArray(articulate::names::AxisOrigin);
  vtkDataArray* heights = ref.Map->GetFieldData()->GetArray(articulate::names::HeightRange);
  for (int c = 0; c < 3; ++c)
  {
    ref.AxisOrigin[c] = origin->GetTuple1(c);
  }
  for (int c = 0; c < 2; ++c)
  {
    ref.HeightRange[c] = heights->GetTuple1(c);
  }
}

namespace
{
// Markers -> alignment -> map of one sequence, as every pass builds it.
void ConfigureMap(vtkAlignedCylindricalMap* map, vtkScanSequenceReader* reader, vtkTable* markers, vtkTable* referenceMarkers,
  int referenceFrame, const int size[2], const double origin[3], const double heights[2])
{
  articulate::QuietMessages(map);
  map->SetInputConnection(reader->GetOutputPort());
  map->SetMarkersData(markers);
  map->SetReferenceMarkersData(referenceMarkers);
  map->SetReferenceFrame(referenceFrame);
  map->SetMapSize(const_cast<int*>(size));
  map->AutomaticAxisOff();
  map->SetAxisOrigin(const_cast<double*>(origin));
  map->SetHeightRange(const_cast<double*>(heights));
}
} // namespace

vtkCorpusRegistration::Sequence vtkCorpusRegistration::NameMarkers(
  const Reference& ref, const std::string& id, const std::string& scans)
{
  Sequence named;
  if (id == ref.Id)
  {
    named.Markers = ref.Markers; // the reference's own names
    return named;
  }
  std::string note;
  named.Markers = TrackMarkers(scans, id, note);
  this->Note(note);
  named.Ids =
    articulate::MatchMarkerSets(articulate::MarkersAt(ref.Markers, ref.Frame), articulate::MarkersAt(named.Markers, 0));
  return named;
}

void vtkCorpusRegistration::CropToCommonMask(Reference& ref, const std::vector<std::string>& ids, const std::vector<std::size_t>& mine)
{
  const std::size_t cells = static_cast<std::size_t>(ref.Map->GetNumberOfPoints());
  std::vector<int> mask(cells, 1);
  for (std::size_t s : mine)
  {
    const std::string& id = ids[s];
    const std::string scans = ScansOf(this->Corpus, id);
    const Sequence& named = (*ref.Tracked)[id] = this->NameMarkers(ref, id, scans);
    vtkNew<vtkScanSequenceReader> reader;
    articulate::QuietMessages(reader);
    reader->SetFileName(scans.c_str());
    vtkNew<vtkAlignedCylindricalMap> map;
    ConfigureMap(map, reader, articulate::RenameMarkers(named.Markers, named.Ids), ref.NamedMarkers, ref.Frame, this->MapSize,
      ref.AxisOrigin, ref.HeightRange);
    vtkNew<vtkCommonMask> common;
    articulate::QuietMessages(common);
    common->SetInputConnection(map->GetOutputPort());
    common->Update();
    vtkDataArray* valid = common->GetOutput()->GetPointData()->GetArray(articulate::names::Valid);
    if (!valid || static_cast<std::size_t>(valid->GetNumberOfTuples()) != cells)
    {
      throw std::runtime_error(id + ": " + FirstError({ reader->GetErrorMessage(), map->GetErrorMessage(), common->GetErrorMessage() },
                                             "its maps could not be made"));
    }
    for (std::size_t c = 0; c < cells; ++c)
    {
      mask[c] &= valid->GetTuple1(static_cast<vtkIdType>(c)) != 0 ? 1 : 0;
    }
    this->ReportFrames(reader->GetNumberOfFrames());
  }
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
  {
    std::vector<int> all(cells);
    this->Controller->AllReduce(mask.data(), all.data(), static_cast<vtkIdType>(cells), vtkCommunicator::MIN_OP);
    mask = all;
  }
  ref.Mask = vtkSmartPointer<vtkImageData>::New();
  ref.Mask->CopyStructure(ref.Map);
  vtkNew<vtkUnsignedCharArray> maskValid;
  maskValid->SetName(articulate::names::Valid);
  maskValid->SetNumberOfTuples(static_cast<vtkIdType>(cells));
  vtkNew<vtkUnsignedCharArray> cropped;
  cropped->SetName(articulate::names::Valid);
  cropped->SetNumberOfTuples(static_cast<vtkIdType>(cells));
  vtkDataArray* refValid = ref.Map->GetPointData()->GetArray(articulate::names::Valid);
  long kept = 0;
  for (std::size_t c = 0; c < cells; ++c)
  {
    const vtkIdType cell = static_cast<vtkIdType>(c);
    maskValid->SetValue(cell, static_cast<unsigned char>(mask[c]));
    const bool in = mask[c] && refValid->GetTuple1(cell) != 0;
    cropped->SetValue(cell, in ? 1 : 0);
    kept += in;
  }
  ref.Mask->GetPointData()->AddArray(maskValid);
  ref.Map->GetPointData()->AddArray(cropped);
  if (kept < 100)
  {
    throw std::runtime_error("the sequences' maps have only " + std::to_string(kept) +
      " cells in common: the heads do not overlap (check the markers, or register without cropping)");
  }
  this->NumberOfCommonCells = kept;
}

articulate::RegisteredSequenceSummary vtkCorpusRegistration::RegisterOne(
  const Reference& ref, const std::string& id, std::vector<int>& common)
{
  const std::string scans = ScansOf(this->Corpus, id);
  vtkNew<vtkScanSequenceReader> reader;
  articulate::QuietMessages(reader);
  reader->SetFileName(scans.c_str());
  reader->UpdateInformation();
  if (*reader->GetErrorMessage())
  {
    throw std::runtime_error(reader->GetErrorMessage());
  }
  const int frames = reader->GetNumberOfFrames();
  if (frames < 2)
  {
    throw std::runtime_error(scans + ": " + std::to_string(frames) + " frame(s); registration needs at least two");
  }
  // The markers, named as the reference's (tracked already by the crop pass, or now).
  const auto tracked = ref.Tracked->find(id);
  const Sequence named = tracked != ref.Tracked->end() ? tracked->second : this->NameMarkers(ref, id, scans);
  articulate::TemporaryFolder output(articulate::layout::RegisteredSequenceFolder(this->Corpus, id), "articulate register");
  const std::string& partial = output.GetPath();
  articulate::WriteMarkerTable(named.Markers, named.Ids, partial + "/markers.tsv");
  // The pipeline (thesis 8.1-8.3), streamed from the local reference f_k outwards.
  const int k = id == ref.Id ? ref.Frame : 0;
  vtkNew<vtkAlignedCylindricalMap> map;
  ConfigureMap(map, reader, articulate::RenameMarkers(named.Markers, named.Ids), ref.NamedMarkers, ref.Frame, this->MapSize,
    ref.AxisOrigin, ref.HeightRange);
  if (this->RefineWithICP)
  {
    map->RefineWithICPOn();
    map->SetReferenceScanData(ref.Scan);
  }
  if (ref.Mask)
  {
    map->SetMaskData(ref.Mask);
  }
  vtkNew<vtkMultistageFlow> flow;
  articulate::QuietMessages(flow);
  flow->SetInputConnection(map->GetOutputPort());
  if (id != ref.Id)
  {
    flow->SetInputData(1, ref.Map); // through G_k to the global reference
  }
  flow->SetLocalReferenceFrame(k);
  flow->SetMode(this->Mode);
  flow->SetPyramidLevels(this->PyramidLevels);
  flow->SetClosedEyeShare(this->ClosedEyeShare); // the hold across blinks sees what the flags see
  flow->SetClosedEyeContrastLoss(this->ClosedEyeContrastLoss);
  vtkNew<vtkCorrespondenceResampler> resample;
  articulate::QuietMessages(resample);
  resample->SetInputConnection(0, map->GetOutputPort());
  resample->SetInputConnection(1, flow->GetOutputPort());
  resample->SetInputData(2, ref.Map);
  vtkNew<vtkRegistrationQuality> quality;
  articulate::QuietMessages(quality);
  quality->SetInputConnection(resample->GetOutputPort());
  quality->SetReferenceMapData(ref.Map);
  quality->SetFrameMapConnection(map->GetOutputPort());
  quality->SetFlowConnection(flow->GetOutputPort());
  quality->SetLocalReferenceFrame(k); // the eyes judged against those f_k shows open
  quality->SetMinimumValidFraction(this->MinimumValidFraction);
  quality->SetClosedEyeContrastLoss(this->ClosedEyeContrastLoss);
  quality->SetClosedEyeShare(this->ClosedEyeShare);
  vtkNew<vtkMeshSequenceWriter> writer;
  articulate::QuietMessages(writer);
  writer->SetInputConnection(quality->GetOutputPort());
  writer->SetDirectory(partial.c_str());
  writer->SetStartTimeStep(k);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(this);
  progress->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<vtkCorpusRegistration*>(self)->ReportFrames(1); });
  writer->AddObserver(vtkCommand::ProgressEvent, progress);
  if (!writer->Write())
  {
    throw std::runtime_error(id + ": " + FirstError({ reader->GetErrorMessage(), map->GetErrorMessage(), flow->GetErrorMessage(),
                                           resample->GetErrorMessage(), quality->GetErrorMessage() },
                                           writer->GetErrorMessage()));
  }
  // What these meshes were made from and how, for the stages after this one.
  articulate::Provenance made;
  made.Stage = "register";
  made.Inputs = articulate::RecordCollection(this->Corpus, ScansRelativeOf(this->Corpus, id));
  made.Settings = { { "map_size", { this->MapSize[0], this->MapSize[1] } }, { "mode", this->GetModeName() },
    { "reference_sequence", ref.Id }, { "reference_frame", ref.Frame }, { "levels", this->PyramidLevels },
    { "crop", this->Crop }, { "icp", this->RefineWithICP } };
  articulate::WriteProvenance(partial, made);
  output.Commit();
  common = quality->GetCommonVertices();
  return quality->GetSummary(id, frames);
}

namespace
{
// The registration summaries of every rank (one JSON line a sequence) on
// rank 0; whether any rank failed, on all; the common vertices over every
// rank's sequences (a rank without any counts as all 1), on all.
std::string GatherOnFirstRank(vtkMultiProcessController* mpi, const std::string& local, int& failed,
  std::vector<int>& common, vtkImageData* referenceMap)
{
  const int ranks = mpi->GetNumberOfProcesses();
  const vtkIdType length = static_cast<vtkIdType>(local.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  mpi->Gather(&length, lengths.data(), 1, 0);
  vtkIdType total = 0;
  for (int r = 0; r < ranks; ++r)
  {
    offsets[static_cast<std::size_t>(r)] = total;
    total += lengths[static_cast<std::size_t>(r)];
  }
  std::vector<char> gathered(static_cast<std::size_t>(std::max<vtkIdType>(1, total)));
  mpi->GatherV(local.data(), gathered.data(), length, lengths.data(), offsets.data(), 0);
  int anyFailed = 0;
  mpi->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
  failed = anyFailed;
  if (common.empty())
  {
    vtkDataArray* valid = referenceMap->GetPointData()->GetArray(articulate::names::Valid);
    long vertices = 0;
    for (vtkIdType c = 0; c < valid->GetNumberOfTuples(); ++c)
    {
      vertices += valid->GetTuple1(c) != 0;
    }
    common.assign(static_cast<std::size_t>(vertices), 1);
  }
  std::vector<int> reduced(common.size());
  mpi->AllReduce(common.data(), reduced.data(), static_cast<vtkIdType>(common.size()), vtkCommunicator::MIN_OP);
  common = reduced;
  return std::string(gathered.data(), static_cast<std::size_t>(total));
}

// The common mask (thesis 8.2) as an image on the reference grid: Valid 1
// at the reference's valid cells that every frame of every sequence has
// (`common`, one entry per valid cell of the reference), written atomically.
// Returns the number of common cells.
long WriteCommonMask(vtkImageData* referenceMap, const std::vector<int>& common, const std::string& maskFile)
{
  vtkNew<vtkImageData> mask;
  mask->CopyStructure(referenceMap);
  vtkNew<vtkUnsignedCharArray> maskValid;
  maskValid->SetName(articulate::names::Valid);
  maskValid->SetNumberOfTuples(mask->GetNumberOfPoints());
  maskValid->Fill(0);
  vtkDataArray* refValid = referenceMap->GetPointData()->GetArray(articulate::names::Valid);
  long commonCount = 0;
  for (vtkIdType c = 0, v = 0; c < mask->GetNumberOfPoints(); ++c)
  {
    if (refValid->GetTuple1(c))
    {
      const int in = static_cast<std::size_t>(v) < common.size() ? common[static_cast<std::size_t>(v)] : 0;
      maskValid->SetValue(c, static_cast<unsigned char>(in));
      commonCount += in;
      ++v;
    }
  }
  mask->GetPointData()->AddArray(maskValid);
  vtkNew<vtkXMLImageDataWriter> maskWriter;
  articulate::QuietMessages(maskWriter);
  maskWriter->SetInputData(mask);
  maskWriter->SetFileName((maskFile + ".partial").c_str());
  if (!maskWriter->Write() || std::rename((maskFile + ".partial").c_str(), maskFile.c_str()) != 0)
  {
    std::remove((maskFile + ".partial").c_str());
    throw std::runtime_error(maskFile + ": could not be written (disk full?)");
  }
  return commonCount;
}
} // namespace

void vtkCorpusRegistration::RegisterSequences(const Reference& ref, const std::vector<std::string>& ids,
  const std::vector<std::size_t>& mine, std::vector<articulate::RegisteredSequenceSummary>& results,
  std::vector<std::string>& failures, std::vector<int>& common)
{
  auto registerRange = [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType m = begin; m < end; ++m)
    {
      const std::size_t s = mine[static_cast<std::size_t>(m)];
      try
      {
        std::vector<int> vertices;
        results[s] = this->RegisterOne(ref, ids[s], vertices);
        std::lock_guard<std::mutex> guard(this->Lock);
        if (common.empty())
        {
          common = vertices;
        }
        for (std::size_t v = 0; v < common.size() && v < vertices.size(); ++v)
        {
          common[v] &= vertices[v];
        }
      }
      catch (const std::exception& e)
      {
        failures[s] = e.what();
      }
    }
  };
  if (this->NumberOfThreads > 1 && mine.size() > 1)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config(this->NumberOfThreads),
      [&] { vtkSMPTools::For(0, static_cast<vtkIdType>(mine.size()), 1, registerRange); });
  }
  else
  {
    registerRange(0, static_cast<vtkIdType>(mine.size()));
  }
}

bool vtkCorpusRegistration::Run()
{
  this->Summary = articulate::RegistrationSummary();
  this->Notes.clear();
  this->NumberOfCommonCells = 0;
  this->FramesDone = this->FramesTotal = 0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->Corpus.empty())
    {
      throw std::runtime_error("vtkCorpusRegistration: no Corpus");
    }
    if (this->MapSize[0] < 16 || this->MapSize[1] < 16)
    {
      throw std::runtime_error("the map of " + std::to_string(this->MapSize[0]) + "x" + std::to_string(this->MapSize[1]) +
        " cells is smaller than 16x16");
    }
    if (!std::filesystem::exists(layout::Manifest(this->Corpus)))
    {
      throw std::runtime_error(this->Corpus + ": not a corpus (no corpus.json)");
    }
    vtkNew<vtkCorpusManifest> manifest;
    if (!manifest->Read(layout::Manifest(this->Corpus)))
    {
      throw std::runtime_error(manifest->GetErrorMessage());
    }
    std::vector<std::string> ids;
    for (int s = 0; s < manifest->GetNumberOfSequences(); ++s)
    {
      ids.push_back(manifest->GetSequenceId(s));
    }
    if (ids.empty())
    {
      throw std::runtime_error(layout::Manifest(this->Corpus) + ": no sequences");
    }
    const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
    const int ranks = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
    this->NumberOfProcesses = ranks;
    // One run at a time writes into a corpus: rank 0 holds the lock for all.
    const auto lock = LockOnFirstRank(this->Corpus, "register", rank,
      ranks > 1 ? std::function<void(int&)>([this](int& locked) { this->Controller->Broadcast(&locked, 1, 0); }) : nullptr);
    CheckScanInputs(this->Corpus, ids);
    MakeDirectories(layout::RegisteredFolder(this->Corpus));
    std::map<std::string, Sequence> tracked;
    Reference ref;
    ref.Tracked = &tracked;
    this->PrepareReference(ref, ids);
    // Sequence s on rank s mod ranks.
    std::vector<std::size_t> mine;
    for (std::size_t s = 0; s < ids.size(); ++s)
    {
      if (static_cast<int>(s % static_cast<std::size_t>(ranks)) == rank)
      {
        mine.push_back(s);
        this->FramesTotal += std::max(0, manifest->GetSequenceNumberOfFrames(static_cast<int>(s))) * (this->Crop ? 2 : 1);
      }
    }
    if (this->Crop)
    {
      this->CropToCommonMask(ref, ids, mine);
    }
    // The sequences, NumberOfThreads at a time.
    std::vector<RegisteredSequenceSummary> results(ids.size());
    std::vector<std::string> failures(ids.size());
    std::vector<int> common; // AND over this rank's sequences
    this->RegisterSequences(ref, ids, mine, results, failures, common);
    std::string failure;
    for (std::size_t s : mine)
    {
      if (!failures[s].empty() && failure.empty())
      {
        failure = failures[s];
      }
    }
    // The summaries gathered on rank 0, one JSON line each.
    std::string local;
    for (std::size_t s : mine)
    {
      if (failures[s].empty())
      {
        local += ToJSON(s, results[s]).dump() + "\n";
      }
    }
    std::string all = local;
    int failed = failure.empty() ? 0 : 1;
    if (ranks > 1)
    {
      all = GatherOnFirstRank(this->Controller, local, failed, common, ref.Map);
    }
    if (!failure.empty())
    {
      throw std::runtime_error(failure);
    }
    if (failed)
    {
      throw std::runtime_error("another process failed (its message is above)");
    }
    if (rank != 0)
    {
      return;
    }
    std::map<std::size_t, RegisteredSequenceSummary> ordered;
    std::istringstream lines(all);
    std::string line;
    while (std::getline(lines, line))
    {
      const json::Value v = json::Value::parse(line);
      ordered[v.at("index").get<std::size_t>()] = FromJSON(v);
    }
    // The common mask on the reference grid: the cells every frame of every
    // sequence has (thesis 8.2: the scans are cropped to it).
    const long commonCount = WriteCommonMask(ref.Map, common, layout::CommonMask(this->Corpus));
    RegistrationSummary& summary = this->Summary;
    summary.ReferenceSequence = ref.Id;
    summary.ReferenceFrame = ref.Frame;
    summary.MapSize[0] = this->MapSize[0];
    summary.MapSize[1] = this->MapSize[1];
    summary.Mode = this->GetModeName();
    summary.CommonMaskVertices = commonCount;
    for (auto& entry : ordered)
    {
      summary.Sequences.push_back(entry.second);
    }
    WriteRegistrationSummary(summary, layout::RegistrationSummary(this->Corpus));
  }) != 0;
}

void vtkCorpusRegistration::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Reference: " << (this->ReferenceSequence.empty() ? "(first)" : this->ReferenceSequence) << " frame "
     << this->ReferenceFrame << "\n";
  os << indent << "Mode: " << this->GetModeName() << "\n";
  os << indent << "MapSize: " << this->MapSize[0] << " x " << this->MapSize[1] << "\n";
  os << indent << "PyramidLevels: " << this->PyramidLevels << "\n";
  os << indent << "Crop: " << this->Crop << ", RefineWithICP: " << this->RefineWithICP << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MinimumValidFraction: " << this->MinimumValidFraction << ", ClosedEyeContrastLoss: "
     << this->ClosedEyeContrastLoss << ", ClosedEyeShare: " << this->ClosedEyeShare << "\n";
}
