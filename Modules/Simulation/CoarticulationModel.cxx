#include "CoarticulationModel.h"

#include "ArticulateArrayNames.h"
#include "ArticulateTSV.h"
#include "vtkPhonemeInventory.h"

#include "ArticulateDataArticulationTargets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace
{
const char* const ParameterNames[NumberOfArticulatoryParameters] = { "jaw_open", "lip_open",
  "lip_spread", "lip_round", "upper_lip_raise", "lower_lip_tuck", "lip_press", "tongue_tip" };

// The dominance of a phoneme's dominant parameters (Data/articulation_targets.tsv):
// 20 times stronger, 3 times steeper.
constexpr double DominantGain = 20.0;
constexpr double DominantSharpness = 3.0;

const std::map<std::string, ArticulationTarget>& Table()
{
  static std::map<std::string, ArticulationTarget> table;
  static std::once_flag once;
  std::call_once(once, [] {
    const auto tsv = ParseTSV(reinterpret_cast<const char*>(ArticulateDataArticulationTargets),
      "Data/articulation_targets.tsv");
    for (std::size_t r = 0; r < tsv.Rows.size(); ++r)
    {
      ArticulationTarget t;
      const double alpha = std::stod(tsv.Get(r, "alpha"));
      const double before = std::stod(tsv.Get(r, "theta_before"));
      const double after = std::stod(tsv.Get(r, "theta_after"));
      for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
      {
        t.Target[p] = std::stod(tsv.Get(r, ParameterNames[p]));
        t.Alpha[p] = alpha;
        t.ThetaBefore[p] = before;
        t.ThetaAfter[p] = after;
      }
      std::istringstream dominant(tsv.Get(r, "dominant"));
      std::string name;
      while (std::getline(dominant, name, ','))
      {
        for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
        {
          if (name == ParameterNames[p])
          {
            t.Alpha[p] = alpha * DominantGain;
            t.ThetaBefore[p] = before * DominantSharpness;
            t.ThetaAfter[p] = after * DominantSharpness;
          }
        }
      }
      table[tsv.Get(r, "phoneme")] = t;
    }
  });
  return table;
}
} // namespace

const char* ArticulatoryParameterName(int parameter)
{
  return parameter >= 0 && parameter < NumberOfArticulatoryParameters ? ParameterNames[parameter] : "";
}

const ArticulationTarget& GetArticulationTarget(const std::string& phoneme)
{
  const auto& table = Table();
  auto it = table.find(vtkPhonemeInventory::Normalize(phoneme));
  if (it == table.end())
  {
    throw std::runtime_error("no articulation target for phoneme '" + phoneme + "'");
  }
  return it->second;
}

CoarticulationModel::CoarticulationModel(
  const std::vector<PhonemeSegment>& segments, const UtteranceStyle& style)
{
  this->Rest = GetArticulationTarget(SilenceName).Target;
  std::mt19937 random(style.Seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (const auto& s : segments)
  {
    const auto& t = GetArticulationTarget(s.Label);
    Unit u;
    u.Middle = 0.5 * (s.Start + s.End);
    u.Alpha = t.Alpha;
    u.ThetaBefore = t.ThetaBefore;
    u.ThetaAfter = t.ThetaAfter;
    for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
    {
      double value = this->Rest[p] + style.Strength * (t.Target[p] - this->Rest[p]);
      // A target at rest (a closure) stays exact: noise would open closed lips.
      if (style.Jitter > 0 && t.Target[p] != this->Rest[p])
      {
        value += style.Jitter * gauss(random);
      }
      u.Target[p] = std::min(1.0, std::max(0.0, value));
    }
    this->Units.push_back(u);
  }
  if (this->Units.empty())
  {
    throw std::runtime_error("no phoneme segments to articulate");
  }
}

Articulation CoarticulationModel::Evaluate(double t) const
{
  Articulation sum{}, weight{};
  for (const auto& u : this->Units)
  {
    const double d = t - u.Middle;
    // Beyond half a second no phoneme has a say (exp(-12 * 0.5) < 0.25 %).
    if (std::abs(d) > 0.5)
    {
      continue;
    }
    for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
    {
      const double w =
        u.Alpha[p] * std::exp(-(d < 0 ? u.ThetaBefore[p] : u.ThetaAfter[p]) * std::abs(d));
      sum[p] += w * u.Target[p];
      weight[p] += w;
    }
  }
  Articulation value{};
  for (int p = 0; p < NumberOfArticulatoryParameters; ++p)
  {
    value[p] = weight[p] > 0 ? sum[p] / weight[p] : this->Rest[p];
  }
  return value;
}

std::vector<Articulation> CoarticulationModel::Sample(double start, double rate, int count) const
{
  std::vector<Articulation> out;
  out.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int i = 0; i < count; ++i)
  {
    out.push_back(this->Evaluate(start + i / rate));
  }
  return out;
}
} // namespace articulate
