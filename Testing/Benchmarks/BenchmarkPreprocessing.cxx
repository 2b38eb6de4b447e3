// Preprocessing benchmark, against the simulator's truth at 640x480: a
// speaking sequence of the virtual actor decoded from its camera images
// (the real pipeline: patterns, tracking, triangulation), then
//  - teeth and tongue: intersection over union of the removed pixels with the
//    true teeth, tongue and cavity pixels the decoder marked valid, over the
//    sequence; the share of true skin and lip pixels removed;
//  - hole filling: RMS depth error of the filled pixels (the shadows and
//    occlusions the face encloses) against the true surface; the peers on the
//    same depth images and masks: OpenCV's cv::inpaint, Telea and
//    Navier-Stokes (radius 5);
//  - stripes: the high-frequency residue of the depth error (the error minus
//    its 15-pixel running mean along rows) before and after the stripe
//    smoothing, and the error in the eye regions before and after;
//  - speed of the three filters per frame, one core (run.sh pins it).
//
//   ArticulatePreprocessingBenchmark WORK_DIR [reuse [HOLE_BORDER_WIDTH [depth|texture [HOLE_FILL_METHOD [COLUMN_PASSES]]]]]
// (HOLE_FILL_METHOD: biharmonic, the default, or derivative-smoothing, the thesis's;
// COLUMN_PASSES: the stripe filter's passes along columns, default 0).
// Environment: ARTICULATE_MOUTH_MODULATION sets the mouth filter's
// MinimumRelativeModulation; ARTICULATE_MOUTH_RESIDUAL its MaximumFringeResidual;
// ARTICULATE_MOUTH_REGION_FRAMES the union of the last frames' regions;
// ARTICULATE_MOUTH_REGIONS=1 prints each frame's
// region of interest against the true mouth's and lips' boxes;
// ARTICULATE_STRIPE_PASSES, ARTICULATE_STRIPE_KERNEL and
// ARTICULATE_STRIPE_EDGE_STOP set the stripe filter's passes along rows, its
// taps and its edge stop along columns; ARTICULATE_CAMERA_NOISE the
// simulated camera's noise (grey levels, default 1.5) when the sequence is made;
// ARTICULATE_SIM_FACE, ARTICULATE_SIM_SEED and ARTICULATE_SIM_SENTENCE another
// actor (face-shape seed), seed and sentence (a held-out sequence).
#include "ArticulateArrayNames.h"
#include "HoleFilling.h"
#include "MouthInterior.h"
#include "ParametricHead.h"
#include "RegionLabelling.h"
#include "StripeSmoothing.h"
#include "vtkDataArray.h"
#include "vtkHoleFillFilter.h"
#include "vtkImageData.h"
#include "vtkMouthCavityFilter.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkScanSequenceReader.h"
#include "vtkSessionSimulator.h"
#include "vtkStripeSmoothingFilter.h"

#if ARTICULATE_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/photo.hpp>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using Clock = std::chrono::steady_clock;

#if ARTICULATE_HAVE_CGAL
// PeerCGALHoleFilling.cxx
std::vector<float> FillHolesWithCGAL(const std::vector<float>& x, const std::vector<float>& y,
  const std::vector<float>& z, const std::vector<std::uint8_t>& valid, const std::vector<std::uint8_t>& hole, int w,
  int h, double fx, double fy, double cx, double cy, double& seconds);
#endif

