#include "RegistrationQuality.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <utility>

namespace articulate
{
namespace
{
// How a closed-eye problem begins (IsClosedEyesProblem reads it back).
const std::string ClosedEyesProblem = "the eyes look closed";

// The surround's lower quartile: an eye is darker than three quarters of
// its ring, which the edge of a dark region (half its ring as dark) is not.
double LowerQuartile(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const auto quartile = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 4);
  std::nth_element(values.begin(), quartile, values.end());
  return *quartile;
}

// A frame's contrast at an eye vertex: its surround's lower quartile less its texture.
double ContrastAt(const EyeVertex& eye, const std::vector<std::uint8_t>& valid, const std::vector<double>& texture)
{
  std::vector<double> around;
  for (long long s : eye.Surround)
  {
    const std::size_t v = static_cast<std::size_t>(s);
    if (v < valid.size() && valid[v])
    {
      around.push_back(texture[v]);
    }
  }
  return LowerQuartile(around) - texture[static_cast<std::size_t>(eye.Vertex)];
}

// The groups (8-connected) of a width x height map's cells marked in `in`.
std::vector<std::vector<std::size_t>> ConnectedGroups(const std::vector<std::uint8_t>& in, int width, int height)
{
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::uint8_t> seen(in.size(), 0);
  for (std::size_t start = 0; start < in.size(); ++start)
  {
    if (!in[start] || seen[start])
    {
      continue;
    }
    std::vector<std::size_t> group{ start };
    seen[start] = 1;
    for (std::size_t g = 0; g < group.size(); ++g)
    {
      const int x = static_cast<int>(group[g] % static_cast<std::size_t>(width)), y = static_cast<int>(group[g] / static_cast<std::size_t>(width));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= width || yy >= height)
          {
            continue;
          }
          const std::size_t n = static_cast<std::size_t>(yy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(xx);
          if (n < in.size() && in[n] && !seen[n])
          {
            seen[n] = 1;
            group.push_back(n);
          }
        }
    }
    groups.push_back(std::move(group));
  }
  return groups;
}

// Which of the darkest `count` candidates (sorted, darkest first) are dark
// strips rather than eyes: a group of them (8-connected) taller than wide,
// and what touches it later, is no eye, whose opening is wider than tall,
// but e.g. the shadow beside the nose, darker than a ring wider than it (at
// 256 x 256 a strip of 6 x 28 cells held a third of the eye vertices, so a
// closed lid covered 0.64 of them). The next darkest take their places,
// until no group is left out.
std::vector<std::uint8_t> DarkStrips(const std::vector<std::pair<double, EyeVertex>>& candidates, std::size_t count,
  int width, int height, std::size_t cells)
{
  std::vector<std::uint8_t> rejected(candidates.size(), 0);
  std::vector<std::uint8_t> rejectedCell(cells, 0); // a strip's cells, its pieces found later joining it
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<int> chosen(cells, -1); // cell -> candidate index, for the chosen ones
    std::vector<std::uint8_t> grouped(rejectedCell); // the chosen and the rejected cells
    for (std::size_t k = 0, taken = 0; k < candidates.size() && taken < count; ++k)
    {
      if (!rejected[k])
      {
        const std::size_t c = static_cast<std::size_t>(candidates[k].second.Cell);
        chosen[c] = static_cast<int>(k);
        grouped[c] = 1;
        ++taken;
      }
    }
    for (const std::vector<std::size_t>& group : ConnectedGroups(grouped, width, height))
    {
      bool joinsStrip = false;
      int x0 = width, x1 = -1, y0 = height, y1 = -1;
      for (const std::size_t c : group)
      {
        const int x = static_cast<int>(c % static_cast<std::size_t>(width)), y = static_cast<int>(c / static_cast<std::size_t>(width));
        joinsStrip = joinsStrip || rejectedCell[c];
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
      if (joinsStrip || y1 - y0 > x1 - x0)
      {
        for (const std::size_t c : group)
        {
          if (chosen[c] >= 0)
          {
            rejected[static_cast<std::size_t>(chosen[c])] = 1;
            rejectedCell[c] = 1;
            changed = true;
          }
        }
      }
    }
  }
  return rejected;
}

