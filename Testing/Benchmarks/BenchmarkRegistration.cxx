// Registration benchmark: optical flow on the virtual actor's cylindrical
// maps (640 x 480 scans, 640 x 480 maps) against the simulator's true flow,
// with OpenCV's DIS (MEDIUM preset) and Farneback as peers on the same maps,
// in the same run, and the speed of one flow on one core.
//   ArticulateRegistrationBenchmark [REPEATS]
//   ArticulateRegistrationBenchmark multistage FRAMES [STRIP.png [SUBSPACE ...]]
//     SUBSPACE: the multistage flows held to R trajectory bases, `R` or
//     `R:FILL` (TrajectorySubspace.h), each a row of its own; with
//     ARTICULATE_MULTISTAGE_FLOW a flow setting (ParseSetting) for every
//     mode and ARTICULATE_MULTISTAGE_MODES how many of the four modes run
//   ArticulateRegistrationBenchmark eyes SCAN_W SCAN_H MAP_W MAP_H
//     the closed-eye measure's response to the lids alone (EyeResponse)
// Pairs: (a) large mouth deformations from an almost closed mouth (jaw and
// lips open; lips rounded), (b) different head positions (another sitting
// position, each map around its own fitted axis: two sequences before any
// pre-alignment), (c) the small step between neighbouring frames, which the
// multistage flow (thesis 8.3) relies on. The OpenCV flows take one 8-bit
// channel: they get the texture g and, separately, the radius r scaled to
// 0-255 over the map; invalid cells are 0 for them.
#include "ArticulateArrayNames.h"
#include "FlowMapArrays.h"
#include "MultistageFlowEstimation.h"
#include "OpticalFlowEstimation.h"
#include "RegistrationQuality.h"
#include "RegistrationTruth.h"
#include "TrajectorySubspace.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkOpticalFlow.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#if ARTICULATE_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace
{
const int ScanWidth = 640, ScanHeight = 480, MapWidth = 640, MapHeight = 480;

// The mean and the fastest of the repeats, after a warm-up: on a shared
// machine the slower runs' time is the neighbours' as much as ours.
struct Timing
{
  double Mean = 0.0, Fastest = 0.0;
};
Timing Time(const std::function<void()>& f, int repeats)
{
  f(); // warm-up
  Timing t{ 0.0, 1e30 };
  for (int r = 0; r < repeats; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.Mean += seconds / repeats;
    t.Fastest = std::min(t.Fastest, seconds);
  }
  return t;
}

double Seconds(const std::function<void()>& f, int repeats)
{
  return Time(f, repeats).Mean;
}

double Epe(const registration_truth::TrueFlow& truth, const std::vector<float>& u, const std::vector<float>& v, long& n,
  double& noFlow)
{
  double sum = 0;
  n = 0;
  noFlow = 0;
  for (std::size_t c = 0; c < truth.Known.size(); ++c)
  {
    if (truth.Known[c])
    {
      sum += std::hypot(u[c] - truth.U[c], v[c] - truth.V[c]);
      noFlow += std::hypot(truth.U[c], truth.V[c]);
      ++n;
    }
  }
  noFlow /= std::max(1L, n);
  return sum / std::max(1L, n);
}

#if ARTICULATE_HAVE_OPENCV
// One channel of a map as an 8-bit image, rows in the map's order (so the
// flow's y is the map's v); `scale` maps [lo, hi] to [1, 255], invalid 0.
cv::Mat Channel8(vtkImageData* map, const char* name, double lo, double hi)
{
  vtkDataArray* x = map->GetPointData()->GetArray(name);
  vtkDataArray* valid = map->GetPointData()->GetArray(articulate::names::Valid);
  cv::Mat m(MapHeight, MapWidth, CV_8UC1);
  for (int j = 0; j < MapHeight; ++j)
    for (int i = 0; i < MapWidth; ++i)
    {
      const vtkIdType c = static_cast<vtkIdType>(j) * MapWidth + i;
      const double value = 1 + 254 * (x->GetTuple1(c) - lo) / (hi - lo);
      m.at<unsigned char>(j, i) = valid->GetTuple1(c) ? static_cast<unsigned char>(std::max(1.0, std::min(255.0, value))) : 0;
    }
  return m;
}

void Range(vtkImageData* map, const char* name, double& lo, double& hi)
{
  vtkDataArray* x = map->GetPointData()->GetArray(name);
  vtkDataArray* valid = map->GetPointData()->GetArray(articulate::names::Valid);
  lo = 1e30;
  hi = -1e30;
  for (vtkIdType c = 0; c < x->GetNumberOfTuples(); ++c)
  {
    if (valid->GetTuple1(c))
    {
      lo = std::min(lo, x->GetTuple1(c));
      hi = std::max(hi, x->GetTuple1(c));
    }
  }
}

void Split(const cv::Mat& flow, std::vector<float>& u, std::vector<float>& v)
{
  u.resize(static_cast<std::size_t>(MapWidth) * MapHeight);
  v.resize(u.size());
  for (int j = 0; j < MapHeight; ++j)
    for (int i = 0; i < MapWidth; ++i)
    {
      const cv::Point2f p = flow.at<cv::Point2f>(j, i);
      u[static_cast<std::size_t>(j) * MapWidth + i] = p.x;
      v[static_cast<std::size_t>(j) * MapWidth + i] = p.y;
    }
}
#endif

// One row of the multistage table: the mean EPE over frames 1.., the worst
// frame, the frames above 0.5 cells, the mean over the open-mouth frames.
void PrintSequenceRow(const char* name, const std::vector<double>& epe, const std::vector<double>& opening, double seconds,
  const std::string& note = "")
{
  const int frames = static_cast<int>(epe.size());
  double total = 0, worst = 0, openSum = 0;
  int above = 0, openCount = 0, worstFrame = 0;
  for (int i = 1; i < frames; ++i)
  {
    total += epe[static_cast<std::size_t>(i)];
    if (epe[static_cast<std::size_t>(i)] > worst)
    {
      worst = epe[static_cast<std::size_t>(i)];
      worstFrame = i;
    }
    above += epe[static_cast<std::size_t>(i)] > 0.5;
    if (opening[static_cast<std::size_t>(i)] > 0.4)
    {
      openSum += epe[static_cast<std::size_t>(i)];
      ++openCount;
    }
  }
  std::printf("%-14s %12.3f %6.3f (%4d) %14d %16.3f %10.3f%s\n", name, total / (frames - 1), worst, worstFrame, above,
    openCount ? openSum / openCount : 0.0, seconds, note.c_str());
}

// `... multistage FRAMES`: the multistage flow over a long speaking-like
// sequence (jaw, lips, rounding and spread driven by sums of sinusoids of
// syllable rates, small head motion), 320x240 scans, 200x160 maps, against
// the truth, with absolute-only and relative-only in the same run; the
// flicker of the registered texture; a strip of registered frames as PNG.
articulate::FlowOptions ParseSetting(const std::string& text);

int Multistage(int frames, const std::string& strip, const std::vector<std::string>& subspaces)
{
  const int sw = 320, sh = 240, mw = 200, mh = 160;
  std::vector<articulate::FlowMap> maps;
  std::vector<registration_truth::TrueFlow> truths;
  std::vector<double> opening;
  const double* axis = nullptr;
  std::unique_ptr<registration_truth::Shot> first;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i)
  {
    const double t = i / 40.0;
    // Syllables at 3-5 Hz: the jaw and lips open and close, the lips round and spread.
    const double open = std::max(0.0, 0.5 * std::sin(2 * 3.14159265 * 3.7 * t) + 0.25 * std::sin(2 * 3.14159265 * 1.3 * t + 1.0));
    const double round = std::max(0.0, 0.6 * std::sin(2 * 3.14159265 * 0.9 * t + 0.3));
    const double spread = std::max(0.0, -0.5 * std::sin(2 * 3.14159265 * 0.9 * t + 0.3));
    const double articulation[8] = { 0.05 + 0.5 * open, 0.05 + 0.5 * open, 0.1 + spread, round, 0.1 * open, 0, 0, 0 };
    const double shift[3] = { 0.6 * std::sin(0.7 * t), 0.4 * std::sin(0.5 * t + 1), 0.5 * std::sin(0.3 * t) };
    std::unique_ptr<registration_truth::Shot> shot(
      new registration_truth::Shot(articulation, shift, 0.5 * std::sin(0.4 * t), axis, 100 + i, sw, sh, mw, mh));
    if (i == 0)
    {
      first = std::move(shot);
      axis = vtkDoubleArray::SafeDownCast(first->Output()->GetFieldData()->GetArray("AxisOrigin"))->GetPointer(0);
      maps.push_back(articulate::ReadFlowMap(first->Output(), { articulate::names::Radius, articulate::names::Texture }, "map"));
      truths.emplace_back();
    }
    else
    {
      maps.push_back(articulate::ReadFlowMap(shot->Output(), { articulate::names::Radius, articulate::names::Texture }, "map"));
      truths.push_back(registration_truth::FlowBetween(first->Rest, shot->Rest, 25));
    }
    opening.push_back(open);
  }
  std::printf("%d frames simulated with their true flows in %.1f s\n", frames,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const char* names[4] = { "multistage", "absolute only", "relative only", "thesis literal" };
  std::vector<articulate::FlowField> multistageFlows(static_cast<std::size_t>(frames)), absoluteFlows(multistageFlows);
  std::printf("%-14s %12s %12s %14s %16s %10s\n", "registration", "mean EPE", "worst frame", "frames > 0.5", "open frames EPE", "s/frame");
  // ARTICULATE_MULTISTAGE_FLOW: a flow setting (ParseSetting) for every
  // mode's flows; ARTICULATE_MULTISTAGE_MODES: how many of the four modes run.
  const char* flowSetting = std::getenv("ARTICULATE_MULTISTAGE_FLOW");
  const char* modeCount = std::getenv("ARTICULATE_MULTISTAGE_MODES");
  for (int mode = 0; mode < (modeCount ? std::min(4, std::atoi(modeCount)) : 4); ++mode)
  {
    articulate::MultistageOptions options;
    options.Mode = mode;
    if (flowSetting)
    {
      options.Flow = ParseSetting(flowSetting);
    }
    std::vector<double> epe(static_cast<std::size_t>(frames), 0.0);
    // Registered texture on the reference grid: running mean and variance (Welford).
    const std::size_t cells = static_cast<std::size_t>(mw) * mh;
    std::vector<double> mean(cells, 0.0), m2(cells, 0.0), rawMean(cells, 0.0), rawM2(cells, 0.0);
    std::vector<int> count(cells, 0), rawCount(cells, 0);
    std::vector<std::vector<float>> stripFrames;
    const auto start = std::chrono::steady_clock::now();
    articulate::RegisterSequence(0, frames - 1, 0, [&](int i) { return maps[static_cast<std::size_t>(i)]; },
      [&](int i, const articulate::FlowField& f) {
        const auto& truth = truths[static_cast<std::size_t>(i)];
        if (mode <= 1)
        {
          (mode == 0 ? multistageFlows : absoluteFlows)[static_cast<std::size_t>(i)] = f;
        }
        double sum = 0;
        long n = 0;
        for (std::size_t c = 0; i > 0 && c < truth.Known.size(); ++c)
        {
          if (truth.Known[c])
          {
            sum += std::hypot(f.U[c] - truth.U[c], f.V[c] - truth.V[c]);
            ++n;
          }
        }
        epe[static_cast<std::size_t>(i)] = n ? sum / n : 0.0;
        const articulate::FlowMap warped = articulate::WarpBack(maps[static_cast<std::size_t>(i)], f);
        const articulate::FlowMap& raw = maps[static_cast<std::size_t>(i)];
        for (std::size_t c = 0; c < cells; ++c)
        {
          if (warped.Valid[c] && maps[0].Valid[c])
          {
            const double x = warped.Channels[1][c], d = x - mean[c];
            mean[c] += d / ++count[c];
            m2[c] += d * (x - mean[c]);
          }
          if (raw.Valid[c] && maps[0].Valid[c])
          {
            const double x = raw.Channels[1][c], d = x - rawMean[c];
            rawMean[c] += d / ++rawCount[c];
            rawM2[c] += d * (x - rawMean[c]);
          }
        }
        if (mode == 0 && i % (frames / 8 > 0 ? frames / 8 : 1) == 0 && stripFrames.size() < 8)
        {
          std::vector<float> g(cells, 0.0f);
          for (std::size_t c = 0; c < cells; ++c)
          {
            g[c] = warped.Valid[c] ? warped.Channels[1][c] : 0.0f;
          }
          stripFrames.push_back(std::move(g));
        }
      },
      options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / frames;
    PrintSequenceRow(names[mode], epe, opening, seconds);
    // Flicker: the temporal standard deviation of the texture at each
    // reference cell, registered and as the raw maps have it.
    double sd = 0, rawSd = 0;
    long n = 0;
    for (std::size_t c = 0; c < cells; ++c)
    {
      if (count[c] > frames / 2 && rawCount[c] > frames / 2)
      {
        sd += std::sqrt(m2[c] / (count[c] - 1));
        rawSd += std::sqrt(rawM2[c] / (rawCount[c] - 1));
        ++n;
      }
    }
    std::printf("%-14s texture's temporal standard deviation per cell: %.2f grey levels registered, %.2f unregistered "
                "(%ld cells)\n", "", sd / std::max(1L, n), rawSd / std::max(1L, n), n);
    if (mode == 0 && !strip.empty() && !stripFrames.empty())
    {
      vtkNew<vtkImageData> image;
      image->SetDimensions(mw * static_cast<int>(stripFrames.size()), mh, 1);
      image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
      for (std::size_t k = 0; k < stripFrames.size(); ++k)
        for (int j = 0; j < mh; ++j)
          for (int i = 0; i < mw; ++i)
          {
            const float g = stripFrames[k][static_cast<std::size_t>(j) * mw + i];
            *static_cast<unsigned char*>(image->GetScalarPointer(static_cast<int>(k) * mw + i, j, 0)) =
              static_cast<unsigned char>(std::max(0.0f, std::min(255.0f, g)));
          }
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(image);
      writer->SetFileName(strip.c_str());
      writer->Write();
      std::printf("%-14s a strip of %zu registered frames: %s\n", "", stripFrames.size(), strip.c_str());
    }
    std::fflush(stdout);
  }
  // What choosing per cell between the multistage and the absolute flow
  // (forward-backward checks, residuals: the first approach) could
  // give at best: each cell's smaller error of the two, as if told by the truth.
  {
    std::vector<double> epe(static_cast<std::size_t>(frames), 0.0);
    for (int i = 1; i < frames; ++i)
    {
      const auto& truth = truths[static_cast<std::size_t>(i)];
      const auto& m = multistageFlows[static_cast<std::size_t>(i)];
      const auto& a = absoluteFlows[static_cast<std::size_t>(i)];
      double sum = 0;
      long n = 0;
      for (std::size_t c = 0; c < truth.Known.size(); ++c)
      {
        if (truth.Known[c])
        {
          sum += std::min(std::hypot(m.U[c] - truth.U[c], m.V[c] - truth.V[c]), std::hypot(a.U[c] - truth.U[c], a.V[c] - truth.V[c]));
          ++n;
        }
      }
      epe[static_cast<std::size_t>(i)] = n ? sum / n : 0.0;
    }
    PrintSequenceRow("best per cell", epe, opening, 0.0, "  (of multistage and absolute, told by the truth: a bound)");
  }
  // The multistage flows held to a trajectory subspace (TrajectorySubspace.h):
  // `R` bases, or `R:FILL` with FILL rounds filling the unreliable cells.
  for (const std::string& setting : subspaces)
  {
    articulate::TrajectorySubspaceOptions o;
    o.Rank = std::atoi(setting.c_str());
    const std::size_t colon = setting.find(':');
    o.FillIterations = colon == std::string::npos ? 0 : std::atoi(setting.c_str() + colon + 1);
    std::vector<articulate::FlowField> projected = multistageFlows;
    const auto started = std::chrono::steady_clock::now();
    const double share = articulate::ProjectOntoTrajectorySubspace(projected, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::vector<double> epe(static_cast<std::size_t>(frames), 0.0);
    for (int i = 1; i < frames; ++i)
    {
      long n = 0;
      double unused = 0;
      const auto& f = projected[static_cast<std::size_t>(i)];
      epe[static_cast<std::size_t>(i)] = Epe(truths[static_cast<std::size_t>(i)], f.U, f.V, n, unused);
    }
    char note[80];
    std::snprintf(note, sizeof note, "  (subspace %s, %.4f of the energy)", setting.c_str(), share);
    PrintSequenceRow("multistage+sub", epe, opening, seconds / frames, note);
    std::fflush(stdout);
  }
  return 0;
}
// A flow setting as `key=value,...` on top of MapFlowOptions: s smoothness,
// i iterations, f finest iterations, l levels, w window, t minimum contrast, q sweeps, x maximum
// step, c candidate distance, n candidate steps, z candidate margin, d data
// scale, e smoothness scale, k edge scale, b gradient constancy, m median
// size, g the radius's weight; "thesis" the thesis's form (equal weights).
articulate::FlowOptions ParseSetting(const std::string& text)
{
  if (text == "thesis")
  {
    return articulate::ThesisFlowOptions();
  }
  articulate::FlowOptions o = articulate::MapFlowOptions();
  std::size_t at = 0;
  while (at < text.size())
  {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    at = comma + 1;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
    {
      continue;
    }
    const char key = item[0];
    const double value = std::atof(item.c_str() + eq + 1);
    switch (key)
    {
      case 's': o.Smoothness = value; break;
      case 'i': o.Iterations = static_cast<int>(value); break;
      case 'f': o.FinestIterations = static_cast<int>(value); break;
      case 'l': o.Levels = static_cast<int>(value); break;
      case 'w': o.Window = static_cast<int>(value); break;
      case 't': o.MinimumContrast = value; break;
      case 'q': o.SmoothingSweeps = static_cast<int>(value); break;
      case 'x': o.MaximumStep = value; break;
      case 'c': o.CandidateDistance = static_cast<int>(value); break;
      case 'n': o.CandidateSteps = static_cast<int>(value); break;
      case 'z': o.CandidateMargin = value; break;
      case 'd': o.DataScale = value; break;
      case 'e': o.SmoothnessScale = value; break;
      case 'k': o.EdgeScale = value; break;
      case 'b': o.GradientConstancy = value; break;
      case 'm': o.MedianSize = static_cast<int>(value); break;
      case 'g': o.Weights = { value, 1.0 }; break;
      default: throw std::runtime_error("unknown flow setting " + item);
    }
  }
  return o;
}
} // namespace

// `... eyes SCAN_W SCAN_H MAP_W MAP_H`: the closed-eye measure's response to
// the lids alone: the eye vertices of an open face's map, and their coverage
// (EyeCoverageThroughSurround, no flow: the head still) in maps of the same
// face with the lids 0 to 100 % down, as the simulator's eyelids.tsv says it,
// without flow and through the flow found between the two maps.
// ARTICULATE_EYE_FLOW_TOLERANCE and ARTICULATE_EYE_SURROUND_RADIUS set the
// measure's EyeFlowTolerance and EyeSurroundRadius.
int EyeResponse(int scanWidth, int scanHeight, int mapWidth, int mapHeight)
{
  const double mouthClosed[8] = { 0.05, 0.05, 0.1, 0, 0, 0, 0, 0 };
  const double still[3] = { 0, 0, 0 };
  articulate::RegistrationQualityOptions options;
  if (const char* tolerance = std::getenv("ARTICULATE_EYE_FLOW_TOLERANCE"))
  {
    options.EyeFlowTolerance = std::atof(tolerance);
  }
  if (const char* radius = std::getenv("ARTICULATE_EYE_SURROUND_RADIUS"))
  {
    options.EyeSurroundRadius = std::atoi(radius);
  }
  registration_truth::Shot open(mouthClosed, still, 0, nullptr, 1, scanWidth, scanHeight, mapWidth, mapHeight);
  const double* axis = vtkDoubleArray::SafeDownCast(open.Output()->GetFieldData()->GetArray("AxisOrigin"))->GetPointer(0);
  const articulate::FlowMap reference =
    articulate::ReadFlowMap(open.Output(), { articulate::names::Radius, articulate::names::Texture }, "open");
  const std::vector<articulate::EyeVertex> eyes = articulate::FindEyeVertices(reference, 1, options);
  std::printf("%dx%d scans, %dx%d maps: %zu eye vertices\n", scanWidth, scanHeight, mapWidth, mapHeight, eyes.size());
  articulate::FlowField noFlow;
  noFlow.Width = reference.Width;
  noFlow.Height = reference.Height;
  noFlow.U.assign(static_cast<std::size_t>(reference.Width) * reference.Height, 0.0f);
  noFlow.V = noFlow.U;
  for (int step = 0; step <= 20; ++step)
  {
    const double closure = step / 20.0;
    registration_truth::Shot lid(mouthClosed, still, 0, axis, 2 + step, scanWidth, scanHeight, mapWidth, mapHeight, closure);
    const articulate::FlowMap frame =
      articulate::ReadFlowMap(lid.Output(), { articulate::names::Radius, articulate::names::Texture }, "frame");
    // Through the flow found from the open face to this one (the default
    // FlowOptions), as the registration sees it: how far the flow follows
    // the lid's edge within the surround's tolerance.
    const articulate::FlowField found = articulate::EstimateFlow(reference, frame);
    std::printf("  lids %3.0f %% down: coverage %.3f, through the flow found %.3f\n", 100 * closure,
      articulate::EyeCoverageThroughSurround(reference, eyes, frame, noFlow, 1, options),
      articulate::EyeCoverageThroughSurround(reference, eyes, frame, found, 1, options));
  }
  return 0;
}

int main(int argc, char* argv[])
{
  if (argc > 5 && std::string(argv[1]) == "eyes")
  {
    return EyeResponse(std::atoi(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
  }
  if (argc > 2 && std::string(argv[1]) == "multistage")
  {
    return Multistage(std::max(10, std::atoi(argv[2])), argc > 3 ? argv[3] : "",
      std::vector<std::string>(argv + std::min(argc, 4), argv + argc));
  }
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  // `... REPEATS speed`: only the time of our flow on the first pair.
  const bool speedOnly = argc > 2 && std::string(argv[2]) == "speed";
  // `... REPEATS settings S1 S2 ...`: our EPE on every pair with each
  // setting (ParseSetting) and its time on the first pair, no peers.
  std::vector<std::string> settings;
  if (argc > 2 && std::string(argv[2]) == "settings")
  {
    settings.assign(argv + 3, argv + argc);
  }
  const double closed[8] = { 0.05, 0.05, 0.1, 0, 0, 0, 0, 0 };
  const double open[8] = { 0.45, 0.45, 0.2, 0, 0.1, 0, 0, 0 };
  const double rounded[8] = { 0.2, 0.25, 0, 0.8, 0, 0, 0, 0 };
  const double opening[8] = { 0.12, 0.12, 0.12, 0, 0.02, 0, 0, 0 };
  const double still[3] = { 0, 0, 0 }, moved[3] = { 6, -4, 5 };
  registration_truth::Shot a(closed, still, 0, nullptr, 1, ScanWidth, ScanHeight, MapWidth, MapHeight);
  const double* axis = vtkDoubleArray::SafeDownCast(a.Output()->GetFieldData()->GetArray("AxisOrigin"))->GetPointer(0);
  struct Pair
  {
    const char* Name;
    const double* Articulation;
    const double* Shift;
    double Turn;
    bool OwnAxis;
  };
  const Pair pairs[] = { { "(a) jaw and lips open (AA-like)", open, still, 0, false },
    { "(a) lips rounded (OW-like)", rounded, still, 0, false },
    { "(b) head moved 6, -4, 5 mm, turned 4 deg", closed, moved, 4, true },
    { "(c) neighbouring frames (mouth opening a little)", opening, still, 0, false } };
  std::printf("%-48s %8s %10s %10s %12s %12s %12s %12s\n", "pair (mean EPE in cells; 640x480 maps)", "cells", "no flow",
    "ours", "DIS on g", "DIS on r", "Farneback g", "Farneback r");
  double oursSeconds = 0, disSeconds = 0, farnebackSeconds = 0;
  for (const Pair& p : pairs)
  {
    registration_truth::Shot b(p.Articulation, p.Shift, p.Turn, p.OwnAxis ? nullptr : axis, 2, ScanWidth, ScanHeight,
      MapWidth, MapHeight);
    if (speedOnly)
    {
      vtkNew<vtkOpticalFlow> flow;
      flow->SetSourceConnection(a.Map->GetOutputPort());
      flow->SetTargetConnection(b.Map->GetOutputPort());
      const auto once = [&] {
        flow->Modified();
        flow->Update();
      };
      const Timing t = Time(once, repeats);
      std::printf("one flow, 640x480 map, (r, g), automatic levels (4): ours %.1f ms (mean), %.1f ms (fastest)\n",
        1e3 * t.Mean, 1e3 * t.Fastest);
      return 0;
    }
    // The true flow: searched up to 60 cells away (the head moved by ~50).
    const registration_truth::TrueFlow truth = registration_truth::FlowBetween(a.Rest, b.Rest, 60);
    if (!settings.empty())
    {
      const articulate::FlowMap ma = articulate::ReadFlowMap(a.Output(), { articulate::names::Radius, articulate::names::Texture }, "A");
      const articulate::FlowMap mb = articulate::ReadFlowMap(b.Output(), { articulate::names::Radius, articulate::names::Texture }, "B");
      std::printf("%s\n", p.Name);
      for (const std::string& setting : settings)
      {
        const articulate::FlowOptions o = ParseSetting(setting);
        articulate::FlowField f;
        const double seconds = Seconds([&] { f = articulate::EstimateFlow(ma, mb, o); }, p.Articulation == open ? repeats : 0);
        long n = 0;
        double noFlow = 0;
        const double epe = Epe(truth, f.U, f.V, n, noFlow);
        std::printf("  %-40s EPE %7.3f (no flow %.2f)%s\n", setting.c_str(), epe, noFlow,
          p.Articulation == open ? (", " + std::to_string(static_cast<int>(1e3 * seconds)) + " ms").c_str() : "");
        std::fflush(stdout);
      }
      continue;
    }
    vtkNew<vtkOpticalFlow> flow;
    flow->SetSourceConnection(a.Map->GetOutputPort());
    flow->SetTargetConnection(b.Map->GetOutputPort());
    flow->Update();
    const articulate::FlowField ours = articulate::ReadFlowField(flow->GetOutput(), "our flow");
    long n = 0;
    double noFlow = 0;
    const double epe = Epe(truth, ours.U, ours.V, n, noFlow);
    if (p.Articulation == open)
    {
      oursSeconds = Seconds([&] {
        flow->Modified();
        flow->Update();
      }, repeats);
    }
    double peer[4] = { -1, -1, -1, -1 };
#if ARTICULATE_HAVE_OPENCV
    double rlo, rhi;
    Range(a.Output(), articulate::names::Radius, rlo, rhi);
    const cv::Mat ga = Channel8(a.Output(), articulate::names::Texture, 0, 255),
                  gb = Channel8(b.Output(), articulate::names::Texture, 0, 255);
    const cv::Mat ra = Channel8(a.Output(), articulate::names::Radius, rlo, rhi),
                  rb = Channel8(b.Output(), articulate::names::Radius, rlo, rhi);
    cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
    std::vector<float> u, v;
    long m;
    double unused;
    cv::Mat f;
    dis->calc(ga, gb, f);
    Split(f, u, v);
    peer[0] = Epe(truth, u, v, m, unused);
    dis->calc(ra, rb, f);
    Split(f, u, v);
    peer[1] = Epe(truth, u, v, m, unused);
    // OpenCV's documented example parameters (pyramid 0.5, 3 levels, window 15).
    cv::calcOpticalFlowFarneback(ga, gb, f, 0.5, 3, 15, 3, 5, 1.2, 0);
    Split(f, u, v);
    peer[2] = Epe(truth, u, v, m, unused);
    cv::calcOpticalFlowFarneback(ra, rb, f, 0.5, 3, 15, 3, 5, 1.2, 0);
    Split(f, u, v);
    peer[3] = Epe(truth, u, v, m, unused);
    if (p.Articulation == open)
    {
      disSeconds = Seconds([&] { dis->calc(ga, gb, f); }, repeats);
      farnebackSeconds = Seconds([&] { cv::calcOpticalFlowFarneback(ga, gb, f, 0.5, 3, 15, 3, 5, 1.2, 0); }, repeats);
    }
#endif
    std::printf("%-48s %8ld %10.3f %10.3f %12.3f %12.3f %12.3f %12.3f\n", p.Name, n, noFlow, epe, peer[0], peer[1], peer[2],
      peer[3]);
    std::fflush(stdout);
  }
  std::printf("\none flow, 640x480 map, (r, g), automatic levels (4): ours %.1f ms; DIS MEDIUM on g %.1f ms; Farneback on g %.1f ms "
              "(goal for ours: <= 40 ms on one core)\n",
    oursSeconds * 1e3, disSeconds * 1e3, farnebackSeconds * 1e3);
  return 0;
}
