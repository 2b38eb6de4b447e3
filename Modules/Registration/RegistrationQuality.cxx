#include "RegistrationQuality.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <utility>

namespace articulate
{
std::vector<EyeVertex> FindEyeVertices(const std::vector<std::uint8_t>& valid, const std::vector<double>& texture, int width,
  int height, const RegistrationQualityOptions& options)
{
  std::vector<std::pair<double, long long>> upper;
  long long vertex = 0;
  for (std::size_t c = 0; c < valid.size() && c < texture.size(); ++c)
  {
    if (!valid[c])
    {
      continue;
    }
    if (static_cast<int>(c / static_cast<std::size_t>(width)) > height / 2)
    {
      upper.emplace_back(texture[c], vertex);
    }
    ++vertex;
  }
  std::sort(upper.begin(), upper.end());
  const std::size_t count = static_cast<std::size_t>(static_cast<double>(upper.size()) * options.EyeShare + 1e-9);
  std::vector<EyeVertex> eyes;
  for (std::size_t k = 0; k < count; ++k)
  {
    eyes.push_back({ upper[k].second, upper[k].first });
  }
  return eyes;
}

std::string RegistrationProblemOf(double fraction, const std::vector<std::uint8_t>& valid, const std::vector<double>& texture,
  const std::vector<EyeVertex>& eyes, const RegistrationQualityOptions& options)
{
  if (fraction < options.MinimumValidFraction)
  {
    return "only " + std::to_string(static_cast<int>(std::round(100 * fraction))) +
      " % of the reference's vertices found in the frame";
  }
  int seen = 0, covered = 0;
  for (const EyeVertex& eye : eyes)
  {
    const std::size_t v = static_cast<std::size_t>(eye.Vertex);
    if (v < valid.size() && valid[v])
    {
      ++seen;
      covered += texture[v] > eye.Texture + options.ClosedEyeBrightening;
    }
  }
  if (seen > 0 && covered > options.ClosedEyeShare * seen)
  {
    return "the eyes look closed (" + std::to_string(100 * covered / seen) +
      " % of the irises covered): the mapping breaks there (thesis Fig. 8.5)";
  }
  return {};
}

std::string ProblemKind(const std::string& problem)
{
  std::string kind = std::regex_replace(problem, std::regex(R"(^frame [0-9]+: )"), ""); // the alignment names its frame
  kind = std::regex_replace(kind, std::regex(R"(\s*\([^()]*%[^()]*\))"), "");
  return std::regex_replace(kind, std::regex("only [0-9]+ %"), "too few");
}
} // namespace articulate
