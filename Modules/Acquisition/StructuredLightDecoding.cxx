#include "StructuredLightDecoding.h"

#include "ArticulateAtomicFile.h"
#include "ArticulateJSON.h"
#include "PhonemeSegmentFormats.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <type_traits>
#include <utility>
#include <cstdio>
#include <stdexcept>

namespace articulate
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2 * Pi;
// Shifts within this of an even spacing (radians) take the classic N-step sums.
constexpr double EvenShiftTolerance = 1e-6;
// The share of a Gray cell at each of its edges where the bits may name the
// neighbouring cell (camera blur): there the neighbours decide. Where the
// stack tells its camera's noise (Gray bits with inverses), the band is the
// pixel's own: the blur's reach and the phase's noise.
constexpr float CellEdgeBand = 0.15f;
// How far (camera pixels) the camera's blur mixes a neighbour into a pixel.
constexpr float BlurReach = 1.5f;
// A Gray bit with less than this share of the contrast of the pixel's
// clearest bit blends two cells: the pixel mixes two surfaces (a depth edge).
constexpr float RelativeBitContrast = 0.5f;
// Fringe contrast (amplitude over mean) below this share of the best
// neighbour's: the pixel mixes two surfaces whose fringes cancel in part.
constexpr float MixedFringeContrast = 0.6f;
// A coarser set decides a finer set's fringe order with a margin where its
// error, this many standard deviations, stays within half the finer period.
constexpr float OrderNoiseMargin = 4.0f;
// A doubtful pixel's fringe order grown from a confirmed neighbour may change
// the coordinate by at most this share of the finest period (a depth edge
// moves it further; as tracking's step, thesis 3.2).
constexpr float OrderGrowthStep = 0.25f;
// A doubtful pixel's coordinate may differ from the mean of two opposite
// neighbours by this share of the period (a slope's curvature, not a depth edge).
constexpr float OrderFitLimit = 0.75f;
// Neighbours whose brightness is within this ratio of a pixel's lie, most
// likely, on its surface: their orders are grown first.
constexpr float SameSurfaceBrightness = 0.8f;
// The residuals' median absolute value over the standard deviation (Gaussian).
constexpr float MadToSigma = 1.4826f;
// Normal equations this close to singular (relative to N^3) cannot give the phase.
constexpr double SingularShifts = 1e-9;
} // namespace

void WritePatternDescription(const PatternDescription& d, const std::string& fileName)
{
  nlohmann::json j;
  j["format"] = "articulate-patterns";
  j["version"] = 1;
  j["projector_size"] = { d.ProjectorSize[0], d.ProjectorSize[1] };
  j["gray_cell"] = { { "x", d.GrayCell[0] }, { "y", d.GrayCell[1] } };
  nlohmann::json thresholds = nlohmann::json::object();
  const std::pair<const char*, double> given[] = { { "min_modulation", d.MinimumModulation },
    { "gray_contrast", d.MinimumGrayContrast }, { "saturation", d.SaturationLevel } };
  for (const auto& t : given)
  {
    if (t.second >= 0)
    {
      thresholds[t.first] = t.second;
    }
  }
  if (!thresholds.empty())
  {
    j["thresholds"] = thresholds;
  }
  nlohmann::json images = nlohmann::json::array();
  static const char* kinds[] = { "sinusoid", "gray", "white", "black", "texture" };
  for (const auto& p : d.Images)
  {
    nlohmann::json e;
    e["file"] = p.File;
    e["kind"] = kinds[p.Kind];
    if (p.Axis >= 0)
    {
      e["axis"] = p.Axis == 0 ? "x" : "y";
    }
    if (p.Kind == PatternImage::Sinusoid)
    {
      e["period"] = p.Period;
      e["shift"] = p.Shift * 180.0 / Pi;
    }
    if (p.Kind == PatternImage::Gray)
    {
      e["bit"] = p.Bit;
      e["inverse"] = p.Inverse;
    }
    if (p.Frame != 0)
    {
      e["frame"] = p.Frame;
    }
    images.push_back(e);
  }
  j["images"] = images;
  WriteFileAtomically(fileName, j.dump(1) + "\n");
}

std::vector<float> RenderPattern(const PatternDescription& d, const PatternImage& p)
{
  const int w = d.ProjectorSize[0], h = d.ProjectorSize[1];
  std::vector<float> image(static_cast<std::size_t>(w) * h, 0.0f);
  int bits = 0;
  for (const auto& q : d.Images)
  {
    if (q.Kind == PatternImage::Gray && q.Axis == p.Axis)
    {
      bits = std::max(bits, q.Bit + 1);
    }
  }
  for (int v = 0; v < h; ++v)
  {
    for (int u = 0; u < w; ++u)
    {
      const double c = p.Axis == 1 ? v : u;
      float value = 0.0f;
      switch (p.Kind)
      {
        case PatternImage::Sinusoid:
          value = static_cast<float>(127.5 + 127.5 * std::cos(TwoPi * c / p.Period + p.Shift));
          break;
        case PatternImage::Gray:
        {
          const auto cell = static_cast<unsigned>(c / d.GrayCell[p.Axis]);
          const bool on = ((cell ^ (cell >> 1)) >> (bits - 1 - p.Bit)) & 1u;
          value = on != p.Inverse ? 255.0f : 0.0f;
          break;
        }
        case PatternImage::White:
        case PatternImage::Texture:
          value = 255.0f;
          break;
        default:
          break;
      }
      image[static_cast<std::size_t>(v) * w + u] = value;
    }
  }
  return image;
}

void AppendFringeSet(PatternDescription& d, int axis, double period, const std::vector<double>& shifts, int frame)
{
  for (double shift : shifts)
  {
    PatternImage p;
    p.Kind = PatternImage::Sinusoid;
    p.Axis = axis;
    p.Period = period;
    p.Shift = shift;
    p.Frame = frame;
    d.Images.push_back(p);
  }
}

void AppendFringeSet(PatternDescription& d, int axis, double period, int steps, int frame)
{
  std::vector<double> shifts;
  for (int k = 0; k < steps; ++k)
  {
    shifts.push_back(TwoPi * k / steps);
  }
  AppendFringeSet(d, axis, period, shifts, frame);
}

void AppendGrayCode(PatternDescription& d, int axis, int bits, double cell, bool inverses, int frame)
{
  d.GrayCell[axis] = cell;
  for (int b = 0; b < bits; ++b)
  {
    for (bool inverse : { false, true })
    {
      if (inverse && !inverses)
      {
        continue;
      }
      PatternImage p;
      p.Kind = PatternImage::Gray;
      p.Axis = axis;
      p.Bit = b;
      p.Inverse = inverse;
      p.Frame = frame;
      d.Images.push_back(p);
    }
  }
}

PatternDescription MakeThesisSchedule(int width, int height, int axis, double period, int cycles)
{
  PatternDescription d;
  d.ProjectorSize[0] = width;
  d.ProjectorSize[1] = height;
  const std::vector<double> shifts{ 0.0, Pi / 2, 2 * Pi / 2, 3 * Pi / 2 };
  AppendGrayCode(d, axis, 3, period, false, 0);
  for (int cycle = -1; cycle < cycles; ++cycle)
  {
    AppendFringeSet(d, axis, period, shifts, cycle + 1);
    if (cycle >= 0)
    {
      PatternImage p;
      p.Kind = PatternImage::Texture;
      p.Frame = cycle + 1;
      d.Images.push_back(p);
    }
  }
  // The files in the order the scanner records them.
  for (std::size_t n = 0; n < d.Images.size(); ++n)
  {
    char file[32];
    std::snprintf(file, sizeof(file), "image_%05zu.png", n);
    d.Images[n].File = file;
  }
  return d;
}

namespace
{
// The largest projector side and Gray bit index a description may give: far
// beyond any projector, small enough that no size or shift overflows.
constexpr double MaximumProjectorSide = 65536.0;
constexpr long long MaximumGrayBit = 24;

// Each frame's Gray bits of an axis must be 0 (most significant) to B-1: the
// decoder reads them in that order, so another index would be taken for a
// neighbouring bit and put the coordinate hundreds of pixels off. (A code
// that covers only part of the projector is left alone: a scanner may code
// just the part its camera sees.)
void CheckGrayBits(const PatternDescription& d, const std::string& fileName)
{
  std::map<std::pair<int, int>, std::set<int>> bits; // (frame, axis) -> bits
  for (const auto& p : d.Images)
  {
    if (p.Kind == PatternImage::Gray)
    {
      bits[{ p.Frame, p.Axis }].insert(p.Bit);
    }
  }
  for (const auto& [key, set] : bits)
  {
    const int axis = key.second;
    const char* name = axis == 0 ? "x" : "y";
    const int count = static_cast<int>(set.size());
    if (*set.rbegin() != count - 1)
    {
      std::string list;
      for (int b : set)
      {
        list += (list.empty() ? "" : ", ") + std::to_string(b);
      }
      throw std::runtime_error(fileName + ": the Gray bits of " + name + " in frame " + std::to_string(key.first) +
        " are " + list + ": they must be 0 (most significant) to " + std::to_string(count - 1) + " without a gap");
    }
    const double cell = d.GrayCell[axis];
    if (!(cell > 0))
    {
      throw std::runtime_error(fileName + ": gray_cell." + name + " must be positive where " + name +
        " has Gray patterns");
    }
  }
}
} // namespace

