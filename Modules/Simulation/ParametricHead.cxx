#include "ParametricHead.h"

#include "ArticulateSmoothstep.h"

#include "ArticulateTSV.h"
#include "VirtualScanner.h"

#include "ArticulateDataFaceMarkers.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace articulate
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Degree = Pi / 180.0;

double Bump(double x, double y, double x0, double y0, double sx, double sy)
{
  const double u = (x - x0) / sx, v = (y - y0) / sy;
  return std::exp(-u * u - v * v);
}

// Half-width and depth of the skull's elliptical cross-section at height y:
// widest at the cheekbones, narrowing to the chin and the crown.
void CrossSection(double y, double& width, double& depth)
{
  double s = 1.0;
  if (y < -20)
  {
    const double t = (y + 20) / 115.0;
    s = std::sqrt(std::max(0.05, 1 - t * t));
  }
  else if (y > 60)
  {
    const double t = (y - 60) / 75.0;
    s = std::sqrt(std::max(0.05, 1 - t * t));
  }
  width = 75.0 * s;
  depth = 95.0 * (0.35 + 0.65 * s);
}

// Facial relief (mm, out of the face) at face position (x, y), each
// feature's amplitude and width the identity's, and its own detail.
double Relief(double x, double y, const FaceShape& shape, const std::vector<FaceShape::Bump>& detail)
{
  const double m = ParametricHead::MouthLine;
  double h = 0.0;
  const double nose = shape.NoseWidth, lips = shape.LipHeight;
  h += shape.NoseSize * (22 * Bump(x, y, 0, 5, 9 * nose, 22) + 6 * Bump(x, y, 0, -8, 7 * nose, 7)); // nose, tip
  h += shape.NoseSize * 6 * Bump(x, y, 0, 35, 10 * nose, 15);                                       // nose bridge
  for (double side : { -1.0, 1.0 })
  {
    h += shape.BrowRidge * 6 * Bump(x, y, side * 30, 45, 18, 6);  // brow ridge
    h -= 10 * Bump(x, y, side * 32, 28, 14, 8);                   // eye socket
    h += 6 * Bump(x, y, side * 32, 28, 9, 6);                     // eyeball under the lid
    h += shape.CheekFullness * 8 * Bump(x, y, side * 42, -10, 18, 18); // cheek
  }
  h += shape.LipFullness * 7 * Bump(x, y, 0, m + 4, 22, 5 * lips); // upper lip
  h += shape.LipFullness * 6 * Bump(x, y, 0, m - 6, 20, 5 * lips); // lower lip
  h += shape.ChinProminence * 10 * Bump(x, y, 0, -95, 18 * shape.ChinWidth, 12); // chin
  for (const auto& b : detail)
  {
    h += b.Height * Bump(x, y, b.X, b.Y, b.Width, b.Width);
  }
  return h;
}

// The jaw turns about an axis in front of the ears.
const ParametricHead::Point JawPivot = { 0.0, -15.0, -5.0 };

// The eye openings: centres, half axes (mm).
constexpr double EyeCentreX = 32.0, EyeCentreY = 28.0, EyeHalfWidth = 12.0, EyeHalfHeight = 5.0;

ParametricHead::Point RotateJaw(const ParametricHead::Point& p, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle);
  const double y = p[1] - JawPivot[1], z = p[2] - JawPivot[2];
  return { p[0], JawPivot[1] + y * c - z * s, JawPivot[2] + y * s + z * c };
}
} // namespace

Expression MakeExpression(const std::string& name, double weight)
{
  Expression e;
  if (name == "happiness")
  {
    e.Happiness = weight;
  }
  else if (name == "sadness")
  {
    e.Sadness = weight;
  }
  else if (name == "fear")
  {
    e.Fear = weight;
  }
  else if (name == "disgust")
  {
    e.Disgust = weight;
  }
  else
  {
    throw std::runtime_error("unknown expression '" + name + "' (happiness, sadness, fear, disgust)");
  }
  return e;
}