// The chosen eye cells (`eyes`) of the `kept` groups of the greatest summed
// contrast, the rest dropped: a face has two eyes, and the other dark groups
// (the shadow at the nose's bridge, 110 of 562 eye vertices at 256 x 256;
// its side at 64 x 64) no lid covers, so shut lids covered only 0.73 and 0.67
// of the eye vertices there, and half shut lids read by the map's size
// (BENCHMARKS.md 2026-12-18, fifth session).
void KeepStrongestGroups(std::vector<EyeVertex>& eyes, int kept, int width, int height, std::size_t cells)
{
  std::vector<std::uint8_t> isEye(cells, 0);
  std::vector<double> contrastOf(cells, 0.0);
  for (const EyeVertex& eye : eyes)
  {
    isEye[static_cast<std::size_t>(eye.Cell)] = 1;
    contrastOf[static_cast<std::size_t>(eye.Cell)] = eye.Contrast;
  }
  std::vector<std::pair<double, std::vector<std::size_t>>> groups;
  for (std::vector<std::size_t>& group : ConnectedGroups(isEye, width, height))
  {
    double contrast = 0.0;
    for (const std::size_t c : group)
    {
      contrast += contrastOf[c];
    }
    groups.emplace_back(contrast, std::move(group));
  }
  if (kept <= 0 || groups.size() <= static_cast<std::size_t>(kept))
  {
    return;
  }
  std::sort(groups.begin(), groups.end(),
    [](const std::pair<double, std::vector<std::size_t>>& a, const std::pair<double, std::vector<std::size_t>>& b) { return a.first > b.first; });
  std::vector<std::uint8_t> keep(cells, 0);
  for (int g = 0; g < kept; ++g)
  {
    for (const std::size_t c : groups[static_cast<std::size_t>(g)].second)
    {
      keep[c] = 1;
    }
  }
  eyes.erase(std::remove_if(eyes.begin(), eyes.end(), [&keep](const EyeVertex& eye) { return !keep[static_cast<std::size_t>(eye.Cell)]; }),
    eyes.end());
}
} // namespace