PatternDescription ReadPatternDescription(const std::string& fileName)
{
  if (!std::ifstream(fileName))
  {
    throw std::runtime_error(fileName + ": cannot open the pattern description");
  }
  // Checked reading (ArticulateJSON.h): syntax errors with their line,
  // values of the wrong type or range with their key.
  const json::Value j = json::ReadFile(fileName);
  const json::Object top(j, fileName, "");
  auto fail = [&fileName](const std::string& what) { throw std::runtime_error(fileName + ": " + what); };
  if (top.String("format", "") != "articulate-patterns")
  {
    fail("format must be \"articulate-patterns\"");
  }
  PatternDescription d;
  const std::vector<double> size = top.Numbers("projector_size", 2);
  for (int a = 0; a < 2; ++a)
  {
    if (!(size[a] >= 1 && size[a] <= MaximumProjectorSide && size[a] == std::floor(size[a])))
    {
      fail("projector_size must be [width, height], whole numbers of pixels from 1 to " +
        FormatDouble(MaximumProjectorSide));
    }
    d.ProjectorSize[a] = static_cast<int>(size[a]);
  }
  if (top.Has("gray_cell"))
  {
    const json::Object cell = top.Child("gray_cell");
    d.GrayCell[0] = cell.Number("x", 0.0);
    d.GrayCell[1] = cell.Number("y", 0.0);
    if (d.GrayCell[0] < 0 || d.GrayCell[1] < 0)
    {
      fail("gray_cell's x and y must not be negative");
    }
  }
  if (top.Has("thresholds"))
  {
    // In 8-bit grey levels, as vtkPhaseShiftReader's.
    const json::Object thresholds = top.Child("thresholds");
    const std::pair<const char*, double*> keys[] = { { "min_modulation", &d.MinimumModulation },
      { "gray_contrast", &d.MinimumGrayContrast }, { "saturation", &d.SaturationLevel } };
    for (const auto& key : keys)
    {
      if (thresholds.Has(key.first))
      {
        *key.second = thresholds.Number(key.first);
        if (!(*key.second >= 0 && *key.second <= 255))
        {
          fail(std::string("thresholds.") + key.first + " must be from 0 to 255 (grey levels of an 8-bit image)");
        }
      }
    }
  }
  const std::vector<json::Object> images = top.Has("images") ? top.Children("images") : std::vector<json::Object>{};
  if (images.empty())
  {
    fail("images must list the stack's images");
  }
  for (std::size_t i = 0; i < images.size(); ++i)
  {
    const json::Object& e = images[i];
    const std::string where = "images[" + std::to_string(i) + "]";
    PatternImage p;
    p.File = e.String("file", "");
    if (p.File.empty())
    {
      fail(where + ".file is missing");
    }
    const std::string kind = e.String("kind", "");
    const long long frame = e.Integer("frame", 0, 0);
    if (frame > std::numeric_limits<int>::max() / 2 || (i > 0 && frame < d.Images.back().Frame))
    {
      fail(where + ".frame must be 0 or more and never decrease");
    }
    p.Frame = static_cast<int>(frame);
    const std::string axis = e.String("axis", "");
    p.Axis = axis == "x" ? 0 : axis == "y" ? 1 : -1;
    if (kind == "sinusoid")
    {
      p.Kind = PatternImage::Sinusoid;
      p.Period = e.Number("period", 0.0);
      p.Shift = e.Number("shift", 0.0) * Pi / 180.0;
      if (!(p.Period > 0 && p.Period <= MaximumProjectorSide * 2))
      {
        fail(where + ".period must be positive");
      }
    }
    else if (kind == "gray")
    {
      p.Kind = PatternImage::Gray;
      if (!e.Has("bit"))
      {
        fail(where + ".bit must be 0 (most significant) or more");
      }
      const long long bit = e.Integer("bit", 0);
      if (bit > MaximumGrayBit)
      {
        fail(where + ".bit " + std::to_string(bit) + " is beyond any projector's code (at most " +
          std::to_string(MaximumGrayBit) + ")");
      }
      p.Bit = static_cast<int>(bit);
      p.Inverse = e.Boolean("inverse", false);
    }
    else if (kind == "white" || kind == "black" || kind == "texture")
    {
      p.Kind = kind == "white" ? PatternImage::White : kind == "black" ? PatternImage::Black : PatternImage::Texture;
    }
    else
    {
      fail(where + ".kind '" + kind + "' is not sinusoid, gray, white, black or texture");
    }
    if ((p.Kind == PatternImage::Sinusoid || p.Kind == PatternImage::Gray) && p.Axis < 0)
    {
      fail(where + ".axis must be \"x\" or \"y\"");
    }
    d.Images.push_back(p);
  }
  CheckGrayBits(d, fileName);
  return d;
}

int PatternDescription::GetNumberOfFrames() const
{
  int frames = 0;
  for (const auto& p : this->Images)
  {
    frames = std::max(frames, p.Frame + 1);
  }
  return frames;
}

PatternDescription PatternDescription::SelectFrame(int frame, std::vector<std::size_t>* indices) const
{
  PatternDescription d = *this;
  d.Images.clear();
  if (indices)
  {
    indices->clear();
  }
  for (std::size_t i = 0; i < this->Images.size(); ++i)
  {
    if (this->Images[i].Frame == frame)
    {
      d.Images.push_back(this->Images[i]);
      if (indices)
      {
        indices->push_back(i);
      }
    }
  }
  return d;
}

double PatternDescription::TextureDelay(int frame) const
{
  const PatternDescription images = this->SelectFrame(frame);
  double fringes = 0.0;
  int count = 0, texture = -1;
  for (std::size_t i = 0; i < images.Images.size(); ++i)
  {
    const PatternImage::Kinds kind = images.Images[i].Kind;
    if (kind == PatternImage::Sinusoid)
    {
      fringes += static_cast<double>(i);
      ++count;
    }
    else if (texture < 0 && (kind == PatternImage::White || kind == PatternImage::Texture))
    {
      texture = static_cast<int>(i); // the decoder's texture (Decode): the first such image
    }
  }
  if (texture < 0 || count == 0)
  {
    return 0.0;
  }
  return (texture - fringes / count) / static_cast<double>(images.Images.size());
}

namespace
{
// The images that code one axis: N-step sets by period, Gray bits by index
// (pattern, inverse).
struct AxisImages
{
  std::map<double, std::vector<std::size_t>> Sets;
  std::map<int, std::pair<int, int>> Bits;
};

AxisImages ImagesOfAxis(const PatternDescription& d, int axis)
{
  AxisImages a;
  for (std::size_t i = 0; i < d.Images.size(); ++i)
  {
    const auto& p = d.Images[i];
    if (p.Axis != axis)
    {
      continue;
    }
    if (p.Kind == PatternImage::Sinusoid)
    {
      a.Sets[p.Period].push_back(i);
    }
    else if (p.Kind == PatternImage::Gray)
    {
      auto& pair = a.Bits.emplace(p.Bit, std::make_pair(-1, -1)).first->second;
      (p.Inverse ? pair.second : pair.first) = static_cast<int>(i);
    }
  }
  return a;
}

// The heterodyne beat of the two coarsest periods, 0 without two.
double BeatPeriod(const AxisImages& a)
{
  if (a.Sets.size() < 2)
  {
    return 0.0;
  }
  auto it = a.Sets.rbegin();
  const double p1 = it->first, p2 = (++it)->first;
  return p1 * p2 / (p1 - p2);
}

bool Spans(double period, int extent)
{
  return period >= extent * (1.0 - 1e-9);
}
} // namespace

bool PatternDescription::Codes(int axis) const
{
  const AxisImages a = ImagesOfAxis(*this, axis);
  return !a.Sets.empty() || !a.Bits.empty();
}

bool PatternDescription::IsAbsolute(int axis) const
{
  const AxisImages a = ImagesOfAxis(*this, axis);
  if (a.Sets.empty())
  {
    return !a.Bits.empty(); // Gray code alone: cells as coordinates
  }
  return !a.Bits.empty() || Spans(a.Sets.rbegin()->first, this->ProjectorSize[axis]) ||
    Spans(BeatPeriod(a), this->ProjectorSize[axis]);
}