ParametricHead::ParametricHead(const HeadOptions& o)
{
  const double m = MouthLine, hw = MouthHalfWidth;
  // Columns around the head, rows up it; the mouth line is a row, twice.
  std::vector<double> phis;
  for (double phi = -100.0; phi <= 100.0 + 1e-9; phi += o.PhiStep)
  {
    phis.push_back(phi * Degree);
  }
  struct Row
  {
    double Y;
    int Edge; // -1 lower lip edge, +1 upper lip edge, 0 other
  };
  std::vector<Row> rows;
  const int below = static_cast<int>(std::floor((m + 115.0) / o.HeightStep));
  const int above = static_cast<int>(std::floor((115.0 - m) / o.HeightStep));
  for (int k = -below; k <= above; ++k)
  {
    const double y = m + k * o.HeightStep;
    if (k == 0)
    {
      rows.push_back({ y, -1 });
      rows.push_back({ y, +1 });
    }
    else
    {
      rows.push_back({ y, 0 });
    }
  }
  const std::size_t nc = phis.size();
  const std::vector<FaceShape::Bump> detail = o.Shape.DetailBumps();
  auto id = [nc](std::size_t r, std::size_t c) { return static_cast<long long>(r * nc + c); };
  std::size_t lowerEdgeRow = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
  {
    lowerEdgeRow = rows[r].Edge == -1 ? r : lowerEdgeRow;
    for (double phi : phis)
    {
      double width, depth;
      const double y = rows[r].Y;
      CrossSection(y, width, depth);
      const double x = width * std::sin(phi);
      const double front = std::max(0.0, std::cos(phi));
      const double z = (depth + Relief(x, y, o.Shape, detail) * front) * std::cos(phi);
      const bool upper = rows[r].Edge == 1 || (rows[r].Edge == 0 && y > m);
      this->AddSkinVertex({ x, y, z }, upper ? 1 : -1, std::abs(x) < hw ? rows[r].Edge : 0, front);
    }
  }
  for (std::size_t r = 0; r + 1 < rows.size(); ++r)
  {
    for (std::size_t c = 0; c + 1 < nc; ++c)
    {
      // No skin between the lips: the mouth slit.
      if (rows[r].Edge == -1 && rows[r + 1].Edge == 1 && std::abs(this->Rest[id(r, c)][0]) < hw &&
        std::abs(this->Rest[id(r, c + 1)][0]) < hw)
      {
        continue;
      }
      this->Cells.push_back({ id(r, c), id(r, c + 1), id(r + 1, c + 1), id(r + 1, c) });
    }
  }
  // Landmarks.
  const std::size_t middle = nc / 2;
  this->LowerLipCenter = id(lowerEdgeRow, middle);
  this->UpperLipCenter = id(lowerEdgeRow + 1, middle);
  double leftBest = 1e9, rightBest = 1e9, noseZ = -1e9, chinBest = 1e9;
  for (std::size_t c = 0; c < nc; ++c)
  {
    const auto& p = this->Rest[id(lowerEdgeRow + 1, c)];
    if (std::abs(p[0] - hw) < leftBest)
    {
      leftBest = std::abs(p[0] - hw);
      this->MouthCornerLeft = id(lowerEdgeRow + 1, c);
    }
    if (std::abs(p[0] + hw) < rightBest)
    {
      rightBest = std::abs(p[0] + hw);
      this->MouthCornerRight = id(lowerEdgeRow + 1, c);
    }
  }
  for (std::size_t r = 0; r < rows.size(); ++r)
  {
    const auto& p = this->Rest[id(r, middle)];
    if (p[2] > noseZ && p[1] > m + 20)
    {
      noseZ = p[2];
      this->NoseTip = id(r, middle);
    }
    if (std::abs(p[1] + 95.0) < chinBest)
    {
      chinBest = std::abs(p[1] + 95.0);
      this->ChinTip = id(r, middle);
    }
  }

  this->FinishFace();
  this->SetShape(o.Shape);
}

void ParametricHead::SetShape(const FaceShape& shape)
{
  this->Shape = shape;
  this->ShapedRest.clear();
  if (!shape.IsDefault())
  {
    this->ShapedRest.reserve(this->Rest.size());
    for (const auto& p : this->Rest)
    {
      this->ShapedRest.push_back(shape.Warp(p));
    }
  }
}

