#include "vtkMouthCavityFilter.h"

#include "HoleFilling.h"
#include "LipstickSearch.h"
#include "MouthInterior.h"
#include "ArticulateArrayNames.h"
#include "ScanFrameArrays.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <array>
#include <numeric>

vtkStandardNewMacro(vtkMouthCavityFilter);

namespace
{
/// Texture edges without a threshold: brighter than this times the face's
/// median grey (the white lipstick against the skin).
constexpr double AutomaticThresholdRatio = 1.3;

// The median texture of the valid pixels.
double MedianTexture(const articulate::ScanFrameArrays& a)
{
  std::vector<float> t;
  for (std::size_t k = 0; k < a.Valid.size(); ++k)
  {
    if (a.Valid[k])
    {
      t.push_back(a.Texture[k]);
    }
  }
  if (t.empty())
  {
    return 0.0;
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}
} // namespace

int vtkMouthCavityFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  this->NumberOfRemovedPixels = 0;
  try
  {
    articulate::ScanFrameArrays a;
    a.Read(input);
    output->ShallowCopy(input);
    const int w = a.Width, h = a.Height;
    if (std::find(a.Valid.begin(), a.Valid.end(), 1) == a.Valid.end())
    {
      throw std::runtime_error("the scan frame has no valid pixel: no face to find the mouth in");
    }
    const double threshold =
      this->TextureThreshold > 0 ? this->TextureThreshold : AutomaticThresholdRatio * MedianTexture(a);
    if (this->RegionOfInterest[1] >= 0)
    {
      std::copy_n(this->RegionOfInterest, 4, this->UsedRegionOfInterest);
    }
    else if (this->TrackRegion || this->RegionTime != this->GetMTime() || this->UsedRegionOfInterest[1] < 0)
    {
      articulate::LipstickSearchOptions search;
      search.WeakBrightRatio = this->WeakLipstickRatio;
      search.BrightRatio = this->TextureThreshold > 0 ? 0.0 : search.BrightRatio;
      search.AbsoluteThreshold = this->TextureThreshold;
      const auto region = articulate::FindLipstickRegion(a.Texture, a.Valid, w, h, search);
      std::copy(region.begin(), region.end(), this->UsedRegionOfInterest);
      this->RegionTime = this->GetMTime();
    }
    // A region given for another frame size (or reaching past this frame's
    // edge) is cut to the frame: every loop below indexes the frame with it.
    int* used = this->UsedRegionOfInterest;
    used[0] = std::max(0, used[0]);
    used[1] = std::min(w - 1, used[1]);
    used[2] = std::max(0, used[2]);
    used[3] = std::min(h - 1, used[3]);
    if (used[1] < used[0] || used[3] < used[2])
    {
      throw std::runtime_error("the mouth's region of interest lies outside the " + std::to_string(w) + "x" +
        std::to_string(h) + " frame");
    }
    articulate::MouthOptions options;
    std::copy_n(this->UsedRegionOfInterest, 4, options.Roi);
    options.TextureEdges = this->EdgeMode == EDGES_TEXTURE;
    options.DepthJump = this->DepthJump;
    options.TextureThreshold = threshold;
    options.DilatePatch = this->DilatePatch;
    options.DilatePasses = this->DilatePasses;
    options.ErodePatch = this->ErodePatch;
    options.ErodePasses = this->ErodePasses;
    options.MinimumRelativeModulation = this->MinimumRelativeModulation;
    options.MaximumFringeResidual = this->MaximumFringeResidual;
    // The decoder's arrays, read only where their test is asked for (frames
    // without them are not affected).
    articulate::MouthEvidence evidence;
    if (this->MinimumRelativeModulation > 0.0)
    {
      evidence.Modulation = articulate::ReadScalarArray(input, articulate::names::Modulation);
    }
    if (this->MaximumFringeResidual > 0.0)
    {
      evidence.FringeResidual = articulate::ReadScalarArray(input, articulate::names::FringeResidual);
    }
    const auto removed = articulate::FindMouthInterior(a.Z, a.Texture, a.Valid, w, h, options, evidence);
    const auto cavity = articulate::MouthCavityRegion(removed, a.Valid, this->UsedRegionOfInterest, w, h);
    this->NumberOfRemovedPixels = std::accumulate(removed.begin(), removed.end(), vtkIdType(0));
    std::vector<std::uint8_t> keep(a.Valid.size());
    for (std::size_t k = 0; k < keep.size(); ++k)
    {
      keep[k] = a.Valid[k] && !removed[k];
    }
    articulate::FillCavity(a.Channels(), 2, keep, cavity, w, h, this->CavityDepth);
    for (std::size_t k = 0; k < keep.size(); ++k)
    {
      a.Valid[k] = keep[k] || cavity[k];
    }
    a.Write(output);
    articulate::SetMaskArray(output, "Removed", removed);
    articulate::SetMaskArray(output, "MouthCavity", cavity);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkMouthCavityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionOfInterest: " << this->RegionOfInterest[0] << " " << this->RegionOfInterest[1] << " "
     << this->RegionOfInterest[2] << " " << this->RegionOfInterest[3] << "\n";
  os << indent << "EdgeMode: " << (this->EdgeMode == EDGES_DEPTH ? "DEPTH" : "TEXTURE") << "\n";
  os << indent << "DepthJump: " << this->DepthJump << "\n";
  os << indent << "TextureThreshold: " << this->TextureThreshold << "\n";
  os << indent << "Dilate: " << this->DilatePatch << " x " << this->DilatePasses << "\n";
  os << indent << "Erode: " << this->ErodePatch << " x " << this->ErodePasses << "\n";
  os << indent << "CavityDepth: " << this->CavityDepth << "\n";
  os << indent << "MinimumRelativeModulation: " << this->MinimumRelativeModulation << "\n";
  os << indent << "MaximumFringeResidual: " << this->MaximumFringeResidual << "\n";
  os << indent << "WeakLipstickRatio: " << this->WeakLipstickRatio << "\n";
  os << indent << "TrackRegion: " << this->TrackRegion << "\n";
}