namespace
{
/**
 * Why a pixel's fringe order, decided by a code or a coarser set, is in
 * doubt (bits of one byte per pixel). A doubtful pixel takes its order from a
 * confirmed neighbour (ConfirmFringeOrders), where its code allows.
 */
enum OrderDoubt : std::uint8_t
{
  CellEdgeDoubt = 1, ///< near a Gray cell's edge: the bits may name the neighbouring cell
  MixedDoubt = 2,    ///< the pixel mixes two surfaces (a depth edge, the lips over the teeth)
  NoisyDoubt = 4     ///< noise may flip a Gray bit, or a coarser set's reach the finer set's next order
};

// Any value may be taken (the growth of spatial unwrapping and tracking).
struct AnyValue
{
  bool operator()(std::size_t, std::size_t, float) const { return true; }
};

// The fringe order of period `period` nearest `reference` for a wrapped
// coordinate `within` in [0, period).
inline float Nearest(float reference, float within, float period)
{
  // Round half away from zero by truncation: std::round is a libm call.
  const float q = (reference - within) / period;
  return static_cast<float>(static_cast<long>(q + (q >= 0 ? 0.5f : -0.5f))) * period + within;
}

/**
 * Reliability-guided region growing (used by spatial unwrapping and by
 * tracking): pixels with state 1 are unwrapped, 0 are candidates, 2 never
 * take part. Candidates are reached from unwrapped neighbours, the most
 * reliable (highest quality) first, and take the fringe order nearest that
 * neighbour, unless that is more than maxStep away. With seedRegions, each
 * region no unwrapped pixel reaches is seeded at its most reliable pixel with
 * fringe order 0. The order by quality is kept in 256 buckets (quality
 * relative to the best), not a heap: linear time, and within a bucket first
 * come, first served. A candidate k takes only a value v that allowed(k, v)
 * accepts (its code's interval, for ConfirmFringeOrders).
 */
template <typename Allowed = AnyValue>
void GrowUnwrapped(int width, int height, float period, const std::vector<float>& within,
  const std::vector<float>& quality, std::vector<std::uint8_t>& state, std::vector<float>& c, float maxStep,
  bool seedRegions, std::vector<std::int32_t>* regions = nullptr, Allowed allowed = Allowed())
{
  std::int32_t region = 0;
  constexpr int Buckets = 256;
  float best = 0.0f;
  for (std::size_t k = 0; k < state.size(); ++k)
  {
    best = state[k] != 2 ? std::max(best, quality[k]) : best;
  }
  const float scale = best > 0 ? (Buckets - 1) / best : 0.0f;
  auto bucketOf = [&](std::size_t k) {
    return std::min(Buckets - 1, std::max(0, static_cast<int>(quality[k] * scale)));
  };
  // Entries: (pixel, the unwrapped neighbour it is reached from).
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> bucket(Buckets);
  std::vector<std::size_t> head(Buckets, 0);
  int top = -1;
  const double inverseWidth = 1.0 / width;
  auto pushNeighbours = [&](std::size_t k) {
    // The row by multiplication: an integer division would cost more than
    // the rest of the step.
    const int j = static_cast<int>((k + 0.5) * inverseWidth), i = static_cast<int>(k - static_cast<std::size_t>(j) * width);
    const std::size_t neighbours[4] = { k - 1, k + 1, k - width, k + width };
    const bool inside[4] = { i > 0, i + 1 < width, j > 0, j + 1 < height };
    for (int q = 0; q < 4; ++q)
    {
      if (inside[q] && state[neighbours[q]] == 0)
      {
        const int b = bucketOf(neighbours[q]);
        bucket[b].emplace_back(static_cast<std::uint32_t>(neighbours[q]), static_cast<std::uint32_t>(k));
        top = std::max(top, b);
      }
    }
  };
  auto drain = [&]() {
    while (top >= 0)
    {
      if (head[top] == bucket[top].size())
      {
        bucket[top].clear();
        head[top] = 0;
        --top;
        continue;
      }
      const auto [k, from] = bucket[top][head[top]++];
      if (state[k] != 0)
      {
        continue;
      }
      const float value = static_cast<float>(Nearest(c[from], within[k], period));
      if (std::abs(value - c[from]) > maxStep || !allowed(k, from, value))
      {
        continue;
      }
      c[k] = value;
      state[k] = 1;
      if (regions)
      {
        (*regions)[k] = (*regions)[from];
      }
      pushNeighbours(k);
    }
  };
  // Start from the unwrapped pixels that touch a candidate.
  for (int j = 0; j < height; ++j)
  {
    const std::uint8_t* row = state.data() + static_cast<std::size_t>(j) * width;
    for (int i = 0; i < width; ++i)
    {
      if (row[i] == 1 &&
        ((i > 0 && row[i - 1] == 0) || (i + 1 < width && row[i + 1] == 0) || (j > 0 && row[i - width] == 0) ||
          (j + 1 < height && row[i + width] == 0)))
      {
        pushNeighbours(static_cast<std::size_t>(j) * width + i);
      }
    }
  }
  drain();
  if (!seedRegions)
  {
    return;
  }
  // Seeds, most reliable first: candidates by bucket, highest first.
  std::vector<std::vector<std::uint32_t>> seeds(Buckets);
  for (std::size_t k = 0; k < state.size(); ++k)
  {
    if (state[k] == 0)
    {
      seeds[bucketOf(k)].push_back(static_cast<std::uint32_t>(k));
    }
  }
  for (int b = Buckets - 1; b >= 0; --b)
  {
    for (std::uint32_t k : seeds[b])
    {
      if (state[k] == 0)
      {
        c[k] = within[k];
        state[k] = 1;
        if (regions)
        {
          (*regions)[k] = ++region;
        }
        pushNeighbours(k);
        drain();
      }
    }
  }
}

// atan2 to within 1.2e-5 rad (Abramowitz & Stegun 4.4.49 on [0, 1], folded
// by octant): 2e-4 px on fringes of 128 px. Branch-free, so that the loops
// below vectorize; a fifth of libm's time even before that.
inline float FastAtan2(float y, float x)
{
  const float ax = std::abs(x), ay = std::abs(y);
  const float mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  const float a = mn / (mx > 1e-30f ? mx : 1e-30f);
  const float s = a * a;
  float r = a * (0.9998660f + s * (-0.3302995f + s * (0.1801410f + s * (-0.0851330f + s * 0.0208351f))));
  r = ay > ax ? 1.57079632679489662f - r : r;
  r = x < 0 ? 3.14159265358979324f - r : r;
  return y < 0 ? -r : r;
}

// Amplitudes under a thousandth of a grey level are no fringe to compare a
// second harmonic with.
constexpr float SmallestAmplitude = 1e-3f;

// The second harmonic's amplitude (before its scale) over the fringe's B.
inline float HarmonicRatio(float scale, float harmonic, float b)
{
  return scale * harmonic / (b > SmallestAmplitude ? b : SmallestAmplitude);
}

// The second harmonic of an N-step set, for FringeResidual: the cosine and
// sine of twice each shift, and its amplitude's scale, 2/N, or 1/N for N = 4,
// the second harmonic's Nyquist rate (its sine part vanishes, its cosine
// counts once).
struct HarmonicWeights
{
  std::vector<float> Cosine, Sine;
  float Scale = 0.0f;
};

// One pass over the pixels of an M-step set (M known at compile time, so the
// loop unrolls and vectorizes): sums, angle, amplitude, wrapped coordinate;
// WithResidual, the second harmonic over the amplitude into `residual` (the
// larger of it and what `residual` held).
template <int M, bool WithPhase, bool WithResidual>
void WrapPixels(const float* const* rows, const float* sq, const float* cq, const HarmonicWeights& harmonic,
  std::size_t n, float period, float* __restrict within, float* __restrict amplitude, float* __restrict phase,
  float* __restrict residual)
{
  const float scale = 2.0f / M;
  const float toCoordinate = period / static_cast<float>(TwoPi);
  const float twoPi = static_cast<float>(TwoPi);
  float s[M], c[M], s2[M], c2[M];
  const float* r[M];
  for (int q = 0; q < M; ++q)
  {
    s[q] = sq[q];
    c[q] = cq[q];
    s2[q] = WithResidual ? harmonic.Sine[static_cast<std::size_t>(q)] : 0.0f;
    c2[q] = WithResidual ? harmonic.Cosine[static_cast<std::size_t>(q)] : 0.0f;
    r[q] = rows[q];
  }
  const float scale2 = harmonic.Scale;
  for (std::size_t k = 0; k < n; ++k)
  {
    float sine = 0.0f, cosine = 0.0f, sine2 = 0.0f, cosine2 = 0.0f;
    for (int q = 0; q < M; ++q)
    {
      sine += r[q][k] * s[q];
      cosine += r[q][k] * c[q];
      if (WithResidual)
      {
        sine2 += M == 4 ? 0.0f : r[q][k] * s2[q]; // at 4, the Nyquist rate, no sine part
        cosine2 += r[q][k] * c2[q];
      }
    }
    const float y = -sine, x = cosine;
    const float b = scale * std::sqrt(y * y + x * x);
    amplitude[k] = b;
    float phi = FastAtan2(y, x);
    phi = phi < 0 ? phi + twoPi : phi;
    const float w = phi * toCoordinate;
    within[k] = w >= period ? 0.0f : w;
    if (WithPhase)
    {
      phase[k] = phi;
    }
    if (WithResidual)
    {
      const float harmonic2 = M == 4 ? std::abs(cosine2) : std::sqrt(sine2 * sine2 + cosine2 * cosine2);
      const float ratio = HarmonicRatio(scale2, harmonic2, b);
      residual[k] = residual[k] > ratio ? residual[k] : ratio;
    }
  }
}

// The weights of an N-step set's images in the phase's two sums (sine sq,
// cosine cq, as the loops below take them: y = -sum I sq, x = sum I cq,
// amplitude 2/N |(x, y)|). Shifts spaced evenly around the circle, in any
// order, take the classic sin and cos of the shifts. Any other known shifts
// (0/90/180 degrees, a scanner's own) take the least-squares solution of
// I_k = A + B cos(phi + d_k) = A + a cos d_k - b sin d_k for (A, a, b), the
// general N-step formula, scaled to the same form; shifts that cannot
// determine the phase (fewer than three distinct ones) are refused.
// True where the shifts are spaced evenly around the circle, in any order.
bool EvenlySpaced(const std::vector<double>& shifts)
{
  const std::size_t m = shifts.size();
  std::vector<double> sorted(m);
  for (std::size_t q = 0; q < m; ++q)
  {
    sorted[q] = std::fmod(std::fmod(shifts[q], TwoPi) + TwoPi, TwoPi);
  }
  std::sort(sorted.begin(), sorted.end());
  bool even = m > 0;
  for (std::size_t q = 0; q < m && even; ++q)
  {
    const double next = q + 1 < m ? sorted[q + 1] : sorted[0] + TwoPi;
    even = std::abs(next - sorted[q] - TwoPi / static_cast<double>(m)) < EvenShiftTolerance;
  }
  return even;
}

void ShiftWeights(const std::vector<double>& shifts, double period, std::vector<float>& sq, std::vector<float>& cq)
{
  const std::size_t m = shifts.size();
  if (EvenlySpaced(shifts))
  {
    for (std::size_t q = 0; q < m; ++q)
    {
      sq[q] = static_cast<float>(std::sin(shifts[q]));
      cq[q] = static_cast<float>(std::cos(shifts[q]));
    }
    return;
  }
  // Normal equations of the rows (1, cos d, -sin d).
  double n[3][3] = { { 0 } };
  for (double shift : shifts)
  {
    const double row[3] = { 1.0, std::cos(shift), -std::sin(shift) };
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        n[i][j] += row[i] * row[j];
      }
    }
  }
  const double det = n[0][0] * (n[1][1] * n[2][2] - n[1][2] * n[2][1]) -
    n[0][1] * (n[1][0] * n[2][2] - n[1][2] * n[2][0]) + n[0][2] * (n[1][0] * n[2][1] - n[1][1] * n[2][0]);
  if (std::abs(det) < SingularShifts * static_cast<double>(m * m * m))
  {
    throw std::runtime_error("the fringes of period " + std::to_string(period) +
      " have shifts that do not determine the phase (at least 3 different shifts are needed)");
  }
  // Rows 1 and 2 of the inverse (cofactors / det).
  const double inverse[2][3] = {
    { (n[1][2] * n[2][0] - n[1][0] * n[2][2]) / det, (n[0][0] * n[2][2] - n[0][2] * n[2][0]) / det,
      (n[0][2] * n[1][0] - n[0][0] * n[1][2]) / det },
    { (n[1][0] * n[2][1] - n[1][1] * n[2][0]) / det, (n[0][1] * n[2][0] - n[0][0] * n[2][1]) / det,
      (n[0][0] * n[1][1] - n[0][1] * n[1][0]) / det }
  };
  const double half = 0.5 * static_cast<double>(m); // the loops scale by 2 / N
  for (std::size_t q = 0; q < m; ++q)
  {
    const double row[3] = { 1.0, std::cos(shifts[q]), -std::sin(shifts[q]) };
    const double a = inverse[0][0] * row[0] + inverse[0][1] * row[1] + inverse[0][2] * row[2]; // B cos phi
    const double b = inverse[1][0] * row[0] + inverse[1][1] * row[1] + inverse[1][2] * row[2]; // B sin phi
    cq[q] = static_cast<float>(half * a);
    sq[q] = static_cast<float>(-half * b);
  }
}