ParametricHead ParametricHead::FromMesh(const std::vector<Point>& points,
  const std::vector<std::vector<long long>>& polygons, const std::string& landmarkFile)
{
  std::ifstream in(landmarkFile);
  if (!in)
  {
    throw std::runtime_error(landmarkFile + ": cannot open the landmark map");
  }
  nlohmann::json map;
  try
  {
    in >> map;
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(landmarkFile + ": invalid JSON (" + std::string(e.what()) + ")");
  }
  const long long n = static_cast<long long>(points.size());
  auto vertex = [&](const nlohmann::json& v, const std::string& key) {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= n)
    {
      throw std::runtime_error(landmarkFile + ": " + key + " holds " + v.dump() + ", not a vertex id of the " +
        std::to_string(n) + "-vertex mesh");
    }
    return v.get<long long>();
  };
  auto one = [&](const std::string& key) {
    if (!map.contains(key))
    {
      throw std::runtime_error(landmarkFile + ": " + key + " is missing");
    }
    return vertex(map[key], key);
  };
  auto list = [&](const std::string& key) {
    if (!map.contains(key) || !map[key].is_array() || map[key].empty())
    {
      throw std::runtime_error(landmarkFile + ": " + key + " is missing (a list of vertex ids)");
    }
    std::vector<long long> ids;
    for (const auto& v : map[key])
    {
      ids.push_back(vertex(v, key));
    }
    return ids;
  };
  const double toMm = map.value("units_to_mm", 1.0);
  const auto upperInner = list("upper_lip_inner"), lowerInner = list("lower_lip_inner");
  const auto corners = list("mouth_corners"), eyeLeft = list("eye_left"), eyeRight = list("eye_right");
  if (corners.size() != 2)
  {
    throw std::runtime_error(landmarkFile + ": mouth_corners must be two ids (left, right)");
  }
  const long long upperCentre = one("upper_lip_center"), lowerCentre = one("lower_lip_center");
  const long long nose = one("nose_tip"), chin = one("chin");

  // Where the same features are on the built-in head.
  const ParametricHead model;
  auto nearest = [&model](double x, double y) {
    long long best = 0;
    double d = 1e30;
    for (std::size_t i = 0; i < model.Rest.size(); ++i)
    {
      const auto& p = model.Rest[i];
      const double e = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y);
      if (model.Regions[i] <= RegionEye && p[2] > 0 && e < d)
      {
        d = e;
        best = static_cast<long long>(i);
      }
    }
    return model.Rest[static_cast<std::size_t>(best)];
  };
  auto mean = [&](const std::vector<long long>& ids) -> Eigen::Vector3d {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (long long i : ids)
    {
      m += Eigen::Vector3d(points[i][0], points[i][1], points[i][2]) * toMm;
    }
    return Eigen::Vector3d(m / static_cast<double>(ids.size()));
  };
  // Explicit return types: an Eigen expression would outlive its operands.
  auto at = [&](long long i) -> Eigen::Vector3d {
    return Eigen::Vector3d(points[i][0], points[i][1], points[i][2]) * toMm;
  };
  auto from = [](const Point& p) -> Eigen::Vector3d { return Eigen::Vector3d(p[0], p[1], p[2]); };
  Eigen::Matrix<double, 3, 8> source, target;
  const Eigen::Vector3d userMouth = 0.5 * (at(upperCentre) + at(lowerCentre));
  source << at(corners[0]), at(corners[1]), userMouth, mean(eyeLeft), mean(eyeRight), at(nose), at(chin),
    0.5 * (mean(eyeLeft) + mean(eyeRight));
  const Eigen::Vector3d modelMouth = 0.5 * (from(model.Rest[model.UpperLipCenter]) + from(model.Rest[model.LowerLipCenter]));
  const Eigen::Vector3d modelEyeLeft = from(nearest(EyeCentreX, EyeCentreY)), modelEyeRight = from(nearest(-EyeCentreX, EyeCentreY));
  target << from(model.Rest[model.MouthCornerLeft]), from(model.Rest[model.MouthCornerRight]), modelMouth, modelEyeLeft,
    modelEyeRight, from(model.Rest[model.NoseTip]), from(model.Rest[model.ChinTip]), 0.5 * (modelEyeLeft + modelEyeRight);
  const Eigen::Matrix4d fit = Eigen::umeyama(source, target, true);

  ParametricHead head{ Empty{} };
  std::vector<Point> placed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector4d p = fit * Eigen::Vector4d(points[i][0] * toMm, points[i][1] * toMm, points[i][2] * toMm, 1.0);
    placed[i] = { p[0], p[1], p[2] };
  }
  std::set<long long> upper(upperInner.begin(), upperInner.end()), lower(lowerInner.begin(), lowerInner.end());
  // The mouth's boundary holds more vertices than the map names (after
  // subdivision, or in a sparse map): each boundary vertex between the mouth
  // corners joins the inner contour it is nearer to.
  {
    std::map<std::pair<long long, long long>, int> edges;
    for (const auto& poly : polygons)
    {
      for (std::size_t k = 0; k < poly.size(); ++k)
      {
        const long long a = poly[k], b = poly[(k + 1) % poly.size()];
        ++edges[{ std::min(a, b), std::max(a, b) }];
      }
    }
    std::set<long long> boundary;
    for (const auto& e : edges)
    {
      if (e.second == 1)
      {
        boundary.insert(e.first.first);
        boundary.insert(e.first.second);
      }
    }
    auto distanceTo = [&placed](const std::vector<long long>& ids, const Point& p) {
      double best = 1e30;
      for (long long i : ids)
      {
        const auto& q = placed[static_cast<std::size_t>(i)];
        best = std::min(best, std::hypot(q[0] - p[0], q[1] - p[1]));
      }
      return best;
    };
    const auto& left = placed[static_cast<std::size_t>(corners[0])];
    const auto& right = placed[static_cast<std::size_t>(corners[1])];
    for (long long b : boundary)
    {
      const auto& p = placed[static_cast<std::size_t>(b)];
      const double toUpper = distanceTo(upperInner, p), toLower = distanceTo(lowerInner, p);
      if (p[0] <= std::min(left[0], right[0]) || p[0] >= std::max(left[0], right[0]) ||
        std::min(toUpper, toLower) > 4.0 || upper.count(b) || lower.count(b))
      {
        continue;
      }
      (toUpper < toLower ? upper : lower).insert(b);
    }
  }
  for (std::size_t i = 0; i < placed.size(); ++i)
  {
    const auto id = static_cast<long long>(i);
    const bool inUpper = upper.count(id) > 0, inLower = lower.count(id) > 0;
    // The inner contours give each lip its side; the corners (in both) and
    // the rest of the face go by the mouth line.
    const int side = inUpper && !inLower ? 1 : inLower && !inUpper ? -1 : placed[i][1] >= MouthLine ? 1 : -1;
    const int edge = inUpper && !inLower ? 1 : inLower && !inUpper ? -1 : 0;
    head.AddSkinVertex(placed[i], side, edge, 1.0);
  }
  // The lips' distance at rest, along the mouth: upper minus lower contour.
  const std::vector<long long> upperEdge(upper.begin(), upper.end()), lowerEdge(lower.begin(), lower.end());
  auto contour = [&placed](const std::vector<long long>& ids, double x) {
    double best = 1e30, y = 0.0;
    for (long long i : ids)
    {
      const double d = std::abs(placed[static_cast<std::size_t>(i)][0] - x);
      if (d < best)
      {
        best = d;
        y = placed[static_cast<std::size_t>(i)][1];
      }
    }
    return y;
  };
  for (std::size_t i = 0; i < placed.size(); ++i)
  {
    if (head.UpperLip[i] > 0 || head.LowerLip[i] > 0)
    {
      head.RestGap[i] = std::max(0.0, contour(upperEdge, placed[i][0]) - contour(lowerEdge, placed[i][0])) *
        std::max(0.0, 1.0 - std::pow(placed[i][0] / MouthHalfWidth, 2));
    }
  }
  head.Cells = polygons;
  head.UpperLipCenter = upperCentre;
  head.LowerLipCenter = lowerCentre;
  head.MouthCornerLeft = corners[0];
  head.MouthCornerRight = corners[1];
  head.NoseTip = nose;
  head.ChinTip = chin;
  head.FinishFace();
  return head;
}

