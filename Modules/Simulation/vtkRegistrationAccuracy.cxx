#include "vtkRegistrationAccuracy.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateJSON.h"
#include "ArticulateTSV.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkScanSequenceReader.h"
#include "vtkStaticPointLocator.h"
#include "vtkXMLPolyDataReader.h"

#include <Eigen/Core>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkRegistrationAccuracy);

namespace
{
constexpr int NoRegion = 255;

/// Head to camera per frame (truth/<id>/pose.tsv: r00 r01 r02 tx r10 ... tz).
std::vector<Eigen::Matrix<double, 3, 4>> ReadPoses(const std::string& file)
{
  std::ifstream in(file);
  if (!in)
  {
    throw std::runtime_error(file + ": cannot open the truth's poses");
  }
  std::vector<Eigen::Matrix<double, 3, 4>> poses;
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line))
  {
    std::istringstream fields(line);
    double frame, time;
    Eigen::Matrix<double, 3, 4> p;
    if (!(fields >> frame >> time))
    {
      continue;
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        fields >> p(r, c);
      }
    }
    poses.push_back(p);
  }
  return poses;
}

/// A locator over the given points (kept alive with it).
struct Cloud
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkPolyData> Data;
  vtkNew<vtkStaticPointLocator> Locator;
  void Build()
  {
    this->Data->SetPoints(this->Points);
    this->Locator->SetDataSet(this->Data);
    this->Locator->BuildLocator();
  }
};

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error(file + ": not a registered mesh");
  }
  return reader->GetOutput();
}

/// Where a sequence's truth is: `truth/<id>/scans.pvd` for a corpus simulated
/// as camera images, the scans themselves for one simulated as scans.
std::string TruthOf(const std::string& corpus, const std::string& id)
{
  const std::string truth = articulate::layout::TruthScans(corpus, id);
  return std::ifstream(truth).good() ? truth : articulate::layout::SequenceScans(corpus, id);
}

} // namespace

void vtkRegistrationAccuracy::SetVertexWeights(vtkDataArray* weights)
{
  this->VertexWeights = weights;
  this->Modified();
}