// Per pixel of one N-step set: the wrapped coordinate in [0, period) and the
// fringe amplitude B (phi = atan2(-sum I_k sin d_k, sum I_k cos d_k)); with
// `residual`, for N >= 4 shifts spaced evenly, the second harmonic over B
// (the larger of it and what `residual` held; sized and zeroed here if empty).
// A fringe A + B cos(phi + d_k) has none; the camera's noise gives
// sigma sqrt(2/N) / B of it (a few hundredths on lit skin); a pixel whose
// surface changes between the set's images (the lips' rim over the cavity,
// the tracked frame's motion) more. Nothing for fewer or uneven shifts.
void WrapSet(const PatternDescription& d, const std::vector<std::vector<float>>& images,
  const std::vector<std::size_t>& set, double period, std::vector<float>& within, std::vector<float>& amplitude,
  std::vector<float>* phase, std::vector<float>* residual = nullptr)
{
  const std::size_t n = images[set[0]].size();
  const std::size_t m = set.size();
  within.resize(n);
  amplitude.resize(n);
  if (phase)
  {
    phase->resize(n);
  }
  std::vector<float> sq(m), cq(m);
  std::vector<const float*> rows(m);
  std::vector<double> shifts(m);
  for (std::size_t q = 0; q < m; ++q)
  {
    shifts[q] = d.Images[set[q]].Shift;
    rows[q] = images[set[q]].data();
  }
  ShiftWeights(shifts, period, sq, cq);
  HarmonicWeights harmonic;
  if (residual && m >= 4 && EvenlySpaced(shifts))
  {
    for (double shift : shifts)
    {
      harmonic.Cosine.push_back(static_cast<float>(std::cos(2.0 * shift)));
      harmonic.Sine.push_back(static_cast<float>(std::sin(2.0 * shift)));
    }
    harmonic.Scale = (m == 4 ? 1.0f : 2.0f) / static_cast<float>(m);
    residual->resize(n, 0.0f);
  }
  float* ph = phase ? phase->data() : nullptr;
  float* res = harmonic.Scale > 0 ? residual->data() : nullptr;
  const float p = static_cast<float>(period);
  // Pixel loops without a branch inside, so that they vectorize: one
  // instance per number of steps and per output asked for.
  auto wrap = [&](auto steps) {
    constexpr int M = decltype(steps)::value;
    auto pass = [&](auto withPhase, auto withResidual) {
      WrapPixels<M, decltype(withPhase)::value, decltype(withResidual)::value>(
        rows.data(), sq.data(), cq.data(), harmonic, n, p, within.data(), amplitude.data(), ph, res);
    };
    if (ph)
    {
      res ? pass(std::true_type(), std::true_type()) : pass(std::true_type(), std::false_type());
    }
    else
    {
      res ? pass(std::false_type(), std::true_type()) : pass(std::false_type(), std::false_type());
    }
  };
  switch (m)
  {
    case 3:
      wrap(std::integral_constant<int, 3>());
      return;
    case 4:
      wrap(std::integral_constant<int, 4>());
      return;
    case 5:
      wrap(std::integral_constant<int, 5>());
      return;
    case 6:
      wrap(std::integral_constant<int, 6>());
      return;
    default:
      break;
  }
  // Any other N: the sums image by image, then the same per-pixel step.
  std::vector<float> sine(n, 0.0f), cosine(n, 0.0f), sine2(res ? n : 0, 0.0f), cosine2(res ? n : 0, 0.0f);
  for (std::size_t q = 0; q < m; ++q)
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      sine[k] += rows[q][k] * sq[q];
      cosine[k] += rows[q][k] * cq[q];
    }
    for (std::size_t k = 0; res && k < n; ++k)
    {
      sine2[k] += rows[q][k] * harmonic.Sine[q];
      cosine2[k] += rows[q][k] * harmonic.Cosine[q];
    }
  }
  const float scale = 2.0f / static_cast<float>(m);
  for (std::size_t k = 0; k < n; ++k)
  {
    const float y = -sine[k], x = cosine[k];
    amplitude[k] = scale * std::sqrt(y * y + x * x);
    float phi = FastAtan2(y, x);
    phi = phi < 0 ? phi + static_cast<float>(TwoPi) : phi;
    const float w = phi * p / static_cast<float>(TwoPi);
    within[k] = w >= p ? 0.0f : w;
    if (ph)
    {
      ph[k] = phi;
    }
    if (res)
    {
      const float ratio =
        HarmonicRatio(harmonic.Scale, std::sqrt(sine2[k] * sine2[k] + cosine2[k] * cosine2[k]), amplitude[k]);
      res[k] = std::max(res[k], ratio);
    }
  }
}

// Half-way between the stack's white and black images, where it has both:
// what a Gray bit without its inverse is compared with; empty otherwise.
std::vector<float> WhiteBlackMiddle(const PatternDescription& d, const std::vector<std::vector<float>>& images)
{
  const float *white = nullptr, *black = nullptr;
  for (std::size_t i = 0; i < d.Images.size(); ++i)
  {
    white = d.Images[i].Kind == PatternImage::White ? images[i].data() : white;
    black = d.Images[i].Kind == PatternImage::Black ? images[i].data() : black;
  }
  std::vector<float> middle;
  if (white && black)
  {
    const std::size_t n = images.front().size();
    middle.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      middle[k] = 0.5f * (white[k] + black[k]);
    }
  }
  return middle;
}

// A Gray bit's images, most significant first: each bit's pattern and the
// image it is compared with (its inverse, else `middle`).
void GrayBitImages(const AxisImages& a, const std::vector<std::vector<float>>& images, const std::vector<float>& middle,
  std::vector<const float*>& on, std::vector<const float*>& off)
{
  for (const auto& b : a.Bits)
  {
    on.push_back(images[static_cast<std::size_t>(b.second.first)].data());
    off.push_back(b.second.second >= 0 ? images[static_cast<std::size_t>(b.second.second)].data() : middle.data());
  }
}

// Gray bits read over blocks of pixels that stay in the cache (loops that
// vectorize): for pixels start to start + m, each one's cell index (the Gray
// code made binary) and its bits' least and greatest contrast.
constexpr std::size_t GrayBlock = 1024;
void ReadGrayBlock(const std::vector<const float*>& on, const std::vector<const float*>& off, std::size_t start,
  std::size_t m, std::uint32_t* cell, float* lowest, float* highest)
{
  std::fill_n(cell, m, 0u);
  std::fill_n(lowest, m, std::numeric_limits<float>::max());
  std::fill_n(highest, m, 0.0f);
  for (std::size_t b = 0; b < on.size(); ++b)
  {
    const float* lit = on[b] + start;
    const float* dark = off[b] + start;
    for (std::size_t q = 0; q < m; ++q)
    {
      cell[q] = (cell[q] << 1) | (lit[q] > dark[q] ? 1u : 0u);
      const float contrast = std::abs(lit[q] - dark[q]);
      lowest[q] = std::min(lowest[q], contrast);
      highest[q] = std::max(highest[q], contrast);
    }
  }
  for (std::size_t shift = 1; shift < on.size(); shift *= 2)
  {
    // Gray to binary: the prefix XOR of the bits, in log2(bits) steps.
    for (std::size_t q = 0; q < m; ++q)
    {
      cell[q] ^= cell[q] >> shift;
    }
  }
}

// An axis coded by Gray bits alone (no fringes): each pixel the middle of its
// cell, valid where every bit is readable; the modulation is the least bit
// contrast.
void DecodeGrayOnly(const PatternDescription& d, const std::vector<std::vector<float>>& images, int axis,
  const AxisImages& a, const DecodeOptions& o, DecodedStack& out)
{
  const char* name = axis == 0 ? "x" : "y";
  const std::vector<float> middle = WhiteBlackMiddle(d, images);
  for (const auto& b : a.Bits)
  {
    if (b.second.second < 0 && middle.empty())
    {
      throw std::runtime_error(std::string("Gray bit ") + std::to_string(b.first) + " of " + name +
        " has neither its inverse nor white and black images to compare with (and no fringes)");
    }
  }
  std::vector<const float*> on, off;
  GrayBitImages(a, images, middle, on, off);
  const std::size_t n = images.front().size();
  const double cell = d.GrayCell[axis];
  const int extent = d.ProjectorSize[axis];
  out.HasAxis[axis] = true;
  out.Coordinate[axis].assign(n, 0.0f);
  out.Valid[axis].assign(n, 0);
  out.Phase[axis].assign(n, 0.0f);
  out.Modulation[axis].assign(n, 0.0f);
  const float minimumContrast = static_cast<float>(o.MinimumGrayContrast);
  std::uint32_t index[GrayBlock];
  float highest[GrayBlock];
  for (std::size_t start = 0; start < n; start += GrayBlock)
  {
    const std::size_t m = std::min(GrayBlock, n - start);
    float* lowest = out.Modulation[axis].data() + start;
    ReadGrayBlock(on, off, start, m, index, lowest, highest);
    for (std::size_t q = 0; q < m; ++q)
    {
      const double c = (index[q] + 0.5) * cell;
      out.Coordinate[axis][start + q] = static_cast<float>(c);
      out.Valid[axis][start + q] = lowest[q] >= minimumContrast && c < extent ? 1 : 0;
    }
  }
}

// Region labels renumbered by size: 1 the largest (ties by first label).
void NumberRegionsBySize(std::vector<std::int32_t>& regions)
{
  std::int32_t count = 0;
  for (std::int32_t r : regions)
  {
    count = std::max(count, r);
  }
  std::vector<std::pair<std::size_t, std::int32_t>> sizes(static_cast<std::size_t>(count));
  for (std::int32_t r = 0; r < count; ++r)
  {
    sizes[static_cast<std::size_t>(r)] = { 0, r + 1 };
  }
  for (std::int32_t r : regions)
  {
    if (r > 0)
    {
      ++sizes[static_cast<std::size_t>(r - 1)].first;
    }
  }
  std::stable_sort(sizes.begin(), sizes.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::int32_t> rank(static_cast<std::size_t>(count) + 1, 0);
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    rank[static_cast<std::size_t>(sizes[i].second)] = static_cast<std::int32_t>(i + 1);
  }
  for (std::int32_t& r : regions)
  {
    r = rank[static_cast<std::size_t>(r)];
  }
}

// Decodes one axis. With `previous` (tracking) the coarsest set's fringe
// order comes from the previous coordinate instead of a code.
// An axis's images checked: every N-step set has 3 images or more, every Gray
// bit its pattern.
void CheckAxisImages(const AxisImages& a, const char* name)
{
  for (const auto& s : a.Sets)
  {
    if (s.second.size() < 3)
    {
      throw std::runtime_error(std::string("the ") + name + " fringes of period " + std::to_string(s.first) +
        " have " + std::to_string(s.second.size()) + " images: phase shifting needs at least 3");
    }
  }
  for (const auto& b : a.Bits)
  {
    if (b.second.first < 0)
    {
      throw std::runtime_error(std::string("Gray bit ") + std::to_string(b.first) + " of " + name +
        " has only its inverse");
    }
  }
}

