#include "BlendshapeCurves.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace blendshapes
{
namespace
{
// Where the landmarks are looked for (mm).
constexpr double ColumnHalfWidth = 2.0;        // the two lips of a pair: this close sideways
constexpr double LipPairMaximumDistance = 12.0; // and this close up and down, and in depth, on average
constexpr double MiddleOpeningShare = 0.9;     // the lips' middles: of the pairs opening this share of the most, the closest
constexpr double CornerLineHalfHeight = 3.0;   // the corners: this close to where the lips meet
constexpr double CornerMinimumOffset = 5.0;    // and at least this far sideways from the middle
constexpr double CornerLineWidening = 3.0;     // a side without a vertex there: its corner within 3 times the band
constexpr double CornerMirrorTolerance = 0.5;  // and within half the other corner's distance of its mirror image
constexpr int LipAttempts = 16;                // pairs tried for the lips before giving up
constexpr double MidlineHalfWidth = 4.0;       // the chin: this close to the lower lip's column
constexpr double ChinMinimumDepth = 15.0;      // and this far below it
constexpr double ChinMaximumDepth = 45.0;
// The share of frames below the displacement that scales a curve to 1.
constexpr double RangePercentile = 0.95;

struct Frame
{
  Eigen::Vector3d Up, Forward, Lateral;
};

Frame AxesOf(Axes axes)
{
  Frame f;
  f.Lateral = Eigen::Vector3d::UnitX(); // the actor's left in both
  const double sign = axes == Axes::Camera ? -1.0 : 1.0;
  f.Up = sign * Eigen::Vector3d::UnitY();
  f.Forward = sign * Eigen::Vector3d::UnitZ();
  return f;
}

Eigen::Vector3d Point(const Eigen::VectorXd& frame, Eigen::Index v)
{
  return frame.segment<3>(3 * v);
}

double StandardDeviation(const std::vector<double>& values)
{
  double mean = 0.0;
  for (double v : values)
  {
    mean += v / static_cast<double>(values.size());
  }
  double sum = 0.0;
  for (double v : values)
  {
    sum += (v - mean) * (v - mean);
  }
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(values.size(), 1)));
}

/// The component of each vertex along `axis`, frame by frame.
std::vector<double> Along(const std::vector<Eigen::VectorXd>& frames, Eigen::Index v, const Eigen::Vector3d& axis)
{
  std::vector<double> values;
  values.reserve(frames.size());
  for (const Eigen::VectorXd& f : frames)
  {
    values.push_back(axis.dot(Point(f, v)));
  }
  return values;
}

/// The curve's scale: the displacement (positive part) that RangePercentile of the frames stay below.
double Scale(std::vector<double> values)
{
  for (double& v : values)
  {
    v = std::max(v, 0.0);
  }
  std::sort(values.begin(), values.end());
  const double s = values.empty() ? 0.0 : values[static_cast<std::size_t>(RangePercentile * (values.size() - 1))];
  return s > 1e-9 ? s : 1.0;
}
} // namespace