std::vector<EyeVertex> FindEyeVertices(const std::vector<std::uint8_t>& valid, const std::vector<double>& texture, int width,
  int height, const RegistrationQualityOptions& options)
{
  const std::size_t cells = std::min(valid.size(), texture.size());
  // Each valid cell's vertex (its index among the valid cells).
  std::vector<long long> vertexOf(cells, -1);
  long long vertex = 0;
  for (std::size_t c = 0; c < cells; ++c)
  {
    vertexOf[c] = valid[c] ? vertex++ : -1;
  }
  const int radius = options.EyeSurroundRadius > 0 ? options.EyeSurroundRadius : std::max(2, width / 20);
  std::vector<std::pair<double, EyeVertex>> candidates;
  std::size_t upperCells = 0;
  for (std::size_t c = 0; c < cells; ++c)
  {
    const int x = static_cast<int>(c % static_cast<std::size_t>(width)), y = static_cast<int>(c / static_cast<std::size_t>(width));
    if (!valid[c] || y <= height / 2)
    {
      continue;
    }
    ++upperCells;
    EyeVertex eye;
    eye.Vertex = vertexOf[c];
    eye.Cell = static_cast<long long>(c);
    eye.Texture = texture[c];
    std::vector<double> around;
    for (int dy = -radius; dy <= radius; ++dy)
    {
      for (int dx = -radius; dx <= radius; ++dx)
      {
        const int xx = x + dx, yy = y + dy;
        if (std::max(std::abs(dx), std::abs(dy)) != radius || xx < 0 || yy < 0 || xx >= width || yy >= height)
        {
          continue;
        }
        const std::size_t n = static_cast<std::size_t>(yy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(xx);
        if (n < cells && valid[n])
        {
          eye.Surround.push_back(vertexOf[n]);
          eye.SurroundCells.push_back(static_cast<long long>(n));
          around.push_back(texture[n]);
        }
      }
    }
    // A cell at the map's edge, with half its ring missing, is no eye.
    if (around.size() < static_cast<std::size_t>(4 * radius))
    {
      continue;
    }
    eye.Contrast = LowerQuartile(around) - eye.Texture;
    if (eye.Contrast >= options.MinimumEyeContrast)
    {
      candidates.emplace_back(-eye.Contrast, std::move(eye));
    }
  }
  std::sort(candidates.begin(), candidates.end(),
    [](const std::pair<double, EyeVertex>& a, const std::pair<double, EyeVertex>& b) { return a.first < b.first; });
  const std::size_t count = static_cast<std::size_t>(static_cast<double>(upperCells) * options.EyeShare + 1e-9);
  const std::vector<std::uint8_t> rejected = DarkStrips(candidates, count, width, height, cells); // not eyes
  std::vector<EyeVertex> eyes;
  for (std::size_t k = 0; k < candidates.size() && eyes.size() < count; ++k)
  {
    if (!rejected[k])
    {
      eyes.push_back(std::move(candidates[k].second));
    }
  }
  KeepStrongestGroups(eyes, options.NumberOfEyes, width, height, cells);
  return eyes;
}

std::string RegistrationProblemOf(double fraction, const std::vector<std::uint8_t>& valid, const std::vector<double>& texture,
  const std::vector<EyeVertex>& eyes, const RegistrationQualityOptions& options)
{
  return RegistrationProblemOf(fraction, EyeCoverage(valid, texture, eyes, options), options);
}

std::string RegistrationProblemOf(double fraction, double coverage, const RegistrationQualityOptions& options)
{
  // Closed eyes are said first, also where too few vertices were found: the
  // frames that hold a blink are what the eyelid motion is learnt from
  // (IsClosedEyesProblem), and at an edge of the map a blink's frames were
  // otherwise reported only as too few (BENCHMARKS.md).
  std::string problem;
  if (coverage > options.ClosedEyeShare)
  {
    problem = ClosedEyesProblem + (" (" + std::to_string(static_cast<int>(100 * coverage + 1e-9))) +
      " % of the irises covered): the mapping breaks there (thesis Fig. 8.5)";
  }
  if (fraction < options.MinimumValidFraction)
  {
    problem += (problem.empty() ? "only " : "; only ") + std::to_string(static_cast<int>(std::round(100 * fraction))) +
      " % of the reference's vertices found in the frame";
  }
  return problem;
}

namespace
{
// Whether a frame sees an eye vertex, and then the share of its contrast it lost.
bool ContrastLost(const EyeVertex& eye, const std::vector<std::uint8_t>& valid, const std::vector<double>& texture,
  double& loss)
{
  const std::size_t v = static_cast<std::size_t>(eye.Vertex);
  if (v >= valid.size() || !valid[v])
  {
    return false;
  }
  loss = 1.0 - ContrastAt(eye, valid, texture) / eye.Contrast;
  return true;
}

// Per eye vertex: -1 not seen, 1 covered (ClosedEyeContrastLoss of its contrast lost), 0 open.
std::vector<int> CoveredEyes(const std::vector<std::uint8_t>& valid, const std::vector<double>& texture,
  const std::vector<EyeVertex>& eyes, const RegistrationQualityOptions& options)
{
  std::vector<int> covered(eyes.size(), -1);
  double loss = 0.0;
  for (std::size_t e = 0; e < eyes.size(); ++e)
  {
    if (ContrastLost(eyes[e], valid, texture, loss))
    {
      covered[e] = loss > options.ClosedEyeContrastLoss;
    }
  }
  return covered;
}
} // namespace

// How far either side of ClosedEyeContrastLoss a vertex's covered share
// ramps from 0 to 1 (EyeCoverage): a vertex the lid's edge half covers counts
// about half, while the few tenths of contrast a registration's drift takes
// from an open iris count nothing (TestMultistageFlowFilter's clean 64 x 64
// scans: open eyes read up to 0.40 after a blink when every loss counted).
constexpr double CoveredRamp = 0.25;
double EyeCoverage(const std::vector<std::uint8_t>& valid, const std::vector<double>& texture,
  const std::vector<EyeVertex>& eyes, const RegistrationQualityOptions& options)
{
  // The ramp kept within [0, 1] of contrast lost, whatever the setting.
  const double rampStart = std::max(0.0, std::min(1.0 - 2 * CoveredRamp, options.ClosedEyeContrastLoss - CoveredRamp));
  const double rampEnd = rampStart + 2 * CoveredRamp;
  int seen = 0;
  double lost = 0.0, loss = 0.0;
  for (const EyeVertex& eye : eyes)
  {
    if (ContrastLost(eye, valid, texture, loss))
    {
      ++seen;
      lost += std::min(1.0, std::max(0.0, (loss - rampStart) / (rampEnd - rampStart)));
    }
  }
  return seen > 0 ? lost / seen : -1.0;
}

namespace
{
// A map's cells as the vertices of a registered mesh: its valid cells in
// order, their texture.
void AsVertices(const FlowMap& cells, const FlowMap& values, int textureChannel, std::vector<std::uint8_t>& valid,
  std::vector<double>& texture)
{
  valid.clear();
  texture.clear();
  const std::size_t n = static_cast<std::size_t>(cells.Width) * static_cast<std::size_t>(cells.Height);
  for (std::size_t c = 0; c < n; ++c)
  {
    if (cells.Valid.empty() || cells.Valid[c])
    {
      valid.push_back(values.Valid.empty() ? 1 : values.Valid[c]);
      texture.push_back(values.Channels[static_cast<std::size_t>(textureChannel)][c]);
    }
  }
}
} // namespace

std::vector<EyeVertex> FindEyeVertices(const FlowMap& map, int textureChannel, const RegistrationQualityOptions& options)
{
  const std::size_t n = static_cast<std::size_t>(map.Width) * static_cast<std::size_t>(map.Height);
  std::vector<std::uint8_t> valid = map.Valid.empty() ? std::vector<std::uint8_t>(n, 1) : map.Valid;
  const std::vector<float>& channel = map.Channels[static_cast<std::size_t>(textureChannel)];
  return FindEyeVertices(valid, std::vector<double>(channel.begin(), channel.end()), map.Width, map.Height, options);
}

FlowField SurroundFlow(const FlowField& flow, const std::vector<EyeVertex>& eyes, double tolerance)
{
  const float t = static_cast<float>(std::max(0.0, tolerance));
  FlowField moved = flow;
  const std::size_t n = flow.U.size();
  std::vector<float> u, v;
  for (const EyeVertex& eye : eyes)
  {
    u.clear();
    v.clear();
    for (long long s : eye.SurroundCells)
    {
      if (static_cast<std::size_t>(s) < n)
      {
        u.push_back(flow.U[static_cast<std::size_t>(s)]);
        v.push_back(flow.V[static_cast<std::size_t>(s)]);
      }
    }
    const std::size_t c = static_cast<std::size_t>(eye.Cell);
    if (u.empty() || c >= n)
    {
      continue;
    }
    std::nth_element(u.begin(), u.begin() + u.size() / 2, u.end());
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    const float mu = u[u.size() / 2], mv = v[v.size() / 2];
    moved.U[c] = std::max(mu - t, std::min(mu + t, flow.U[c]));
    moved.V[c] = std::max(mv - t, std::min(mv + t, flow.V[c]));
  }
  return moved;
}

namespace
{
// The frame warped back through SurroundFlow onto `cells`, as registered vertices.
void VerticesThroughSurround(const FlowMap& cells, const std::vector<EyeVertex>& eyes, const FlowMap& frame,
  const FlowField& flow, int textureChannel, const RegistrationQualityOptions& options, std::vector<std::uint8_t>& valid,
  std::vector<double>& texture)
{
  const FlowMap warped = WarpBack(frame, SurroundFlow(flow, eyes, options.EyeFlowTolerance));
  AsVertices(cells, warped, textureChannel, valid, texture);
}
} // namespace

double EyeCoverageThroughSurround(const FlowMap& cells, const std::vector<EyeVertex>& eyes, const FlowMap& frame,
  const FlowField& flow, int textureChannel, const RegistrationQualityOptions& options)
{
  if (eyes.empty())
  {
    return -1.0;
  }
  std::vector<std::uint8_t> valid;
  std::vector<double> texture;
  VerticesThroughSurround(cells, eyes, frame, flow, textureChannel, options, valid, texture);
  return EyeCoverage(valid, texture, eyes, options);
}

std::vector<EyeVertex> EyesSeenOpen(const FlowMap& cells, const std::vector<EyeVertex>& eyes, const FlowMap& frame,
  const FlowField& flow, int textureChannel, const RegistrationQualityOptions& options)
{
  if (eyes.empty())
  {
    return eyes;
  }
  std::vector<std::uint8_t> valid;
  std::vector<double> texture;
  VerticesThroughSurround(cells, eyes, frame, flow, textureChannel, options, valid, texture);
  const std::vector<int> covered = CoveredEyes(valid, texture, eyes, options);
  std::vector<EyeVertex> open;
  for (std::size_t e = 0; e < eyes.size(); ++e)
  {
    if (covered[e] == 0)
    {
      open.push_back(eyes[e]);
    }
  }
  return open;
}

bool EyesLookClosed(const FlowMap& local, const std::vector<EyeVertex>& eyes, const FlowMap& frame,
  const FlowField& flow, int textureChannel, const RegistrationQualityOptions& options)
{
  return EyeCoverageThroughSurround(local, eyes, frame, flow, textureChannel, options) > options.ClosedEyeShare;
}

std::string ProblemKind(const std::string& problem)
{
  std::string kind = std::regex_replace(problem, std::regex(R"(^frame [0-9]+: )"), ""); // the alignment names its frame
  kind = std::regex_replace(kind, std::regex(R"(\s*\([^()]*%[^()]*\))"), "");
  return std::regex_replace(kind, std::regex("only [0-9]+ %"), "too few");
}

bool IsClosedEyesProblem(const std::string& problem)
{
  return problem.compare(0, ClosedEyesProblem.size(), ClosedEyesProblem) == 0;
}
} // namespace articulate