using SetIterator = std::map<double, std::vector<std::size_t>>::const_iterator;

// The set that gives the coarse coordinate: the Gray cell's period, else the coarsest.
SetIterator CoarseSet(const AxisImages& a, double cell, const char* name)
{
  if (a.Bits.empty())
  {
    return std::prev(a.Sets.end());
  }
  auto coarse = a.Sets.end();
  for (auto it = a.Sets.begin(); it != a.Sets.end(); ++it)
  {
    if (std::abs(it->first - cell) < 1e-6 * std::max(1.0, cell))
    {
      coarse = it;
    }
  }
  if (coarse == a.Sets.end())
  {
    throw std::runtime_error(std::string("the Gray code of ") + name + " has cells of " + std::to_string(cell) +
      " projector pixels but no fringe set of that period");
  }
  return coarse;
}

// Every set's wrapped coordinate and amplitude (into `within` and
// `amplitudes`), the axis's modulation (the least amplitude), its finest
// phase, and the pixels valid by modulation and saturation.
void WrapAxis(const PatternDescription& d, const std::vector<std::vector<float>>& images, const AxisImages& a,
  const DecodeOptions& o, int axis, std::map<double, std::vector<float>>& within,
  std::map<double, std::vector<float>>& amplitudes, DecodedStack& out)
{
  const std::size_t n = images.front().size();
  auto& valid = out.Valid[axis];
  auto& modulation = out.Modulation[axis];
  valid.assign(n, 1);
  modulation.assign(n, 1e30f);
  out.FringeResidual[axis].clear();
  std::vector<float> finestPhase;
  for (const auto& s : a.Sets)
  {
    auto& amplitude = amplitudes[s.first];
    WrapSet(d, images, s.second, s.first, within[s.first], amplitude,
      s.first == a.Sets.begin()->first ? &finestPhase : nullptr, &out.FringeResidual[axis]);
    for (std::size_t k = 0; k < n; ++k)
    {
      modulation[k] = std::min(modulation[k], amplitude[k]);
    }
    if (o.SaturationLevel > 0)
    {
      for (std::size_t i : s.second)
      {
        for (std::size_t k = 0; k < n; ++k)
        {
          valid[k] = valid[k] && images[i][k] < o.SaturationLevel;
        }
      }
    }
  }
  out.Phase[axis] = finestPhase;
  double threshold = o.MinimumModulation;
  if (o.AutomaticModulation)
  {
    threshold = std::max(threshold, NoiseModulationThreshold(modulation, valid, o.GreyLevel));
  }
  out.ModulationThreshold[axis] = threshold;
  for (std::size_t k = 0; k < n; ++k)
  {
    valid[k] = valid[k] && modulation[k] >= threshold;
  }
}

/**
 * Pixels that mix two surfaces (a depth edge, the lips' rim over the teeth):
 * the camera's blur adds two fringes of different phase, which cancel in
 * part, so the fringe contrast (an N-step set's amplitude over its mean,
 * independent of the albedo) falls below MixedFringeContrast of the best of
 * the 8 neighbours'. Steep fringes lower every pixel's contrast alike.
 * `sum` is the sum of the set's `steps` images.
 */
void FlagMixedPixels(const std::vector<float>& sum, std::size_t steps, const std::vector<float>& amplitude,
  const std::vector<std::uint8_t>& valid, int width, int height, std::vector<std::uint8_t>& doubt)
{
  // Row by row over a ring of three rows (the rows stay in the cache), in
  // branch-free loops that vectorize: the decoder's time is a goal.
  const std::size_t w = static_cast<std::size_t>(width);
  const float count = static_cast<float>(steps);
  std::vector<float> contrast(3 * w), rowBest(3 * w);
  auto computeRow = [&](int j) {
    float* own = contrast.data() + (j % 3) * w;
    float* best = rowBest.data() + (j % 3) * w;
    const std::size_t row = static_cast<std::size_t>(j) * w;
    const float* b = amplitude.data() + row;
    const float* total = sum.data() + row;
    const std::uint8_t* v = valid.data() + row;
    for (std::size_t i = 0; i < w; ++i)
    {
      // Amplitude over mean; invalid pixels, and a mean of 0, have none.
      own[i] = v[i] ? count * b[i] / std::max(total[i], 1e-6f) : 0.0f;
    }
    best[0] = std::max(own[0], w > 1 ? own[1] : 0.0f);
    for (std::size_t i = 1; i + 1 < w; ++i)
    {
      best[i] = std::max(own[i], std::max(own[i - 1], own[i + 1]));
    }
    best[w - 1] = std::max(own[w - 1], w > 1 ? own[w - 2] : 0.0f);
  };
  const float share = MixedFringeContrast;
  computeRow(0);
  for (int j = 0; j < height; ++j)
  {
    if (j + 1 < height)
    {
      computeRow(j + 1);
    }
    const float* above = rowBest.data() + ((j > 0 ? j - 1 : j) % 3) * w;
    const float* here = rowBest.data() + (j % 3) * w;
    const float* below = rowBest.data() + ((j + 1 < height ? j + 1 : j) % 3) * w;
    const float* own = contrast.data() + (j % 3) * w;
    std::uint8_t* flags = doubt.data() + static_cast<std::size_t>(j) * w;
    for (std::size_t i = 0; i < w; ++i)
    {
      const float best = std::max(here[i], std::max(above[i], below[i]));
      flags[i] |= own[i] > 0.0f && own[i] < share * best ? MixedDoubt : 0;
    }
  }
}

/**
 * Each doubtful pixel's fringe order (OrderDoubt) from its confirmed
 * neighbours: grown on the finest set by modulation, as the spatial
 * unwrapping grows it, taking the order nearest the neighbour where that
 * moves the coordinate by at most OrderGrowthStep of the period and the
 * pixel's code allows it (allowed(k, from, value)); with `brightness`
 * (each pixel's mean grey value), first from neighbours of about the same
 * brightness (SameSurfaceBrightness: across a depth edge the other surface,
 * the teeth behind the lips, is brighter or darker, and reaches first by its
 * modulation), then from any. A pixel no confirmed
 * neighbour reaches keeps its own order if only a cell's edge put it in
 * doubt, and becomes invalid if it mixes two surfaces or its coarser set's
 * noise may reach the next order. Returns the number made invalid.
 */
template <typename Allowed>
std::size_t ConfirmFringeOrders(int width, int height, double period, const std::vector<float>& within,
  const std::vector<float>& modulation, const std::vector<std::uint8_t>& doubt, Allowed allowed,
  std::vector<std::uint8_t>& valid, std::vector<float>& c, const std::vector<float>* brightness = nullptr)
{
  const std::size_t n = c.size();
  if (std::none_of(doubt.begin(), doubt.end(), [](std::uint8_t d) { return d != 0; }))
  {
    return 0; // every order confirmed: nothing to grow (a large clean stack)
  }
  // The growth's state: 0 candidates (in doubt), 1 confirmed, 2 invalid.
  std::vector<std::uint8_t> state(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    state[k] = !valid[k] ? 2 : doubt[k] ? 0 : 1;
  }
  const float p = static_cast<float>(period);
  if (brightness)
  {
    const auto& b = *brightness;
    const auto sameSurface = [&](std::size_t k, std::size_t from, float value) {
      return std::min(b[k], b[from]) >= SameSurfaceBrightness * std::max(b[k], b[from]) && allowed(k, from, value);
    };
    GrowUnwrapped(width, height, p, within, modulation, state, c, OrderGrowthStep * p, false, nullptr, sameSurface);
  }
  GrowUnwrapped(width, height, p, within, modulation, state, c, OrderGrowthStep * p, false, nullptr, allowed);
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (state[k] == 0 && (doubt[k] & (MixedDoubt | NoisyDoubt)))
    {
      valid[k] = 0;
      ++dropped;
    }
  }
  // A doubtful pixel's coordinate, grown or its own, must lie between each
  // pair of opposite neighbours (within OrderFitLimit of the period of their
  // mean: a surface's slope passes) or continue one of them (within a growth
  // step: a pixel at a depth edge); a value that does neither is a mix of
  // the two surfaces or a wrong order.
  const float limit = OrderFitLimit * p, step = OrderGrowthStep * p;
  std::vector<std::uint8_t> fits(n, 1);
  for (int j = 1; j + 1 < height; ++j)
  {
    for (int i = 1; i + 1 < width; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * width + i;
      if (!valid[k] || !doubt[k])
      {
        continue;
      }
      const std::size_t pairs[2][2] = { { k - 1, k + 1 }, { k - width, k + width } };
      for (const auto& q : pairs)
      {
        const bool continues = std::abs(c[q[0]] - c[k]) <= step || std::abs(c[q[1]] - c[k]) <= step;
        const bool between = std::abs(c[q[0]] - 2 * c[k] + c[q[1]]) <= limit;
        fits[k] = fits[k] && (!valid[q[0]] || !valid[q[1]] || between || continues);
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!fits[k])
    {
      valid[k] = 0;
      ++dropped;
    }
  }
  return dropped;
}

// The camera noise of one image (grey levels) from Gray bits with their
// inverses: a bit and its inverse light each pixel once between them, so
// their sum is the same for every bit but for the noise. The median absolute
// deviation over the valid pixels (every fourth); 0 where a bit lacks its
// inverse or there are fewer than two bits.
float GrayPairNoise(const std::vector<const float*>& on, const std::vector<const float*>& off, bool inverses,
  const std::vector<std::uint8_t>& valid)
{
  const std::size_t bits = on.size();
  if (!inverses || bits < 2)
  {
    return 0.0f;
  }
  std::vector<float> deviations;
  deviations.reserve(valid.size() / 4 * bits / 2 + 1);
  std::vector<float> sums(bits);
  for (std::size_t k = 0; k < valid.size(); k += 4)
  {
    if (!valid[k])
    {
      continue;
    }
    float mean = 0.0f;
    for (std::size_t b = 0; b < bits; ++b)
    {
      sums[b] = on[b][k] + off[b][k];
      mean += sums[b];
    }
    mean /= static_cast<float>(bits);
    for (std::size_t b = 0; b < bits; ++b)
    {
      deviations.push_back(std::abs(sums[b] - mean));
    }
  }
  if (deviations.empty())
  {
    return 0.0f;
  }
  auto middle = deviations.begin() + static_cast<std::ptrdiff_t>(deviations.size() / 2);
  std::nth_element(deviations.begin(), middle, deviations.end());
  // A sum's deviation from the bits' mean has variance 2 sigma^2 (1 - 1/bits).
  return MadToSigma * *middle / std::sqrt(2.0f * (1.0f - 1.0f / static_cast<float>(bits)));
}