// The lips' middles and the mouth's corners for the pairs' openings as they
// stand: of the pairs that open nearly the most, the closest (the lips'
// inner edges); the corners -1 where none is found.
Landmarks FindMouth(const std::vector<Eigen::VectorXd>& frames, const Frame& f, const Eigen::VectorXd& opening,
  const std::vector<Eigen::Index>& above, const Eigen::VectorXd& lateral, const Eigen::VectorXd& height)
{
  const Eigen::Index n = opening.size();
  const double widest = opening.maxCoeff();
  Landmarks l;
  double closest = 1e300;
  for (Eigen::Index v = 0; v < n; ++v)
  {
    const Eigen::Index a = above[static_cast<std::size_t>(v)];
    if (opening(v) >= MiddleOpeningShare * widest && height(a) - height(v) < closest)
    {
      closest = height(a) - height(v);
      l.LowerLip = v;
      l.UpperLip = a;
    }
  }
  const Eigen::Index lower = l.LowerLip;
  // How far a vertex moves sideways over the frames (sum of squares).
  auto sideways = [&](Eigen::Index v) {
    double moved = 0.0;
    for (const Eigen::VectorXd& frame : frames)
    {
      moved += std::pow(f.Lateral.dot(Point(frame, v)) - lateral(v), 2);
    }
    return moved;
  };
  // The corners: on the line where the lips meet, the vertices that move
  // most sideways (spreading and rounding move the corners most).
  double leftBest = 0.0, rightBest = 0.0;
  const double line = 0.5 * (height(l.UpperLip) + height(lower));
  for (Eigen::Index v = 0; v < n; ++v)
  {
    const double side = lateral(v) - lateral(lower);
    if (std::abs(height(v) - line) > CornerLineHalfHeight || std::abs(side) < CornerMinimumOffset)
    {
      continue;
    }
    const double moved = sideways(v);
    if (side > 0 && moved > leftBest)
    {
      leftBest = moved;
      l.LeftCorner = v;
    }
    if (side < 0 && moved > rightBest)
    {
      rightBest = moved;
      l.RightCorner = v;
    }
  }
  if ((l.LeftCorner < 0) != (l.RightCorner < 0))
  {
    // A coarse or partial grid with no vertex that close to the line on one
    // side: there, within a band CornerLineWidening times as high and about
    // as far from the middle as the other corner (a face is nearly
    // symmetric), the vertex that moves most sideways.
    const Eigen::Index found = l.LeftCorner >= 0 ? l.LeftCorner : l.RightCorner;
    const double mirrored = -(lateral(found) - lateral(lower));
    double best = 0.0;
    Eigen::Index& missing = l.LeftCorner >= 0 ? l.RightCorner : l.LeftCorner;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      const double side = lateral(v) - lateral(lower);
      if (side * mirrored <= 0 || std::abs(side) < CornerMinimumOffset || std::abs(side / mirrored - 1.0) > CornerMirrorTolerance ||
        std::abs(height(v) - line) > CornerLineWidening * CornerLineHalfHeight)
      {
        continue;
      }
      const double moved = sideways(v);
      if (moved > best)
      {
        best = moved;
        missing = v;
      }
    }
  }
  return l;
}

Landmarks FindLandmarks(const std::vector<Eigen::VectorXd>& frames, Axes axes)
{
  if (frames.size() < 3)
  {
    throw std::runtime_error("the mouth's landmarks are found from its motion: at least 3 frames, " +
      std::to_string(frames.size()) + " given");
  }
  const Frame f = AxesOf(axes);
  const Eigen::Index n = frames.front().size() / 3;
  const Eigen::Index count = static_cast<Eigen::Index>(frames.size());
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(3 * n);
  Eigen::MatrixXd up(count, n); // each vertex's height, frame by frame
  for (Eigen::Index i = 0; i < count; ++i)
  {
    mean += frames[i] / static_cast<double>(count);
    for (Eigen::Index v = 0; v < n; ++v)
    {
      up(i, v) = f.Up.dot(Point(frames[i], v));
    }
  }
  up.rowwise() -= up.colwise().mean();
  Eigen::VectorXd lateral(n), height(n), depth(n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    lateral(v) = f.Lateral.dot(Point(mean, v));
    height(v) = f.Up.dot(Point(mean, v));
    depth(v) = f.Forward.dot(Point(mean, v));
  }
  // The lips are where two vertices close together open apart the most:
  // for each vertex, the vertex just above it (same column, within a lip's
  // height) whose height differs from its own the most over the frames.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v)
  {
    order[static_cast<std::size_t>(v)] = v;
  }
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return lateral(a) < lateral(b); });
  Eigen::VectorXd opening = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Index> above(static_cast<std::size_t>(n), -1);
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const Eigen::Index b = order[i];
    auto consider = [&](Eigen::Index a) {
      const double rise = height(a) - height(b);
      if (rise <= 0.0 || rise > LipPairMaximumDistance || std::abs(depth(a) - depth(b)) > LipPairMaximumDistance)
      {
        return;
      }
      const double s = (up.col(a) - up.col(b)).norm();
      if (s > opening(b))
      {
        opening(b) = s;
        above[static_cast<std::size_t>(b)] = a;
      }
    };
    for (std::size_t j = i; j-- > 0 && lateral(b) - lateral(order[j]) < ColumnHalfWidth;)
    {
      consider(order[j]);
    }
    for (std::size_t j = i + 1; j < order.size() && lateral(order[j]) - lateral(b) < ColumnHalfWidth; ++j)
    {
      consider(order[j]);
    }
  }
  if (!(opening.maxCoeff() > 1e-6 * std::sqrt(static_cast<double>(count))))
  {
    throw std::runtime_error("nothing opens: no mouth to measure (give the landmarks)");
  }
  // A pair at the face's edge, whose registration is extrapolated, may open
  // as much as the lips. The lips have corners on both sides on their line
  // and, first, a chin below them; a pair without is left out with the
  // vertices around it, and the next widest is tried. A grid cut off below
  // the lips has no chin: then the corners alone decide.
  // The chin below a lower lip: in its column, ChinMinimumDepth to
  // ChinMaximumDepth below, the vertex that moves up and down most; -1: none
  // (or none moves).
  auto chinBelow = [&](Eigen::Index lower) {
    Eigen::Index chin = -1;
    double chinBest = 0.0;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      const double below = height(lower) - height(v);
      if (std::abs(lateral(v) - lateral(lower)) < MidlineHalfWidth && below >= ChinMinimumDepth && below <= ChinMaximumDepth)
      {
        const double s = up.col(v).norm();
        if (s > chinBest)
        {
          chinBest = s;
          chin = v;
        }
      }
    }
    return chin;
  };
  Landmarks l;
  bool found = false;
  for (const bool chinRequired : { true, false })
  {
    Eigen::VectorXd remaining = opening;
    for (int attempt = 0; attempt < LipAttempts && remaining.maxCoeff() > 0 && !found; ++attempt)
    {
      l = FindMouth(frames, f, remaining, above, lateral, height);
      found = l.LeftCorner >= 0 && l.RightCorner >= 0 && (!chinRequired || chinBelow(l.LowerLip) >= 0);
      for (Eigen::Index v = 0; v < n && !found; ++v)
      {
        if (std::abs(lateral(v) - lateral(l.LowerLip)) < CornerMinimumOffset &&
          std::abs(height(v) - height(l.LowerLip)) < LipPairMaximumDistance)
        {
          remaining(v) = 0.0;
        }
      }
    }
    if (found)
    {
      break;
    }
  }
  if (!found)
  {
    throw std::runtime_error("the mouth's corners cannot be told from the motion (a partial face? give the landmarks)");
  }
  l.Chin = chinBelow(l.LowerLip);
  if (l.Chin < 0)
  {
    // A face cut off below the lips (a registered grid often is): the jaw
    // is measured at the lower lip, which it carries.
    l.Chin = l.LowerLip;
  }
  return l;
}

