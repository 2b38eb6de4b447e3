#include "VisemeSubstitution.h"

#include <cstdlib>
#include <stdexcept>

namespace articulate
{
namespace substitution
{
Code ParseCode(const std::string& digits)
{
  if (digits.empty())
  {
    throw std::invalid_argument("an empty viseme code");
  }
  Code code;
  for (const char c : digits)
  {
    if (c < '0' || c > '9')
    {
      throw std::invalid_argument("the viseme code \"" + digits + "\" is not a string of digits");
    }
    code.push_back(c - '0');
  }
  return code;
}

std::string CodeString(const Code& code)
{
  std::string text;
  for (const int digit : code)
  {
    text += std::to_string(digit);
  }
  return text;
}

bool Includes(const Code& target, const Code& candidate)
{
  if (target.size() != candidate.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < target.size(); ++i)
  {
    if (candidate[i] > target[i])
    {
      return false;
    }
  }
  return true;
}

int Cost(const Code& target, const Code& candidate)
{
  if (!Includes(target, candidate))
  {
    return -1;
  }
  int cost = 0;
  for (std::size_t i = 0; i < target.size(); ++i)
  {
    cost += target[i] - candidate[i];
  }
  return cost;
}

int TriphoneCost(const Code& previousTarget, const Code& centralTarget, const Code& nextTarget,
  const Code& previousCandidate, const Code& centralCandidate, const Code& nextCandidate)
{
  const int previous = Cost(previousTarget, previousCandidate);
  const int central = Cost(centralTarget, centralCandidate);
  const int next = Cost(nextTarget, nextCandidate);
  if (previous < 0 || central < 0 || next < 0)
  {
    return -1;
  }
  return previous + 2 * central + next; // the central viseme penalized twice (10.3)
}

int Distance(const Code& a, const Code& b)
{
  if (a.size() != b.size())
  {
    return -1;
  }
  int distance = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    distance += std::abs(a[i] - b[i]);
  }
  return distance;
}

std::vector<Edge> Edges(const std::vector<Code>& codes)
{
  std::vector<Edge> edges;
  for (std::size_t a = 0; a < codes.size(); ++a)
  {
    for (std::size_t b = 0; b < codes.size(); ++b)
    {
      const int cost = a == b ? -1 : Cost(codes[a], codes[b]);
      if (cost > 0)
      {
        edges.push_back({ a, b, cost });
      }
    }
  }
  return edges;
}
} // namespace substitution
} // namespace articulate