void ParametricHead::AddSkinVertex(const Point& p, int side, int edge, double front)
{
  const double m = MouthLine, hw = MouthHalfWidth;
  const double x = p[0], y = p[1];
  this->Rest.push_back(p);
  const double lateral = std::exp(-std::pow(x / (1.15 * hw), 4));
  double wu = 0.0, wl = 0.0, wj = 0.0;
  // The inner edge of a lip moves with it wholly, wherever the mouth line of
  // a user's mesh lies.
  if (side > 0)
  {
    wu = lateral * (edge ? 1.0 : std::exp(-std::pow((y - m) / 9.0, 2))) * front;
  }
  else
  {
    wl = lateral * (edge ? 1.0 : std::exp(-std::pow((m - y) / 11.0, 2))) * front;
    // The whole lower face rides on the jaw, less towards the ears.
    wj = Smoothstep((m - y + 4.0) / 14.0) * Smoothstep((70.0 - std::abs(x)) / 20.0);
    wj = std::max(wj, edge == -1 ? 0.3 : 0.0);
  }
  this->UpperLip.push_back(wu);
  this->LowerLip.push_back(wl);
  this->Jaw.push_back(wj);
  this->TipWeight.push_back(0.0);
  this->LipEdge.push_back(edge);
  this->RestGap.push_back(0.0);
  int region = RegionSkin;
  if (wu > 0.3 && y - m < 12)
  {
    region = RegionUpperLip;
  }
  else if (wl > 0.3 && m - y < 12)
  {
    region = RegionLowerLip;
  }
  else if ((y > 50 && std::abs(x) < 40) || (std::abs(x) < 10 && y > 20 && y < 42) ||
    (std::abs(x) > 55 && y > 15 && y < 55))
  {
    region = RegionRigid;
  }
  else if (Bump(std::abs(x), y, 32, 28, 12, 7) > 0.37)
  {
    region = RegionEye;
  }
  this->Regions.push_back(region);
}

