#include "ArticulateEyeSchedule.h"

#include "ArticulateAtomicFile.h"
#include "ArticulateTSV.h"
#include "PhonemeSegmentFormats.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace
{
// The blink profile's phases, s (BlinkDuration in all).
constexpr double BlinkClosing = 0.08;
constexpr double BlinkShut = 0.05;
constexpr double BlinkOpening = BlinkDuration - BlinkClosing - BlinkShut;
// Fixations between saccades, s.
constexpr double ShortestFixation = 0.6;
constexpr double LongestFixation = 2.4;
// Main sequence: duration = intercept + slope x amplitude.
constexpr double SaccadeIntercept = 0.025;
constexpr double SaccadeSlope = 0.002;
} // namespace

std::vector<double> DrawBlinks(double duration, double perMinute, unsigned seed)
{
  std::vector<double> blinks;
  if (perMinute <= 0)
  {
    return blinks;
  }
  std::mt19937 random(seed);
  std::exponential_distribution<double> interval(perMinute / 60.0);
  for (double t = interval(random); t < duration; t += BlinkDuration + interval(random))
  {
    blinks.push_back(t);
  }
  return blinks;
}

double EyelidClosureAt(double t, const std::vector<double>& blinks)
{
  double closure = 0.0;
  for (double b : blinks)
  {
    const double d = t - b;
    if (d < 0 || d > BlinkDuration)
    {
      continue;
    }
    closure = std::max(closure,
      d < BlinkClosing                ? d / BlinkClosing
        : d < BlinkClosing + BlinkShut ? 1.0
                                       : 1.0 - (d - BlinkClosing - BlinkShut) / BlinkOpening);
  }
  return closure;
}

GazeKeyframe GazeAt(const std::vector<GazeKeyframe>& keyframes, double t)
{
  GazeKeyframe g;
  g.Time = t;
  if (keyframes.empty())
  {
    return g;
  }
  const auto after = std::upper_bound(
    keyframes.begin(), keyframes.end(), t, [](double time, const GazeKeyframe& k) { return time < k.Time; });
  if (after == keyframes.begin() || after == keyframes.end())
  {
    const GazeKeyframe& held = after == keyframes.begin() ? keyframes.front() : keyframes.back();
    g.X = held.X;
    g.Y = held.Y;
    return g;
  }
  const GazeKeyframe& a = *(after - 1);
  const GazeKeyframe& b = *after;
  const double u = b.Time > a.Time ? (t - a.Time) / (b.Time - a.Time) : 1.0;
  g.X = a.X + u * (b.X - a.X);
  g.Y = a.Y + u * (b.Y - a.Y);
  return g;
}

double SaccadeDuration(double degrees)
{
  return SaccadeIntercept + SaccadeSlope * std::abs(degrees);
}

std::vector<GazeKeyframe> DrawSaccades(double duration, double range, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> fixation(ShortestFixation, LongestFixation);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<GazeKeyframe> keys{ { 0.0, 0.0, 0.0 } };
  bool away = true;
  for (double t = fixation(random); t < duration; t += fixation(random))
  {
    const GazeKeyframe from = keys.back(); // a copy: the push below moves the keys
    GazeKeyframe to;
    to.X = away ? range * unit(random) : 0.0;
    to.Y = away ? 0.5 * range * unit(random) : 0.0;
    away = !away;
    keys.push_back({ t, from.X, from.Y });
    to.Time = t + SaccadeDuration(std::hypot(to.X - from.X, to.Y - from.Y));
    keys.push_back(to);
    t = to.Time;
  }
  return keys;
}
} // namespace articulate

namespace articulate
{
namespace
{
constexpr const char* BlinkKind = "blink";
constexpr const char* GazeKind = "gaze";

double NumberIn(const TSVTable& table, std::size_t r, const std::string& column, const std::string& fileName)
{
  const std::string& cell = table.Get(r, column);
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || !std::isfinite(value))
  {
    throw std::runtime_error(fileName + ":" + std::to_string(table.Lines[r]) + ": " + column + " '" + cell.substr(0, 40) +
      "' is not a number");
  }
  return value;
}
} // namespace

void WriteEyeKeyframes(const EyeKeyframes& eyes, const std::string& fileName)
{
  std::ostringstream text;
  text.precision(17);
  text << "Kind\tTime\tX\tY\n";
  for (double b : eyes.Blinks)
  {
    text << BlinkKind << '\t' << b << "\t\t\n";
  }
  for (const GazeKeyframe& g : eyes.Gaze)
  {
    text << GazeKind << '\t' << g.Time << '\t' << g.X << '\t' << g.Y << '\n';
  }
  WriteFileAtomically(fileName, text.str());
}

EyeKeyframes ReadEyeKeyframes(const std::string& fileName)
{
  const TSVTable table = ParseTSV(DecodeText(ReadFileBytes(fileName), fileName), fileName);
  for (const char* column : { "Kind", "Time", "X", "Y" })
  {
    if (table.Column(column) < 0)
    {
      throw std::runtime_error(fileName + ": no column " + column + " (Kind, Time, X, Y)");
    }
  }
  EyeKeyframes eyes;
  for (std::size_t r = 0; r < table.Rows.size(); ++r)
  {
    const std::string& kind = table.Get(r, "Kind");
    const double time = NumberIn(table, r, "Time", fileName);
    if (kind == BlinkKind)
    {
      eyes.Blinks.push_back(time);
    }
    else if (kind == GazeKind)
    {
      eyes.Gaze.push_back({ time, NumberIn(table, r, "X", fileName), NumberIn(table, r, "Y", fileName) });
    }
    else
    {
      throw std::runtime_error(fileName + ":" + std::to_string(table.Lines[r]) + ": kind '" + kind.substr(0, 40) +
        "' is not blink or gaze");
    }
  }
  std::stable_sort(eyes.Gaze.begin(), eyes.Gaze.end(),
    [](const GazeKeyframe& a, const GazeKeyframe& b) { return a.Time < b.Time; });
  return eyes;
}
} // namespace articulate