// The coarse coordinate from the Gray code: the fringe order of the coarse
// set that puts each pixel nearest the middle of its cell; where that is in
// doubt (a cell's edge, two surfaces mixed, a bit within the noise) the
// confirmed neighbours' (ConfirmFringeOrders).
void GrayCoarse(const PatternDescription& d, const std::vector<std::vector<float>>& images, const AxisImages& a,
  SetIterator coarse, const DecodeOptions& o, int axis, int width, int height, const std::vector<float>& coarseWithin,
  const std::vector<float>& coarseAmplitude, const std::vector<float>& modulation, std::vector<std::uint8_t>& valid,
  std::vector<float>& c)
{
  std::vector<std::uint8_t> doubt(c.size());
  const std::size_t n = c.size();
  // The bits' images, most significant first; a bit without its inverse is
  // compared with the middle of the stack's white and black images where it
  // has them, else with the fringes' mean (the thesis's 3 Gray patterns have
  // neither): half-way between lit and dark.
  bool lacksInverse = false;
  for (const auto& b : a.Bits)
  {
    lacksInverse = lacksInverse || b.second.second < 0;
  }
  std::vector<float> middle = lacksInverse ? WhiteBlackMiddle(d, images) : std::vector<float>();
  if (lacksInverse && middle.empty())
  {
    middle.assign(n, 0.0f);
    for (std::size_t i : coarse->second)
    {
      const float* row = images[i].data();
      for (std::size_t k = 0; k < n; ++k)
      {
        middle[k] += row[k];
      }
    }
    const float share = 1.0f / static_cast<float>(coarse->second.size());
    for (auto& x : middle)
    {
      x *= share;
    }
  }
  std::vector<const float*> on, off;
  GrayBitImages(a, images, middle, on, off);
  const float minimumContrast = static_cast<float>(o.MinimumGrayContrast);
  const float cellSize = static_cast<float>(d.GrayCell[axis]), p = static_cast<float>(coarse->first);
  const float band = CellEdgeBand * cellSize;
  // Each pixel's cell and its bits' least and greatest contrast.
  std::vector<float> lowestContrast(n);
  const float inverseP = 1.0f / p;
  std::uint32_t gray[GrayBlock];
  float highest[GrayBlock];
  for (std::size_t start = 0; start < n; start += GrayBlock)
  {
    const std::size_t m = std::min(GrayBlock, n - start);
    float* lowest = lowestContrast.data() + start;
    ReadGrayBlock(on, off, start, m, gray, lowest, highest);
    for (std::size_t q = 0; q < m; ++q)
    {
      const std::size_t k = start + q;
      const float index = static_cast<float>(gray[q]);
    // The fringe order that puts the pixel nearest the middle of its Gray
    // cell; the fringes wrap at the cell edges (the shifts hold any offset),
    // so that is the cell itself, and a tie (a phase of exactly 0 at the
    // cell's start) stays in it. (The ceiling by truncation: std::ceil is a
    // libm call that keeps the loop from vectorizing.)
      const float x = (index * cellSize + 0.5f * cellSize - coarseWithin[k]) * inverseP - 0.5f;
      const float truncated = static_cast<float>(static_cast<int>(x));
      c[k] = (truncated + (x > truncated ? 1.0f : 0.0f)) * p + coarseWithin[k];
      valid[k] = valid[k] && lowest[q] >= minimumContrast;
      // A bit much fainter than the others blends two cells (two surfaces).
      doubt[k] = lowest[q] < RelativeBitContrast * highest[q] ? MixedDoubt : 0;
    }
  }
  // Near a cell's edge the Gray bits blur between the two cells and can name
  // the wrong one, and the phase's noise can wrap it past the edge: a whole
  // period off either way. How near: the blur's reach (the coordinate's
  // change to the next pixel, BlurReach pixels) and the phase's noise
  // (OrderNoiseMargin standard deviations), where the stack tells the
  // camera's noise; else the fixed band. A bit within the noise of flipping
  // makes the cell itself a guess.
  const float noise = GrayPairNoise(on, off, !lacksInverse, valid);
  const float setSteps = static_cast<float>(coarse->second.size());
  const float phaseNoise = noise * std::sqrt(2.0f / setSteps) * p / static_cast<float>(TwoPi);
  const float halfPeriod = 0.5f * p;
  const float bitNoise = OrderNoiseMargin * std::sqrt(2.0f) * noise;
  // Each pixel's own reach where the noise is known, else the fixed band.
  std::vector<float> reach(noise > 0 ? n : 0);
  const auto reachOf = [&](std::size_t k) { return reach.empty() ? band : reach[k]; };
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * width + i;
      if (!valid[k])
      {
        continue;
      }
      if (noise > 0)
      {
        const std::size_t neighbours[4] = { k - 1, k + 1, k - width, k + width };
        const bool inside[4] = { i > 0, i + 1 < width, j > 0, j + 1 < height };
        float steepest = 0.0f;
        for (int q = 0; q < 4; ++q)
        {
          if (inside[q] && valid[neighbours[q]])
          {
            const float step = std::abs(coarseWithin[neighbours[q]] - coarseWithin[k]);
            steepest = std::max(steepest, step > halfPeriod ? p - step : step);
          }
        }
        // Never beyond the fixed band: wider, the neighbours decide more
        // pixels, and across a depth edge they decide wrong (measured).
        reach[k] = std::min(band,
          std::max(BlurReach * steepest, OrderNoiseMargin * phaseNoise / std::max(coarseAmplitude[k], 1e-6f)));
        if (lowestContrast[k] < bitNoise)
        {
          doubt[k] |= NoisyDoubt;
          reach[k] = std::numeric_limits<float>::max();
        }
      }
      const float toEdge = std::min(coarseWithin[k], p - coarseWithin[k]);
      doubt[k] |= toEdge < reachOf(k) ? CellEdgeDoubt : 0;
    }
  }
  // The set's sum: its brightness, and its amplitude's reference.
  std::vector<float> brightness(n, 0.0f);
  for (std::size_t i : coarse->second)
  {
    const float* image = images[i].data();
    for (std::size_t k = 0; k < n; ++k)
    {
      brightness[k] += image[k];
    }
  }
  FlagMixedPixels(brightness, coarse->second.size(), coarseAmplitude, valid, width, height, doubt);
  // The cell starts at the pixel's own coordinate less its phase (c is the
  // code's until a neighbour's order replaces it); the blur and the noise
  // reach past its edges.
  const auto inCell = [&](std::size_t k, std::size_t, float value) {
    const float start = c[k] - coarseWithin[k];
    return value >= start - reachOf(k) && value <= start + cellSize + reachOf(k);
  };
  ConfirmFringeOrders(width, height, p, coarseWithin, modulation, doubt, inCell, valid, c, &brightness);
}

// Heterodyne: the phase difference of the two coarsest sets is the phase of
// their beat, which spans the projector.
void HeterodyneCoarse(const AxisImages& a, SetIterator coarse, const std::map<double, std::vector<float>>& within,
  std::vector<float>& c)
{
  const double period = coarse->first;
  const double beat = BeatPeriod(a);
  const auto& coarseWithin = within.at(period);
  const double fineP = std::prev(coarse)->first;
  const auto& fine = within.at(fineP);
  for (std::size_t k = 0; k < c.size(); ++k)
  {
    double difference = fine[k] / fineP - coarseWithin[k] / period; // in cycles
    difference -= std::floor(difference);
    c[k] = Nearest(difference * beat, coarseWithin[k], period);
  }
}

// Without code: the fringe order nearest the previous frame's coordinate
// (tracking, thesis 3.2), or spatial unwrapping (relative, regions labelled).
void UnwrapCoarse(int axis, int width, int height, double period, const std::vector<float>& coarseWithin,
  const DecodeOptions& o, const DecodedStack* previous, std::vector<float>& c, DecodedStack& out)
{
  const std::size_t n = c.size();
  auto& valid = out.Valid[axis];
  const auto& modulation = out.Modulation[axis];
  std::vector<std::uint8_t> state(n);
  if (previous)
  {
    const auto& before = previous->Coordinate[axis];
    const auto& beforeValid = previous->Valid[axis];
    const double step = o.MaximumTrackingStep * period;
    for (std::size_t k = 0; k < n; ++k)
    {
      state[k] = valid[k] ? 0 : 2;
      if (valid[k] && beforeValid[k])
      {
        c[k] = Nearest(before[k], coarseWithin[k], period);
        // A large change is a depth jump: invalid, not grown into.
        state[k] = std::abs(c[k] - before[k]) <= step ? 1 : 2;
      }
    }
    GrowUnwrapped(width, height, period, coarseWithin, modulation, state, c, step, false);
    // Tracked from a relative frame, the coordinate is as relative.
    out.Relative[axis] = previous->Relative[axis];
    out.RelativePeriod[axis] = previous->RelativePeriod[axis];
  }
  else
  {
    out.Relative[axis] = true;
    out.RelativePeriod[axis] = period;
    for (std::size_t k = 0; k < n; ++k)
    {
      state[k] = valid[k] ? 0 : 2;
    }
    std::vector<std::int32_t>& regions = out.Region[axis];
    regions.assign(n, 0);
    GrowUnwrapped(width, height, period, coarseWithin, modulation, state, c, 0.5 * period, true, &regions);
    NumberRegionsBySize(regions);
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    valid[k] = valid[k] && state[k] == 1;
  }
}

/**
 * The noise of a coarser set's coordinate, from the set itself: where a finer
 * set refines it, the difference is the coarser set's error (the finer one's
 * is smaller by the periods' ratio), whose standard deviation at a pixel is
 * S / B, B the coarser set's amplitude (phase noise sigma / B per image,
 * thesis 3.1). Returns S, the median of |difference| B over the valid pixels
 * (every sixteenth: plenty for a median, and a large stack's time) as a
 * standard deviation.
 */
float CoarseNoiseScale(const std::vector<float>& difference, const std::vector<float>& amplitude,
  const std::vector<std::uint8_t>& valid)
{
  std::vector<float> scaled;
  scaled.reserve(difference.size() / 16 + 1);
  for (std::size_t k = 0; k < difference.size(); k += 16)
  {
    if (valid[k])
    {
      scaled.push_back(std::abs(difference[k]) * amplitude[k]);
    }
  }
  if (scaled.empty())
  {
    return 0.0f;
  }
  auto middle = scaled.begin() + static_cast<std::ptrdiff_t>(scaled.size() / 2);
  std::nth_element(scaled.begin(), middle, scaled.end());
  return MadToSigma * *middle;
}