void ParametricHead::FinishFace()
{
  const double m = MouthLine;
  // Teeth: two arcs 8 mm behind the lips; the lower one on the jaw.
  const double lipFront = this->Rest[this->UpperLipCenter][2];
  const double radius = 30.0, centre = lipFront - 8.0 - radius;
  for (int row = 0; row < 2; ++row)
  {
    const double top = row == 0 ? m + 11.0 : m - 1.5;
    const double bottom = row == 0 ? m + 1.5 : m - 10.0;
    const long long first = static_cast<long long>(this->Rest.size());
    int columns = 0;
    for (double a = -70.0; a <= 70.0 + 1e-9; a += 10.0, ++columns)
    {
      for (double y : { bottom, top })
      {
        this->Rest.push_back({ radius * std::sin(a * Degree), y, centre + radius * std::cos(a * Degree) });
        this->UpperLip.push_back(0.0);
        this->LowerLip.push_back(0.0);
        this->Jaw.push_back(row == 1 ? 1.0 : 0.0);
        this->TipWeight.push_back(0.0);
        this->LipEdge.push_back(0);
        this->Regions.push_back(RegionTeeth);
        this->RestGap.push_back(0.0); // only lips part at rest
      }
    }
    for (int c = 0; c + 1 < columns; ++c)
    {
      const long long b = first + 2 * c;
      this->Cells.push_back({ b, b + 2, b + 3, b + 1 });
    }
  }
  // Tongue: the upper half of an ellipsoid behind the lower teeth, its top
  // level with them.
  const Point tongue = { 0.0, m - 9.0, centre + radius - 6.0 - 24.0 };
  const long long first = static_cast<long long>(this->Rest.size());
  const int rings = 6, segments = 16;
  for (int i = 0; i <= rings; ++i)
  {
    const double elevation = 0.5 * Pi * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double azimuth = 2 * Pi * j / segments;
      const Point p = { tongue[0] + 20.0 * std::cos(elevation) * std::sin(azimuth),
        tongue[1] + 7.0 * std::sin(elevation), tongue[2] + 24.0 * std::cos(elevation) * std::cos(azimuth) };
      this->Rest.push_back(p);
      this->UpperLip.push_back(0.0);
      this->LowerLip.push_back(0.0);
      this->Jaw.push_back(1.0);
      this->TipWeight.push_back(Smoothstep((p[2] - tongue[2]) / 24.0 * 1.6 - 0.6));
      this->LipEdge.push_back(0);
      this->Regions.push_back(RegionTongue);
      this->RestGap.push_back(0.0); // only lips part at rest
    }
  }
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const long long a = first + i * segments + j, b = first + i * segments + (j + 1) % segments;
      this->Cells.push_back({ a, b, b + segments, a + segments });
    }
  }
  // The back of the mouth: a bowl open to the front, behind teeth and tongue;
  // its floor rides on the jaw.
  const Point cavity = { 0.0, m, centre };
  const long long bowl = static_cast<long long>(this->Rest.size());
  const int arcs = 8, around = 16;
  for (int i = 0; i <= arcs; ++i)
  {
    const double behind = 0.5 * Pi * i / arcs; // 0 at the rim, pi/2 at the back
    for (int j = 0; j < around; ++j)
    {
      const double t = 2 * Pi * j / around;
      const Point p = { cavity[0] + 26.0 * std::cos(behind) * std::cos(t),
        cavity[1] + 16.0 * std::cos(behind) * std::sin(t), cavity[2] + 20.0 - 30.0 * std::sin(behind) };
      this->Rest.push_back(p);
      this->UpperLip.push_back(0.0);
      this->LowerLip.push_back(0.0);
      this->Jaw.push_back(p[1] < m ? Smoothstep((m - p[1]) / 10.0) : 0.0);
      this->TipWeight.push_back(0.0);
      this->LipEdge.push_back(0);
      this->Regions.push_back(RegionMouthCavity);
      this->RestGap.push_back(0.0); // only lips part at rest
    }
  }
  for (int i = 0; i < arcs; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      const long long a = bowl + i * around + j, b = bowl + i * around + (j + 1) % around;
      this->Cells.push_back({ a, b, b + around, a + around });
    }
  }

  // Appearance.
  for (std::size_t i = 0; i < this->Rest.size(); ++i)
  {
    const auto& p = this->Rest[i];
    this->BaseAlbedo.push_back(DefaultAlbedo(this->Regions[i]));
    this->MarkerOf.push_back(-1);
    const bool skin = this->Regions[i] <= RegionEye && p[2] > 0;
    const double ex = (std::abs(p[0]) - EyeCentreX) / EyeHalfWidth, ey = (p[1] - EyeCentreY) / EyeHalfHeight;
    const bool eye = skin && ex * ex + ey * ey <= 1.0;
    this->EyeX.push_back(eye ? ex : 9.0);
    this->EyeY.push_back(eye ? ey : 9.0);
    // White lipstick on the outer borders of the lips.
    const double fromLine = std::abs(p[1] - m);
    if ((this->Regions[i] == RegionUpperLip || this->Regions[i] == RegionLowerLip) && fromLine > 6.0)
    {
      this->BaseAlbedo[i] = 0.95;
    }
  }
  // The lid's edge spans the mesh's rows in the openings: the median
  // vertical step between neighbouring eye vertices (2.5 mm on the built-in
  // head), in units of the opening's half height.
  std::vector<double> steps;
  for (const auto& cell : this->Cells)
  {
    for (std::size_t k = 0; k < cell.size(); ++k)
    {
      const std::size_t a = static_cast<std::size_t>(cell[k]), b = static_cast<std::size_t>(cell[(k + 1) % cell.size()]);
      const double step = std::abs(this->EyeY[a] - this->EyeY[b]);
      if (this->EyeX[a] < 8.0 && this->EyeX[b] < 8.0 && step * EyeHalfHeight > 0.1)
      {
        steps.push_back(step);
      }
    }
  }
  if (!steps.empty())
  {
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
    this->LidEdgeWidth = steps[steps.size() / 2];
  }
  const auto table = ParseTSV(reinterpret_cast<const char*>(ArticulateDataFaceMarkers), "Data/face_markers.tsv");
  for (std::size_t r = 0; r < table.Rows.size(); ++r)
  {
    const double x = std::stod(table.Get(r, "x")), y = std::stod(table.Get(r, "y"));
    long long best = -1;
    double bestDistance = 1e30;
    for (std::size_t i = 0; i < this->Rest.size(); ++i)
    {
      const auto& p = this->Rest[i];
      if (this->Regions[i] > RegionEye || p[2] <= 0 || this->LipEdge[i] != 0)
      {
        continue;
      }
      const double d = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y);
      if (d < bestDistance)
      {
        bestDistance = d;
        best = static_cast<long long>(i);
      }
    }
    const int index = static_cast<int>(this->MarkerCentres.size());
    this->MarkerCentres.push_back(best);
    this->MarkerNames.push_back(table.Get(r, "name"));
    this->MarkerRigid.push_back(table.Get(r, "rigid") == "1");
    const auto& c = this->Rest[static_cast<std::size_t>(best)];
    for (std::size_t i = 0; i < this->Rest.size(); ++i)
    {
      const auto& p = this->Rest[i];
      const double d = std::sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]));
      if (d <= 3.5 && this->Regions[i] <= RegionEye)
      {
        this->MarkerOf[i] = index;
        this->BaseAlbedo[i] = 1.0;
      }
    }
  }
}

