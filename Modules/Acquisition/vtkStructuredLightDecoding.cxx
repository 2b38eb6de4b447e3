#include "vtkStructuredLightDecoding.h"

#include "vtkArticulateAtomicFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <cstdio>
#include <stdexcept>

namespace articulate
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2 * Pi;
} // namespace

void WritePatternDescription(const PatternDescription& d, const std::string& fileName)
{
  nlohmann::json j;
  j["format"] = "articulate-patterns";
  j["version"] = 1;
  j["projector_size"] = { d.ProjectorSize[0], d.ProjectorSize[1] };
  j["gray_cell"] = { { "x", d.GrayCell[0] }, { "y", d.GrayCell[1] } };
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

PatternDescription MakeThesisSchedule(int width, int height, int axis, double period, int cycles)
{
  PatternDescription d;
  d.ProjectorSize[0] = width;
  d.ProjectorSize[1] = height;
  d.GrayCell[axis] = period;
  int n = 0;
  auto name = [&n]() {
    char file[32];
    std::snprintf(file, sizeof(file), "image_%05d.png", n++);
    return std::string(file);
  };
  for (int b = 0; b < 3; ++b)
  {
    PatternImage p;
    p.File = name();
    p.Kind = PatternImage::Gray;
    p.Axis = axis;
    p.Bit = b;
    d.Images.push_back(p);
  }
  for (int cycle = -1; cycle < cycles; ++cycle)
  {
    for (int k = 0; k < 4; ++k)
    {
      PatternImage p;
      p.File = name();
      p.Kind = PatternImage::Sinusoid;
      p.Axis = axis;
      p.Period = period;
      p.Shift = k * Pi / 2;
      d.Images.push_back(p);
    }
    if (cycle >= 0)
    {
      PatternImage p;
      p.File = name();
      p.Kind = PatternImage::Texture;
      d.Images.push_back(p);
    }
  }
  return d;
}

PatternDescription ReadPatternDescription(const std::string& fileName)
{
  std::ifstream in(fileName);
  if (!in)
  {
    throw std::runtime_error(fileName + ": cannot open the pattern description");
  }
  nlohmann::json j;
  try
  {
    in >> j;
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(fileName + ": invalid JSON (" + std::string(e.what()) + ")");
  }
  auto fail = [&fileName](const std::string& what) { throw std::runtime_error(fileName + ": " + what); };
  if (j.value("format", "") != "articulate-patterns")
  {
    fail("format must be \"articulate-patterns\"");
  }
  PatternDescription d;
  if (!j.contains("projector_size") || !j["projector_size"].is_array() || j["projector_size"].size() != 2)
  {
    fail("projector_size must be [width, height]");
  }
  d.ProjectorSize[0] = j["projector_size"][0].get<int>();
  d.ProjectorSize[1] = j["projector_size"][1].get<int>();
  if (j.contains("gray_cell"))
  {
    d.GrayCell[0] = j["gray_cell"].value("x", 0.0);
    d.GrayCell[1] = j["gray_cell"].value("y", 0.0);
  }
  if (!j.contains("images") || !j["images"].is_array() || j["images"].empty())
  {
    fail("images must list the stack's images");
  }
  for (std::size_t i = 0; i < j["images"].size(); ++i)
  {
    const auto& e = j["images"][i];
    const std::string where = "images[" + std::to_string(i) + "]";
    PatternImage p;
    p.File = e.value("file", "");
    if (p.File.empty())
    {
      fail(where + ".file is missing");
    }
    const std::string kind = e.value("kind", "");
    const std::string axis = e.value("axis", "");
    p.Axis = axis == "x" ? 0 : axis == "y" ? 1 : -1;
    if (kind == "sinusoid")
    {
      p.Kind = PatternImage::Sinusoid;
      p.Period = e.value("period", 0.0);
      p.Shift = e.value("shift", 0.0) * Pi / 180.0;
      if (p.Period <= 0)
      {
        fail(where + ".period must be positive");
      }
    }
    else if (kind == "gray")
    {
      p.Kind = PatternImage::Gray;
      p.Bit = e.value("bit", -1);
      p.Inverse = e.value("inverse", false);
      if (p.Bit < 0)
      {
        fail(where + ".bit must be 0 (most significant) or more");
      }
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
  return d;
}

DecodedStack DecodeStack(const PatternDescription& d, const std::vector<std::vector<float>>& images, int width,
  int height, const DecodeOptions& o)
{
  if (images.size() != d.Images.size())
  {
    throw std::runtime_error(std::to_string(images.size()) + " images for a description of " +
      std::to_string(d.Images.size()));
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  DecodedStack out;
  out.Width = width;
  out.Height = height;
  for (int axis = 0; axis < 2; ++axis)
  {
    // N-step sets by period, Gray bits by index (pattern, inverse).
    std::map<double, std::vector<std::size_t>> sets;
    std::map<int, std::pair<int, int>> bits;
    for (std::size_t i = 0; i < d.Images.size(); ++i)
    {
      const auto& p = d.Images[i];
      if (p.Axis != axis)
      {
        continue;
      }
      if (p.Kind == PatternImage::Sinusoid)
      {
        sets[p.Period].push_back(i);
      }
      else if (p.Kind == PatternImage::Gray)
      {
        auto& pair = bits.emplace(p.Bit, std::make_pair(-1, -1)).first->second;
        (p.Inverse ? pair.second : pair.first) = static_cast<int>(i);
      }
    }
    if (sets.empty() && bits.empty())
    {
      continue;
    }
    const char* name = axis == 0 ? "x" : "y";
    for (const auto& s : sets)
    {
      if (s.second.size() < 3)
      {
        throw std::runtime_error(std::string("the ") + name + " fringes of period " + std::to_string(s.first) +
          " have " + std::to_string(s.second.size()) + " images: phase shifting needs at least 3");
      }
    }
    for (const auto& b : bits)
    {
      if (b.second.first < 0)
      {
        throw std::runtime_error(std::string("Gray bit ") + std::to_string(b.first) + " of " + name +
          " has only its inverse");
      }
    }
    const double cell = d.GrayCell[axis];
    auto coarse = sets.end();
    for (auto it = sets.begin(); it != sets.end(); ++it)
    {
      if (std::abs(it->first - cell) < 1e-6 * std::max(1.0, cell))
      {
        coarse = it;
      }
    }
    if (!bits.empty() && coarse == sets.end())
    {
      throw std::runtime_error(std::string("the Gray code of ") + name + " has cells of " + std::to_string(cell) +
        " projector pixels but no fringe set of that period");
    }
    if (bits.empty())
    {
      throw std::runtime_error(std::string("the ") + name +
        " fringes have no Gray code to make their phase absolute (multi-frequency and spatial unwrapping are "
        "not built yet)");
    }
    out.HasAxis[axis] = true;
    auto& coordinate = out.Coordinate[axis];
    auto& valid = out.Valid[axis];
    auto& phase = out.Phase[axis];
    auto& modulation = out.Modulation[axis];
    coordinate.assign(n, 0.0f);
    valid.assign(n, 0);
    phase.assign(n, 0.0f);
    modulation.assign(n, 0.0f);
    // Sets from the coarsest (the cell's period) to the finest.
    std::vector<std::pair<double, const std::vector<std::size_t>*>> order;
    order.emplace_back(coarse->first, &coarse->second);
    for (auto it = sets.rbegin(); it != sets.rend(); ++it)
    {
      if (it->first < coarse->first)
      {
        order.emplace_back(it->first, &it->second);
      }
    }
    // The shifts' sines and cosines, once, not at every pixel.
    std::vector<double> shiftSin(d.Images.size()), shiftCos(d.Images.size());
    for (std::size_t i = 0; i < d.Images.size(); ++i)
    {
      shiftSin[i] = std::sin(d.Images[i].Shift);
      shiftCos[i] = std::cos(d.Images[i].Shift);
    }
    bool lacksInverse = false;
    for (const auto& b : bits)
    {
      lacksInverse = lacksInverse || b.second.second < 0;
    }
    for (std::size_t k = 0; k < n; ++k)
    {
      bool ok = true;
      unsigned gray = 0;
      // A bit without its inverse is compared with the fringes' mean (the
      // thesis's 3 Gray patterns have none): half-way between lit and dark.
      double middle = 0.0;
      if (lacksInverse)
      {
        for (std::size_t i : coarse->second)
        {
          middle += images[i][k];
        }
        middle /= static_cast<double>(coarse->second.size());
      }
      for (const auto& b : bits)
      {
        const float a = images[static_cast<std::size_t>(b.second.first)][k];
        const float c = b.second.second >= 0 ? images[static_cast<std::size_t>(b.second.second)][k]
                                             : static_cast<float>(middle);
        gray = (gray << 1) | (a > c ? 1u : 0u);
        ok = ok && std::abs(a - c) >= o.MinimumGrayContrast;
      }
      unsigned index = gray;
      for (unsigned shifted = gray >> 1; shifted; shifted >>= 1)
      {
        index ^= shifted;
      }
      double c = 0.0, lowest = 1e30, finest = 0.0;
      for (std::size_t s = 0; s < order.size(); ++s)
      {
        double sine = 0.0, cosine = 0.0;
        for (std::size_t i : *order[s].second)
        {
          const double v = images[i][k];
          sine += v * shiftSin[i];
          cosine += v * shiftCos[i];
        }
        const double count = static_cast<double>(order[s].second->size());
        double phi = std::atan2(-sine, cosine);
        phi = phi < 0 ? phi + TwoPi : phi;
        lowest = std::min(lowest, 2.0 / count * std::sqrt(sine * sine + cosine * cosine));
        const double period = order[s].first;
        const double within = phi / TwoPi * period;
        if (s == 0)
        {
          // The fringe order that puts the pixel nearest the middle of its
          // Gray cell; the fringes wrap at the cell edges (the shifts hold
          // any offset), so that is the cell itself, and a tie (a phase of
          // exactly 0 at the cell's start) stays in it.
          c = std::ceil((index * cell + 0.5 * cell - within) / period - 0.5) * period + within;
        }
        else
        {
          c = std::round((c - within) / period) * period + within;
        }
        finest = phi;
      }
      ok = ok && lowest >= o.MinimumModulation && c >= 0 && c < d.ProjectorSize[axis];
      coordinate[k] = static_cast<float>(c);
      valid[k] = ok ? 1 : 0;
      phase[k] = static_cast<float>(finest);
      modulation[k] = static_cast<float>(lowest);
    }
  }
  // Texture: the white image, else the first fringe set's mean.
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
  for (std::size_t k = 0; k < n && !first.empty(); ++k)
  {
    double sum = 0.0;
    for (std::size_t i : first)
    {
      sum += images[i][k];
    }
    out.Texture[k] = static_cast<float>(sum / first.size());
  }
  return out;
}
bool TriangulatePixel(const TriangulationGeometry& g, double u, double v, double projector, double point[3])
{
  // Camera ray X = lambda d; the projector's plane: X_p[axis] = a X_p[z].
  const double d[3] = { (u - g.CameraC[0]) / g.CameraF[0], (v - g.CameraC[1]) / g.CameraF[1], 1.0 };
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
