#include "vtkScanAccuracy.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateCorpusLayout.h"
#include "ParametricHead.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkScanSequenceReader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>
#include <vector>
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
  vtkDataArray* region = real->GetArray(articulate::names::TrueRegion);
  vtkDataArray* shadow = real->GetArray(articulate::names::Shadow);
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

namespace
{
/// Adds a sequence's frames to the tallies; the number of frames compared.
int Tally(const std::string& scanFile, const std::string& truthFile, double grossError, articulate::ScanErrors& errors)
{
  using namespace articulate;
  vtkNew<vtkScanSequenceReader> scans, truth;
  scans->SetFileName(scanFile.c_str());
  truth->SetFileName(truthFile.c_str());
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
  for (int f = 0; f < frames; ++f)
  {
    scans->UpdateTimeStep(scans->GetFrameTime(f));
    truth->UpdateTimeStep(truth->GetFrameTime(f));
    try
    {
      errors.Add(scans->GetOutput(), truth->GetOutput(), grossError);
    }
    catch (const std::runtime_error& e)
    {
      throw std::runtime_error(scanFile + ", frame " + std::to_string(f) + ": " + e.what());
    }
  }
  return frames;
}
} // namespace

bool vtkScanAccuracy::Run()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    std::vector<std::pair<std::string, std::string>> pairs;
    if (this->Corpus.empty())
    {
      pairs.emplace_back(this->ScanFileName, this->TruthFileName);
    }
    else
    {
      vtkNew<vtkCorpusManifest> manifest;
      if (!manifest->Read(layout::Manifest(this->Corpus)))
      {
        throw std::runtime_error(manifest->GetErrorMessage());
      }
      for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
      {
        const std::string id = manifest->GetSequenceId(i);
        const std::string truth = layout::TruthScans(this->Corpus, id);
        pairs.emplace_back(layout::SequenceScans(this->Corpus, id),
          std::ifstream(truth).good() ? truth : layout::SequenceScans(this->Corpus, id));
      }
    }
    ScanErrors errors;
    int frames = 0;
    for (const auto& pair : pairs)
    {
      frames += Tally(pair.first, pair.second, this->GrossError, errors);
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
  os << indent << "Corpus: " << this->Corpus << "\n";
  os << indent << "GrossError: " << this->GrossError << "\n";
}