bool vtkRegistrationAccuracy::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    const std::string summaryFile = layout::RegistrationSummary(this->Corpus);
    const json::Value summaryValue = json::ReadFile(summaryFile);
    const json::Object summary(summaryValue, summaryFile, "");
    const json::Object reference = summary.Child("reference");
    const std::string referenceId = reference.String("sequence");
    const int referenceFrame = static_cast<int>(reference.Integer("frame", 0));

    // Each reference vertex's true surface point: the nearest decoded reference pixel's.
    vtkNew<vtkScanSequenceReader> decoded, referenceTruth;
    decoded->SetFileName(layout::SequenceScans(this->Corpus, referenceId).c_str());
    referenceTruth->SetFileName(TruthOf(this->Corpus, referenceId).c_str());
    QuietMessages(decoded);
    QuietMessages(referenceTruth);
    decoded->UpdateInformation();
    referenceTruth->UpdateInformation();
    if (decoded->GetNumberOfFrames() <= referenceFrame || referenceTruth->GetNumberOfFrames() <= referenceFrame)
    {
      throw std::runtime_error(this->Corpus + ": no decoded scan and truth of the reference frame " + referenceId + ":" +
        std::to_string(referenceFrame) + " (a simulated corpus?)");
    }
    decoded->UpdateTimeStep(decoded->GetFrameTime(referenceFrame));
    referenceTruth->UpdateTimeStep(referenceTruth->GetFrameTime(referenceFrame));
    vtkDataArray* coordinates = decoded->GetOutput()->GetPointData()->GetArray(names::Coordinates);
    vtkDataArray* valid = decoded->GetOutput()->GetPointData()->GetArray(names::Valid);
    vtkDataArray* rest = referenceTruth->GetOutput()->GetPointData()->GetArray(names::TrueCorrespondence);
    vtkDataArray* region = referenceTruth->GetOutput()->GetPointData()->GetArray(articulate::names::TrueRegion);
    if (!coordinates || !valid || !rest || !region)
    {
      throw std::runtime_error(this->Corpus + ": the reference frame has no Coordinates or truth");
    }
    Cloud referencePixels;
    std::vector<Eigen::Vector3d> referenceRest;
    for (vtkIdType k = 0; k < coordinates->GetNumberOfTuples(); ++k)
    {
      if (valid->GetTuple1(k) && static_cast<int>(region->GetTuple1(k)) != NoRegion)
      {
        referencePixels.Points->InsertNextPoint(coordinates->GetTuple3(k));
        referenceRest.emplace_back(rest->GetTuple3(k));
      }
    }
    referencePixels.Build();
    const std::vector<CollectionEntry> referenceFrames =
      ReadCollection(layout::RegisteredFrames(this->Corpus, referenceId));
    const vtkSmartPointer<vtkPolyData> referenceMesh =
      ReadMesh(articulate::ParentFolder(layout::RegisteredFrames(this->Corpus, referenceId)) + "/" + referenceFrames.at(referenceFrame).File);
    const vtkIdType n = referenceMesh->GetNumberOfPoints();
    std::vector<Eigen::Vector3d> vertexRest(static_cast<std::size_t>(n));
    std::vector<vtkIdType> vertices;
    for (vtkIdType v = 0; v < n; ++v)
    {
      vertexRest[static_cast<std::size_t>(v)] =
        referenceRest[static_cast<std::size_t>(referencePixels.Locator->FindClosestPoint(referenceMesh->GetPoint(v)))];
      if (!this->VertexWeights || (v < this->VertexWeights->GetNumberOfTuples() && this->VertexWeights->GetTuple1(v) > 0))
      {
        vertices.push_back(v);
      }
    }
    const Eigen::Matrix<double, 3, 4> referencePose =
      ReadPoses(this->Corpus + "/truth/" + referenceId + "/pose.tsv").at(static_cast<std::size_t>(referenceFrame));

    std::vector<std::string> ids;
    if (this->SequenceId.empty())
    {
      vtkNew<vtkCorpusManifest> manifest;
      if (!manifest->Read(layout::Manifest(this->Corpus).c_str()))
      {
        throw std::runtime_error(manifest->GetErrorMessage());
      }
      for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
      {
        ids.push_back(manifest->GetSequenceId(i));
      }
    }
    else
    {
      ids.push_back(this->SequenceId);
    }
    double squares = 0.0;
    long long found = 0, missed = 0;
    int measured = 0;
    const double tolerance2 = this->MatchTolerance * this->MatchTolerance;
    for (const std::string& id : ids)
    {
      const std::string framesFile = layout::RegisteredFrames(this->Corpus, id);
      const std::vector<CollectionEntry> frames = ReadCollection(framesFile);
      const std::vector<Eigen::Matrix<double, 3, 4>> poses = ReadPoses(this->Corpus + "/truth/" + id + "/pose.tsv");
      vtkNew<vtkScanSequenceReader> truth;
      truth->SetFileName(TruthOf(this->Corpus, id).c_str());
      QuietMessages(truth);
      truth->UpdateInformation();
      for (int f = 0; f < static_cast<int>(frames.size()) && f < truth->GetNumberOfFrames() &&
           f < static_cast<int>(poses.size());
           f += this->FrameStep)
      {
        truth->UpdateTimeStep(truth->GetFrameTime(f));
        vtkPointData* data = truth->GetOutput()->GetPointData();
        vtkDataArray* correspondence = data->GetArray(names::TrueCorrespondence);
        vtkDataArray* where = data->GetArray(names::TrueCoordinates);
        vtkDataArray* seen = data->GetArray(articulate::names::TrueRegion);
        if (!correspondence || !where || !seen)
        {
          throw std::runtime_error(TruthOf(this->Corpus, id) + ": frame " + std::to_string(f) + " has no truth");
        }
        Cloud pixels;
        std::vector<vtkIdType> pixel;
        for (vtkIdType k = 0; k < correspondence->GetNumberOfTuples(); ++k)
        {
          if (static_cast<int>(seen->GetTuple1(k)) != NoRegion)
          {
            pixels.Points->InsertNextPoint(correspondence->GetTuple3(k));
            pixel.push_back(k);
          }
        }
        pixels.Build();
        const vtkSmartPointer<vtkPolyData> mesh = ReadMesh(articulate::ParentFolder(framesFile) + "/" + frames[static_cast<std::size_t>(f)].File);
        const Eigen::Matrix3d rotation = poses[static_cast<std::size_t>(f)].leftCols<3>();
        const Eigen::Vector3d translation = poses[static_cast<std::size_t>(f)].col(3);
        for (vtkIdType v : vertices)
        {
          const Eigen::Vector3d& r = vertexRest[static_cast<std::size_t>(v)];
          const vtkIdType k = pixels.Locator->FindClosestPoint(r.data());
          if (k < 0 || (Eigen::Vector3d(pixels.Points->GetPoint(k)) - r).squaredNorm() > tolerance2)
          {
            ++missed;
            continue;
          }
          // Camera -> head in frame f, head -> camera in the reference frame's pose.
          const Eigen::Vector3d head = rotation.transpose() * (Eigen::Vector3d(where->GetTuple3(pixel[k])) - translation);
          const Eigen::Vector3d expected = referencePose.leftCols<3>() * head + referencePose.col(3);
          squares += (Eigen::Vector3d(mesh->GetPoint(v)) - expected).squaredNorm();
          ++found;
        }
        ++measured;
      }
    }
    this->NumberOfFrames = measured;
    this->RMS = std::sqrt(squares / std::max(1LL, found));
    this->Seen = static_cast<double>(found) / std::max(1LL, found + missed);
  }) != 0;
}

void vtkRegistrationAccuracy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Corpus: " << this->Corpus << "\n";
  os << indent << "SequenceId: " << this->SequenceId << "\n";
  os << indent << "FrameStep: " << this->FrameStep << "\n";
  os << indent << "MatchTolerance: " << this->MatchTolerance << "\n";
}
