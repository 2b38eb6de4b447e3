#include "ArticulateRegistrationCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateCollectionFile.h"
#include "ArticulateImageFiles.h"
#include "vtkArticulateArrayNames.h"
#include "vtkArticulateAtomicFile.h"
#include "vtkCorrespondenceResampler.h"
#include "vtkCylindricalProjection.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMPIController.h"
#include "vtkMarkerTable.h"
#include "vtkMarkerTracker.h"
#include "vtkMarkerTracking.h"
#include "vtkMultistageFlowEstimation.h"
#include "vtkPolyData.h"
#include "vtkRigidHeadAlignment.h"
#include "vtkScanSequenceReader.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkDataArray.h"
#include "vtkFlowMapArrays.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "ArticulateCorpusLayout.h"
#include "vtkNew.h"
#include "vtkMorphableModelReader.h"
#include "vtkRegistrationAccuracy.h"
#include "vtkOpticalFlow.h"
#include "vtkOpticalFlowEstimation.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <thread>
#include <memory>
#include <mutex>
#include <limits>
#include <algorithm>
#include <sstream>

namespace articulate
{
namespace cli
{
namespace
{
struct FlowOptions
{
  std::string A, B, Out, Channels;
  int Levels = 0, Window = 5, Iterations = 3, Sweeps = 30;
  double Contrast = 0.01;
  bool Laplacian = false;
};

bool EndsWith(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// A map (.vti) or any image VTK reads (PNG, JPEG, TIFF, PNM, ...).
vtkSmartPointer<vtkImageData> ReadMap(const std::string& file)
{
  if (!Exists(file))
  {
    throw CommandError(file + ": no such file");
  }
  vtkSmartPointer<vtkImageData> image;
  if (EndsWith(file, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else
  {
    // The factory asks every reader whether it can read the file; some warn.
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    vtkSmartPointer<vtkImageReader2> reader;
    reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
    vtkObject::SetGlobalWarningDisplay(warnings);
    if (!reader)
    {
      throw CommandError(file + ": not an image VTK can read (PNG, JPEG, TIFF, PNM, BMP) nor a .vti map");
    }
    if (HasPNGSignature(file))
    {
      CheckPNGFile(file);
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  if (!image || image->GetNumberOfPoints() == 0)
  {
    throw CommandError(file + ": could not be read (empty or damaged)");
  }
  if (image->GetDimensions()[2] != 1)
  {
    throw CommandError(file + ": a volume, not a 2D map");
  }
  return image;
}

// The channels to match: as asked; else a map's Radius and Texture; else the
// image's scalars (all their components).
std::vector<std::string> ChannelsOf(vtkImageData* image, const std::string& asked, const std::string& file)
{
  std::vector<std::string> names;
  if (!asked.empty())
  {
    std::stringstream in(asked);
    std::string name;
    while (std::getline(in, name, ','))
    {
      if (!image->GetPointData()->GetArray(name.c_str()))
      {
        throw CommandError(file + ": no point array '" + name + "' (--channels)");
      }
      names.push_back(name);
    }
    return names;
  }
  if (image->GetPointData()->GetArray(names::Radius) && image->GetPointData()->GetArray(names::Texture))
  {
    return { names::Radius, names::Texture };
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    scalars = image->GetPointData()->GetArray(0);
  }
  if (!scalars || !scalars->GetName())
  {
    throw CommandError(file + ": no array to match");
  }
  return { scalars->GetName() };
}

void RunFlow(const FlowOptions& o)
{
  if (!EndsWith(o.Out, ".flo") && !EndsWith(o.Out, ".vti"))
  {
    throw CommandError("--out '" + o.Out + "': give a .flo (Middlebury) or .vti (flow field) file");
  }
  CheckOutputAgainstInputs(o.Out, { o.A, o.B });
  vtkSmartPointer<vtkImageData> a = ReadMap(o.A), b = ReadMap(o.B);
  const int* da = a->GetDimensions();
  const int* db = b->GetDimensions();
  if (da[0] != db[0] || da[1] != db[1])
  {
    throw CommandError(o.A + " is " + std::to_string(da[0]) + "x" + std::to_string(da[1]) + ", " + o.B + " " +
      std::to_string(db[0]) + "x" + std::to_string(db[1]) + ": the two must be the same size");
  }
  const std::vector<std::string> channels = ChannelsOf(a, o.Channels, o.A);
  for (const std::string& name : channels)
  {
    if (!b->GetPointData()->GetArray(name.c_str()))
    {
      throw CommandError(o.B + ": no point array '" + name + "' (" + o.A + " has it)");
    }
  }
  vtkNew<vtkOpticalFlow> flow;
  ObserveErrors(flow);
  flow->SetInputData(0, a);
  flow->SetInputData(1, b);
  for (const std::string& name : channels)
  {
    flow->AddChannel(name.c_str());
  }
  flow->SetPyramidLevels(o.Levels);
  flow->SetWindowSize(o.Window);
  flow->SetIterations(o.Iterations);
  flow->SetRelaxationSweeps(o.Sweeps);
  flow->SetMinimumContrast(o.Contrast);
  flow->SetPyramidType(o.Laplacian ? vtkOpticalFlow::LAPLACIAN : vtkOpticalFlow::GAUSSIAN);
  flow->Update();
  if (*flow->GetErrorMessage())
  {
    throw CommandError(flow->GetErrorMessage());
  }
  vtkImageData* field = flow->GetOutput();
  const FlowField f = ReadFlowField(field, "the flow");
  if (EndsWith(o.Out, ".flo"))
  {
    WriteFlo(o.Out, f);
  }
  else
  {
    // Written beside, then renamed: nothing half-written under the name.
    const std::string partial = o.Out + ".partial";
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(field);
    writer->SetFileName(partial.c_str());
    if (!writer->Write() || std::rename(partial.c_str(), o.Out.c_str()) != 0)
    {
      std::remove(partial.c_str());
      throw CommandError(o.Out + ": could not be written");
    }
  }
  double mean = 0;
  long reliable = 0;
  for (std::size_t c = 0; c < f.U.size(); ++c)
  {
    mean += std::hypot(f.U[c], f.V[c]);
    reliable += f.Reliable.empty() ? 0 : f.Reliable[c];
  }
  char line[256];
  std::snprintf(line, sizeof(line), "[flow] %dx%d, mean displacement %.2f px, %.0f%% of the vectors reliable -> %s", f.Width,
    f.Height, mean / std::max<std::size_t>(1, f.U.size()), 100.0 * reliable / std::max<std::size_t>(1, f.U.size()),
    o.Out.c_str());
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

// What one sequence's registration leaves for the summary.
struct SequenceSummary
{
  std::string Id;
  int Frames = 0;
  double MeanValidFraction = 0.0, MeanAlignmentResidual = 0.0;
  std::vector<std::pair<int, std::string>> Flagged;
  /// Per vertex: 1 where every frame of the sequence had data (the common mask).
  std::vector<int> Common;
  std::string Json() const
  {
    std::ostringstream out;
    out.precision(6);
    out << "{\"id\": \"" << this->Id << "\", \"frames\": " << this->Frames << ", \"mean_valid_fraction\": "
        << this->MeanValidFraction << ", \"mean_alignment_residual_mm\": " << this->MeanAlignmentResidual
        << ", \"flagged\": [";
    for (std::size_t k = 0; k < this->Flagged.size(); ++k)
    {
      out << (k ? ", " : "") << "{\"frame\": " << this->Flagged[k].first << ", \"reason\": \"" << this->Flagged[k].second << "\"}";
    }
    out << "]}";
    return out.str();
  }
};

std::string ScansOf(const std::string& corpus, const std::string& id)
{
  const std::string preprocessed = corpus + "/preprocessed/" + id + "/scans.pvd";
  if (Exists(preprocessed))
  {
    return preprocessed;
  }
  const std::string raw = corpus + "/sequences/" + id + "/scans.pvd";
  if (!Exists(raw))
  {
    throw CommandError(raw + ": no scan sequence (articulate decode " + corpus + " first)");
  }
  return raw;
}

std::size_t CountValid(vtkImageData* map)
{
  vtkDataArray* valid = map->GetPointData()->GetArray(names::Valid);
  std::size_t n = 0;
  for (vtkIdType c = 0; valid && c < valid->GetNumberOfTuples(); ++c)
  {
    n += valid->GetTuple1(c) != 0;
  }
  return n;
}

struct Reference
{
  std::string Id, MarkersFile;
  int Frame = 0;
  vtkSmartPointer<vtkTable> Markers;
  vtkSmartPointer<vtkImageData> Map;
  vtkSmartPointer<vtkImageData> Scan; ///< the reference frame's scan (for --icp)
  /// The corpus's common mask over the map cells (empty: no cropping).
  std::vector<std::uint8_t> Crop;
  double AxisOrigin[3] = { 0, 0, 0 }, HeightRange[2] = { 0, 0 };
  /// The eyes' darkest cells (irises, pupils) as registered vertices, with
  /// the reference's texture there: where they turn bright, the lids are down.
  std::vector<std::pair<vtkIdType, double>> EyeVertices;
};

// The darkest 2 % of the reference's valid cells in the upper half of the
// map: the irises and pupils (the shadow beside the nose is invalid).
void FindEyes(Reference& ref)
{
  vtkDataArray* valid = ref.Map->GetPointData()->GetArray(names::Valid);
  vtkDataArray* texture = ref.Map->GetPointData()->GetArray(names::Texture);
  const int w = ref.Map->GetDimensions()[0], h = ref.Map->GetDimensions()[1];
  std::vector<std::pair<double, vtkIdType>> upper;
  vtkIdType vertex = 0;
  for (vtkIdType c = 0; c < ref.Map->GetNumberOfPoints(); ++c)
  {
    if (!valid->GetTuple1(c))
    {
      continue;
    }
    if (c / w > h / 2)
    {
      upper.emplace_back(texture->GetTuple1(c), vertex);
    }
    ++vertex;
  }
  std::sort(upper.begin(), upper.end());
  for (std::size_t k = 0; k < upper.size() / 50; ++k)
  {
    ref.EyeVertices.emplace_back(upper[k].second, upper[k].first);
  }
}

vtkSmartPointer<vtkTable> TrackMarkers(const std::string& scans, const std::string& id)
{
  vtkNew<vtkScanSequenceReader> reader;
  reader->SetFileName(scans.c_str());
  vtkNew<vtkMarkerTracker> tracker;
  ObserveErrors(tracker);
  tracker->SetInputConnection(reader->GetOutputPort());
  tracker->Update();
  if (*tracker->GetErrorMessage())
  {
    throw CommandError(id + ": " + tracker->GetErrorMessage());
  }
  vtkSmartPointer<vtkTable> table = vtkSmartPointer<vtkTable>::New();
  table->DeepCopy(tracker->GetOutput());
  Verbose("[register] " + id + ": " + std::to_string(tracker->GetNumberOfMarkers()) + " markers, " +
    std::to_string(tracker->GetNumberOfLostPositions()) + " marker-frames lost");
  return table;
}

void ParseMapSize(const std::string& text, int size[2])
{
  ParseSize(text, size[0], size[1], "--map");
  if (size[0] < 16 || size[1] < 16)
  {
    throw CommandError("--map '" + text + "' is smaller than 16x16");
  }
}

// A sequence's tracked markers and their names in the reference's (empty:
// the reference's own).
struct NamedMarkers
{
  vtkSmartPointer<vtkTable> Table;
  std::vector<int> Ids;
};

NamedMarkers TrackAndName(const RegisterOptions& o, const std::string& id, const Reference& ref)
{
  NamedMarkers m;
  m.Table = id == ref.Id ? ref.Markers : TrackMarkers(ScansOf(o.Corpus, id), id);
  if (id != ref.Id)
  {
    m.Ids = MatchMarkerSets(MarkersAt(ref.Markers, ref.Frame), MarkersAt(m.Table, 0));
  }
  return m;
}

/// `known`: the markers tracked already (the --crop pass), else nullptr.
SequenceSummary RegisterOne(const RegisterOptions& o, const std::string& id, const Reference& ref, const NamedMarkers* known)
{
  const std::string scans = ScansOf(o.Corpus, id);
  int size[2];
  ParseMapSize(o.MapSize, size);
  vtkNew<vtkScanSequenceReader> reader;
  reader->SetFileName(scans.c_str());
  reader->UpdateInformation();
  if (*reader->GetErrorMessage())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  const int frames = reader->GetNumberOfFrames();
  if (frames < 2)
  {
    throw CommandError(scans + ": " + std::to_string(frames) + " frame(s); registration needs at least two");
  }
  // Markers, named as the reference's.
  const std::string folder = o.Corpus + "/registered/" + id;
  TemporaryFolder output(folder, "articulate register");
  const std::string& partial = output.GetPath();
  MakeDirectories(partial + "/frames");
  const NamedMarkers markers = known ? *known : TrackAndName(o, id, ref);
  WriteMarkerTable(markers.Table, markers.Ids, partial + "/markers.tsv");
  // Aligned to the reference frame, mapped around the reference's axis.
  vtkNew<vtkRigidHeadAlignment> align;
  ObserveErrors(align);
  align->SetInputConnection(reader->GetOutputPort());
  align->SetMarkersFileName((partial + "/markers.tsv").c_str());
  align->SetReferenceMarkersFileName(ref.MarkersFile.c_str());
  align->SetReferenceFrame(ref.Frame);
  if (o.Icp)
  {
    align->RefineWithICPOn();
    align->SetInputData(1, ref.Scan);
  }
  vtkNew<vtkCylindricalProjection> project;
  ObserveErrors(project);
  project->SetInputConnection(align->GetOutputPort());
  project->SetMapSize(size);
  project->SetPhiRange(-1.2, 1.2);
  project->AutomaticAxisOff();
  project->SetAxisOrigin(const_cast<double*>(ref.AxisOrigin));
  project->SetHeightRange(const_cast<double*>(ref.HeightRange));
  SequenceSummary summary;
  summary.Id = id;
  summary.Frames = frames;
  std::map<int, std::string> problems;
  vtkSmartPointer<vtkImageData> last;
  FlowMap lastMap; // last's channels, read once for the flow and G_k
  int lastIndex = -1;
  double residuals = 0;
  int aligned = 0;
  auto frame = [&](int i) {
    project->UpdateTimeStep(reader->GetFrameTime(i));
    last = vtkSmartPointer<vtkImageData>::New();
    lastIndex = i;
    if (*align->GetErrorMessage() || *project->GetErrorMessage())
    {
      // Flagged, and registered as an empty map (no cell valid) so that the
      // sequence goes on.
      problems[i] = *align->GetErrorMessage() ? align->GetErrorMessage() : project->GetErrorMessage();
      last->DeepCopy(ref.Map);
      vtkDataArray* valid = last->GetPointData()->GetArray(names::Valid);
      for (vtkIdType c = 0; c < valid->GetNumberOfTuples(); ++c)
      {
        valid->SetTuple1(c, 0);
      }
    }
    else
    {
      last->DeepCopy(project->GetOutput());
      residuals += align->GetOutput()->GetFieldData()->GetArray("AlignmentResidual")->GetTuple1(0);
      ++aligned;
    }
    if (!ref.Crop.empty())
    {
      // Cropped to the corpus's common mask before the flow (thesis 8.2).
      vtkDataArray* valid = last->GetPointData()->GetArray(names::Valid);
      for (vtkIdType c = 0; c < valid->GetNumberOfTuples(); ++c)
      {
        if (!ref.Crop[static_cast<std::size_t>(c)])
        {
          valid->SetTuple1(c, 0);
        }
      }
    }
    lastMap = ReadFlowMap(last, { names::Radius, names::Texture }, id + " frame " + std::to_string(i));
    return lastMap;
  };
  MultistageOptions options;
  options.Mode = o.Mode == "absolute" ? MultistageOptions::AbsoluteOnly
    : o.Mode == "relative"            ? MultistageOptions::RelativeOnly
    : o.Mode == "literal"             ? MultistageOptions::Literal
                                      : MultistageOptions::Multistage;
  options.Flow.Levels = o.Levels;
  const int k = id == ref.Id ? ref.Frame : 0;
  const FlowMap reference = ReadFlowMap(ref.Map, { names::Radius, names::Texture }, "the reference map");
  FlowField toLocal; // G_k
  std::vector<double> validFraction(static_cast<std::size_t>(frames), 0.0);
  ProgressReporter progress("registering " + id);
  int done = 0;
  auto write = [&](int i, const FlowField& f) {
    if (i != lastIndex)
    {
      throw std::logic_error("frame order");
    }
    if (i == k)
    {
      toLocal = id == ref.Id ? ConstantFlow(reference.Width, reference.Height, 0, 0)
                             : AlignToReference(reference, lastMap, nullptr, options);
    }
    vtkNew<vtkImageData> flowImage;
    flowImage->CopyStructure(ref.Map);
    WriteFlowField(flowImage, ComposeFlows(toLocal, f));
    vtkNew<vtkCorrespondenceResampler> resample;
    resample->SetInputData(0, last);
    resample->SetInputData(1, flowImage);
    resample->SetInputData(2, ref.Map);
    resample->Update();
    if (*resample->GetErrorMessage())
    {
      throw CommandError(id + " frame " + std::to_string(i) + ": " + resample->GetErrorMessage());
    }
    vtkPolyData* mesh = resample->GetOutput();
    const double fraction = mesh->GetFieldData()->GetArray("ValidFraction")->GetTuple1(0);
    vtkDataArray* vertexValid = mesh->GetPointData()->GetArray(names::Valid);
    if (summary.Common.empty())
    {
      summary.Common.assign(static_cast<std::size_t>(vertexValid->GetNumberOfTuples()), 1);
    }
    for (vtkIdType v = 0; v < vertexValid->GetNumberOfTuples(); ++v)
    {
      summary.Common[static_cast<std::size_t>(v)] &= vertexValid->GetTuple1(v) != 0 ? 1 : 0;
    }
    validFraction[static_cast<std::size_t>(i)] = fraction;
    if (!problems.count(i) && fraction < 0.7)
    {
      problems[i] = "only " + std::to_string(static_cast<int>(std::round(100 * fraction))) +
        " % of the reference's vertices found in the frame";
    }
    // Closed eyes break the mapping (thesis Fig. 8.5): the irises' vertices
    // much brighter than the reference's.
    vtkDataArray* registeredTexture = mesh->GetPointData()->GetArray(names::Texture);
    int seen = 0, covered = 0;
    for (const auto& eye : ref.EyeVertices)
    {
      if (eye.first < vertexValid->GetNumberOfTuples() && vertexValid->GetTuple1(eye.first))
      {
        ++seen;
        covered += registeredTexture->GetTuple1(eye.first) > eye.second + 30.0;
      }
    }
    if (!problems.count(i) && seen > 0 && covered > 0.2 * seen)
    {
      problems[i] = "the eyes look closed (" + std::to_string(100 * covered / seen) +
        " % of the irises covered): the mapping breaks there (thesis Fig. 8.5)";
    }
    vtkNew<vtkIntArray> flagged;
    flagged->SetName("Flagged");
    flagged->InsertNextValue(problems.count(i) ? 1 : 0);
    mesh->GetFieldData()->AddArray(flagged);
    vtkNew<vtkDoubleArray> time;
    time->SetName(names::Time);
    time->InsertNextValue(reader->GetFrameTime(i));
    mesh->GetFieldData()->AddArray(time);
    char name[64];
    std::snprintf(name, sizeof(name), "/frames/frame_%05d.vtp", i);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mesh);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToLZ4();
    writer->SetFileName((partial + name).c_str());
    if (!writer->Write())
    {
      throw CommandError(partial + name + ": could not be written");
    }
    progress.Report(static_cast<double>(++done) / frames);
  };
  try
  {
    RegisterSequence(0, frames - 1, k, frame, write, options);
  }
  catch (const std::runtime_error& e)
  {
    throw CommandError(id + ": " + e.what());
  }
  progress.Finish();
  std::vector<CollectionEntry> entries(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i)
  {
    char name[64];
    std::snprintf(name, sizeof(name), "frames/frame_%05d.vtp", i);
    entries[static_cast<std::size_t>(i)] = { reader->GetFrameTime(i), name };
  }
  WriteCollection(partial + "/frames.pvd", entries);
  output.Commit();
  double sum = 0;
  for (double f : validFraction)
  {
    sum += f;
  }
  summary.MeanValidFraction = sum / frames;
  summary.MeanAlignmentResidual = residuals / std::max(1, aligned);
  // One line per kind of problem, not one per frame (-v lists each frame).
  std::map<std::string, std::vector<int>> kinds;
  for (const auto& p : problems)
  {
    summary.Flagged.emplace_back(p.first, p.second);
    Verbose("[register] " + id + ": frame " + std::to_string(p.first) + " flagged: " + p.second);
    // The kind: the reason without its per-frame figures.
    const std::string kind = std::regex_replace(
      std::regex_replace(p.second, std::regex(R"(\s*\([^()]*%[^()]*\))"), ""), std::regex("only [0-9]+ %"), "too few");
    kinds[kind].push_back(p.first);
  }
  for (const auto& kind : kinds)
  {
    Say("[register] " + id + ": " + std::to_string(kind.second.size()) + " frame" + (kind.second.size() > 1 ? "s" : "") +
      " flagged (" + FrameRanges(kind.second) + "): " + kind.first);
  }
  return summary;
}

void RunRegister(const RegisterOptions& o)
{
  if (o.Mode != "multistage" && o.Mode != "absolute" && o.Mode != "relative" && o.Mode != "literal")
  {
    throw CommandError("--mode '" + o.Mode + "' is not multistage, literal, absolute or relative");
  }
  int size[2];
  ParseMapSize(o.MapSize, size);
  const std::string manifestFile = o.Corpus + "/corpus.json";
  const std::vector<std::string> ids = CorpusSequenceIds(o.Corpus);
  if (ids.empty())
  {
    throw CommandError(manifestFile + ": no sequences");
  }
  vtkSmartPointer<vtkMPIController> mpi;
  int rank = 0, ranks = 1;
  if (o.Mpi)
  {
    mpi = vtkSmartPointer<vtkMPIController>::New();
    mpi->Initialize(nullptr, nullptr, 0);
    rank = mpi->GetLocalProcessId();
    ranks = mpi->GetNumberOfProcesses();
  }
  // The reference: ID:FRAME, by default the first sequence's first frame
  // (the still start: mouth closed, neutral).
  Reference ref;
  ref.Id = ids[0];
  if (!o.Reference.empty())
  {
    const std::size_t colon = o.Reference.rfind(':');
    ref.Id = o.Reference.substr(0, colon);
    if (colon != std::string::npos)
    {
      try
      {
        ref.Frame = std::stoi(o.Reference.substr(colon + 1));
      }
      catch (const std::exception&)
      {
        throw CommandError("--reference '" + o.Reference + "' is not ID:FRAME");
      }
    }
    if (std::find(ids.begin(), ids.end(), ref.Id) == ids.end())
    {
      throw CommandError("--reference: no sequence '" + ref.Id + "' in " + manifestFile);
    }
  }
  MakeDirectories(o.Corpus + "/registered");
  const std::string scans = ScansOf(o.Corpus, ref.Id);
  ref.Markers = TrackMarkers(scans, ref.Id);
  ref.MarkersFile = o.Corpus + "/registered/.reference-markers-" + std::to_string(rank) + ".tsv";
  WriteMarkerTable(ref.Markers, {}, ref.MarkersFile);
  {
    vtkNew<vtkScanSequenceReader> reader;
    reader->SetFileName(scans.c_str());
    reader->UpdateInformation();
    if (ref.Frame < 0 || ref.Frame >= reader->GetNumberOfFrames())
    {
      throw CommandError("--reference: " + ref.Id + " has no frame " + std::to_string(ref.Frame));
    }
    vtkNew<vtkRigidHeadAlignment> align;
    align->SetInputConnection(reader->GetOutputPort());
    align->SetMarkersFileName(ref.MarkersFile.c_str());
    align->SetReferenceMarkersFileName(ref.MarkersFile.c_str());
    align->SetReferenceFrame(ref.Frame);
    vtkNew<vtkCylindricalProjection> project;
    project->SetInputConnection(align->GetOutputPort());
    project->SetMapSize(size);
    project->SetPhiRange(-1.2, 1.2);
    project->UpdateTimeStep(reader->GetFrameTime(ref.Frame));
    if (*align->GetErrorMessage() || *project->GetErrorMessage())
    {
      throw CommandError(ref.Id + " frame " + std::to_string(ref.Frame) + " cannot be the reference: " +
        (*align->GetErrorMessage() ? align->GetErrorMessage() : project->GetErrorMessage()));
    }
    ref.Map = vtkSmartPointer<vtkImageData>::New();
    ref.Map->DeepCopy(project->GetOutput());
    ref.Scan = vtkSmartPointer<vtkImageData>::New();
    ref.Scan->DeepCopy(reader->GetOutput());
    FindEyes(ref);
    vtkDataArray* origin = ref.Map->GetFieldData()->GetArray("AxisOrigin");
    vtkDataArray* heights = ref.Map->GetFieldData()->GetArray("HeightRange");
    for (int c = 0; c < 3; ++c)
    {
      ref.AxisOrigin[c] = origin->GetTuple1(c);
    }
    for (int c = 0; c < 2; ++c)
    {
      ref.HeightRange[c] = heights->GetTuple1(c);
    }
  }
  // Sequences over ranks (MPI) and over worker threads.
  std::vector<std::size_t> mine;
  for (std::size_t s = 0; s < ids.size(); ++s)
  {
    if (static_cast<int>(s % static_cast<std::size_t>(ranks)) == rank)
    {
      mine.push_back(s);
    }
  }
  // Markers tracked by the crop pass, kept for the registration (read only by the workers).
  std::map<std::string, NamedMarkers> tracked;
  if (o.Crop)
  {
    // The common mask (thesis 8.2): the map cells valid in every frame of
    // every sequence, aligned and mapped as for the flows; then the
    // reference map and every frame's map are cropped to it.
    const std::size_t cells = static_cast<std::size_t>(ref.Map->GetNumberOfPoints());
    std::vector<int> mask(cells, 1);
    for (std::size_t s : mine)
    {
      const std::string id = ids[s];
      vtkNew<vtkScanSequenceReader> reader;
      reader->SetFileName(ScansOf(o.Corpus, id).c_str());
      reader->UpdateInformation();
      const std::string markers = o.Corpus + "/registered/.crop-markers-" + std::to_string(rank) + ".tsv";
      const NamedMarkers& named = tracked[id] = TrackAndName(o, id, ref);
      WriteMarkerTable(named.Table, named.Ids, markers);
      vtkNew<vtkRigidHeadAlignment> align;
      ObserveErrors(align);
      align->SetInputConnection(reader->GetOutputPort());
      align->SetMarkersFileName(markers.c_str());
      align->SetReferenceMarkersFileName(ref.MarkersFile.c_str());
      align->SetReferenceFrame(ref.Frame);
      vtkNew<vtkCylindricalProjection> project;
      ObserveErrors(project);
      project->SetInputConnection(align->GetOutputPort());
      project->SetMapSize(size);
      project->SetPhiRange(-1.2, 1.2);
      project->AutomaticAxisOff();
      project->SetAxisOrigin(ref.AxisOrigin);
      project->SetHeightRange(ref.HeightRange);
      ProgressReporter progress("common mask, " + id);
      for (int i = 0; i < reader->GetNumberOfFrames(); ++i)
      {
        project->UpdateTimeStep(reader->GetFrameTime(i));
        progress.Report(static_cast<double>(i + 1) / reader->GetNumberOfFrames());
        if (*align->GetErrorMessage() || *project->GetErrorMessage())
        {
          continue; // a frame that cannot be aligned is flagged later, it does not empty the mask
        }
        vtkDataArray* valid = project->GetOutput()->GetPointData()->GetArray(names::Valid);
        for (std::size_t c = 0; c < cells; ++c)
        {
          mask[c] &= valid->GetTuple1(static_cast<vtkIdType>(c)) != 0 ? 1 : 0;
        }
      }
      progress.Finish();
      std::filesystem::remove(markers);
    }
    if (mpi)
    {
      std::vector<int> all(cells);
      mpi->AllReduce(mask.data(), all.data(), static_cast<vtkIdType>(cells), vtkCommunicator::MIN_OP);
      mask = all;
    }
    ref.Crop.assign(mask.begin(), mask.end());
    vtkDataArray* valid = ref.Map->GetPointData()->GetArray(names::Valid);
    long kept = 0;
    for (std::size_t c = 0; c < cells; ++c)
    {
      if (!ref.Crop[c])
      {
        valid->SetTuple1(static_cast<vtkIdType>(c), 0);
      }
      kept += valid->GetTuple1(static_cast<vtkIdType>(c)) != 0;
    }
    if (kept < 100)
    {
      throw CommandError("the sequences' maps have only " + std::to_string(kept) +
        " cells in common: the heads do not overlap (check the markers, or register without --crop)");
    }
    Verbose("[register] common mask: " + std::to_string(kept) + " map cells");
    ref.EyeVertices.clear();
    FindEyes(ref);
  }
  std::vector<std::string> results(ids.size());
  std::vector<std::string> failures(ids.size());
  std::vector<int> common; // AND over this rank's sequences
  std::mutex commonLock;
  std::size_t next = 0;
  std::mutex lock;
  auto worker = [&] {
    for (;;)
    {
      std::size_t s;
      {
        std::lock_guard<std::mutex> guard(lock);
        if (next >= mine.size())
        {
          return;
        }
        s = mine[next++];
      }
      try
      {
        const auto found = tracked.find(ids[s]);
        const SequenceSummary summary = RegisterOne(o, ids[s], ref, found == tracked.end() ? nullptr : &found->second);
        results[s] = summary.Json();
        std::lock_guard<std::mutex> guard(commonLock);
        if (common.empty())
        {
          common = summary.Common;
        }
        for (std::size_t v = 0; v < common.size() && v < summary.Common.size(); ++v)
        {
          common[v] &= summary.Common[v];
        }
      }
      catch (const std::exception& e)
      {
        failures[s] = e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::max(1, o.Jobs); ++t)
  {
    threads.emplace_back(worker);
  }
  worker();
  for (auto& t : threads)
  {
    t.join();
  }
  std::filesystem::remove(ref.MarkersFile);
  std::string failure;
  for (std::size_t s : mine)
  {
    if (!failures[s].empty() && failure.empty())
    {
      failure = failures[s];
    }
  }
  // The summaries gathered on rank 0, in sequence order.
  std::string local;
  for (std::size_t s : mine)
  {
    local += std::to_string(s) + "\t" + (failures[s].empty() ? results[s] : "") + "\n";
  }
  std::string all = local;
  int failed = failure.empty() ? 0 : 1;
  if (mpi)
  {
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
    all.assign(gathered.data(), static_cast<std::size_t>(total));
    int anyFailed = 0;
    mpi->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
    failed = anyFailed;
    // The common mask over every rank's sequences (a rank without any: all 1).
    const vtkIdType vertices = ref.Map ? static_cast<vtkIdType>(CountValid(ref.Map)) : 0;
    if (common.empty())
    {
      common.assign(static_cast<std::size_t>(vertices), 1);
    }
    std::vector<int> all(common.size());
    mpi->AllReduce(common.data(), all.data(), static_cast<vtkIdType>(common.size()), vtkCommunicator::MIN_OP);
    common = all;
  }
  if (rank == 0 && !failed)
  {
    std::map<std::size_t, std::string> ordered;
    std::istringstream in(all);
    std::string line;
    while (std::getline(in, line))
    {
      const std::size_t tab = line.find('\t');
      ordered[std::stoul(line.substr(0, tab))] = line.substr(tab + 1);
    }
    std::ostringstream json;
    json << "{\n  \"reference\": {\"sequence\": \"" << ref.Id << "\", \"frame\": " << ref.Frame << "},\n  \"map\": [" << size[0]
         << ", " << size[1] << "],\n  \"mode\": \"" << o.Mode << "\",\n  \"sequences\": [\n";
    for (auto it = ordered.begin(); it != ordered.end(); ++it)
    {
      json << "    " << it->second << (std::next(it) == ordered.end() ? "\n" : ",\n");
    }
    json << "  ]\n}\n";
    // The common mask on the reference grid: the cells every frame of every
    // sequence has (thesis 8.2: the scans are cropped to it).
    vtkNew<vtkImageData> mask;
    mask->CopyStructure(ref.Map);
    vtkNew<vtkUnsignedCharArray> maskValid;
    maskValid->SetName(names::Valid);
    maskValid->SetNumberOfTuples(mask->GetNumberOfPoints());
    maskValid->Fill(0);
    vtkDataArray* refValid = ref.Map->GetPointData()->GetArray(names::Valid);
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
    const std::string maskFile = o.Corpus + "/registered/common_mask.vti";
    vtkNew<vtkXMLImageDataWriter> maskWriter;
    maskWriter->SetInputData(mask);
    maskWriter->SetFileName((maskFile + ".partial").c_str());
    if (!maskWriter->Write() || std::rename((maskFile + ".partial").c_str(), maskFile.c_str()) != 0)
    {
      throw CommandError(maskFile + ": could not be written");
    }
    std::string text = json.str();
    text.insert(text.find("  \"sequences\""), "  \"common_mask_vertices\": " + std::to_string(commonCount) + ",\n");
    WriteFileAtomically(o.Corpus + "/registered/registration.json", text);
    Say("[register] " + std::to_string(ordered.size()) + " sequences to registered/<id>/frames.pvd (reference " + ref.Id +
      " frame " + std::to_string(ref.Frame) + ", " + o.Mode + ")" + (ranks > 1 ? " on " + std::to_string(ranks) + " ranks" : ""));
  }
  if (mpi)
  {
    mpi->Finalize();
  }
  if (!failure.empty())
  {
    throw CommandError(failure);
  }
  if (failed)
  {
    throw CommandError("another rank failed (its message is above)");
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
  vtkNew<vtkMorphableModelReader> model;
  model->SetFileName(layout::ModelMesh(layout::ModelFolder(corpus)).c_str());
  ObserveErrors(model);
  model->Update();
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
  auto o = std::make_shared<FlowOptions>();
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
  f->add_option("--iterations", o->Iterations, "Warping iterations per level")->capture_default_str()->check(CLI::Range(1, 100));
  f->add_option("--relaxation", o->Sweeps, "Relaxation sweeps after each level")->capture_default_str()
    ->check(CLI::Range(0, 100000));
  f->add_option("--contrast", o->Contrast, "Smallest contrast of a reliable vector")->capture_default_str()
    ->check(FiniteNumber(0.0));
  commands.push_back({ f, [o] { RunFlow(*o); } });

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
