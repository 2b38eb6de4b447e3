#include "vtkScanAccuracy.h"

#include "ArticulateAlgorithmErrors.h"
#include "vtkArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkParametricHead.h"
#include "vtkPointData.h"
#include "vtkScanSequenceReader.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkScanAccuracy);

namespace
{
// TrueRegion of a pixel no surface covers.
constexpr int NoRegion = 255;
}

namespace articulate
{
void ScanErrors::Add(vtkImageData* decodedFrame, vtkImageData* truthFrame, double grossError)
{
  vtkPointData* decoded = decodedFrame->GetPointData();
  vtkPointData* real = truthFrame->GetPointData();
  vtkDataArray* c = decoded->GetArray(names::Coordinates);
  vtkDataArray* v = decoded->GetArray(names::Valid);
  vtkDataArray* q = real->GetArray(names::TrueCoordinates);
  vtkDataArray* region = real->GetArray("TrueRegion");
  vtkDataArray* shadow = real->GetArray("Shadow");
  if (!c || !v)
  {
    throw std::runtime_error("the scan has no Coordinates and Valid");
  }
  if (!q || !region || !shadow)
  {
    throw std::runtime_error("the truth has no TrueCoordinates, TrueRegion and Shadow (not a simulator's truth)");
  }
  if (c->GetNumberOfTuples() != q->GetNumberOfTuples())
  {
    throw std::runtime_error("the scan is not the truth's size");
  }
  for (vtkIdType k = 0; k < c->GetNumberOfTuples(); ++k)
  {
    const int r = static_cast<int>(region->GetTuple1(k));
    if (r == NoRegion || r == RegionTeeth || r == RegionTongue || r == RegionMouthCavity || shadow->GetTuple1(k))
    {
      continue;
    }
    ++this->Lit;
    if (!v->GetTuple1(k))
    {
      continue;
    }
    double a[3], b[3];
    c->GetTuple(k, a);
    q->GetTuple(k, b);
    const double d2 = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
    this->AllSquares += d2;
    if (d2 > grossError * grossError)
    {
      ++this->Gross;
      continue;
    }
    ++this->Good;
    this->Squares += d2;
  }
}

double ScanErrors::RMS() const
{
  return std::sqrt(this->Squares / std::max(1LL, this->Good));
}

double ScanErrors::RMSAll() const
{
  return std::sqrt(this->AllSquares / std::max(1LL, this->Good + this->Gross));
}

double ScanErrors::GrossShare() const
{
  return static_cast<double>(this->Gross) / std::max(1LL, this->Good + this->Gross);
}

double ScanErrors::Coverage() const
{
  return static_cast<double>(this->Good + this->Gross) / std::max(1LL, this->Lit);
}
} // namespace articulate

bool vtkScanAccuracy::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkNew<vtkScanSequenceReader> scans, truth;
    scans->SetFileName(this->ScanFileName.c_str());
    truth->SetFileName(this->TruthFileName.c_str());
    QuietMessages(scans);
    QuietMessages(truth);
    scans->UpdateInformation();
    truth->UpdateInformation();
    for (vtkScanSequenceReader* r : { scans.Get(), truth.Get() })
    {
      if (*r->GetErrorMessage() || r->GetNumberOfFrames() == 0)
      {
        throw std::runtime_error(*r->GetErrorMessage() ? r->GetErrorMessage() : std::string(r->GetFileName()) + ": no frames");
      }
    }
    const int frames = std::min(scans->GetNumberOfFrames(), truth->GetNumberOfFrames());
    ScanErrors errors;
    for (int f = 0; f < frames; ++f)
    {
      scans->UpdateTimeStep(scans->GetFrameTime(f));
      truth->UpdateTimeStep(truth->GetFrameTime(f));
      try
      {
        errors.Add(scans->GetOutput(), truth->GetOutput(), this->GrossError);
      }
      catch (const std::runtime_error& e)
      {
        throw std::runtime_error(this->ScanFileName + ", frame " + std::to_string(f) + ": " + e.what());
      }
    }
    this->NumberOfFrames = frames;
    this->RMS = errors.RMS();
    this->RMSAll = errors.RMSAll();
    this->GrossShare = errors.GrossShare();
    this->Coverage = errors.Coverage();
  }) != 0;
}

void vtkScanAccuracy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScanFileName: " << this->ScanFileName << "\n";
  os << indent << "TruthFileName: " << this->TruthFileName << "\n";
  os << indent << "GrossError: " << this->GrossError << "\n";
}
