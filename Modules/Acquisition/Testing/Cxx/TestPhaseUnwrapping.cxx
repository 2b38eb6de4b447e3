// Absolute phase without Gray code, and temporal tracking, against known
// projector coordinates: two periods whose heterodyne beat spans the
// projector give absolute columns; a single period unwrapped spatially gives
// them up to one whole number of periods; a frame of fringes alone, tracked
// from the frame before, follows a small motion, refuses a depth jump (the
// pixels become invalid, not wrong) and grows into pixels that come out of a
// shadow. And lens distortion: a point imaged through OpenCV's model and
// triangulated comes back.
#include "ArticulateTestCheck.h"
#include "StructuredLightDecoding.h"

#include <cmath>
#include <map>
#include <random>

namespace
{
constexpr double Pi = 3.14159265358979323846;
const int Width = 96, Height = 64;

// N-step sets of the given periods along x for a map of projector columns;
// modulation 0 where `dark` is set (a shadow).
articulate::PatternDescription Fringes(const std::vector<std::pair<double, int>>& sets, int frame = 0)
{
  articulate::PatternDescription d;
  d.ProjectorSize[0] = 960;
  d.ProjectorSize[1] = 512;
  for (const auto& s : sets)
  {
    for (int k = 0; k < s.second; ++k)
    {
      articulate::PatternImage p;
      p.Kind = articulate::PatternImage::Sinusoid;
      p.Axis = 0;
      p.Period = s.first;
      p.Shift = 2 * Pi * k / s.second;
      p.Frame = frame;
      p.File = "f" + std::to_string(frame) + "_" + std::to_string(d.Images.size()) + ".png";
      d.Images.push_back(p);
    }
  }
  return d;
}

std::vector<std::vector<float>> Images(const articulate::PatternDescription& d, const std::vector<double>& column,
  const std::vector<bool>& dark, double noise, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<std::vector<float>> images;
  for (const auto& p : d.Images)
  {
    std::vector<float> image(column.size());
    for (std::size_t k = 0; k < column.size(); ++k)
    {
      const double v = dark[k] ? 10.0 : 120.0 + 80.0 * std::cos(2 * Pi * column[k] / p.Period + p.Shift);
      image[k] = static_cast<float>(std::min(255.0, std::max(0.0, std::round(v + gauss(random)))));
    }
    images.push_back(image);
  }
  return images;
}

std::vector<double> Surface(double shift)
{
  std::vector<double> x(static_cast<std::size_t>(Width) * Height);
  for (int j = 0; j < Height; ++j)
  {
    for (int i = 0; i < Width; ++i)
    {
      x[static_cast<std::size_t>(j) * Width + i] = shift + 20.0 + 7.3 * i + 0.9 * j + 0.01 * i * j;
    }
  }
  return x;
}
} // namespace

