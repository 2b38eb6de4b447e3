#include "vtkMouthCavityFilter.h"

#include "ScanFrameArrays.h"
#include "ScanPreprocessing.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <array>

vtkStandardNewMacro(vtkMouthCavityFilter);

namespace
{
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
    const double threshold = this->TextureThreshold > 0 ? this->TextureThreshold : 1.3 * MedianTexture(a);
    if (this->RegionOfInterest[1] >= 0)
    {
      std::copy_n(this->RegionOfInterest, 4, this->UsedRegionOfInterest);
    }
    else if (this->TrackRegion || this->RegionTime != this->GetMTime() || this->UsedRegionOfInterest[1] < 0)
    {
      // The face's box; the mouth in its lower middle (rows are upright: row 0
      // at the bottom); there, the largest bright blob.
      int box[4] = { w, -1, h, -1 };
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          if (a.Valid[static_cast<std::size_t>(j) * w + i])
          {
            box[0] = std::min(box[0], i);
            box[1] = std::max(box[1], i);
            box[2] = std::min(box[2], j);
            box[3] = std::max(box[3], j);
          }
      const int fw = box[1] - box[0] + 1, fh = box[3] - box[2] + 1;
      const int search[4] = { box[0] + fw / 4, box[1] - fw / 4, box[2], box[2] + (2 * fh) / 5 };
      // Bright against the neighbourhood (a window of an eighth of the
      // face's width), not in absolute terms: the projector's light falls
      // off across the face far more than lipstick stands out.
      const int half = std::max(2, fw / 16);
      // All within the search box and its margin: a sub-image of (sw x sh)
      // from (x0, y0), its integral image one larger.
      const int x0 = std::max(0, search[0] - half), x1 = std::min(w - 1, search[1] + half);
      const int y0 = std::max(0, search[2] - half), y1 = std::min(h - 1, search[3] + half);
      const int sw = x1 - x0 + 1, sh = y1 - y0 + 1;
      std::vector<double> sum(static_cast<std::size_t>(sw + 1) * (sh + 1), 0.0), count(sum.size(), 0.0);
      for (int j = 0; j < sh; ++j)
        for (int i = 0; i < sw; ++i)
        {
          const std::size_t k = static_cast<std::size_t>(j + y0) * w + i + x0;
          const std::size_t t = static_cast<std::size_t>(j + 1) * (sw + 1) + i + 1;
          sum[t] = sum[t - 1] + sum[t - sw - 1] - sum[t - sw - 2] + (a.Valid[k] ? a.Texture[k] : 0.0);
          count[t] = count[t - 1] + count[t - sw - 1] - count[t - sw - 2] + (a.Valid[k] ? 1.0 : 0.0);
        }
      auto boxMean = [&](int i, int j) { // sub-image coordinates
        const int a0 = std::max(0, i - half), a1 = std::min(sw, i + half + 1);
        const int b0 = std::max(0, j - half), b1 = std::min(sh, j + half + 1);
        auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * (sw + 1) + x; };
        const double c = count[at(a1, b1)] - count[at(a0, b1)] - count[at(a1, b0)] + count[at(a0, b0)];
        const double t = sum[at(a1, b1)] - sum[at(a0, b1)] - sum[at(a1, b0)] + sum[at(a0, b0)];
        return c > 0 ? t / c : 0.0;
      };
      const double ratio = this->TextureThreshold > 0 ? 0.0 : 1.25;
      std::vector<std::uint8_t> bright(static_cast<std::size_t>(sw) * sh, 0);
      for (int j = search[2]; j <= search[3]; ++j)
        for (int i = search[0]; i <= search[1]; ++i)
        {
          const std::size_t k = static_cast<std::size_t>(j) * w + i;
          bright[static_cast<std::size_t>(j - y0) * sw + (i - x0)] = a.Valid[k] &&
            (ratio > 0 ? a.Texture[k] >= ratio * boxMean(i - x0, j - y0) : a.Texture[k] >= this->TextureThreshold);
        }
      // The lipstick: the bright blobs wider than a tenth of the face (the
      // markers are dots); the upper and lower lip's when the mouth is open.
      std::vector<long> areas;
      const auto label = articulate::LabelRegions(bright, sw, sh, &areas);
      std::vector<std::array<int, 4>> boxes(areas.size(), std::array<int, 4>{ { w, -1, h, -1 } });
      for (int j = 0; j < sh; ++j)
        for (int i = 0; i < sw; ++i)
        {
          const int l = label[static_cast<std::size_t>(j) * sw + i];
          if (l)
          {
            auto& bb = boxes[static_cast<std::size_t>(l)];
            bb[0] = std::min(bb[0], i + x0);
            bb[1] = std::max(bb[1], i + x0);
            bb[2] = std::min(bb[2], j + y0);
            bb[3] = std::max(bb[3], j + y0);
          }
        }
      int blob[4] = { w, -1, h, -1 };
      for (std::size_t l = 1; l < boxes.size(); ++l)
      {
        const auto& bb = boxes[l];
        if (bb[1] - bb[0] + 1 >= fw / 10)
        {
          blob[0] = std::min(blob[0], bb[0]);
          blob[1] = std::max(blob[1], bb[1]);
          blob[2] = std::min(blob[2], bb[2]);
          blob[3] = std::max(blob[3], bb[3]);
        }
      }
      std::copy_n(search, 4, this->UsedRegionOfInterest);
      if (blob[1] >= 0)
      {
        // Grown by a quarter of the mouth's width on every side: an open
        // mouth may show only one lip's lipstick.
        const int gw = (blob[1] - blob[0] + 1) / 4 + 1, gh = gw;
        const int grown[4] = { std::max(0, blob[0] - gw), std::min(w - 1, blob[1] + gw), std::max(0, blob[2] - gh),
          std::min(h - 1, blob[3] + gh) };
        std::copy_n(grown, 4, this->UsedRegionOfInterest);
      }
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
    const auto removed = articulate::FindMouthInterior(a.Z, a.Texture, a.Valid, w, h, options);
    // The cavity: the removed pixels and the invalid ones joined to them
    // inside the region, unless such a region leaks to the region's border.
    const int* r = this->UsedRegionOfInterest;
    std::vector<std::uint8_t> open(a.Valid.size(), 0);
    for (int j = r[2]; j <= r[3]; ++j)
      for (int i = r[0]; i <= r[1]; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        open[k] = removed[k] || !a.Valid[k];
      }
    std::vector<long> areas;
    const auto label = articulate::LabelRegions(open, w, h, &areas);
    std::vector<std::uint8_t> hasRemoved(areas.size(), 0), leaks(areas.size(), 0);
    for (int j = r[2]; j <= r[3]; ++j)
      for (int i = r[0]; i <= r[1]; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        const auto l = static_cast<std::size_t>(label[k]);
        hasRemoved[l] = hasRemoved[l] || removed[k];
        leaks[l] = leaks[l] || i == r[0] || i == r[1] || j == r[2] || j == r[3];
      }
    std::vector<std::uint8_t> cavity(a.Valid.size(), 0);
    for (std::size_t k = 0; k < cavity.size(); ++k)
    {
      const auto l = static_cast<std::size_t>(label[k]);
      cavity[k] = removed[k] || (label[k] && hasRemoved[l] && !leaks[l]);
      this->NumberOfRemovedPixels += removed[k];
    }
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
  os << indent << "TrackRegion: " << this->TrackRegion << "\n";
}