namespace
{
bool InMouth(int r)
{
  return r == articulate::RegionTeeth || r == articulate::RegionTongue || r == articulate::RegionMouthCavity;
}

// The high-frequency part of e along rows: e minus its running mean over
// 15 valid pixels.
double Residue(const std::vector<double>& e, const std::vector<std::uint8_t>& use, int w, int h)
{
  double squares = 0;
  long n = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      if (!use[k])
      {
        continue;
      }
      double sum = 0;
      int count = 0;
      for (int q = std::max(0, i - 7); q <= std::min(w - 1, i + 7); ++q)
      {
        const std::size_t t = static_cast<std::size_t>(j) * w + q;
        if (use[t])
        {
          sum += e[t];
          ++count;
        }
      }
      if (count >= 10)
      {
        const double r = e[k] - sum / count;
        squares += r * r;
        ++n;
      }
    }
  }
  return std::sqrt(squares / std::max(1L, n));
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string work = argc > 1 ? argv[1] : "/tmp";
  const int width = 640, height = 480;
  const std::string corpus = work + "/preprocessing-sequence";
  vtkNew<vtkSessionSimulator> simulator;
  simulator->SetOutputDirectory(corpus.c_str());
  simulator->SetImageSize(width, height);
  simulator->SetLevelToPatterns();
  if (const char* noise = std::getenv("ARTICULATE_CAMERA_NOISE"))
  {
    simulator->SetCameraNoise(std::atof(noise)); // grey levels; to tell the noise's share from the rest
  }
  // A held-out sequence, for settings chosen on the default one: another
  // actor (a face-shape seed), seed and sentence.
  if (const char* face = std::getenv("ARTICULATE_SIM_FACE"))
  {
    simulator->SetFaceShape(face);
  }
  if (const char* seed = std::getenv("ARTICULATE_SIM_SEED"))
  {
    simulator->SetSeed(static_cast<unsigned int>(std::atol(seed)));
  }
  const char* sentence = std::getenv("ARTICULATE_SIM_SENTENCE");
  simulator->AddSentence("s1", sentence ? sentence : "Bob bit the apple while the warm rain fell.");
  // REUSE: keep a corpus an earlier run simulated (the same seed gives the same bytes).
  if (!(argc > 2 && std::string(argv[2]) == "reuse") && !simulator->Write())
  {
    std::fprintf(stderr, "%s\n", simulator->GetErrorMessage());
    return 1;
  }
  vtkNew<vtkPhaseShiftReader> decoder;
  decoder->SetDescriptionFileName((corpus + "/sequences/s1/patterns/patterns.json").c_str());
  decoder->SetCalibrationFileName((corpus + "/calibration.json").c_str());
  decoder->UpdateInformation();
  vtkNew<vtkScanSequenceReader> truth;
  truth->SetFileName((corpus + "/truth/s1/scans.pvd").c_str());
  truth->UpdateInformation();
  vtkNew<vtkImageData> frame;
  vtkNew<vtkMouthCavityFilter> mouth;
  mouth->SetInputData(frame);
  // ARTICULATE_MOUTH_REGION_FRAMES=K: the region of interest the union of the
  // automatic regions of the last K frames (a second filter finds them).
  const char* tracked = std::getenv("ARTICULATE_MOUTH_REGION_FRAMES");
  const int regionFrames = tracked ? std::atoi(tracked) : 1;
  vtkNew<vtkMouthCavityFilter> finder;
  finder->SetInputData(frame);
  std::vector<std::array<int, 4>> foundRegions;
  vtkNew<vtkHoleFillFilter> holes;
  holes->SetInputConnection(mouth->GetOutputPort());
  if (argc > 3)
  {
    holes->SetBorderWidth(std::atoi(argv[3])); // to compare border widths
  }
  if (argc > 4 && std::string(argv[4]) == "texture")
  {
    mouth->SetEdgeMode(vtkMouthCavityFilter::EDGES_TEXTURE);
  }
  if (argc > 5)
  {
    const int method = vtkHoleFillFilter::GetMethodFromName(argv[5]);
    if (method < 0)
    {
      std::fprintf(stderr, "%s is not a hole-filling method\n", argv[5]);
      return 1;
    }
    holes->SetMethod(method);
  }
  if (const char* relative = std::getenv("ARTICULATE_MOUTH_MODULATION"))
  {
    mouth->SetMinimumRelativeModulation(std::atof(relative)); // to compare the reliability's thresholds
  }
  if (const char* residual = std::getenv("ARTICULATE_MOUTH_RESIDUAL"))
  {
    mouth->SetMaximumFringeResidual(std::atof(residual)); // to compare the fringe residual's thresholds
  }
  if (const char* rays = std::getenv("ARTICULATE_HOLES_ALONG_RAYS"))
  {
    holes->SetAlongRays(std::atoi(rays) != 0); // the depth along the rays, or every channel solved alike
  }
  if (const char* coarse = std::getenv("ARTICULATE_HOLES_COARSE"))
  {
    holes->SetCoarseHoleSize(std::atol(coarse)); // holes this large solved at half resolution
  }
  if (const char* weak = std::getenv("ARTICULATE_MOUTH_WEAK_LIPSTICK"))
  {
    mouth->SetWeakLipstickRatio(std::atof(weak)); // the lipstick's hysteresis
  }
  vtkNew<vtkStripeSmoothingFilter> stripes;
  if (argc > 6)
  {
    stripes->SetColumnPasses(std::atoi(argv[6]));
  }
  if (const char* passes = std::getenv("ARTICULATE_STRIPE_PASSES"))
  {
    stripes->SetPasses(std::atoi(passes)); // the rows' passes
  }
  if (const char* taps = std::getenv("ARTICULATE_STRIPE_KERNEL"))
  {
    stripes->SetKernelSize(std::atoi(taps)); // the binomial's taps
  }
  if (const char* stop = std::getenv("ARTICULATE_STRIPE_EDGE_STOP"))
  {
    stripes->SetEdgeStop(std::atof(stop)); // the columns' depth step
  }
  stripes->SetInputConnection(holes->GetOutputPort());
  const int frames = decoder->GetNumberOfFrames();
  long both = 0, either = 0, skin = 0, skinRemoved = 0;
  long mouthValid = 0, otherRemoved = 0;                        // the decoder's valid mouth pixels; removed pixels of no face region
  long keptByRegion[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };             // mouth pixels left valid, by TrueRegion
  long keptNearLips[3] = { 0, 0, 0 };                            // ... by distance to the nearest lip pixel: 1, 2-3, farther
  long keptOutsideRegion = 0;                                    // ... outside the filter's region of interest
  long lipsRemoved = 0;                                          // of the skin and lip pixels removed, the lips
  std::vector<float> keptModulation, lipModulation, keptDepthError, keptTexture, lipTexture; // diagnostics
  double fillSquares = 0, fillSidewaysSquares = 0, teleaSquares = 0, nsSquares = 0;
  long filled = 0, peerFilled = 0;
  double residueBefore = 0, residueAfter = 0, eyeBefore = 0, eyeAfter = 0, skinBefore = 0, skinAfter = 0;
  long eyeCount = 0, skinCount = 0;
  double filterSeconds = 0, peerSeconds[2] = { 0, 0 }, stageSeconds[3] = { 0, 0, 0 };
  double cgalSquares = 0, cgalSeconds = 0;
  long cgalFilled = 0, cgalMissed = 0;
  int measured = 0;
  for (int f = 0; f < frames; ++f)
  {
    decoder->UpdateTimeStep(f / 40.0);
    truth->UpdateTimeStep(truth->GetFrameTime(f));
    frame->DeepCopy(decoder->GetOutput());
    const auto t0 = Clock::now();
    if (regionFrames > 1)
    {
      // The region tracked: the union of the regions found in the last
      // regionFrames frames, this one's included.
      finder->Update();
      const int* found = finder->GetUsedRegionOfInterest();
      foundRegions.push_back({ found[0], found[1], found[2], found[3] });
      if (static_cast<int>(foundRegions.size()) > regionFrames)
      {
        foundRegions.erase(foundRegions.begin());
      }
      int joined[4] = { width, -1, height, -1 };
      for (const auto& r : foundRegions)
      {
        joined[0] = std::min(joined[0], r[0]);
        joined[1] = std::max(joined[1], r[1]);
        joined[2] = std::min(joined[2], r[2]);
        joined[3] = std::max(joined[3], r[3]);
      }
      mouth->SetRegionOfInterest(joined);
    }
    mouth->Update();
    const auto t1 = Clock::now();
    holes->Update();
    const auto t2 = Clock::now();
    stripes->Update();
    const auto t3 = Clock::now();
    filterSeconds += std::chrono::duration<double>(t3 - t0).count();
    stageSeconds[0] += std::chrono::duration<double>(t1 - t0).count();
    stageSeconds[1] += std::chrono::duration<double>(t2 - t1).count();
    stageSeconds[2] += std::chrono::duration<double>(t3 - t2).count();
    ++measured;
    vtkPointData* in = frame->GetPointData();
    vtkPointData* out = stripes->GetOutput()->GetPointData();
    vtkPointData* tr = truth->GetOutput()->GetPointData();
    vtkDataArray* region = tr->GetArray("TrueRegion");
    vtkDataArray* trueXYZ = tr->GetArray(articulate::names::TrueCoordinates);
    vtkDataArray* valid = in->GetArray(articulate::names::Valid);
    vtkDataArray* modulation = in->GetArray(articulate::names::Modulation);
    vtkDataArray* texture = in->GetArray(articulate::names::Texture);
    vtkDataArray* decodedXYZ = in->GetArray(articulate::names::Coordinates);
    vtkDataArray* removed = out->GetArray("Removed");
    vtkDataArray* fill = out->GetArray("Filled");
    vtkDataArray* cleanXYZ = out->GetArray(articulate::names::Coordinates);
    vtkDataArray* beforeStripes = holes->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
    const std::size_t n = static_cast<std::size_t>(width) * height;
    if (std::getenv("ARTICULATE_MOUTH_REGIONS"))
    {
      // The true mouth's valid pixels' box against the filter's region, per frame.
      int box[4] = { width, -1, height, -1 }, lips[4] = { width, -1, height, -1 };
      for (std::size_t k = 0; k < n; ++k)
      {
        const int r = static_cast<int>(region->GetTuple1(static_cast<vtkIdType>(k)));
        const int i = static_cast<int>(k % width), j = static_cast<int>(k / width);
        int* b = InMouth(r) && valid->GetTuple1(static_cast<vtkIdType>(k)) ? box
          : (r == articulate::RegionUpperLip || r == articulate::RegionLowerLip) ? lips
                                                                                : nullptr;
        if (b)
        {
          b[0] = std::min(b[0], i);
          b[1] = std::max(b[1], i);
          b[2] = std::min(b[2], j);
          b[3] = std::max(b[3], j);
        }
      }
      const int* roi = mouth->GetUsedRegionOfInterest();
      std::printf("frame %d: region %d-%d x %d-%d, valid mouth %d-%d x %d-%d, lips %d-%d x %d-%d\n", f, roi[0], roi[1],
        roi[2], roi[3], box[0], box[1], box[2], box[3], lips[0], lips[1], lips[2], lips[3]);
    }
    std::vector<double> errorBefore(n, 0), errorAfter(n, 0);
    std::vector<std::uint8_t> useSkin(n, 0);
    for (std::size_t k = 0; k < n; ++k)
    {
      const vtkIdType id = static_cast<vtkIdType>(k);
      const int r = static_cast<int>(region->GetTuple1(id));
      const bool ok = valid->GetTuple1(id) != 0;
      if (ok)
      {
        const bool gone = removed->GetTuple1(id) != 0;
        both += InMouth(r) && gone;
        either += InMouth(r) || gone;
        mouthValid += InMouth(r);
        otherRemoved += gone && r == 255;
        if (InMouth(r) && !gone)
        {
          ++keptByRegion[r];
          const int i = static_cast<int>(k % width), j = static_cast<int>(k / width);
          int nearest = 99;
          for (int dj = -4; dj <= 4; ++dj)
          {
            for (int di = -4; di <= 4; ++di)
            {
              const int ii = i + di, jj = j + dj;
              if (ii < 0 || jj < 0 || ii >= width || jj >= height)
              {
                continue;
              }
              const int rr = static_cast<int>(region->GetTuple1(static_cast<vtkIdType>(jj) * width + ii));
              if (rr == articulate::RegionUpperLip || rr == articulate::RegionLowerLip)
              {
                nearest = std::min(nearest, std::max(std::abs(di), std::abs(dj)));
              }
            }
          }
          ++keptNearLips[nearest <= 1 ? 0 : nearest <= 3 ? 1 : 2];
          const int* roi = mouth->GetUsedRegionOfInterest();
          keptOutsideRegion += i < roi[0] || i > roi[1] || j < roi[2] || j > roi[3];
          keptModulation.push_back(static_cast<float>(modulation->GetTuple1(id)));
          keptTexture.push_back(static_cast<float>(texture->GetTuple1(id)));
          keptDepthError.push_back(
            static_cast<float>(std::abs(decodedXYZ->GetComponent(id, 2) - trueXYZ->GetComponent(id, 2))));
        }
        if (r == articulate::RegionUpperLip || r == articulate::RegionLowerLip)
        {
          lipModulation.push_back(static_cast<float>(modulation->GetTuple1(id)));
          lipTexture.push_back(static_cast<float>(texture->GetTuple1(id)));
        }
        if (r != 255 && !InMouth(r))
        {
          ++skin;
          skinRemoved += gone;
          lipsRemoved += gone && (r == articulate::RegionUpperLip || r == articulate::RegionLowerLip);
        }
      }
      if (fill->GetTuple1(id) && r != 255 && !InMouth(r))
      {
        // Before the stripe smoothing: the filling alone.
        const double e0 = beforeStripes->GetComponent(id, 2) - trueXYZ->GetComponent(id, 2);
        fillSquares += e0 * e0;
        for (int axis = 0; axis < 2; ++axis)
        {
          const double e = beforeStripes->GetComponent(id, axis) - trueXYZ->GetComponent(id, axis);
          fillSidewaysSquares += e * e;
        }
        ++filled;
      }
      if (ok && r != 255 && !InMouth(r) && !removed->GetTuple1(id))
      {
        const double e0 = beforeStripes->GetComponent(id, 2) - trueXYZ->GetComponent(id, 2);
        const double e1 = cleanXYZ->GetComponent(id, 2) - trueXYZ->GetComponent(id, 2);
        if (std::abs(e0) < 5 && std::abs(e1) < 5)
        {
          errorBefore[k] = e0;
          errorAfter[k] = e1;
          useSkin[k] = 1;
          skinBefore += e0 * e0;
          skinAfter += e1 * e1;
          ++skinCount;
          if (r == articulate::RegionEye)
          {
            eyeBefore += e0 * e0;
            eyeAfter += e1 * e1;
            ++eyeCount;
          }
        }
      }
    }
    residueBefore += Residue(errorBefore, useSkin, width, height);
    residueAfter += Residue(errorAfter, useSkin, width, height);

#if ARTICULATE_HAVE_CGAL
    // CGAL on the same holes of the same frame (every 10th: it is slow).
    if (f % 10 == 0)
    {
      vtkPointData* mouthOut = mouth->GetOutput()->GetPointData();
      vtkDataArray* mouthXYZ = mouthOut->GetArray(articulate::names::Coordinates);
      vtkDataArray* mouthValid = mouthOut->GetArray(articulate::names::Valid);
      std::vector<float> x(n), y(n), z(n);
      std::vector<std::uint8_t> ok(n), hole(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        const vtkIdType id = static_cast<vtkIdType>(k);
        x[k] = static_cast<float>(mouthXYZ->GetComponent(id, 0));
        y[k] = static_cast<float>(mouthXYZ->GetComponent(id, 1));
        z[k] = static_cast<float>(mouthXYZ->GetComponent(id, 2));
        ok[k] = mouthValid->GetTuple1(id) != 0;
        hole[k] = fill->GetTuple1(id) != 0;
      }
      const double fx = 800.0 * width / 640.0;
      const auto zc = FillHolesWithCGAL(x, y, z, ok, hole, width, height, fx, fx, (width - 1) / 2.0,
        (height - 1) / 2.0, cgalSeconds);
      for (std::size_t k = 0; k < n; ++k)
      {
        const int r = static_cast<int>(region->GetTuple1(static_cast<vtkIdType>(k)));
        if (hole[k] && r != 255 && !InMouth(r))
        {
          if (std::isnan(zc[k]))
          {
            ++cgalMissed;
            continue;
          }
          const double e = zc[k] - trueXYZ->GetComponent(static_cast<vtkIdType>(k), 2);
          cgalSquares += e * e;
          ++cgalFilled;
        }
      }
    }
#endif
#if ARTICULATE_HAVE_OPENCV
    // The peers fill the same holes of the same depth image (after the mouth
    // filter, as ours); depth only.
    vtkPointData* mouthOut = mouth->GetOutput()->GetPointData();
    vtkDataArray* mouthXYZ = mouthOut->GetArray(articulate::names::Coordinates);
    vtkDataArray* mouthValid = mouthOut->GetArray(articulate::names::Valid);
    cv::Mat depth(height, width, CV_32F), mask(height, width, CV_8U);
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i)
      {
        const vtkIdType id = static_cast<vtkIdType>(j) * width + i;
        const bool hole = fill->GetTuple1(id) != 0;
        depth.at<float>(j, i) = mouthValid->GetTuple1(id) ? static_cast<float>(mouthXYZ->GetComponent(id, 2)) : 0.0f;
        mask.at<unsigned char>(j, i) = hole ? 255 : 0;
      }
    // The peers see what our filler sees: the same valid depths. They know no
    // validity: every pixel outside their mask counts, so the background
    // (no depth) is given the nearest valid depth first, lest its zeros bleed
    // into the holes.
    {
      std::vector<std::uint8_t> known(static_cast<std::size_t>(width) * height, 0);
      std::vector<std::size_t> queue;
      for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
        {
          const std::size_t k = static_cast<std::size_t>(j) * width + i;
          if (mouthValid->GetTuple1(static_cast<vtkIdType>(k)) && !mask.at<unsigned char>(j, i))
          {
            known[k] = 1;
            queue.push_back(k);
          }
        }
      for (std::size_t q = 0; q < queue.size(); ++q)
      {
        const std::size_t k = queue[q];
        const int i = static_cast<int>(k % width), j = static_cast<int>(k / width);
        const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
        for (const auto& c : nb)
        {
          if (c[0] >= 0 && c[1] >= 0 && c[0] < width && c[1] < height)
          {
            const std::size_t t = static_cast<std::size_t>(c[1]) * width + c[0];
            if (!known[t] && !mask.at<unsigned char>(c[1], c[0]))
            {
              known[t] = 1;
              depth.at<float>(c[1], c[0]) = depth.at<float>(j, i);
              queue.push_back(t);
            }
          }
        }
      }
    }
    for (int m = 0; m < 2; ++m)
    {
      cv::Mat result;
      const auto p0 = Clock::now();
      cv::inpaint(depth, mask, result, 5, m == 0 ? cv::INPAINT_TELEA : cv::INPAINT_NS);
      peerSeconds[m] += std::chrono::duration<double>(Clock::now() - p0).count();
      for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
        {
          const vtkIdType id = static_cast<vtkIdType>(j) * width + i;
          const int r = static_cast<int>(region->GetTuple1(id));
          if (fill->GetTuple1(id) && r != 255 && !InMouth(r))
          {
            const double e = result.at<float>(j, i) - trueXYZ->GetComponent(id, 2);
            (m == 0 ? teleaSquares : nsSquares) += e * e;
            peerFilled += m == 0;
          }
        }
    }
