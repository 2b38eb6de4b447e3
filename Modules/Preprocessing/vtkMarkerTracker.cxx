#include "vtkMarkerTracker.h"

#include "ArticulateArrayNames.h"
#include "MarkerTable.h"
#include "MarkerTracking.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <cmath>
#include <limits>
#include <stdexcept>

vtkStandardNewMacro(vtkMarkerTracker);

// The state of one pass over the sequence.
struct vtkMarkerTracker::Run
{
  std::vector<double> Times;
  std::size_t Next = 0;
  articulate::MarkerImage Previous;
  std::vector<std::vector<articulate::MarkerPosition>> Tracks;
  std::vector<std::vector<std::vector<double>>> Points; // frames x markers x (x, y, z)
};

vtkMarkerTracker::vtkMarkerTracker() = default;
vtkMarkerTracker::~vtkMarkerTracker() = default;

void vtkMarkerTracker::AddInitialPosition(double u, double v)
{
  this->InitialPositions.push_back(u);
  this->InitialPositions.push_back(v);
  this->Modified();
}

void vtkMarkerTracker::RemoveAllInitialPositions()
{
  this->InitialPositions.clear();
  this->Modified();
}

int vtkMarkerTracker::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMarkerTracker::RequestInformation(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  this->Current.reset(new Run);
  if (in->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* t = in->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    this->Current->Times.assign(t, t + in->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  return 1;
}

int vtkMarkerTracker::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  if (this->Current && this->Current->Next < this->Current->Times.size())
  {
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->Current->Times[this->Current->Next]);
  }
  return 1;
}

namespace
{
// Coordinates at (u, v), bilinear over valid pixels; NaN where a corner is invalid.
std::vector<double> PointAt(vtkImageData* frame, double u, double v)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkDataArray* xyz = frame->GetPointData()->GetArray(articulate::names::Coordinates);
  vtkDataArray* valid = frame->GetPointData()->GetArray(articulate::names::Valid);
  const int w = frame->GetDimensions()[0], h = frame->GetDimensions()[1];
  const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
  if (i < 0 || j < 0 || i + 1 >= w || j + 1 >= h)
  {
    return { nan, nan, nan };
  }
  const double fx = u - i, fy = v - j;
  std::vector<double> p(3, 0.0);
  const int di[4] = { 0, 1, 0, 1 }, dj[4] = { 0, 0, 1, 1 };
  const double weight[4] = { (1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy };
  for (int q = 0; q < 4; ++q)
  {
    const vtkIdType c = static_cast<vtkIdType>(j + dj[q]) * w + i + di[q];
    if (valid && valid->GetTuple1(c) == 0)
    {
      return { nan, nan, nan };
    }
    for (int x = 0; x < 3; ++x)
    {
      p[static_cast<std::size_t>(x)] += weight[q] * xyz->GetComponent(c, x);
    }
  }
  return p;
}
} // namespace