// Refined by each finer set: the fringe order that lands nearest, where the
// two agree (a pixel beyond MaximumSetDisagreement becomes invalid). Where
// the coarser set's noise at the pixel (CoarseNoiseScale) may reach the finer
// set's next order, the pixel's order is in doubt, and the coarser
// coordinate allows it only within that noise. Returns the share of the
// pixels made invalid (0 where no finer set refines).
double RefineByFinerSets(const AxisImages& a, SetIterator coarse, const std::map<double, std::vector<float>>& within,
  const std::map<double, std::vector<float>>& amplitudes, const DecodeOptions& o, int width, int height,
  const std::vector<float>& modulation, std::vector<std::uint8_t>& valid, std::vector<float>& c)
{
  if (coarse == a.Sets.begin())
  {
    return 0.0; // no finer set (the thesis's schedule): nothing to refine
  }
  std::size_t disagreeing = 0, considered = 0;
  std::vector<float> difference(c.size());
  std::vector<std::uint8_t> doubt(c.size());
  for (auto it = std::make_reverse_iterator(coarse); it != a.Sets.rend(); ++it)
  {
    const auto& w = within.at(it->first);
    const double agreement = o.MaximumSetDisagreement * it->first;
    const auto& coarser = amplitudes.at(std::prev(it)->first);
    for (std::size_t k = 0; k < c.size(); ++k)
    {
      const double refined = Nearest(c[k], w[k], it->first);
      difference[k] = static_cast<float>(refined - c[k]);
      if (valid[k] && std::abs(difference[k]) > agreement)
      {
        valid[k] = 0;
        ++disagreeing;
      }
      c[k] = refined;
    }
    // The coarser coordinate's reach at a pixel: OrderNoiseMargin standard
    // deviations of its noise (the reach of a noiseless one is half the
    // finer period, which any order nearest it keeps).
    const float scale = OrderNoiseMargin * CoarseNoiseScale(difference, coarser, valid);
    const float half = 0.5f * static_cast<float>(it->first);
    for (std::size_t k = 0; k < c.size(); ++k)
    {
      doubt[k] = valid[k] && scale > half * coarser[k] ? NoisyDoubt : 0;
    }
    // The coarser coordinate is c less its difference until a neighbour's
    // order replaces c.
    const auto withinReach = [&](std::size_t k, std::size_t, float value) {
      const float reach = std::max(half, scale / std::max(coarser[k], 1e-6f));
      return std::abs(value - (c[k] - difference[k])) <= reach;
    };
    ConfirmFringeOrders(width, height, it->first, w, modulation, doubt, withinReach, valid, c);
  }
  for (std::size_t k = 0; k < c.size(); ++k)
  {
    considered += valid[k] ? 1 : 0;
  }
  considered += disagreeing;
  return considered > 0 ? static_cast<double>(disagreeing) / static_cast<double>(considered) : 0.0;
}

/**
 * The camera noise of one image (grey levels) from an N-step set itself,
 * N >= 4 shifts spaced evenly: the images' second harmonic, sum I_k cos 2 d_k,
 * is orthogonal to the mean and the fringe (A + B cos(phi + d_k)), so it is
 * noise alone, of variance sigma^2 sum cos^2 2 d_k. The median absolute value
 * over the valid pixels (every 64th: thousands, plenty for a median); 0 for
 * fewer than 4 or uneven shifts.
 */
float SetNoise(const PatternDescription& d, const std::vector<std::vector<float>>& images,
  const std::vector<std::size_t>& set, const std::vector<std::uint8_t>& valid)
{
  std::vector<double> shifts;
  for (std::size_t i : set)
  {
    shifts.push_back(d.Images[i].Shift);
  }
  if (set.size() < 4 || !EvenlySpaced(shifts))
  {
    return 0.0f;
  }
  std::vector<float> weights(set.size());
  float norm = 0.0f;
  for (std::size_t q = 0; q < set.size(); ++q)
  {
    weights[q] = static_cast<float>(std::cos(2.0 * shifts[q]));
    norm += weights[q] * weights[q];
  }
  std::vector<float> residuals;
  residuals.reserve(valid.size() / 64 + 1);
  for (std::size_t k = 0; k < valid.size(); k += 64)
  {
    if (valid[k])
    {
      float r = 0.0f;
      for (std::size_t q = 0; q < set.size(); ++q)
      {
        r += weights[q] * images[set[q]][k];
      }
      residuals.push_back(std::abs(r));
    }
  }
  if (residuals.empty())
  {
    return 0.0f;
  }
  auto middle = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), middle, residuals.end());
  return MadToSigma * *middle / std::sqrt(norm);
}

/**
 * Tracking: each pixel takes `blend` of the previous frame's coordinate where
 * the two agree within `gate` standard deviations of their difference's noise
 * (sqrt 2 times one frame's, sigma sqrt(2/N) / B of a period over 2 pi, the
 * noise from SetNoise): a still surface averages its cycles, recursively, and
 * a moving one keeps its own. Nothing where the set cannot tell its noise.
 */
void BlendWithPrevious(const PatternDescription& d, const std::vector<std::vector<float>>& images,
  SetIterator set, const std::vector<float>& amplitude, const DecodedStack& previous, int axis, double blend,
  double gate, const std::vector<std::uint8_t>& valid, std::vector<float>& c)
{
  const float noise = blend > 0 ? SetNoise(d, images, set->second, valid) : 0.0f;
  if (noise <= 0)
  {
    return;
  }
  const auto& before = previous.Coordinate[axis];
  const auto& beforeValid = previous.Valid[axis];
  const float share = static_cast<float>(blend);
  // The difference's reach times B: gate sqrt 2 sigma sqrt(2/N) period / 2 pi.
  const float reach = static_cast<float>(gate * std::sqrt(2.0) * noise *
    std::sqrt(2.0 / static_cast<double>(set->second.size())) * set->first / TwoPi);
  // Branch-free, so that the loop vectorizes (tracking's time is a goal).
  const std::size_t n = c.size();
  float* __restrict coordinate = c.data();
  const float* __restrict last = before.data();
  const float* __restrict b = amplitude.data();
  const std::uint8_t* __restrict now = valid.data();
  const std::uint8_t* __restrict then = beforeValid.data();
  for (std::size_t k = 0; k < n; ++k)
  {
    const float difference = coordinate[k] - last[k];
    const bool agree = (now[k] & then[k]) != 0 && std::abs(difference) * b[k] <= reach;
    coordinate[k] -= agree ? share * difference : 0.0f;
  }
}