const std::vector<std::string>& CurveNames()
{
  static const std::vector<std::string> names{ "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft",
    "EyeLookUpLeft", "EyeSquintLeft", "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight",
    "EyeLookOutRight", "EyeLookUpRight", "EyeSquintRight", "EyeWideRight", "JawForward", "JawRight", "JawLeft",
    "JawOpen", "MouthClose", "MouthFunnel", "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft",
    "MouthSmileRight", "MouthFrownLeft", "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight",
    "MouthStretchLeft", "MouthStretchRight", "MouthRollLower", "MouthRollUpper", "MouthShrugLower",
    "MouthShrugUpper", "MouthPressLeft", "MouthPressRight", "MouthLowerDownLeft", "MouthLowerDownRight",
    "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft", "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft",
    "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft", "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight",
    "TongueOut", "HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw",
    "RightEyePitch", "RightEyeRoll" };
  return names;
}

Eigen::MatrixXd Curves(const std::vector<Eigen::VectorXd>& frames, const Landmarks& l, Axes axes, std::size_t rest)
{
  const std::vector<std::string>& names = CurveNames();
  std::map<std::string, Eigen::Index> column;
  for (std::size_t c = 0; c < names.size(); ++c)
  {
    column[names[c]] = static_cast<Eigen::Index>(c);
  }
  Eigen::MatrixXd curves = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frames.size()), static_cast<Eigen::Index>(names.size()));
  if (frames.empty())
  {
    return curves;
  }
  if (rest >= frames.size())
  {
    throw std::runtime_error("the rest frame " + std::to_string(rest) + " is not one of the " +
      std::to_string(frames.size()) + " frames");
  }
  const Frame f = AxesOf(axes);
  // The measures, each a displacement from the rest frame (mm).
  enum Measure
  {
    ChinDown, LowerLipOwnDown, UpperLipUp, Aperture, Narrowing, Forward, LeftUp, RightUp, LeftOut, RightOut,
    CentreLeft, LowerBack, UpperBack, Count
  };
  auto measure = [&](const Eigen::VectorXd& s) {
    std::array<double, Count> m{};
    const Eigen::Vector3d upper = Point(s, l.UpperLip), lower = Point(s, l.LowerLip), chin = Point(s, l.Chin);
    const Eigen::Vector3d left = Point(s, l.LeftCorner), right = Point(s, l.RightCorner);
    m[ChinDown] = -f.Up.dot(chin);
    m[LowerLipOwnDown] = -f.Up.dot(lower) - m[ChinDown];
    m[UpperLipUp] = f.Up.dot(upper);
    m[Aperture] = f.Up.dot(upper - lower);
    m[Narrowing] = -(left - right).norm();
    m[Forward] = f.Forward.dot(0.5 * (upper + lower));
    m[LeftUp] = f.Up.dot(left);
    m[RightUp] = f.Up.dot(right);
    m[LeftOut] = f.Lateral.dot(left);
    m[RightOut] = -f.Lateral.dot(right);
    m[CentreLeft] = f.Lateral.dot(0.5 * (left + right));
    m[LowerBack] = -f.Forward.dot(lower);
    m[UpperBack] = -f.Forward.dot(upper);
    return m;
  };
  const std::array<double, Count> at = measure(frames[rest]);
  std::vector<std::array<double, Count>> d(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    d[i] = measure(frames[i]);
    for (int k = 0; k < Count; ++k)
    {
      d[i][k] -= at[k];
    }
  }
  // n(k, sign): the displacement in one direction, scaled by its range.
  std::array<double, Count> up{}, down{};
  for (int k = 0; k < Count; ++k)
  {
    std::vector<double> positive, negative;
    for (const auto& row : d)
    {
      positive.push_back(row[k]);
      negative.push_back(-row[k]);
    }
    up[k] = Scale(positive);
    down[k] = Scale(negative);
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    auto n = [&](int k, double sign = 1.0) {
      return std::clamp(sign * d[i][k] / (sign > 0 ? up[k] : down[k]), 0.0, 1.0);
    };
    auto set = [&](const char* name, double value) {
      curves(static_cast<Eigen::Index>(i), column.at(name)) = std::clamp(value, 0.0, 1.0);
    };
    const double jaw = n(ChinDown), opening = n(Aperture), rounding = 0.5 * (n(Narrowing) + n(Forward));
    set("JawOpen", jaw);
    set("MouthLowerDownLeft", n(LowerLipOwnDown));
    set("MouthLowerDownRight", n(LowerLipOwnDown));
    set("MouthUpperUpLeft", n(UpperLipUp));
    set("MouthUpperUpRight", n(UpperLipUp));
    set("MouthClose", jaw - opening);
    set("MouthPressLeft", n(Aperture, -1.0));
    set("MouthPressRight", n(Aperture, -1.0));
    set("MouthPucker", rounding * (1.0 - opening));
    set("MouthFunnel", rounding * opening);
    set("MouthStretchLeft", n(LeftOut));
    set("MouthStretchRight", n(RightOut));
    set("MouthSmileLeft", n(LeftUp));
    set("MouthSmileRight", n(RightUp));
    set("MouthFrownLeft", n(LeftUp, -1.0));
    set("MouthFrownRight", n(RightUp, -1.0));
    set("MouthLeft", n(CentreLeft));
    set("MouthRight", n(CentreLeft, -1.0));
    set("MouthRollLower", n(LowerBack));
    set("MouthRollUpper", n(UpperBack));
  }
  return curves;
}

