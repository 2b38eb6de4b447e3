#include "FaceShape.h"

#include "ParametricHead.h"

#include "ArticulateSmoothstep.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace articulate
{
namespace
{
// Where the warp's local stretches act on the canonical head (mm; see
// ParametricHead.cxx: the mouth line, eyes at x = +-32, y = 28).
constexpr double MouthLineY = ParametricHead::MouthLine;
constexpr double MouthBandHalfHeight = 20.0; // the mouth stretch fades over this
constexpr double MouthBandHalfWidth = 40.0;
constexpr double JawTop = MouthLineY + 8.0; // the jaw stretch starts here
constexpr double JawRamp = 25.0;            // and is whole this far below
constexpr double EyeX = 32.0, EyeY = 28.0;
constexpr double EyeReachX = 20.0, EyeReachY = 18.0;
constexpr double EyeMidlineWidth = 8.0; // the shift turns over smoothly at the midline
constexpr double CutOff = 2.5;          // standard deviations of a drawn parameter
constexpr double JacobianStep = 1e-3;   // mm
// The person's detail: how many bumps, where and how wide (mm).
constexpr int DetailCount = 24;
constexpr double DetailXReach = 60.0, DetailYLow = -110.0, DetailYHigh = 70.0;
constexpr double DetailNarrowest = 8.0, DetailWidest = 20.0;
constexpr double DrawnDetailAmplitude = 1.0;

struct Parameter
{
  const char* Key;
  double FaceShape::*Member;
  double Default, Spread, Low, High; // spread of adult faces; the valid range
};

// The valid ranges keep the warp one-to-one (its Jacobian positive).
const Parameter Parameters[] = {
  { "face_width", &FaceShape::FaceWidth, 1.0, 0.05, 0.7, 1.3 },
  { "face_height", &FaceShape::FaceHeight, 1.0, 0.04, 0.7, 1.3 },
  { "face_depth", &FaceShape::FaceDepth, 1.0, 0.05, 0.7, 1.3 },
  { "jaw_length", &FaceShape::JawLength, 1.0, 0.07, 0.7, 1.4 },
  { "mouth_width", &FaceShape::MouthWidth, 1.0, 0.08, 0.7, 1.4 },
  { "eye_spacing", &FaceShape::EyeSpacing, 0.0, 2.0, -8.0, 8.0 },
  { "nose_size", &FaceShape::NoseSize, 1.0, 0.2, 0.0, 2.0 },
  { "lip_fullness", &FaceShape::LipFullness, 1.0, 0.2, 0.0, 2.0 },
  { "chin_prominence", &FaceShape::ChinProminence, 1.0, 0.25, 0.0, 2.0 },
  { "cheek_fullness", &FaceShape::CheekFullness, 1.0, 0.25, 0.0, 2.0 },
  { "brow_ridge", &FaceShape::BrowRidge, 1.0, 0.25, 0.0, 2.0 },
  { "nose_width", &FaceShape::NoseWidth, 1.0, 0.12, 0.5, 1.5 },
  { "lip_height", &FaceShape::LipHeight, 1.0, 0.12, 0.5, 1.5 },
  { "chin_width", &FaceShape::ChinWidth, 1.0, 0.15, 0.5, 1.5 },
};
} // namespace

bool FaceShape::IsDefault() const
{
  for (const auto& p : Parameters)
  {
    if (this->*p.Member != p.Default)
    {
      return false;
    }
  }
  return this->DetailAmplitude == 0.0;
}

std::vector<FaceShape::Bump> FaceShape::DetailBumps() const
{
  std::vector<Bump> bumps;
  if (this->DetailAmplitude == 0.0)
  {
    return bumps;
  }
  std::mt19937 random(this->DetailSeed * 2654435761u + 17u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal;
  for (int k = 0; k < DetailCount; ++k)
  {
    Bump b;
    b.X = DetailXReach * (2 * uniform(random) - 1);
    b.Y = DetailYLow + (DetailYHigh - DetailYLow) * uniform(random);
    b.Width = DetailNarrowest + (DetailWidest - DetailNarrowest) * uniform(random);
    b.Height = this->DetailAmplitude * normal(random);
    bumps.push_back(b);
  }
  return bumps;
}

std::array<double, 3> FaceShape::Warp(const std::array<double, 3>& c) const
{
  double x = c[0], y = c[1];
  const double z = c[2];
  if (this->EyeSpacing != 0.0)
  {
    const double u = (std::abs(c[0]) - EyeX) / EyeReachX, v = (c[1] - EyeY) / EyeReachY;
    x += this->EyeSpacing * std::tanh(c[0] / EyeMidlineWidth) * std::exp(-u * u - v * v);
  }
  if (this->MouthWidth != 1.0)
  {
    const double v = (c[1] - MouthLineY) / MouthBandHalfHeight, u = c[0] / MouthBandHalfWidth;
    x += (this->MouthWidth - 1.0) * c[0] * std::exp(-v * v - u * u * u * u);
  }
  if (this->JawLength != 1.0)
  {
    y += (this->JawLength - 1.0) * (c[1] - JawTop) * Smoothstep((JawTop - c[1]) / JawRamp);
  }
  return { x * this->FaceWidth, y * this->FaceHeight, z * this->FaceDepth };
}

std::array<double, 3> FaceShape::Carry(const std::array<double, 3>& rest, const std::array<double, 3>& moved) const
{
  std::array<double, 3> out = this->Warp(rest);
  // The Jacobian by central differences: the warp is smooth on this scale.
  for (int axis = 0; axis < 3; ++axis)
  {
    const double along = moved[axis] - rest[axis];
    if (along == 0.0)
    {
      continue;
    }
    std::array<double, 3> plus = rest, minus = rest;
    plus[axis] += JacobianStep;
    minus[axis] -= JacobianStep;
    const auto a = this->Warp(plus), b = this->Warp(minus);
    for (int k = 0; k < 3; ++k)
    {
      out[k] += (a[k] - b[k]) / (2 * JacobianStep) * along;
    }
  }
  return out;
}

std::string FaceShape::ToJSON() const
{
  nlohmann::ordered_json j;
  j["format"] = "articulate-face-shape";
  j["version"] = 1;
  for (const auto& p : Parameters)
  {
    j[p.Key] = this->*p.Member;
  }
  j["detail_seed"] = this->DetailSeed;
  j["detail_amplitude"] = this->DetailAmplitude;
  return j.dump(2) + "\n";
}

FaceShape DrawFaceShape(unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  FaceShape shape;
  for (const auto& p : Parameters)
  {
    const double d = std::max(-CutOff, std::min(CutOff, normal(random)));
    shape.*p.Member = p.Default + p.Spread * d;
  }
  shape.DetailSeed = seed;
  shape.DetailAmplitude = DrawnDetailAmplitude;
  return shape;
}

FaceShape FaceShapeFromJSON(const std::string& text, const std::string& where)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(text);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(where + ": invalid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object())
  {
    throw std::runtime_error(where + ": not a JSON object of face shape parameters");
  }
  FaceShape shape;
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    if (it.key() == "format" || it.key() == "version")
    {
      continue;
    }
    if (it.key() == "detail_seed" || it.key() == "detail_amplitude")
    {
      const bool seed = it.key() == "detail_seed";
      if (!it.value().is_number() || (seed && !it.value().is_number_unsigned()) || it.value().get<double>() < 0 ||
        it.value().get<double>() > (seed ? 4294967295.0 : 10.0))
      {
        throw std::runtime_error(where + ": " + it.key() + " is not " +
          (seed ? "a seed (a whole number >= 0)" : "a height in mm from 0 to 10"));
      }
      if (seed)
      {
        shape.DetailSeed = it.value().get<unsigned>();
      }
      else
      {
        shape.DetailAmplitude = it.value().get<double>();
      }
      continue;
    }
    const Parameter* found = nullptr;
    for (const auto& p : Parameters)
    {
      found = it.key() == p.Key ? &p : found;
    }
    if (!found)
    {
      std::string keys;
      for (const auto& p : Parameters)
      {
        keys += (keys.empty() ? "" : ", ") + std::string(p.Key);
      }
      throw std::runtime_error(where + ": unknown face shape parameter '" + it.key() + "' (" + keys + ")");
    }
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
    {
      throw std::runtime_error(where + ": " + it.key() + " is not a number");
    }
    const double v = it.value().get<double>();
    if (v < found->Low || v > found->High)
    {
      throw std::runtime_error(where + ": " + it.key() + " = " + std::to_string(v) + " is outside " +
        std::to_string(found->Low) + " .. " + std::to_string(found->High));
    }
    shape.*found->Member = v;
  }
  return shape;
}
} // namespace articulate