#endif
  }
  const double iou = static_cast<double>(both) / std::max(1L, either);
  std::printf("Preprocessing: a speaking sequence decoded from the virtual scanner's images, %dx%d, %d frames\n",
    width, height, frames);
  std::printf("  teeth and tongue: IoU %.3f (goal >= 0.9), %.3f %% of skin and lip pixels removed (goal <= 1 %%)\n",
    iou, 100.0 * skinRemoved / std::max(1L, skin));
  const long kept = mouthValid - both;
  std::printf("  of the %ld teeth, tongue and cavity pixels the decoder left valid, %.1f %% still valid (goal <= 5 %%): "
              "teeth %ld, tongue %ld, cavity %ld; outside the region of interest %ld; next to a lip pixel %ld, 2-3 pixels from one %ld, farther %ld; "
              "removed besides: %ld skin and lip pixels (%ld of the lips), %ld of no face region\n",
    mouthValid, 100.0 * kept / std::max(1L, mouthValid), keptByRegion[articulate::RegionTeeth],
    keptByRegion[articulate::RegionTongue], keptByRegion[articulate::RegionMouthCavity], keptOutsideRegion, keptNearLips[0], keptNearLips[1],
    keptNearLips[2], skinRemoved, lipsRemoved, otherRemoved);
  auto quartiles = [](std::vector<float> v) {
    if (v.empty())
    {
      return std::string("-");
    }
    std::sort(v.begin(), v.end());
    char text[96];
    std::snprintf(text, sizeof(text), "%.2f / %.2f / %.2f", v[v.size() / 4], v[v.size() / 2], v[3 * v.size() / 4]);
    return std::string(text);
  };
  std::printf("    quartiles: modulation of those left %s, of the valid lip pixels %s; texture %s and %s; "
              "their depth error %s mm\n",
    quartiles(keptModulation).c_str(), quartiles(lipModulation).c_str(), quartiles(keptTexture).c_str(),
    quartiles(lipTexture).c_str(), quartiles(keptDepthError).c_str());
  const double ours = std::sqrt(fillSquares / std::max(1L, filled));
  std::printf("  hole filling (%s, border %d%s): %ld pixels, depth rms ours %.3f mm (x and y: %.3f mm)",
    vtkHoleFillFilter::GetMethodName(holes->GetMethod()), holes->GetBorderWidth(),
    holes->GetAlongRays() ? ", along the rays" : "", filled, ours, std::sqrt(fillSidewaysSquares / std::max(1L, 2 * filled)));