std::string ParametricHead::LandmarkMap() const
{
  nlohmann::ordered_json map;
  map["format"] = "articulate-landmarks";
  map["version"] = 1;
  map["mesh"] = "the simulator's built-in head (vtkParametricHeadSource)";
  map["units_to_mm"] = 1.0;
  map["axes"] = "x to the face's left, y up, z out of the face";
  std::vector<long long> upper, lower;
  for (std::size_t i = 0; i < this->LipEdge.size(); ++i)
  {
    if (this->LipEdge[i] > 0)
    {
      upper.push_back(static_cast<long long>(i));
    }
    else if (this->LipEdge[i] < 0)
    {
      lower.push_back(static_cast<long long>(i));
    }
  }
  // The lip edge rows meet at the corners, which both contours hold.
  upper.insert(upper.begin(), this->MouthCornerRight);
  upper.push_back(this->MouthCornerLeft);
  lower.insert(lower.begin(), this->MouthCornerRight);
  lower.push_back(this->MouthCornerLeft);
  map["upper_lip_inner"] = upper;
  map["lower_lip_inner"] = lower;
  map["upper_lip_center"] = this->UpperLipCenter;
  map["lower_lip_center"] = this->LowerLipCenter;
  map["mouth_corners"] = { this->MouthCornerLeft, this->MouthCornerRight };
  map["nose_tip"] = this->NoseTip;
  map["chin"] = this->ChinTip;
  // The eye openings' corners and lid middles, on the canonical face.
  auto nearest = [this](double x, double y) {
    long long best = 0;
    double d = 1e30;
    for (std::size_t i = 0; i < this->Rest.size(); ++i)
    {
      const auto& p = this->Rest[i];
      const double e = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y);
      if (this->Regions[i] <= RegionEye && p[2] > 0 && this->LipEdge[i] == 0 && e < d)
      {
        d = e;
        best = static_cast<long long>(i);
      }
    }
    return best;
  };
  for (double side : { 1.0, -1.0 })
  {
    const double cx = side * EyeCentreX;
    map[side > 0 ? "eye_left" : "eye_right"] = { nearest(cx, EyeCentreY + EyeHalfHeight),
      nearest(cx, EyeCentreY - EyeHalfHeight), nearest(cx + EyeHalfWidth, EyeCentreY),
      nearest(cx - EyeHalfWidth, EyeCentreY) };
  }
  return map.dump(2) + "\n";
}

