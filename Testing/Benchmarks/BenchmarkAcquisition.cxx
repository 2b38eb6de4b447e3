// Acquisition benchmark, against the simulator's truth at 640x480:
//  - depth error (RMS over lit skin and lips, mm) and wrong fringe orders of
//    the thesis schedule's full decode (3 Gray + 4 sinusoids) of a static
//    face, with and without camera noise;
//  - a speaking sequence decoded in tracking mode (5-image cycles, the face
//    moving between images), with and without camera noise;
//  - the peer on the same 3-step input: OpenCV contrib's
//    cv::structured_light::SinusoidalPattern (PSP, its histogram unwrapping)
//    against our 3-step decode with reliability-guided spatial unwrapping;
//  - stacks without code (3, 4, 6 steps), spatially unwrapped: the face in one
//    region at one fringe offset;
//  - decode times (run on one core by run.sh): full decode, tracking decode.
//
//   ArticulateAcquisitionBenchmark WORK_DIR [static]   (static: without the sequences)
#include "ArticulateArrayNames.h"
#include "ParametricHead.h"
#include "StructuredLightDecoding.h"
#include "VirtualScanner.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkScanAccuracy.h"
#include "vtkScanSequenceReader.h"
#include "vtkSessionSimulator.h"

#if ARTICULATE_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/structured_light.hpp>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

using namespace articulate;
using Clock = std::chrono::steady_clock;