#if ARTICULATE_HAVE_OPENCV
  const double telea = std::sqrt(teleaSquares / std::max(1L, peerFilled));
  const double ns = std::sqrt(nsSquares / std::max(1L, peerFilled));
  std::printf(", OpenCV inpaint Telea %.3f mm, Navier-Stokes %.3f mm: ratio to the better %.2f (goal <= 0.5); "
              "inpaint time %.1f / %.1f ms a frame\n",
    telea, ns, ours / std::min(telea, ns), 1000 * peerSeconds[0] / measured, 1000 * peerSeconds[1] / measured);
#else
  std::printf(" (OpenCV photo not found at configure time: no peer)\n");
#endif
  std::printf("  stripes (%d passes along columns, edge stop %.1f mm): residue %.4f -> %.4f mm (%.0f %% less, goal >= 80 %%); skin rms %.3f -> %.3f mm; eye "
              "regions rms %.3f -> %.3f mm (goal: no increase)\n",
    stripes->GetColumnPasses(), stripes->GetEdgeStop(), residueBefore / frames, residueAfter / frames, 100 * (1 - residueAfter / residueBefore),
    std::sqrt(skinBefore / std::max(1L, skinCount)), std::sqrt(skinAfter / std::max(1L, skinCount)),
    std::sqrt(eyeBefore / std::max(1L, eyeCount)), std::sqrt(eyeAfter / std::max(1L, eyeCount)));
  std::printf("  speed, one core: the three filters %.1f ms a frame (goal <= 20): mouth %.1f, holes %.1f, stripes %.1f\n",
    1000 * filterSeconds / measured, 1000 * stageSeconds[0] / measured, 1000 * stageSeconds[1] / measured,
    1000 * stageSeconds[2] / measured);
#if ARTICULATE_HAVE_CGAL
  std::printf("  CGAL triangulate_refine_and_fair_hole on the scan mesh (every 10th frame): depth rms %.3f mm over %ld "
              "filled pixels, %ld hole pixels it left open; %.0f ms a frame\n",
    std::sqrt(cgalSquares / std::max(1L, cgalFilled)), cgalFilled, cgalMissed, 1000 * cgalSeconds / ((frames + 9) / 10));
#else
  std::printf("  CGAL not found at configure time: no CGAL peer\n");
#endif
  return 0;
}