std::string ARKitName(const std::string& name)
{
  std::string out = name;
  if (!out.empty())
  {
    out[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(out[0])));
  }
  return out;
}

std::string ToLiveLinkCSV(const std::vector<double>& times, const Eigen::MatrixXd& curves, double fps)
{
  const std::vector<std::string>& names = CurveNames();
  std::string out = "Timecode,BlendShapeCount";
  for (const std::string& name : names)
  {
    out += "," + name;
  }
  out += "\n";
  for (Eigen::Index i = 0; i < curves.rows(); ++i)
  {
    const double t = times[static_cast<std::size_t>(i)];
    const long long whole = static_cast<long long>(std::floor(t));
    const double inSecond = t - whole;
    const long long frame = static_cast<long long>(std::floor(inSecond * fps + 1e-9));
    const double sub = inSecond * fps - frame;
    char timecode[64];
    std::snprintf(timecode, sizeof(timecode), "%02lld:%02lld:%02lld:%02lld.%03d", whole / 3600, whole / 60 % 60,
      whole % 60, frame, static_cast<int>(std::round(std::clamp(sub, 0.0, 0.999) * 1000)));
    out += std::string(timecode) + "," + std::to_string(names.size());
    for (Eigen::Index c = 0; c < curves.cols(); ++c)
    {
      char value[32];
      std::snprintf(value, sizeof(value), ",%.6g", curves(i, c));
      out += value;
    }
    out += "\n";
  }
  return out;
}

