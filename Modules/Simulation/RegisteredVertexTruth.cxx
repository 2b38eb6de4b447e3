#include "RegisteredVertexTruth.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateJSON.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkScanSequenceReader.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace articulate
{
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

/// Where a sequence's truth is: `truth/<id>/scans.pvd` for a corpus simulated
/// as camera images, the scans themselves for one simulated as scans.
std::string TruthOf(const std::string& corpus, const std::string& id)
{
  const std::string truth = layout::TruthScans(corpus, id);
  return std::ifstream(truth).good() ? truth : layout::SequenceScans(corpus, id);
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadRegisteredMesh(const std::string& file)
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

struct RegisteredVertexTruth::Internals
{
  std::string Corpus;
  std::vector<Eigen::Vector3d> VertexRest; ///< each reference vertex's true surface point
  Eigen::Matrix<double, 3, 4> ReferencePose;
  // The open sequence and frame.
  std::string Sequence;
  vtkSmartPointer<vtkScanSequenceReader> Truth;
  std::vector<Eigen::Matrix<double, 3, 4>> Poses;
  int Frame = -1;
  std::unique_ptr<Cloud> Pixels;
  std::vector<vtkIdType> Pixel;
  vtkSmartPointer<vtkDataArray> Where;

  void OpenSequence(const std::string& id)
  {
    if (this->Sequence == id && this->Truth)
    {
      return;
    }
    this->Truth = vtkSmartPointer<vtkScanSequenceReader>::New();
    this->Truth->SetFileName(TruthOf(this->Corpus, id).c_str());
    QuietMessages(this->Truth);
    this->Truth->UpdateInformation();
    this->Poses = ReadPoses(this->Corpus + "/truth/" + id + "/pose.tsv");
    this->Sequence = id;
    this->Frame = -1;
  }

  void OpenFrame(int f)
  {
    if (this->Frame == f)
    {
      return;
    }
    this->Truth->UpdateTimeStep(this->Truth->GetFrameTime(f));
    vtkPointData* data = this->Truth->GetOutput()->GetPointData();
    vtkDataArray* correspondence = data->GetArray(names::TrueCorrespondence);
    this->Where = data->GetArray(names::TrueCoordinates);
    vtkDataArray* seen = data->GetArray(names::TrueRegion);
    if (!correspondence || !this->Where || !seen)
    {
      throw std::runtime_error(TruthOf(this->Corpus, this->Sequence) + ": frame " + std::to_string(f) + " has no truth");
    }
    this->Pixels = std::make_unique<Cloud>();
    this->Pixel.clear();
    for (vtkIdType k = 0; k < correspondence->GetNumberOfTuples(); ++k)
    {
      if (static_cast<int>(seen->GetTuple1(k)) != NoRegion)
      {
        this->Pixels->Points->InsertNextPoint(correspondence->GetTuple3(k));
        this->Pixel.push_back(k);
      }
    }
    this->Pixels->Build();
    this->Frame = f;
  }
};

RegisteredVertexTruth::RegisteredVertexTruth(const std::string& corpus)
  : Data(std::make_unique<Internals>())
{
  Internals& d = *this->Data;
  d.Corpus = corpus;
  const std::string summaryFile = layout::RegistrationSummary(corpus);
  const json::Value summaryValue = json::ReadFile(summaryFile);
  const json::Object summary(summaryValue, summaryFile, "");
  const json::Object reference = summary.Child("reference");
  const std::string referenceId = reference.String("sequence");
  const int referenceFrame = static_cast<int>(reference.Integer("frame", 0));

  // Each reference vertex's true surface point: the nearest decoded reference pixel's.
  vtkNew<vtkScanSequenceReader> decoded, referenceTruth;
  decoded->SetFileName(layout::SequenceScans(corpus, referenceId).c_str());
  referenceTruth->SetFileName(TruthOf(corpus, referenceId).c_str());
  QuietMessages(decoded);
  QuietMessages(referenceTruth);
  decoded->UpdateInformation();
  referenceTruth->UpdateInformation();
  if (decoded->GetNumberOfFrames() <= referenceFrame || referenceTruth->GetNumberOfFrames() <= referenceFrame)
  {
    throw std::runtime_error(corpus + ": no decoded scan and truth of the reference frame " + referenceId + ":" +
      std::to_string(referenceFrame) + " (a simulated corpus?)");
  }
  decoded->UpdateTimeStep(decoded->GetFrameTime(referenceFrame));
  referenceTruth->UpdateTimeStep(referenceTruth->GetFrameTime(referenceFrame));
  vtkDataArray* coordinates = decoded->GetOutput()->GetPointData()->GetArray(names::Coordinates);
  vtkDataArray* valid = decoded->GetOutput()->GetPointData()->GetArray(names::Valid);
  vtkDataArray* rest = referenceTruth->GetOutput()->GetPointData()->GetArray(names::TrueCorrespondence);
  vtkDataArray* region = referenceTruth->GetOutput()->GetPointData()->GetArray(names::TrueRegion);
  if (!coordinates || !valid || !rest || !region)
  {
    throw std::runtime_error(corpus + ": the reference frame has no Coordinates or truth");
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
  const std::vector<CollectionEntry> referenceFrames = ReadCollection(layout::RegisteredFrames(corpus, referenceId));
  const vtkSmartPointer<vtkPolyData> referenceMesh = ReadRegisteredMesh(
    ParentFolder(layout::RegisteredFrames(corpus, referenceId)) + "/" + referenceFrames.at(referenceFrame).File);
  d.VertexRest.resize(static_cast<std::size_t>(referenceMesh->GetNumberOfPoints()));
  for (vtkIdType v = 0; v < referenceMesh->GetNumberOfPoints(); ++v)
  {
    d.VertexRest[static_cast<std::size_t>(v)] =
      referenceRest[static_cast<std::size_t>(referencePixels.Locator->FindClosestPoint(referenceMesh->GetPoint(v)))];
  }
  d.ReferencePose = ReadPoses(corpus + "/truth/" + referenceId + "/pose.tsv").at(static_cast<std::size_t>(referenceFrame));
}

RegisteredVertexTruth::~RegisteredVertexTruth() = default;

long long RegisteredVertexTruth::GetNumberOfVertices() const
{
  return static_cast<long long>(this->Data->VertexRest.size());
}

int RegisteredVertexTruth::GetNumberOfFrames(const std::string& sequence)
{
  this->Data->OpenSequence(sequence);
  return std::min(this->Data->Truth->GetNumberOfFrames(), static_cast<int>(this->Data->Poses.size()));
}

Eigen::MatrixXd RegisteredVertexTruth::TruePositions(
  const std::string& sequence, int frame, const std::vector<long long>& vertices, double tolerance)
{
  Internals& d = *this->Data;
  if (frame < 0 || frame >= this->GetNumberOfFrames(sequence))
  {
    throw std::runtime_error(d.Corpus + ": the truth of " + sequence + " has no frame " + std::to_string(frame));
  }
  d.OpenFrame(frame);
  const Eigen::Matrix3d rotation = d.Poses[static_cast<std::size_t>(frame)].leftCols<3>();
  const Eigen::Vector3d translation = d.Poses[static_cast<std::size_t>(frame)].col(3);
  Eigen::MatrixXd positions =
    Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(vertices.size()), 3, std::numeric_limits<double>::quiet_NaN());
  const double tolerance2 = tolerance * tolerance;
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    if (vertices[i] < 0 || vertices[i] >= this->GetNumberOfVertices())
    {
      throw std::runtime_error(d.Corpus + ": vertex " + std::to_string(vertices[i]) + " is not one of the registered meshes'");
    }
    const Eigen::Vector3d& r = d.VertexRest[static_cast<std::size_t>(vertices[i])];
    const vtkIdType k = d.Pixels->Locator->FindClosestPoint(r.data());
    if (k < 0 || (Eigen::Vector3d(d.Pixels->Points->GetPoint(k)) - r).squaredNorm() > tolerance2)
    {
      continue;
    }
    // Camera -> head in frame f, head -> camera in the reference frame's pose.
    const Eigen::Vector3d head = rotation.transpose() * (Eigen::Vector3d(d.Where->GetTuple3(d.Pixel[k])) - translation);
    positions.row(static_cast<Eigen::Index>(i)) = (d.ReferencePose.leftCols<3>() * head + d.ReferencePose.col(3)).transpose();
  }
  return positions;
}
} // namespace articulate