namespace
{
constexpr double Pi = 3.14159265358979323846;
const int Width = 640, Height = 480;

struct DepthError
{
  double Rms = 0;    ///< mm, over pixels within 5 mm of the truth
  double AllRms = 0; ///< mm, over every pixel compared
  double Gross = 0;  ///< share of pixels more than 5 mm off (a wrong fringe order)
  double Decoded = 0; ///< share of the lit skin and lip pixels decoded
  long Pixels = 0;
};

bool IsSurface(const SurfaceView& view, std::size_t k)
{
  const int r = view.Region[k];
  return view.Triangle[k] >= 0 && view.Lit[k] && view.Incidence[k] >= 0.15f && r != RegionTeeth &&
    r != RegionTongue && r != RegionMouthCavity;
}

TriangulationGeometry Triangulation(const ScannerGeometry& s)
{
  TriangulationGeometry g;
  g.CameraF[0] = s.Camera.Fx;
  g.CameraF[1] = s.Camera.Fy;
  g.CameraC[0] = s.Camera.Cx;
  g.CameraC[1] = s.Camera.Cy;
  g.ProjectorF[0] = s.Projector.Fx;
  g.ProjectorF[1] = s.Projector.Fy;
  g.ProjectorC[0] = s.Projector.Cx;
  g.ProjectorC[1] = s.Projector.Cy;
  std::copy(s.Projector.R.begin(), s.Projector.R.end(), g.R);
  std::copy(s.Projector.T.begin(), s.Projector.T.end(), g.T);
  return g;
}

// Depth error of projector columns (VTK order) against the view's truth.
DepthError Compare(const SurfaceView& view, const TriangulationGeometry& g, const std::vector<double>& column,
  const std::vector<std::uint8_t>& valid)
{
  DepthError e;
  long surface = 0, good = 0, gross = 0;
  double squares = 0, all = 0;
  for (int j = 0; j < Height; ++j)
  {
    for (int i = 0; i < Width; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * Width + i;
      if (!IsSurface(view, k))
      {
        continue;
      }
      ++surface;
      double p[3];
      if (!valid[k] || !TriangulatePixel(g, i, Height - 1 - j, column[k], p))
      {
        continue;
      }
      const auto& q = view.Point[k];
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      all += d * d;
      if (d > 5.0)
      {
        ++gross;
        continue;
      }
      ++good;
      squares += d * d;
    }
  }
  e.Pixels = good + gross;
  e.Rms = std::sqrt(squares / std::max(1L, good));
  e.AllRms = std::sqrt(all / std::max(1L, good + gross));
  e.Gross = static_cast<double>(gross) / std::max(1L, good + gross);
  e.Decoded = static_cast<double>(good + gross) / std::max(1L, surface);
  return e;
}

std::vector<std::vector<float>> Render(const SurfaceView& view, const PatternDescription& d,
  const std::vector<std::vector<float>>& patterns, double noise, unsigned seed)
{
  std::vector<std::vector<float>> images;
  for (std::size_t i = 0; i < patterns.size(); ++i)
  {
    CameraOptions o;
    o.Noise = noise;
    o.Seed = seed + static_cast<unsigned>(i);
    const auto pixels = RenderCameraImage(view, patterns[i], d.ProjectorSize[0], d.ProjectorSize[1], o);
    images.emplace_back(pixels.begin(), pixels.end());
  }
  return images;
}

// A column map from an unwrapped (relative) one: c = scale x + offset, the
// offset the median of the differences to the truth (the same for both
// decoders: spatial unwrapping knows no absolute fringe order).
std::vector<double> Align(const SurfaceView& view, const ScannerGeometry& s, const std::vector<double>& x,
  const std::vector<std::uint8_t>& valid, double scale)
{
  std::vector<double> differences;
  for (std::size_t k = 0; k < x.size(); ++k)
  {
    if (valid[k] && IsSurface(view, k))
    {
      double u, v;
      s.Projector.Project(s.Projector.ToView(view.Point[k]), u, v);
      differences.push_back(u - scale * x[k]);
    }
  }
  std::nth_element(differences.begin(), differences.begin() + differences.size() / 2, differences.end());
  const double offset = differences.empty() ? 0.0 : differences[differences.size() / 2];
  std::vector<double> c(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
  {
    c[k] = scale * x[k] + offset;
  }
  return c;
}

void Print(const char* what, const DepthError& e)
{
  std::printf("  %-44s rms %.3f mm (all %.3f), %.3f %% gross (> 5 mm), %.1f %% of lit skin decoded\n", what, e.Rms,
    e.AllRms, 100 * e.Gross, 100 * e.Decoded);
}

template <typename F>
double Milliseconds(int repeats, F f)
{
  const auto t0 = Clock::now();
  for (int r = 0; r < repeats; ++r)
  {
    f();
  }
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / repeats;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string work = argc > 1 ? argv[1] : "/tmp";
  const bool sequences = !(argc > 2 && std::string(argv[2]) == "static");
  const ParametricHead head;
  const auto triangles = Triangulate(head.GetCells());
  const auto scanner = MakeScannerGeometry(Width, Height);
  const auto g = Triangulation(scanner);
  const auto moved = head.Articulate(GetArticulationTarget("AA").Target, 0.0);
  std::vector<Vector3> camera(moved.size());
  for (std::size_t i = 0; i < moved.size(); ++i)
  {
    camera[i] = { moved[i][0], -moved[i][1], 400.0 - moved[i][2] };
  }
  const SurfaceView view = ViewSurface(camera, triangles, head.GetRegions(), head.Albedo(0.0), scanner);

  // The thesis schedule: frame 0 (3 Gray + 4 sinusoids) and one tracking cycle.
  const auto schedule = MakeThesisSchedule(1024, 768, 0, 128.0, 1);
  std::vector<std::size_t> first, cycle;
  const auto start = schedule.SelectFrame(0, &first), next = schedule.SelectFrame(1, &cycle);
  std::vector<std::vector<float>> startPatterns, cyclePatterns;
  for (const auto& p : start.Images)
    startPatterns.push_back(RenderPattern(schedule, p));
  for (const auto& p : next.Images)
    cyclePatterns.push_back(RenderPattern(schedule, p));
  std::printf("Acquisition: decoding against the simulator's truth, %dx%d, face at 40 cm, projector 1024x768, "
              "fringes of 128 columns\n", Width, Height);
  std::vector<std::vector<float>> startImages, cycleImages;
  for (double noise : { 0.0, 1.5 })
  {
    startImages = Render(view, schedule, startPatterns, noise, 11);
    cycleImages = Render(view, schedule, cyclePatterns, noise, 29);
    const auto full = DecodeStack(start, startImages, Width, Height);
    std::vector<double> c(full.Coordinate[0].begin(), full.Coordinate[0].end());
    char label[96];
    std::snprintf(label, sizeof(label), "static face, full decode, noise %.1f:", noise);
    Print(label, Compare(view, g, c, full.Valid[0]));
    const auto tracked = TrackStack(next, cycleImages, Width, Height, full);
    std::vector<double> t(tracked.Coordinate[0].begin(), tracked.Coordinate[0].end());
    std::snprintf(label, sizeof(label), "static face, tracked cycle, noise %.1f:", noise);
    Print(label, Compare(view, g, t, tracked.Valid[0]));
  }

  // Speed, one core (run.sh pins it): decode to projector columns and
  // triangulate every valid pixel, as vtkPhaseShiftReader does.
  auto triangulateAll = [&](const DecodedStack& d) {
    double p[3];
    long n = 0;
    for (int j = 0; j < Height; ++j)
      for (int i = 0; i < Width; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * Width + i;
        n += d.Valid[0][k] && TriangulatePixel(g, i, Height - 1 - j, d.Coordinate[0][k], p);
      }
    return n;
  };
  const auto full = DecodeStack(start, startImages, Width, Height);
  const double fullMs = Milliseconds(10, [&] { triangulateAll(DecodeStack(start, startImages, Width, Height)); });
  const double trackMs =
    Milliseconds(10, [&] { triangulateAll(TrackStack(next, cycleImages, Width, Height, full)); });
  if (argc > 2 && std::string(argv[2]) == "track")
  {
    Milliseconds(300, [&] { TrackStack(next, cycleImages, Width, Height, full); });
    return 0;
  }
  // A large stack of another scanner's kind: six images of the skull
  // capture's size (1688x1352, 2x3 multi-period: 3 steps of 1688 and of 64
  // columns, the camera seeing the projector one to one, noise 1.5), on one
  // core (goal < 0.3 s).
  {
    PatternDescription large;
    large.ProjectorSize[0] = 1688;
    large.ProjectorSize[1] = 1352;
    for (double period : { 1688.0, 64.0 })
    {
      for (int k = 0; k < 3; ++k)
      {
        PatternImage p;
        p.Kind = PatternImage::Sinusoid;
        p.Axis = 0;
        p.Period = period;
        p.Shift = 2.0 * Pi * k / 3;
        large.Images.push_back(p);
      }
    }
    std::mt19937 random(5);
    std::normal_distribution<float> noise(0.0f, 1.5f);
    std::vector<std::vector<float>> images;
    for (const auto& p : large.Images)
    {
      images.push_back(RenderPattern(large, p));
      for (float& v : images.back())
      {
        v = std::min(255.0f, std::max(0.0f, 0.6f * v + 40.0f + noise(random)));
      }
    }
    DecodedStack decoded;
    const double largeMs = Milliseconds(5, [&] { decoded = DecodeStack(large, images, 1688, 1352); });
    long valid = 0, off = 0;
    for (std::size_t k = 0; k < decoded.Valid[0].size(); ++k)
    {
      if (decoded.Valid[0][k])
      {
        ++valid;
        off += std::abs(decoded.Coordinate[0][k] - static_cast<float>(k % 1688)) > 1.0f ? 1 : 0;
      }
    }
    std::printf("  a 1688x1352 six-image stack (2x3 multi-period), one core: %.0f ms (goal < 300); %ld of %ld pixels "
                "decoded, %ld more than 1 projector pixel off\n",
      largeMs, valid, static_cast<long>(decoded.Valid[0].size()), off);
  }
  const double fullOnlyMs = Milliseconds(10, [&] { DecodeStack(start, startImages, Width, Height); });
  const double trackOnlyMs = Milliseconds(10, [&] { TrackStack(next, cycleImages, Width, Height, full); });
  DecodeOptions alone;
  alone.TemporalBlend = 0.0;
  const double trackAloneMs = Milliseconds(10, [&] { TrackStack(next, cycleImages, Width, Height, full, alone); });
  std::printf("  speed, one core: full decode %.1f ms per 3D frame (goal <= 15), tracking %.1f ms (goal <= 5); "
              "to projector columns alone %.1f and %.1f ms (tracking without the temporal blend %.1f), the rest is "
              "triangulation\n",
    fullMs, trackMs, fullOnlyMs, trackOnlyMs, trackAloneMs);

  // A speaking sequence, tracking mode, through the reader.
  for (double noise : { 0.0, 1.5 })
  {
    if (!sequences)
    {
      break;
    }
    const std::string corpus = work + "/acquisition-sequence-" + std::to_string(static_cast<int>(noise * 10));
    vtkNew<vtkSessionSimulator> simulator;
    simulator->SetOutputDirectory(corpus.c_str());
    simulator->SetImageSize(Width, Height);
    simulator->SetLevelToPatterns();
    simulator->SetCameraNoise(noise);
    simulator->AddSentence("s1", "Bob bit the apple while the warm rain fell.");
    const auto t0 = Clock::now();
    if (!simulator->Write())
    {
      std::fprintf(stderr, "%s\n", simulator->GetErrorMessage());
      return 1;
    }
    const double simulateSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    vtkNew<vtkPhaseShiftReader> reader;
    reader->SetDescriptionFileName((corpus + "/sequences/s1/patterns/patterns.json").c_str());
    reader->SetCalibrationFileName((corpus + "/calibration.json").c_str());
    reader->UpdateInformation();
    vtkNew<vtkScanSequenceReader> truth;
    truth->SetFileName((corpus + "/truth/s1/scans.pvd").c_str());
    truth->UpdateInformation();
    const int frames = reader->GetNumberOfFrames();
    articulate::ScanErrors errors;
    double decodeSeconds = 0;
    for (int f = 0; f < frames; ++f)
    {
      const auto t1 = Clock::now();
      reader->UpdateTimeStep(f / 40.0);
      decodeSeconds += std::chrono::duration<double>(Clock::now() - t1).count();
      truth->UpdateTimeStep(truth->GetFrameTime(f));
      errors.Add(reader->GetOutput(), truth->GetOutput(), 5.0);
    }
    std::printf("  speaking sequence, tracking, noise %.1f: %d frames, rms %.3f mm (all %.3f), %.3f %% gross, %.1f %% "
                "of lit skin decoded; simulated in %.1f s, read+decoded+triangulated %.1f ms a frame\n",
      noise, frames, errors.RMS(), errors.RMSAll(), 100.0 * errors.GrossShare(), 100.0 * errors.Coverage(), simulateSeconds,
      1000 * decodeSeconds / std::max(1, frames));
  }

  // Stacks with a cue of other scanners' kinds, against the truth: the
  // projector-column RMS over the lit face and the share at a wrong fringe
  // order (more than half the finest period off; goal 0).
  {
    struct Kind
    {
      const char* Name;
      PatternDescription Description;
      double Wrong; ///< an error beyond this (columns) is a wrong fringe order or cell
      double Cell = 32.0; ///< the period or cell whose edges the wrong pixels are counted near
    };
    std::vector<Kind> kinds(4);
    for (auto& k : kinds)
    {
      k.Description.ProjectorSize[0] = 1024;
      k.Description.ProjectorSize[1] = 768;
    }
    kinds[0].Name = "2x3 multi-period (3 steps of 1024 and of 64 columns)";
    AppendFringeSet(kinds[0].Description, 0, 1024.0, 3);
    AppendFringeSet(kinds[0].Description, 0, 64.0, 3);
    kinds[0].Wrong = 8.0;
    kinds[0].Cell = 64.0;
    kinds[1].Name = "Gray code alone (7 bits of 8 columns, with inverses)";
    AppendGrayCode(kinds[1].Description, 0, 7, 8.0, true);
    kinds[1].Cell = 8.0;
    kinds[1].Wrong = 6.0; // the cell's middle is up to 4 off by design; a neighbour cell 4-12
    kinds[2].Name = "Gray code (5 bits of 32) and 3 steps at 0/90/180 degrees";
    AppendGrayCode(kinds[2].Description, 0, 5, 32.0, true);
    AppendFringeSet(kinds[2].Description, 0, 32.0, std::vector<double>{ 0.0, 0.5 * Pi, Pi });
    kinds[2].Wrong = 16.0;
    kinds[3].Name = "Gray code (5 bits of 32) and 4 steps";
    AppendGrayCode(kinds[3].Description, 0, 5, 32.0, true);
    AppendFringeSet(kinds[3].Description, 0, 32.0, 4);
    kinds[3].Wrong = 16.0;
    for (const auto& kind : kinds)
    {
      const auto& d = kind.Description;
      std::vector<std::vector<float>> patterns;
      for (const auto& p : d.Images)
      {
        patterns.push_back(RenderPattern(d, p));
      }
      const auto decoded = DecodeStack(d, Render(view, d, patterns, 1.5, 83), Width, Height);
      long face = 0, valid = 0, wrong = 0, edge = 0;
      double squares = 0.0;
      for (std::size_t k = 0; k < view.Triangle.size(); ++k)
      {
        if (!IsSurface(view, k))
        {
          continue;
        }
        ++face;
        if (!decoded.Valid[0][k])
        {
          continue;
        }
        ++valid;
        const double e = decoded.Coordinate[0][k] - view.ProjectorU[k];
        if (std::abs(e) > kind.Wrong)
        {
          const double phase = std::fmod(view.ProjectorU[k], kind.Cell) / kind.Cell;
          edge += phase < 0.1 || phase > 0.9 ? 1 : 0;
          ++wrong;
          continue;
        }
        squares += e * e;
      }
      std::printf("  %s, noise 1.5: column RMS %.3f px, %.3f %% at a wrong fringe order (goal 0), %.1f %% of the lit "
                  "face decoded (%ld wrong, %ld within a tenth of a %.0f-column cell's edge)\n",
        kind.Name, std::sqrt(squares / std::max(1L, valid - wrong)), 100.0 * wrong / std::max(1L, valid),
        100.0 * valid / std::max(1L, face), wrong, edge, kind.Cell);
    }
  }

  // Stacks without code (N steps of one period that does not span the
  // projector), unwrapped spatially: the share of the decoded face in the
  // largest region at one fringe offset against the truth (goal >= 99 %).
  for (double period : { 32.0, 128.0 })
  {
    for (int steps : { 3, 4, 6 })
    {
      PatternDescription d;
      d.ProjectorSize[0] = 1024;
      d.ProjectorSize[1] = 768;
      std::vector<std::vector<float>> patterns;
      for (int k = 0; k < steps; ++k)
      {
        PatternImage p;
        p.Kind = PatternImage::Sinusoid;
        p.Axis = 0;
        p.Period = period;
        p.Shift = 2.0 * Pi * k / steps;
        d.Images.push_back(p);
        patterns.push_back(RenderPattern(d, p));
      }
      const auto decoded = DecodeStack(d, Render(view, d, patterns, 1.5, 71), Width, Height);
      long face = 0, valid = 0;
      std::map<long, long> offsets;
      for (std::size_t k = 0; k < view.Triangle.size(); ++k)
      {
        if (!IsSurface(view, k))
        {
          continue;
        }
        ++face;
        if (decoded.Valid[0][k])
        {
          ++valid;
          if (decoded.Region[0][k] == 1)
          {
            ++offsets[std::lround((decoded.Coordinate[0][k] - view.ProjectorU[k]) / period)];
          }
        }
      }
      long best = 0;
      for (const auto& o : offsets)
      {
        best = std::max(best, o.second);
      }
      const double ms = Milliseconds(5, [&] { DecodeStack(d, Render(view, d, patterns, 1.5, 71), Width, Height); });
      std::printf("  no code, %d steps of %.0f columns, noise 1.5: %.2f %% of the decoded face (%.1f %% of the lit face) "
                  "in the largest region at one fringe offset (goal >= 99 %%); %.1f ms with the rendering\n",
        steps, period, 100.0 * best / std::max(1L, valid), 100.0 * valid / std::max(1L, face), ms);
    }
  }

#if ARTICULATE_HAVE_OPENCV
  // The peer: OpenCV's 3-step PSP patterns, projected onto the same face.
  auto params = cv::makePtr<cv::structured_light::SinusoidalPattern::Params>();
  params->width = 1024;
  params->height = 768;
  params->nbrOfPeriods = 8;
  params->shiftValue = static_cast<float>(2 * Pi / 3);
  params->methodId = cv::structured_light::PSP;
  params->horizontal = false; // fringes across x, as our scanner codes
  params->setMarkers = false;
  auto psp = cv::structured_light::SinusoidalPattern::create(params);
  std::vector<cv::Mat> generated;
  psp->generate(generated);
  PatternDescription three;
  three.ProjectorSize[0] = 1024;
  three.ProjectorSize[1] = 768;
  const double period = 1024.0 / 8;
  std::vector<std::vector<float>> peerPatterns;
  for (std::size_t k = 0; k < generated.size(); ++k)
  {
    // Each pattern's phase, measured from the image itself: A + B cos(2 pi x / P + shift).
    double s = 0, c = 0;
    std::vector<float> pattern(1024 * 768);
    for (int y = 0; y < 768; ++y)
      for (int x = 0; x < 1024; ++x)
        pattern[static_cast<std::size_t>(y) * 1024 + x] = generated[k].at<unsigned char>(y, x);
    for (int x = 0; x < 1024; ++x)
    {
      s += pattern[x] * std::sin(2 * Pi * x / period);
      c += pattern[x] * std::cos(2 * Pi * x / period);
    }
    PatternImage p;
    p.Kind = PatternImage::Sinusoid;
    p.Axis = 0;
    p.Period = period;
    p.Shift = std::atan2(-s, c);
    p.File = "psp" + std::to_string(k);
    three.Images.push_back(p);
    peerPatterns.push_back(pattern);
  }
  const auto pspImages = Render(view, three, peerPatterns, 1.5, 41);
  // OpenCV wants camera images in camera order (row 0 on top).
  std::vector<cv::Mat> cameraImages;
  for (const auto& image : pspImages)
  {
    cv::Mat m(Height, Width, CV_8U);
    for (int j = 0; j < Height; ++j)
      for (int i = 0; i < Width; ++i)
        m.at<unsigned char>(Height - 1 - j, i) = static_cast<unsigned char>(image[static_cast<std::size_t>(j) * Width + i]);
    cameraImages.push_back(m);
  }
  cv::Mat wrapped, unwrapped, shadow;
  const double peerMs = Milliseconds(5, [&] {
    psp->computePhaseMap(cameraImages, wrapped, shadow);
    psp->unwrapPhaseMap(wrapped, unwrapped, cv::Size(Width, Height), shadow);
  });
  std::vector<double> peerX(static_cast<std::size_t>(Width) * Height);
  std::vector<std::uint8_t> peerValid(peerX.size());
  for (int j = 0; j < Height; ++j)
    for (int i = 0; i < Width; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * Width + i;
      const float u = unwrapped.at<float>(Height - 1 - j, i);
      peerX[k] = u;
      peerValid[k] = shadow.at<unsigned char>(Height - 1 - j, i) != 0 && std::isfinite(u);
    }
  // Its phase increases or decreases with the column: take the sign that fits.
  auto peerPlus = Compare(view, g, Align(view, scanner, peerX, peerValid, period / (2 * Pi)), peerValid);
  auto peerMinus = Compare(view, g, Align(view, scanner, peerX, peerValid, -period / (2 * Pi)), peerValid);
  const DepthError peer = peerPlus.AllRms < peerMinus.AllRms ? peerPlus : peerMinus;
  DecodedStack ours;
  const double oursMs = Milliseconds(5, [&] { ours = DecodeStack(three, pspImages, Width, Height); });
  std::vector<double> oursX(ours.Coordinate[0].begin(), ours.Coordinate[0].end());
  const DepthError mine = Compare(view, g, Align(view, scanner, oursX, ours.Valid[0], 1.0), ours.Valid[0]);
  std::printf("  3-step PSP, static face, noise 1.5, relative phase aligned to the truth by one offset:\n");
  Print("ours (reliability-guided unwrapping):", mine);
  Print("OpenCV SinusoidalPattern PSP:", peer);
  std::printf("  ratio of RMS (ours / OpenCV): %.2f (all pixels: %.2f; goal <= 0.5); time ours %.1f ms, OpenCV %.1f ms: "
              "%.1fx faster (goal >= 5x)\n",
    mine.Rms / peer.Rms, mine.AllRms / peer.AllRms, oursMs, peerMs, peerMs / oursMs);
#else
  std::printf("  OpenCV (contrib structured_light) not found at configure time: no peer figures\n");
#endif
  return 0;
}