std::string ToJSON(const std::vector<double>& times, const Eigen::MatrixXd& curves, double fps)
{
  nlohmann::json document;
  document["format"] = "articulate-blendshapes";
  document["version"] = 1;
  document["fps"] = fps;
  nlohmann::json names = nlohmann::json::array();
  for (const std::string& name : CurveNames())
  {
    names.push_back(ARKitName(name));
  }
  document["names"] = names;
  document["frames"] = nlohmann::json::array();
  for (Eigen::Index i = 0; i < curves.rows(); ++i)
  {
    std::vector<double> weights;
    for (Eigen::Index c = 0; c < curves.cols(); ++c)
    {
      weights.push_back(std::round(curves(i, c) * 1e6) / 1e6);
    }
    document["frames"].push_back({ { "time", times[static_cast<std::size_t>(i)] }, { "weights", weights } });
  }
  return document.dump(1) + "\n";
}
CurveTrack Parse(const std::string& text, const std::string& source, double fps)
{
  const std::vector<std::string>& names = CurveNames();
  CurveTrack track;
  std::vector<std::vector<double>> rows;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{')
  {
    try
    {
      const auto document = nlohmann::json::parse(text);
      track.FramesPerSecond = document.value("fps", fps);
      std::vector<int> column;
      for (const auto& name : document.at("names"))
      {
        const auto found = std::find_if(names.begin(), names.end(),
          [&](const std::string& n) { return ARKitName(n) == name.get<std::string>(); });
        column.push_back(found == names.end() ? -1 : static_cast<int>(found - names.begin()));
      }
      for (const auto& frame : document.at("frames"))
      {
        track.Times.push_back(frame.at("time").get<double>());
        std::vector<double> row(names.size(), 0.0);
        const auto& weights = frame.at("weights");
        for (std::size_t c = 0; c < column.size() && c < weights.size(); ++c)
        {
          if (column[c] >= 0)
          {
            row[column[c]] = weights[c].get<double>();
          }
        }
        rows.push_back(row);
      }
    }
    catch (const nlohmann::json::exception& e)
    {
      throw std::runtime_error(source + ": not a blendshape JSON file: " + e.what());
    }
  }
  else
  {
    if (!(fps > 0.0))
    {
      throw std::runtime_error(source + ": Live Link Face's timecodes need the frame rate");
    }
    track.FramesPerSecond = fps;
    std::istringstream lines(text);
    std::string line;
    std::vector<int> column;
    int number = 0;
    while (std::getline(lines, line))
    {
      ++number;
      if (!line.empty() && line.back() == '\r')
      {
        line.pop_back();
      }
      if (line.empty())
      {
        continue;
      }
      std::vector<std::string> cells;
      std::istringstream fields(line);
      for (std::string cell; std::getline(fields, cell, ',');)
      {
        cells.push_back(cell);
      }
      if (column.empty())
      {
        if (cells.size() < 2 || cells[0] != "Timecode")
        {
          throw std::runtime_error(source + ":" + std::to_string(number) + ": not Live Link Face's header (Timecode,...)");
        }
        for (std::size_t c = 0; c < cells.size(); ++c)
        {
          const auto found = std::find(names.begin(), names.end(), cells[c]);
          column.push_back(found == names.end() ? -1 : static_cast<int>(found - names.begin()));
        }
        continue;
      }
      int h = 0, m = 0, sec = 0, frame = 0, milli = 0;
      if (cells.size() != column.size() ||
        std::sscanf(cells[0].c_str(), "%d:%d:%d:%d.%d", &h, &m, &sec, &frame, &milli) != 5)
      {
        throw std::runtime_error(source + ":" + std::to_string(number) + ": not a row of the header's " +
          std::to_string(column.size()) + " columns with a timecode HH:MM:SS:FF.mmm");
      }
      track.Times.push_back(h * 3600.0 + m * 60.0 + sec + (frame + milli / 1000.0) / fps);
      std::vector<double> row(names.size(), 0.0);
      for (std::size_t c = 1; c < cells.size(); ++c)
      {
        if (column[c] >= 0)
        {
          char* end = nullptr;
          row[column[c]] = std::strtod(cells[c].c_str(), &end);
          if (end == cells[c].c_str())
          {
            throw std::runtime_error(source + ":" + std::to_string(number) + ": " + cells[c] + " is not a number");
          }
        }
      }
      rows.push_back(row);
    }
  }
  track.Curves.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    for (std::size_t c = 0; c < names.size(); ++c)
    {
      track.Curves(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = rows[i][c];
    }
  }
  return track;
}
} // namespace blendshapes
} // namespace articulate