// Decodes one axis: the wrapped phase of every set, the coarse coordinate
// (Gray code, a spanning period or beat, tracking from `previous`, or
// spatial unwrapping), refined by each finer set.
void DecodeAxis(const PatternDescription& d, const std::vector<std::vector<float>>& images, int width, int height,
  int axis, const DecodeOptions& o, const DecodedStack* previous, DecodedStack& out)
{
  const AxisImages a = ImagesOfAxis(d, axis);
  if (a.Sets.empty() && a.Bits.empty())
  {
    return;
  }
  const char* name = axis == 0 ? "x" : "y";
  CheckAxisImages(a, name);
  if (a.Sets.empty())
  {
    DecodeGrayOnly(d, images, axis, a, o, out);
    return;
  }
  const SetIterator coarse = CoarseSet(a, d.GrayCell[axis], name);
  const bool tracking = previous && a.Bits.empty() && !d.IsAbsolute(axis);
  if (tracking && !previous->HasAxis[axis])
  {
    throw std::runtime_error(std::string("the ") + name +
      " fringes have no code and the frame before does not code the axis to track from");
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const int extent = d.ProjectorSize[axis];
  out.HasAxis[axis] = true;
  std::map<double, std::vector<float>> within, amplitudes;
  WrapAxis(d, images, a, o, axis, within, amplitudes, out);
  auto& valid = out.Valid[axis];

  const double period = coarse->first;
  const auto& coarseWithin = within[period];
  std::vector<float> c(n, 0.0f);
  if (!a.Bits.empty())
  {
    GrayCoarse(d, images, a, coarse, o, axis, width, height, coarseWithin, amplitudes[period], out.Modulation[axis],
      valid, c);
  }
  else if (Spans(period, extent))
  {
    c = coarseWithin;
  }
  else if (Spans(BeatPeriod(a), extent))
  {
    HeterodyneCoarse(a, coarse, within, c);
  }
  else
  {
    UnwrapCoarse(axis, width, height, period, coarseWithin, o, tracking ? previous : nullptr, c, out);
  }
  out.Disagreeing[axis] =
    RefineByFinerSets(a, coarse, within, amplitudes, o, width, height, out.Modulation[axis], valid, c);
  if (tracking)
  {
    const auto finest = a.Sets.begin();
    BlendWithPrevious(d, images, finest, amplitudes[finest->first], *previous, axis, o.TemporalBlend, o.TemporalGate,
      valid, c);
  }
  const bool relative = out.Relative[axis];
  const float end = static_cast<float>(extent);
  for (std::size_t k = 0; k < n; ++k)
  {
    valid[k] = valid[k] && (relative || (c[k] >= 0 && c[k] < end));
  }
  out.Coordinate[axis] = std::move(c);
}

DecodedStack Decode(const PatternDescription& d, const std::vector<std::vector<float>>& images, int width,
  int height, const DecodeOptions& o, const DecodedStack* previous)
{
  if (images.size() != d.Images.size())
  {
    throw std::runtime_error(std::to_string(images.size()) + " images for a description of " +
      std::to_string(d.Images.size()));
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  for (std::size_t i = 0; i < images.size(); ++i)
  {
    if (images[i].size() != n)
    {
      throw std::runtime_error(d.Images[i].File + ": " + std::to_string(images[i].size()) +
        " pixels, the stack's images have " + std::to_string(n));
    }
  }
  DecodedStack out;
  out.Width = width;
  out.Height = height;
  for (int axis = 0; axis < 2; ++axis)
  {
    DecodeAxis(d, images, width, height, axis, o, previous, out);
  }
  // Texture: the white or texture image, else the first fringe set's mean.
  out.Texture.assign(n, 0.0f);
  for (std::size_t i = 0; i < d.Images.size(); ++i)
  {
    if (d.Images[i].Kind == PatternImage::White || d.Images[i].Kind == PatternImage::Texture)
    {
      out.Texture = images[i];
      return out;
    }
  }
  std::vector<std::size_t> first;
  for (std::size_t i = 0; i < d.Images.size(); ++i)
  {
    if (d.Images[i].Kind == PatternImage::Sinusoid && (first.empty() || d.Images[i].Period == d.Images[first[0]].Period))
    {
      first.push_back(i);
    }
  }
  // The fringes' crest, mean + amplitude: what an evenly lit (white) frame
  // shows, so that frames with and without a texture image agree.
  if (first.empty())
  {
    // Gray code alone: a bit and its inverse light every pixel once between them.
    for (std::size_t i = 0; i < d.Images.size(); ++i)
    {
      for (std::size_t j = 0; j < d.Images.size(); ++j)
      {
        if (d.Images[i].Kind == PatternImage::Gray && !d.Images[i].Inverse && d.Images[j].Kind == PatternImage::Gray &&
          d.Images[j].Inverse && d.Images[j].Axis == d.Images[i].Axis && d.Images[j].Bit == d.Images[i].Bit)
        {
          for (std::size_t k = 0; k < n; ++k)
          {
            out.Texture[k] = images[i][k] + images[j][k];
          }
          return out;
        }
      }
    }
    return out;
  }
  std::vector<float> within;
  std::vector<float> amplitude;
  WrapSet(d, images, first, d.Images[first[0]].Period, within, amplitude, nullptr);
  for (std::size_t k = 0; k < n; ++k)
  {
    double sum = 0.0;
    for (std::size_t i : first)
    {
      sum += images[i][k];
    }
    out.Texture[k] = static_cast<float>(sum / first.size() + amplitude[k]);
  }
  return out;
}
} // namespace

DecodedStack DecodeStack(const PatternDescription& d, const std::vector<std::vector<float>>& images, int width,
  int height, const DecodeOptions& o)
{
  return Decode(d, images, width, height, o, nullptr);
}

DecodedStack TrackStack(const PatternDescription& d, const std::vector<std::vector<float>>& images, int width,
  int height, const DecodedStack& previous, const DecodeOptions& o)
{
  if (previous.Width != width || previous.Height != height)
  {
    throw std::runtime_error("the frame is " + std::to_string(width) + "x" + std::to_string(height) +
      ", the frame before " + std::to_string(previous.Width) + "x" + std::to_string(previous.Height));
  }
  return Decode(d, images, width, height, o, &previous);
}

double NoiseModulationThreshold(
  const std::vector<float>& modulation, const std::vector<std::uint8_t>& valid, double greyLevel)
{
  // Histogram in 8-bit grey levels: 0.25-level bins up to 64 levels (the lit
  // skin's amplitudes above are all one class to the split).
  constexpr int Bins = 256;
  constexpr double BinWidth = 0.25;
  constexpr double LeastShare = 0.02;   // of the pixels in either class
  constexpr double Separation = 4.0;    // the upper class's mean over the lower's
  constexpr double NoiseTail = 4.29;    // Rayleigh scales: the noise's 1 - 1e-4 quantile
  std::vector<double> count(Bins, 0.0), sum(Bins, 0.0), squares(Bins, 0.0);
  double total = 0.0;
  for (std::size_t k = 0; k < modulation.size(); ++k)
  {
    if (!valid[k] || !std::isfinite(modulation[k]))
    {
      continue;
    }
    const double level = std::min(modulation[k] / greyLevel, Bins * BinWidth - 1e-9);
    const int bin = std::max(0, static_cast<int>(level / BinWidth));
    count[bin] += 1.0;
    sum[bin] += level;
    squares[bin] += level * level;
    total += 1.0;
  }
  if (total == 0.0)
  {
    return 0.0;
  }
  // Otsu: the split maximizing the between-class variance.
  const double allSum = std::accumulate(sum.begin(), sum.end(), 0.0);
  double n0 = 0.0, s0 = 0.0, q0 = 0.0, best = -1.0;
  int split = -1;
  for (int b = 0; b + 1 < Bins; ++b)
  {
    n0 += count[b];
    s0 += sum[b];
    const double n1 = total - n0;
    if (n0 == 0.0 || n1 == 0.0)
    {
      continue;
    }
    const double m0 = s0 / n0, m1 = (allSum - s0) / n1;
    const double between = n0 * n1 * (m1 - m0) * (m1 - m0);
    if (between > best)
    {
      best = between;
      split = b;
    }
  }
  if (split < 0)
  {
    return 0.0;
  }
  n0 = s0 = q0 = 0.0;
  for (int b = 0; b <= split; ++b)
  {
    n0 += count[b];
    s0 += sum[b];
    q0 += squares[b];
  }
  const double share = n0 / total, m0 = s0 / n0, m1 = (allSum - s0) / (total - n0);
  if (share < LeastShare || share > 1.0 - LeastShare || !(m1 > Separation * m0))
  {
    return 0.0; // no unlit mode apart from the lit one
  }
  // The noise's amplitude is Rayleigh-distributed: its mode is the scale s,
  // and all but 1e-4 of it lies below s sqrt(-2 ln 1e-4) = 4.29 s. The mode
  // is the lower class's fullest bin (its mean and spread would take in the
  // dim lit skin the split leaves there).
  int peak = 0;
  for (int b = 1; b <= split; ++b)
  {
    peak = count[b] > count[peak] ? b : peak;
  }
  const double scale = count[peak] > 0 ? std::max(0.5 * BinWidth, sum[peak] / count[peak]) : 0.5 * BinWidth;
  return std::min(NoiseTail * scale, (split + 1) * BinWidth) * greyLevel;
}

double ResolveRelativeAxis(DecodedStack& stack, int axis, std::size_t pixel, double coordinate)
{
  const char* name = axis == 0 ? "x" : "y";
  if (axis < 0 || axis > 1 || !stack.Relative[axis] || stack.Region[axis].size() != stack.Coordinate[axis].size())
  {
    throw std::invalid_argument(std::string("the ") + (axis == 0 || axis == 1 ? name : "?") +
      " coordinate is not relative: there is no offset to resolve");
  }
  if (pixel >= stack.Coordinate[axis].size() || !stack.Valid[axis][pixel] || stack.Region[axis][pixel] <= 0)
  {
    throw std::invalid_argument(std::string("the known point's pixel has no decoded ") + name + " coordinate");
  }
  const double period = stack.RelativePeriod[axis];
  const std::int32_t region = stack.Region[axis][pixel];
  const double offset = period * std::round((coordinate - stack.Coordinate[axis][pixel]) / period);
  std::size_t valid = 0, kept = 0;
  for (std::size_t k = 0; k < stack.Coordinate[axis].size(); ++k)
  {
    valid += stack.Valid[axis][k] ? 1 : 0;
    if (stack.Region[axis][k] == region)
    {
      stack.Coordinate[axis][k] += static_cast<float>(offset);
      ++kept;
    }
    else
    {
      stack.Valid[axis][k] = 0; // its offset is unknown: not a wrong coordinate
    }
  }
  stack.Relative[axis] = false;
  stack.Region[axis].clear();
  return valid > 0 ? static_cast<double>(kept) / static_cast<double>(valid) : 0.0;
}

double LargestRegionShare(const DecodedStack& stack, int axis)
{
  if (axis < 0 || axis > 1 || !stack.Relative[axis] || stack.Region[axis].empty())
  {
    return 1.0;
  }
  std::size_t valid = 0, largest = 0;
  for (std::size_t k = 0; k < stack.Region[axis].size(); ++k)
  {
    valid += stack.Valid[axis][k] ? 1 : 0;
    largest += stack.Region[axis][k] == 1 ? 1 : 0;
  }
  return valid > 0 ? static_cast<double>(largest) / static_cast<double>(valid) : 0.0;
}

bool TriangulatePixel(const TriangulationGeometry& g, double u, double v, double projector, double point[3])
{
  // Camera ray X = lambda d; the projector's plane: X_p[axis] = a X_p[z].
  double d[3] = { (u - g.CameraC[0]) / g.CameraF[0], (v - g.CameraC[1]) / g.CameraF[1], 1.0 };
  const double* k = g.CameraDistortion;
  if (k[0] != 0 || k[1] != 0 || k[2] != 0 || k[3] != 0 || k[4] != 0)
  {
    // Undistort OpenCV's model x_d = x (1 + k1 r^2 + k2 r^4 + k3 r^6) +
    // tangential terms by fixed-point iteration (as cv::undistortPoints).
    const double xd = d[0], yd = d[1];
    double x = xd, y = yd;
    for (int iteration = 0; iteration < 20; ++iteration)
    {
      const double r2 = x * x + y * y;
      const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
      const double dx = 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
      const double dy = k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
      x = (xd - dx) / radial;
      y = (yd - dy) / radial;
    }
    d[0] = x;
    d[1] = y;
  }
  const int axis = g.CodedAxis;
  const double a = (projector - g.ProjectorC[axis]) / g.ProjectorF[axis];
  const double* r = g.R;
  const double rd[3] = { r[0] * d[0] + r[1] * d[1] + r[2] * d[2], r[3] * d[0] + r[4] * d[1] + r[5] * d[2],
    r[6] * d[0] + r[7] * d[1] + r[8] * d[2] };
  const double denominator = rd[axis] - a * rd[2];
  if (std::abs(denominator) < 1e-12)
  {
    return false;
  }
  const double lambda = (a * g.T[2] - g.T[axis]) / denominator;
  const double zp = lambda * rd[2] + g.T[2];
  if (lambda <= 0 || zp <= 0)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    point[k] = lambda * d[k];
  }
  return true;
}

void CheckTriangulationGeometry(const TriangulationGeometry& g)
{
  if (!(g.CameraF[0] > 0 && g.CameraF[1] > 0 && g.ProjectorF[0] > 0 && g.ProjectorF[1] > 0))
  {
    throw std::runtime_error("focal lengths must be positive to triangulate");
  }
  // The projector's centre in camera coordinates, C = -R^T t: it must sit off
  // the camera's centre across the coded axis, or every plane holds the rays.
  const double* r = g.R;
  const double c[3] = { -(r[0] * g.T[0] + r[3] * g.T[1] + r[6] * g.T[2]),
    -(r[1] * g.T[0] + r[4] * g.T[1] + r[7] * g.T[2]), -(r[2] * g.T[0] + r[5] * g.T[1] + r[8] * g.T[2]) };
  if (std::hypot(c[g.CodedAxis], c[2]) < 1e-6)
  {
    throw std::runtime_error(std::string("the projector sits on the camera's centre along ") +
      (g.CodedAxis == 0 ? "x" : "y") + ": no baseline to triangulate with");
  }
}
} // namespace articulate