int vtkMarkerTracker::RequestData(vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* frame = vtkImageData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  if (!this->Current)
  {
    this->Current.reset(new Run);
  }
  Run& run = *this->Current;
  try
  {
    if (run.Next == 0)
    {
      this->ErrorMessage.clear();
    }
    vtkDataArray* texture = frame ? frame->GetPointData()->GetArray(articulate::names::Texture) : nullptr;
    if (!texture || !frame->GetPointData()->GetArray(articulate::names::Coordinates))
    {
      throw std::runtime_error("frame " + std::to_string(run.Next) + " is not a scan frame (no Texture or Coordinates)");
    }
    articulate::MarkerImage image;
    image.Width = frame->GetDimensions()[0];
    image.Height = frame->GetDimensions()[1];
    image.Texture.resize(static_cast<std::size_t>(frame->GetNumberOfPoints()));
    image.Valid.assign(image.Texture.size(), 1);
    vtkDataArray* valid = frame->GetPointData()->GetArray(articulate::names::Valid);
    for (vtkIdType k = 0; k < frame->GetNumberOfPoints(); ++k)
    {
      image.Texture[static_cast<std::size_t>(k)] = static_cast<float>(texture->GetTuple1(k));
      image.Valid[static_cast<std::size_t>(k)] = !valid || valid->GetTuple1(k) != 0;
    }
    articulate::MarkerOptions o;
    o.Contrast = this->Contrast;
    o.Patch = this->PatchSize;
    o.Search = this->SearchSize;
    o.MaximumExtent = this->MaximumExtent;
    o.WeakMatch = this->WeakMatch;
    std::vector<articulate::MarkerPosition> positions;
    if (run.Next == 0)
    {
      if (!this->InitialPositions.empty())
      {
        for (std::size_t k = 0; k + 1 < this->InitialPositions.size(); k += 2)
        {
          articulate::MarkerPosition p;
          p.U = this->InitialPositions[k];
          p.V = this->InitialPositions[k + 1];
          positions.push_back(p);
        }
      }
      else
      {
        positions = articulate::DetectMarkers(image, o);
      }
      if (positions.size() < 3)
      {
        throw std::runtime_error("the first frame shows " + std::to_string(positions.size()) +
          " markers (at least 3 are needed; lower Contrast, or give their positions)");
      }
    }
    else
    {
      positions = articulate::TrackMarkers(run.Previous, image, run.Tracks.back(), o);
    }
    std::vector<std::vector<double>> points;
    for (const auto& p : positions)
    {
      points.push_back(PointAt(frame, p.U, p.V));
    }
    run.Tracks.push_back(std::move(positions));
    run.Points.push_back(std::move(points));
    run.Previous = std::move(image);
    ++run.Next;
    if (run.Next < run.Times.size())
    {
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      this->UpdateProgress(static_cast<double>(run.Next) / run.Times.size());
      return 1;
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    // The whole sequence seen: smooth, classify, tabulate.
    articulate::SmoothTrajectories(run.Tracks, this->SmoothingPasses);
    articulate::SmoothPointTrajectories(run.Points, this->SmoothingPasses);
    const std::vector<bool> rigid = articulate::RigidMarkers(run.Points);
    const char* columns[] = { "frame", "time", "marker", "rigid", "u", "v", "x", "y", "z", "score", "weak", "lost" };
    std::vector<vtkSmartPointer<vtkDataArray>> arrays;
    for (const char* name : columns)
    {
      vtkSmartPointer<vtkDataArray> a;
      const std::string n = name;
      if (n == "frame" || n == "marker" || n == "rigid" || n == "weak" || n == "lost")
      {
        a = vtkSmartPointer<vtkIntArray>::New();
      }
      else
      {
        a = vtkSmartPointer<vtkDoubleArray>::New();
      }
      a->SetName(name);
      arrays.push_back(a);
    }
    this->NumberOfMarkers = static_cast<int>(run.Tracks[0].size());
    this->NumberOfLostPositions = 0;
    for (std::size_t f = 0; f < run.Tracks.size(); ++f)
    {
      for (std::size_t k = 0; k < run.Tracks[f].size(); ++k)
      {
        const auto& p = run.Tracks[f][k];
        const auto& x = run.Points[f][k];
        const bool lost = p.Lost || std::isnan(x[0]);
        this->NumberOfLostPositions += lost;
        const double values[] = { static_cast<double>(f), f < run.Times.size() ? run.Times[f] : 0.0, static_cast<double>(k),
          rigid[k] ? 1.0 : 0.0, p.U, p.V, x[0], x[1], x[2], p.Score, p.Weak ? 1.0 : 0.0, lost ? 1.0 : 0.0 };
        for (std::size_t c = 0; c < arrays.size(); ++c)
        {
          arrays[c]->InsertNextTuple1(values[c]);
        }
      }
    }
    output->Initialize();
    for (auto& a : arrays)
    {
      output->AddColumn(a);
    }
    // Ready for the next pass (run is the state being replaced).
    std::vector<double> times = std::move(run.Times);
    this->Current.reset(new Run);
    this->Current->Times = std::move(times);
  }
  catch (const std::exception& e)
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    std::vector<double> times = std::move(run.Times);
    this->Current.reset(new Run);
    this->Current->Times = std::move(times);
    return 0;
  }
  return 1;
}

bool vtkMarkerTracker::WriteMarkers(const char* fileName)
{
  try
  {
    articulate::WriteMarkerTable(this->GetOutput(), {}, fileName ? fileName : "");
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  return true;
}

void vtkMarkerTracker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InitialPositions: " << this->InitialPositions.size() / 2 << "\n";
  os << indent << "Contrast: " << this->Contrast << "\n";
  os << indent << "PatchSize: " << this->PatchSize << "\n";
  os << indent << "SearchSize: " << this->SearchSize << "\n";
  os << indent << "MaximumExtent: " << this->MaximumExtent << "\n";
  os << indent << "WeakMatch: " << this->WeakMatch << "\n";
  os << indent << "SmoothingPasses: " << this->SmoothingPasses << "\n";
}