double ParametricHead::LidCover(std::size_t vertex, double closure) const
{
  const double ey = this->EyeY[vertex];
  if (this->EyeX[vertex] > 8.0)
  {
    return 1.0; // no eye vertex: skin
  }
  // The lid's edge comes down from a row above the opening (closure 0) to a
  // row below it (closure 1); a vertex within a row of it is covered in
  // proportion, so that the surface's linear blend between the vertices puts
  // the edge where the closure says at any closure, not a row at a time (the
  // lids moved in steps of a quarter of the opening before, 2.5 mm rows).
  const double w = this->LidEdgeWidth;
  const double edge = 1.0 + 0.5 * w - (2.0 + w) * closure;
  return std::min(1.0, std::max(0.0, (ey - edge) / w + 0.5));
}

std::vector<double> ParametricHead::Albedo(double closure) const
{
  std::vector<double> albedo = this->BaseAlbedo;
  for (std::size_t i = 0; i < albedo.size(); ++i)
  {
    const double cover = this->LidCover(i, closure);
    if (cover >= 1.0)
    {
      continue;
    }
    const double ex = this->EyeX[i], ey = this->EyeY[i];
    const double r = std::hypot(ex * EyeHalfWidth, ey * EyeHalfHeight); // mm from the centre
    const double eye = r < 2.5 ? 0.05 : r < 5.5 ? 0.3 : 0.9; // pupil, iris, sclera
    albedo[i] = cover * albedo[i] + (1.0 - cover) * eye;
  }
  return albedo;
}