int TestPhaseUnwrapping(int, char*[])
{
  int failures = 0;
  const std::size_t n = static_cast<std::size_t>(Width) * Height;
  const std::vector<bool> lit(n, false);
  const auto truth = Surface(0.0);

  // Heterodyne: periods 64 and 60 beat at 960 px, the projector's width.
  {
    const auto d = Fringes({ { 64.0, 4 }, { 60.0, 4 } });
    ARTICULATE_CHECK(failures, d.IsAbsolute(0) && !d.IsAbsolute(1), "a spanning beat is absolute");
    const auto decoded = articulate::DecodeStack(d, Images(d, truth, lit, 2.0, 1), Width, Height);
    int valid = 0, close = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      valid += decoded.Valid[0][k];
      close += decoded.Valid[0][k] && std::abs(decoded.Coordinate[0][k] - truth[k]) < 0.5;
    }
    std::printf("heterodyne: %d of %d valid, %d within 0.5 px\n", valid, static_cast<int>(n), close);
    ARTICULATE_CHECK(failures, !decoded.Relative[0] && valid > 0.99 * n && close > 0.99 * valid, close << " of " << valid);
  }

  // Shifts that are not spaced evenly (0/90/180 degrees): the least-squares
  // N-step phase is exact where the classic sums are not; with the region
  // labels of the spatial unwrapping, and fewer than 3 distinct shifts refused.
  {
    // A period that spans the projector, 3 steps of 0/90/180, refined by an
    // even 4-step set of 32 px.
    auto d = Fringes({ { 32.0, 4 }, { 960.0, 3 } });
    const double shifts[3] = { 0.0, 0.5 * Pi, Pi };
    for (int k = 0; k < 3; ++k)
    {
      d.Images[static_cast<std::size_t>(4 + k)].Shift = shifts[k];
    }
    const auto decoded = articulate::DecodeStack(d, Images(d, truth, lit, 2.0, 5), Width, Height);
    int valid = 0, close = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      valid += decoded.Valid[0][k];
      close += decoded.Valid[0][k] && std::abs(decoded.Coordinate[0][k] - truth[k]) < 0.5;
    }
    std::printf("0/90/180 degrees: %d of %d valid, %d within 0.5 px\n", valid, static_cast<int>(n), close);
    ARTICULATE_CHECK(failures, valid > 0.99 * n && close > 0.99 * valid, "shifts 0/90/180: " << close << " of " << valid);
    ARTICULATE_CHECK(failures, decoded.Disagreeing[0] < 0.01, "consistent sets agree: " << decoded.Disagreeing[0]);
    // The coarse set described with the wrong sign: the sets disagree nearly
    // everywhere, and those pixels become invalid rather than wrong.
    auto flipped = d;
    for (int k = 0; k < 3; ++k)
    {
      flipped.Images[static_cast<std::size_t>(4 + k)].Shift = -shifts[k];
    }
    const auto wrong = articulate::DecodeStack(flipped, Images(d, truth, lit, 2.0, 5), Width, Height);
    int wrongValid = 0, wrongClose = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      wrongValid += wrong.Valid[0][k];
      wrongClose += wrong.Valid[0][k] && std::abs(wrong.Coordinate[0][k] - truth[k]) < 0.5;
    }
    std::printf("coarse set with the wrong sign: %.1f %% disagree, %d valid left, %d of them right\n",
      100.0 * wrong.Disagreeing[0], wrongValid, wrongClose);
    // (A wrong coarse coordinate lands uniformly within half a fine period:
    // 30 % beyond 0.35 of it.)
    ARTICULATE_CHECK(failures, wrong.Disagreeing[0] > 0.2 && wrongValid < 0.8 * n,
      "a wrong-sign set disagrees: " << wrong.Disagreeing[0]);
    d.Images[5].Shift = 0.0; // 0, 0, 180: the phase is not determined
    try
    {
      articulate::DecodeStack(d, Images(d, truth, lit, 2.0, 5), Width, Height);
      ARTICULATE_CHECK(failures, false, "shifts 0, 0, 180 accepted");
    }
    catch (const std::runtime_error& e)
    {
      ARTICULATE_CHECK(failures, std::string(e.what()).find("do not determine the phase") != std::string::npos, e.what());
    }
  }

  // Spatial: one period of 32 px; the result is the truth plus one multiple
  // of the period, the same for every pixel of the connected surface.
  {
    const auto d = Fringes({ { 32.0, 4 } });
    ARTICULATE_CHECK(failures, !d.IsAbsolute(0), "one short period is not absolute");
    const auto decoded = articulate::DecodeStack(d, Images(d, truth, lit, 2.0, 2), Width, Height);
    std::map<long, int> offsets;
    int valid = 0, close = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      if (decoded.Valid[0][k])
      {
        ++valid;
        const double e = decoded.Coordinate[0][k] - truth[k];
        const long order = std::lround(e / 32.0);
        offsets[order] += std::abs(e - 32.0 * order) < 0.5;
      }
    }
    for (const auto& o : offsets)
    {
      close = std::max(close, o.second);
    }
    std::printf("spatial: %d valid, %d at one fringe offset within 0.5 px (%zu offsets)\n", valid, close, offsets.size());
    ARTICULATE_CHECK(failures, decoded.Relative[0] && valid > 0.99 * n && close > 0.99 * valid, close << " of " << valid);
    ARTICULATE_CHECK(failures, decoded.Region[0].size() == n && articulate::LargestRegionShare(decoded, 0) > 0.99 &&
        decoded.RelativePeriod[0] == 32.0,
      "one region, labelled 1: " << articulate::LargestRegionShare(decoded, 0));
    // A known point makes it absolute.
    auto resolved = decoded;
    std::size_t known = n / 2;
    const double kept = articulate::ResolveRelativeAxis(resolved, 0, known, truth[known]);
    int right = 0, valid2 = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      valid2 += resolved.Valid[0][k];
      right += resolved.Valid[0][k] && std::abs(resolved.Coordinate[0][k] - truth[k]) < 0.5;
    }
    ARTICULATE_CHECK(failures, !resolved.Relative[0] && kept > 0.99 && right > 0.99 * valid2,
      "a known point: " << right << " of " << valid2 << " within 0.5 px");
  }

  // Tracking. Frame 0: Gray-free but absolute (the heterodyne pair), a
  // shadowed block; frame 1: fringes of period 64 only, the surface moved by
  // 5 px, a patch ("the mouth") jumped by 24 px (more than a quarter period),
  // the shadow gone.
  {
    std::vector<bool> shadow(n, false), patch(n, false);
    for (int j = 0; j < Height; ++j)
    {
      for (int i = 0; i < Width; ++i)
      {
        shadow[static_cast<std::size_t>(j) * Width + i] = i >= 70 && i < 80 && j >= 10 && j < 30;
        patch[static_cast<std::size_t>(j) * Width + i] = i >= 30 && i < 45 && j >= 30 && j < 45;
      }
    }
    const auto d0 = Fringes({ { 64.0, 4 }, { 60.0, 4 } });
    const auto frame0 = articulate::DecodeStack(d0, Images(d0, truth, shadow, 1.0, 3), Width, Height);
    auto moved = Surface(5.0);
    for (std::size_t k = 0; k < n; ++k)
    {
      moved[k] += patch[k] ? 24.0 : 0.0;
    }
    const auto d1 = Fringes({ { 64.0, 4 } }, 1);
    ARTICULATE_CHECK(failures, !d1.IsAbsolute(0), "a tracking frame is not absolute");
    const auto frame1 = articulate::TrackStack(d1, Images(d1, moved, lit, 1.0, 4), Width, Height, frame0);
    int tracked = 0, right = 0, patchValid = 0, patchPixels = 0, shadowRight = 0, shadowPixels = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const bool ok = frame1.Valid[0][k] && std::abs(frame1.Coordinate[0][k] - moved[k]) < 0.5;
      if (patch[k])
      {
        ++patchPixels;
        patchValid += frame1.Valid[0][k];
        continue;
      }
      if (shadow[k])
      {
        ++shadowPixels;
        shadowRight += ok;
        continue;
      }
      tracked += frame1.Valid[0][k];
      right += ok;
    }
    std::printf("tracking: %d of %d moved pixels right (%d valid); jumped patch %d of %d valid; out of the "
                "shadow %d of %d right\n",
      right, static_cast<int>(n) - patchPixels - shadowPixels, tracked, patchValid, patchPixels, shadowRight,
      shadowPixels);
    ARTICULATE_CHECK(failures, right > 0.99 * (n - patchPixels - shadowPixels) && right == tracked,
      right << " of " << tracked);
    ARTICULATE_CHECK(failures, patchValid == 0, patchValid << " jumped pixels stayed valid");
    ARTICULATE_CHECK(failures, shadowRight > 0.99 * shadowPixels, shadowRight << " of " << shadowPixels);

    // The temporal blend (DecodeOptions::TemporalBlend): a still surface
    // tracked over ten noisy frames averages its cycles, the RMS against the
    // truth falling to well under a single frame's; the moving surface above
    // kept its own coordinate (no lag: every tracked pixel within 0.5 px), and
    // a 3-step set, which cannot tell its noise, decodes as without.
    {
      double single = 0.0, blended = 0.0;
      articulate::DecodedStack last = frame0, lastAlone = frame0;
      articulate::DecodeOptions alone;
      alone.TemporalBlend = 0.0;
      int counted = 0;
      for (int f = 1; f <= 10; ++f)
      {
        const auto images = Images(d1, truth, lit, 3.0, 10 + f);
        last = articulate::TrackStack(d1, images, Width, Height, last);
        lastAlone = articulate::TrackStack(d1, images, Width, Height, lastAlone, alone);
      }
      for (std::size_t k = 0; k < n; ++k)
      {
        if (last.Valid[0][k] && lastAlone.Valid[0][k])
        {
          ++counted;
          single += std::pow(lastAlone.Coordinate[0][k] - truth[k], 2);
          blended += std::pow(last.Coordinate[0][k] - truth[k], 2);
        }
      }
      single = std::sqrt(single / std::max(1, counted));
      blended = std::sqrt(blended / std::max(1, counted));
      std::printf("temporal blend over 10 still frames: rms %.4f px against %.4f alone (%d pixels)\n", blended, single,
        counted);
      ARTICULATE_CHECK(failures, counted > 0.99 * n && blended < 0.75 * single,
        "temporal blend: rms " << blended << " against " << single << " alone");
      const auto d3 = Fringes({ { 64.0, 3 } }, 1);
      const auto images3 = Images(d3, truth, lit, 3.0, 30);
      const auto three = articulate::TrackStack(d3, images3, Width, Height, frame0);
      const auto threeAlone = articulate::TrackStack(d3, images3, Width, Height, frame0, alone);
      ARTICULATE_CHECK(failures, three.Coordinate[0] == threeAlone.Coordinate[0], "a 3-step set is blended");
    }

    // Without a frame to track from, a frame of fringes alone is refused.
    articulate::DecodedStack none;
    none.Width = Width;
    none.Height = Height;
    bool refused = false;
    try
    {
      articulate::TrackStack(d1, Images(d1, moved, lit, 1.0, 4), Width, Height, none);
    }
    catch (const std::exception& e)
    {
      refused = std::string(e.what()).find("frame before does not code") != std::string::npos;
    }
    ARTICULATE_CHECK(failures, refused, "tracking from nothing");
  }

  // Lens distortion: OpenCV's forward model, then triangulation undoes it.
  {
    articulate::TriangulationGeometry g;
    const double distortion[5] = { -0.21, 0.08, 0.0012, -0.0007, -0.01 };
    std::copy(distortion, distortion + 5, g.CameraDistortion);
    double worst = 0.0;
    for (double x : { -80.0, 0.0, 60.0 })
    {
      for (double y : { -70.0, 10.0, 90.0 })
      {
        const double X[3] = { x, y, 420.0 };
        double xn = X[0] / X[2], yn = X[1] / X[2];
        const double r2 = xn * xn + yn * yn;
        const double radial = 1 + distortion[0] * r2 + distortion[1] * r2 * r2 + distortion[4] * r2 * r2 * r2;
        const double xd = xn * radial + 2 * distortion[2] * xn * yn + distortion[3] * (r2 + 2 * xn * xn);
        const double yd = yn * radial + distortion[2] * (r2 + 2 * yn * yn) + 2 * distortion[3] * xn * yn;
        const double u = g.CameraF[0] * xd + g.CameraC[0], v = g.CameraF[1] * yd + g.CameraC[1];
        double P[3];
        for (int r = 0; r < 3; ++r)
        {
          P[r] = g.R[3 * r] * X[0] + g.R[3 * r + 1] * X[1] + g.R[3 * r + 2] * X[2] + g.T[r];
        }
        const double column = g.ProjectorF[0] * P[0] / P[2] + g.ProjectorC[0];
        double back[3];
        ARTICULATE_CHECK(failures, articulate::TriangulatePixel(g, u, v, column, back), "triangulates");
        worst = std::max(worst, std::hypot(back[0] - X[0], back[1] - X[1], back[2] - X[2]));
      }
    }
    std::printf("distorted lens: points back within %.2g mm\n", worst);
    ARTICULATE_CHECK(failures, worst < 1e-6, worst);
  }
  // The automatic modulation threshold: a third of the pixels unlit (their
  // fringe amplitude Rayleigh noise of scale 2 grey levels), the rest lit
  // skin of amplitude 15-80: the threshold lies at the noise's 1 - 1e-4
  // tail (4.29 x 2), below the lit skin; in 16-bit units (x 257) the same
  // levels; with no unlit pixels (all lit), none.
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<float> modulation;
    for (int k = 0; k < 30000; ++k)
    {
      modulation.push_back(k % 3 == 0 ? static_cast<float>(2.0 * std::sqrt(-2.0 * std::log(1.0 - uniform(random))))
                                      : static_cast<float>(15.0 + 65.0 * uniform(random)));
    }
    const std::vector<std::uint8_t> all(modulation.size(), 1);
    const double threshold = articulate::NoiseModulationThreshold(modulation, all, 1.0);
    std::vector<float> deep(modulation);
    for (float& m : deep)
    {
      m *= 257.0f;
    }
    const double deepThreshold = articulate::NoiseModulationThreshold(deep, all, 257.0);
    long noiseAbove = 0, litBelow = 0;
    for (std::size_t k = 0; k < modulation.size(); ++k)
    {
      noiseAbove += k % 3 == 0 && modulation[k] >= threshold;
      litBelow += k % 3 != 0 && modulation[k] < threshold;
    }
    std::vector<float> litOnly;
    for (std::size_t k = 0; k < modulation.size(); ++k)
    {
      if (k % 3 != 0)
      {
        litOnly.push_back(modulation[k]);
      }
    }
    const double none =
      articulate::NoiseModulationThreshold(litOnly, std::vector<std::uint8_t>(litOnly.size(), 1), 1.0);
    ARTICULATE_CHECK(failures, threshold > 7.5 && threshold < 9.8 && std::abs(deepThreshold / 257.0 - threshold) < 1e-3 &&
        noiseAbove < 10 && litBelow == 0 && none == 0.0,
      "automatic modulation threshold " << threshold << " (16-bit " << deepThreshold / 257.0 << "), " << noiseAbove
                                        << " noise pixels above, " << litBelow << " lit below; all lit: " << none);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
