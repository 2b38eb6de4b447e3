#include "MouthCues.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace cues
{
namespace
{
const std::map<std::string, char>& ShapeTable()
{
  static const std::map<std::string, char> table = [] {
    std::map<std::string, char> t;
    const std::pair<char, const char*> groups[] = { { 'A', "P B M" },
      { 'B', "K G NG S Z T D N TH DH SH ZH CH JH HH Y IY IH" }, { 'C', "EH AE AH EY AY" }, { 'D', "AA AW" },
      { 'E', "AO ER R OY UH" }, { 'F', "UW OW W" }, { 'G', "F V" }, { 'H', "L" } };
    for (const auto& group : groups)
    {
      std::istringstream names(group.second);
      for (std::string name; names >> name;)
      {
        t[name] = group.first;
      }
    }
    return t;
  }();
  return table;
}

/// Rhubarb's precision: centiseconds.
std::string Centiseconds(double seconds)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", std::round(seconds * 100.0) / 100.0);
  return text;
}

bool ValidShape(char shape)
{
  return (shape >= 'A' && shape <= 'H') || shape == 'X';
}
} // namespace

char ShapeOf(const std::string& phoneme)
{
  std::string name;
  for (char c : phoneme)
  {
    if (std::isalpha(static_cast<unsigned char>(c)))
    {
      name.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    }
  }
  const auto found = ShapeTable().find(name);
  return found == ShapeTable().end() ? 'X' : found->second;
}

std::vector<MouthCue> CuesOf(const std::vector<PhonemeSegment>& segments, double duration, double shortest)
{
  if (duration <= 0.0)
  {
    for (const PhonemeSegment& s : segments)
    {
      duration = std::max(duration, s.End);
    }
  }
  std::vector<MouthCue> cues;
  auto append = [&cues](double start, double end, char shape) {
    if (end <= start)
    {
      return;
    }
    if (!cues.empty() && cues.back().Shape == shape)
    {
      cues.back().End = end;
    }
    else
    {
      cues.push_back({ start, end, shape });
    }
  };
  double at = 0.0;
  for (const PhonemeSegment& s : segments)
  {
    const double start = std::clamp(s.Start, 0.0, duration);
    const double end = std::clamp(s.End, 0.0, duration);
    append(at, start, 'X'); // a gap is rest
    append(std::max(at, start), end, ShapeOf(s.Label));
    at = std::max(at, end);
  }
  append(at, duration, 'X');
  if (shortest > 0.0)
  {
    std::vector<MouthCue> merged;
    for (const MouthCue& cue : cues)
    {
      if (!merged.empty() && (cue.End - cue.Start < shortest || merged.back().Shape == cue.Shape))
      {
        merged.back().End = cue.End;
      }
      else
      {
        merged.push_back(cue);
      }
    }
    cues = merged;
  }
  return cues;
}

std::string ToTSV(const std::vector<MouthCue>& cues)
{
  std::string out;
  for (const MouthCue& cue : cues)
  {
    out += Centiseconds(cue.Start) + "\t" + cue.Shape + "\n";
  }
  if (!cues.empty())
  {
    out += Centiseconds(cues.back().End) + "\tX\n";
  }
  return out;
}

std::string ToJSON(const std::vector<MouthCue>& cues, const std::string& soundFile, double duration)
{
  // Written by hand, not by nlohmann::json: Rhubarb's layout has the times
  // as fixed two-decimal numbers and this key order.
  std::string out = "{\n  \"metadata\": {\n    \"soundFile\": " + nlohmann::json(soundFile).dump() +
    ",\n    \"duration\": " + Centiseconds(duration) + "\n  },\n  \"mouthCues\": [\n";
  for (std::size_t i = 0; i < cues.size(); ++i)
  {
    out += "    { \"start\": " + Centiseconds(cues[i].Start) + ", \"end\": " + Centiseconds(cues[i].End) +
      ", \"value\": \"" + cues[i].Shape + "\" }" + (i + 1 < cues.size() ? "," : "") + "\n";
  }
  out += "  ]\n}\n";
  return out;
}

std::vector<MouthCue> Parse(const std::string& text, const std::string& source)
{
  std::vector<MouthCue> cues;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{')
  {
    try
    {
      const auto document = nlohmann::json::parse(text);
      for (const auto& entry : document.at("mouthCues"))
      {
        const std::string value = entry.at("value");
        if (value.size() != 1 || !ValidShape(value[0]))
        {
          throw std::runtime_error("mouth shape '" + value + "' is not one of A-H, X");
        }
        cues.push_back({ entry.at("start").get<double>(), entry.at("end").get<double>(), value[0] });
      }
    }
    catch (const nlohmann::json::exception& e)
    {
      throw std::runtime_error(source + ": not a mouth-cue JSON file: " + e.what());
    }
    catch (const std::runtime_error& e)
    {
      throw std::runtime_error(source + ": " + e.what());
    }
  }
  else
  {
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    while (std::getline(lines, line))
    {
      ++number;
      if (!line.empty() && line.back() == '\r')
      {
        line.pop_back();
      }
      if (line.find_first_not_of(" \t") == std::string::npos)
      {
        continue;
      }
      std::istringstream fields(line);
      double start = 0.0;
      std::string shape;
      if (!(fields >> start >> shape) || shape.size() != 1 || !ValidShape(shape[0]) || !std::isfinite(start))
      {
        throw std::runtime_error(source + ":" + std::to_string(number) + ": not `start<TAB>shape` (A-H, X)");
      }
      if (!cues.empty())
      {
        if (start < cues.back().Start)
        {
          throw std::runtime_error(source + ":" + std::to_string(number) + ": the cues' times decrease");
        }
        cues.back().End = start;
      }
      cues.push_back({ start, start, shape[0] });
    }
    // The last line only closes the cue before it.
    if (!cues.empty())
    {
      cues.pop_back();
    }
  }
  for (std::size_t i = 0; i < cues.size(); ++i)
  {
    if (cues[i].End < cues[i].Start || (i > 0 && cues[i].Start < cues[i - 1].End - 1e-9))
    {
      throw std::runtime_error(source + ": cue " + std::to_string(i + 1) + " overlaps or ends before it starts");
    }
  }
  return cues;
}
} // namespace cues
} // namespace articulate