std::vector<ParametricHead::Point> ParametricHead::Articulate(
  const Articulation& a, double closure, const Expression& e) const
{
  const double hw = MouthHalfWidth;
  const double angle = a[JawOpen] * 20.0 * Degree;
  std::vector<Point> out(this->Rest.size());
  for (std::size_t i = 0; i < this->Rest.size(); ++i)
  {
    const Point& rest = this->Rest[i];
    // Jaw, then the lips on top of it.
    Point p = this->Jaw[i] > 0 ? RotateJaw(rest, angle * this->Jaw[i]) : rest;
    const double wu = this->UpperLip[i], wl = this->LowerLip[i], lips = std::max(wu, wl);
    const double lateral = std::min(1.0, std::abs(rest[0]) / hw);
    // Pressed lips (P B M) seal: the press closes what opening is left.
    const double seal = 1.0 - a[LipPress];
    // A mesh whose lips are apart at rest (RestGap) closes them first.
    const double gap =
      seal * a[LipOpen] * 22.0 * std::max(0.0, 1.0 - std::pow(rest[0] / hw, 2)) - this->RestGap[i];
    if (wu > 0)
    {
      p[1] += (0.3 * gap + 3.5 * seal * a[UpperLipRaise]) * wu;
    }
    if (wl > 0)
    {
      // The lower lip follows the lip parameters, not the jaw.
      const Point target = { rest[0], rest[1] - 0.7 * gap + 5.0 * a[LowerLipTuck], rest[2] - 6.0 * a[LowerLipTuck] };
      for (int k = 0; k < 3; ++k)
      {
        p[k] += wl * (target[k] - p[k]);
      }
    }
    if (lips > 0)
    {
      const double side = rest[0] < 0 ? -1.0 : 1.0;
      p[0] += a[LipSpread] * 7.0 * side * lateral * lips;
      p[0] -= a[LipRound] * 0.5 * rest[0] * lips;
      p[2] += (9.0 * a[LipRound] - 2.0 * a[LipPress]) * lips;
      // Pressed lips thin away from their edge (never across it).
      const double fromEdge = this->LipEdge[i] != 0 ? 0.0 : std::min(1.0, std::abs(rest[1] - MouthLine) / 3.0);
      p[1] += (wu > 0 ? -1.0 : 1.0) * 1.5 * a[LipPress] * lips * fromEdge;
    }
    // Expressions (thesis 8.5): smooth displacements of the face's features.
    if ((e.Happiness > 0 || e.Sadness > 0 || e.Fear > 0 || e.Disgust > 0) && rest[2] > 0 &&
      this->Regions[i] <= RegionEye)
    {
      const double x = rest[0], y = rest[1], ax = std::abs(x), side = x < 0 ? -1.0 : 1.0;
      const double corner = Bump(ax, y, hw, MouthLine, 10, 9);
      const double cheek = Bump(ax, y, 42, -10, 16, 14);
      const double innerBrow = Bump(ax, y, 14, 50, 9, 7);
      const double brow = Bump(ax, y, 28, 48, 20, 8);
      const double upperLip = Bump(x, y, 0, MouthLine + 6, 16, 6);
      const double noseSide = Bump(ax, y, 11, 8, 6, 8);
      const double lowerLip = Bump(x, y, 0, MouthLine - 7, 16, 6);
      p[0] += side * (4.0 * e.Happiness * corner + 6.0 * e.Fear * corner) - side * 2.0 * e.Fear * innerBrow;
      p[1] += (6.0 * e.Happiness - 5.0 * e.Sadness) * corner + 4.0 * e.Happiness * cheek +
        5.0 * e.Sadness * innerBrow + 6.0 * e.Fear * brow + 4.0 * e.Disgust * upperLip +
        2.0 * e.Disgust * noseSide - 3.0 * e.Disgust * innerBrow + 2.0 * e.Sadness * lowerLip;
      p[2] += 3.0 * e.Happiness * cheek - 2.0 * (e.Happiness + e.Fear) * corner + 2.0 * e.Sadness * lowerLip;
    }
    // An open eye sits 1.5 mm under the lids; a closed lid covers it.
    p[2] -= 1.5 * (1.0 - this->LidCover(i, closure));
    if (this->TipWeight[i] > 0)
    {
      // Forward between the teeth, and up to the mouth line whatever the jaw.
      p[2] += 18.0 * a[TongueTip] * this->TipWeight[i];
      p[1] += (8.0 + 35.0 * angle) * a[TongueTip] * this->TipWeight[i];
    }
    out[i] = this->Shape.IsDefault() ? p : this->Shape.Carry(rest, p);
  }
  return out;
}
} // namespace articulate
