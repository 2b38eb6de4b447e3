#include "IdentityFit.h"

#include "MorphableModel.h"

#include "ArticulateArrayNames.h"
#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "ArticulateAtomicFile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace
{
// The first round starts from the features' similarity transform alone; its
// closest points may be this many times OutlierDistance away.
constexpr double FirstRoundReach = 3.0;
// Each feature pulls the fit like this many surface points.
constexpr double FeatureWeight = 20.0;
// A little damping of the rigid motion's step keeps it defined when the face
// is symmetric about an axis.
constexpr double PoseDamping = 1e-6;

// Barycentric weights of p (on or near the triangle a b c) - Ericson,
// Real-Time Collision Detection 3.4.
std::array<double, 3> Barycentric(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denominator = d00 * d11 - d01 * d01;
  if (denominator <= 0)
  {
    return { 1.0, 0.0, 0.0 };
  }
  double v = (d11 * d20 - d01 * d21) / denominator, w = (d00 * d21 - d01 * d20) / denominator;
  v = std::max(0.0, v);
  w = std::max(0.0, w);
  const double sum = v + w;
  if (sum > 1.0)
  {
    v /= sum;
    w /= sum;
  }
  return { 1.0 - v - w, v, w };
}

Eigen::Vector3d Vertex(const Eigen::Ref<const Eigen::VectorXd>& shape, Eigen::Index i)
{
  return shape.segment<3>(3 * i);
}
} // namespace

Eigen::Matrix3Xd FaceFeatures::PointsOf(const Eigen::Ref<const Eigen::VectorXd>& shape) const
{
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(this->Vertices.size()));
  for (std::size_t f = 0; f < this->Vertices.size(); ++f)
  {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (Eigen::Index i : this->Vertices[f])
    {
      sum += Vertex(shape, i);
    }
    points.col(static_cast<Eigen::Index>(f)) = sum * this->ToMillimetres / static_cast<double>(this->Vertices[f].size());
  }
  return points;
}

FaceFeatures ReadFaceFeatures(const std::string& json, const std::string& where, Eigen::Index numberOfPoints)
{
  nlohmann::json map;
  try
  {
    map = nlohmann::json::parse(json);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(where + ": invalid JSON (" + std::string(e.what()) + ")");
  }
  auto ids = [&](const std::string& key) {
    if (!map.contains(key))
    {
      throw std::runtime_error(where + ": " + key + " is missing from the landmark map");
    }
    const nlohmann::json list = map[key].is_array() ? map[key] : nlohmann::json::array({ map[key] });
    std::vector<Eigen::Index> out;
    for (const auto& v : list)
    {
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= numberOfPoints)
      {
        throw std::runtime_error(where + ": " + key + " holds " + v.dump() + ", not a vertex id of the " +
          std::to_string(numberOfPoints) + "-vertex mesh");
      }
      out.push_back(static_cast<Eigen::Index>(v.get<long long>()));
    }
    if (out.empty())
    {
      throw std::runtime_error(where + ": " + key + " is empty");
    }
    return out;
  };
  FaceFeatures f;
  const auto corners = ids("mouth_corners");
  if (corners.size() != 2)
  {
    throw std::runtime_error(where + ": mouth_corners must be two ids (left, right)");
  }
  f.Vertices[0] = { corners[0] };
  f.Vertices[1] = { corners[1] };
  f.Vertices[2] = { ids("upper_lip_center")[0], ids("lower_lip_center")[0] };
  f.Vertices[3] = ids("eye_left");
  f.Vertices[4] = ids("eye_right");
  f.Vertices[5] = ids("nose_tip");
  f.Vertices[6] = ids("chin");
  f.ToMillimetres = map.value("units_to_mm", 1.0);
  if (!(f.ToMillimetres > 0))
  {
    throw std::runtime_error(where + ": units_to_mm must be positive");
  }
  return f;
}

Eigen::Vector3d SurfacePoint::On(const Eigen::Ref<const Eigen::VectorXd>& shape) const
{
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    p += this->Weights[k] * Vertex(shape, this->Vertices[k]);
  }
  return p;
}

IdentityBasis IdentityBasisOf(vtkPolyData* model)
{
  const WeightedPCABasis basis = PolyDataToBasis(model);
  IdentityBasis out;
  out.Mean = basis.Mean;
  out.Components = basis.Components;
  out.StandardDeviations = basis.Variances.cwiseMax(0.0).cwiseSqrt();
  out.Surface = TrianglesOf(model);
  if (out.Surface.empty())
  {
    throw std::runtime_error("the identity model has no surface (no polygons)");
  }
  auto* map = vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray(articulate::names::LandmarkMap));
  if (!map || map->GetNumberOfValues() < 1)
  {
    throw std::runtime_error("not an identity model (no LandmarkMap field data; see articulate identity-model)");
  }
  out.Features = ReadFaceFeatures(map->GetValue(0), "the identity model's landmark map", model->GetNumberOfPoints());
  if (out.Components.cols() == 0)
  {
    throw std::runtime_error("the identity model has no components");
  }
  return out;
}

Triangles TrianglesOf(vtkPolyData* mesh)
{
  Triangles out;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType count;
  const vtkIdType* ids;
  polys->InitTraversal();
  while (polys->GetNextCell(count, ids))
  {
    for (vtkIdType k = 1; k + 1 < count; ++k)
    {
      out.push_back({ ids[0], ids[k], ids[k + 1] });
    }
  }
  return out;
}

void WriteIdentityCoefficients(const std::string& file, const Eigen::VectorXd& coefficients)
{
  std::ostringstream text;
  text << "# articulate identity coefficients: alpha_k of the identity model's components, one a line\n";
  text.precision(17);
  for (Eigen::Index k = 0; k < coefficients.size(); ++k)
  {
    text << coefficients[k] << "\n";
  }
  WriteFileAtomically(file, text.str());
}

Eigen::VectorXd ReadIdentityCoefficients(const std::string& file)
{
  std::ifstream in(file);
  if (!in)
  {
    throw std::runtime_error(file + ": cannot open the identity coefficients");
  }
  std::vector<double> values;
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string word;
    while (words >> word)
    {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v))
      {
        throw std::runtime_error(file + ": line " + std::to_string(number) + ": '" + word + "' is not a number");
      }
      values.push_back(v);
    }
  }
  if (values.empty())
  {
    throw std::runtime_error(file + ": no coefficients");
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::string LandmarkMapText(vtkPolyData* mesh, const std::string& file, const std::string& what)
{
  if (!file.empty())
  {
    std::ifstream in(file);
    if (!in)
    {
      throw std::runtime_error(file + ": cannot open the landmark map of " + what);
    }
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  auto* map = mesh ? vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray(articulate::names::LandmarkMap)) : nullptr;
  if (!map || map->GetNumberOfValues() < 1 || map->GetValue(0).empty())
  {
    throw std::runtime_error(what + " has no landmark map (give one: a JSON map of its mouth corners, lip centres, "
                                    "eyes, nose tip and chin in its vertex ids)");
  }
  return map->GetValue(0);
}

std::vector<double> SilentMeanCoefficients(vtkTable* table, int count)
{
  auto* phonemes = table ? vtkStringArray::SafeDownCast(table->GetColumnByName(names::Phoneme)) : nullptr;
  if (!phonemes)
  {
    throw std::runtime_error("the coefficient table has no phoneme labels (articulate label before articulate model)");
  }
  std::vector<double> mean(static_cast<std::size_t>(count), 0.0);
  int silent = 0;
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    if (phonemes->GetValue(r) != SilenceName)
    {
      continue;
    }
    ++silent;
    for (int k = 0; k < count; ++k)
    {
      vtkAbstractArray* column = table->GetColumnByName(("a" + std::to_string(k + 1)).c_str());
      if (!column)
      {
        throw std::runtime_error("the coefficient table has no column a" + std::to_string(k + 1));
      }
      mean[static_cast<std::size_t>(k)] += column->GetVariantValue(r).ToDouble();
    }
  }
  if (silent == 0)
  {
    throw std::runtime_error("no frame of the coefficient table is labelled " + std::string(SilenceName) +
      ": the neutral face is not known");
  }
  for (double& v : mean)
  {
    v /= silent;
  }
  return mean;
}

Eigen::Matrix3Xd PointsOf(const Eigen::Ref<const Eigen::VectorXd>& shape)
{
  return Eigen::Map<const Eigen::Matrix3Xd>(shape.data(), 3, shape.size() / 3);
}

std::vector<SurfacePoint> ClosestSurfacePoints(const Triangles& surface, const Eigen::Ref<const Eigen::VectorXd>& shape,
  const Eigen::Matrix3Xd& points, double maximumDistance, std::vector<double>* distances)
{
  vtkNew<vtkPoints> vertices;
  vertices->SetDataTypeToDouble();
  const Eigen::Index n = shape.size() / 3;
  vertices->SetNumberOfPoints(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    vertices->SetPoint(i, shape[3 * i], shape[3 * i + 1], shape[3 * i + 2]);
  }
  vtkNew<vtkCellArray> triangles;
  for (const auto& t : surface)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    triangles->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(vertices);
  mesh->SetPolys(triangles);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  std::vector<SurfacePoint> out(static_cast<std::size_t>(points.cols()));
  if (distances)
  {
    distances->assign(out.size(), std::numeric_limits<double>::infinity());
  }
  vtkNew<vtkGenericCell> cell;
  for (Eigen::Index j = 0; j < points.cols(); ++j)
  {
    double x[3] = { points(0, j), points(1, j), points(2, j) }, closest[3], d2;
    vtkIdType cellId;
    int subId;
    locator->FindClosestPoint(x, closest, cell, cellId, subId, d2);
    if (cellId < 0 || d2 > maximumDistance * maximumDistance)
    {
      continue;
    }
    const auto& t = surface[static_cast<std::size_t>(cellId)];
    SurfacePoint& s = out[static_cast<std::size_t>(j)];
    s.Vertices = { t[0], t[1], t[2] };
    s.Weights = Barycentric(Eigen::Vector3d(closest[0], closest[1], closest[2]), Vertex(shape, t[0]),
      Vertex(shape, t[1]), Vertex(shape, t[2]));
    if (distances)
    {
      (*distances)[static_cast<std::size_t>(j)] = std::sqrt(d2);
    }
  }
  return out;
}

double MahalanobisDistance(const IdentityBasis& model, const Eigen::VectorXd& coefficients)
{
  double sum = 0.0;
  for (Eigen::Index k = 0; k < coefficients.size(); ++k)
  {
    const double sigma = model.StandardDeviations[k];
    sum += sigma > 0 ? std::pow(coefficients[k] / sigma, 2) : 0.0;
  }
  return std::sqrt(sum);
}

NeutralFaceFit FitNeutralFace(vtkPolyData* model, const WeightedPCABasis& basis, const IdentityBasis& identity,
  const std::vector<double>& neutralCoefficients, const std::string& landmarkFile, const IdentityFitOptions& options)
{
  if (static_cast<Eigen::Index>(neutralCoefficients.size()) > basis.GetNumberOfComponents())
  {
    throw std::runtime_error(std::to_string(neutralCoefficients.size()) + " neutral coefficients for a model of " +
      std::to_string(basis.GetNumberOfComponents()) + " components");
  }
  NeutralFaceFit out;
  out.Neutral = neutralCoefficients.empty()
    ? basis.Mean
    : basis.Reconstruct(Eigen::Map<const Eigen::VectorXd>(
        neutralCoefficients.data(), static_cast<Eigen::Index>(neutralCoefficients.size())));
  const std::string where = landmarkFile.empty() ? "the viseme model's landmark map" : landmarkFile;
  const FaceFeatures features =
    ReadFaceFeatures(LandmarkMapText(model, landmarkFile, "the viseme model"), where, model->GetNumberOfPoints());
  if (features.ToMillimetres != 1.0)
  {
    throw std::runtime_error(where + ": units_to_mm is " + std::to_string(features.ToMillimetres) +
      ", but a model is in mm (units_to_mm 1)");
  }
  out.Fit = FitIdentity(identity, PointsOf(out.Neutral), features.PointsOf(out.Neutral), options, SurfaceVertices(model));
  return out;
}

std::vector<bool> SurfaceVertices(vtkPolyData* mesh)
{
  std::vector<bool> used(static_cast<std::size_t>(mesh->GetNumberOfPoints()), false);
  for (const auto& t : TrianglesOf(mesh))
  {
    for (Eigen::Index v : t)
    {
      used[static_cast<std::size_t>(v)] = true;
    }
  }
  return used;
}

namespace
{
// What the rounds of the fit share.
struct FitProblem
{
  const IdentityBasis& Model;
  Eigen::MatrixXd U;      // the components used
  Eigen::VectorXd Prior;  // per coefficient: noise^2 / sigma_k^2
  Eigen::Matrix3Xd ModelFeatures;

  // The rows of feature f's coordinate c in the shape: the mean of its
  // vertices' rows of U, and of the mean shape.
  std::pair<Eigen::RowVectorXd, double> FeatureRow(int f, Eigen::Index c) const
  {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(this->U.cols());
    double base = 0.0;
    const auto& ids = this->Model.Features.Vertices[static_cast<std::size_t>(f)];
    for (Eigen::Index i : ids)
    {
      row += this->U.row(3 * i + c);
      base += this->Model.Mean[3 * i + c];
    }
    const double scale = this->Model.Features.ToMillimetres / static_cast<double>(ids.size());
    return { row * scale, base * scale };
  }
};

// One Gauss-Newton step of the coefficients and of a small rigid motion
// (omega about the face's centre, then tau) together: each face point to the
// tangent plane of its closest point (point-to-plane, which lets the surfaces
// slide into place in a few rounds where point-to-point ICP takes dozens),
// each feature to the model's feature (point to point: the features fix what
// sliding the surfaces leave free). Updates the result's coefficients and
// its FaceToModel.
void StepCoefficientsAndPose(const FitProblem& problem, const Eigen::VectorXd& shape, const Eigen::Matrix3Xd& placed,
  const Eigen::Matrix3Xd& placedFeatures, const std::vector<Eigen::Index>& used, IdentityFitResult& result)
{
  const Eigen::Index l = problem.U.cols();
  const Eigen::Vector3d centre = placed.rowwise().mean();
  const Eigen::Index rows = static_cast<Eigen::Index>(used.size()) + 3 * problem.ModelFeatures.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, l + 6);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
  Eigen::Index r = 0;
  for (Eigen::Index j : used)
  {
    const SurfacePoint& s = result.Mapping[static_cast<std::size_t>(j)];
    const Eigen::Vector3d a = Vertex(shape, s.Vertices[0]);
    Eigen::Vector3d normal = (Vertex(shape, s.Vertices[1]) - a).cross(Vertex(shape, s.Vertices[2]) - a);
    if (normal.norm() <= 0)
    {
      ++r; // a degenerate triangle: a zero row
      continue;
    }
    normal.normalize();
    Eigen::Vector3d base = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      A.row(r).head(l) += s.Weights[k] * normal.transpose() * problem.U.middleRows<3>(3 * s.Vertices[k]);
      base += s.Weights[k] * problem.Model.Mean.segment<3>(3 * s.Vertices[k]);
    }
    const Eigen::Vector3d q = placed.col(j);
    A.row(r).segment<3>(l) = -((q - centre).cross(normal)).transpose();
    A.row(r).segment<3>(l + 3) = -normal.transpose();
    b[r++] = normal.dot(q - base);
  }
  const double w = std::sqrt(FeatureWeight);
  for (int f = 0; f < static_cast<int>(problem.ModelFeatures.cols()); ++f)
  {
    const Eigen::Vector3d q = placedFeatures.col(f), arm = q - centre;
    Eigen::Matrix3d cross;
    cross << 0, -arm[2], arm[1], arm[2], 0, -arm[0], -arm[1], arm[0], 0;
    for (int c = 0; c < 3; ++c, ++r)
    {
      const auto row = problem.FeatureRow(f, c);
      A.row(r).head(l) = w * row.first;
      A.row(r).segment<3>(l) = w * cross.row(c);
      A(r, l + 3 + c) = -w;
      b[r] = w * (q[c] - row.second);
    }
  }
  Eigen::MatrixXd normal = A.transpose() * A;
  normal.diagonal().head(l) += problem.Prior;
  normal.diagonal().tail(6).array() += PoseDamping;
  const Eigen::VectorXd step = normal.ldlt().solve(A.transpose() * b);
  result.Coefficients = step.head(l);
  const Eigen::Vector3d omega = step.segment<3>(l), tau = step.segment<3>(l + 3);
  Eigen::Matrix4d motion = Eigen::Matrix4d::Identity();
  if (omega.norm() > 0)
  {
    motion.topLeftCorner<3, 3>() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
  }
  motion.topRightCorner<3, 1>() = centre + tau - motion.topLeftCorner<3, 3>() * centre;
  result.FaceToModel = motion * result.FaceToModel;
}

Eigen::Matrix3Xd Placed(const Eigen::Matrix4d& transform, const Eigen::Matrix3Xd& points)
{
  return (transform.topLeftCorner<3, 3>() * points).colwise() + transform.topRightCorner<3, 1>();
}
} // namespace

IdentityFitResult FitIdentity(const IdentityBasis& model, const Eigen::Matrix3Xd& face,
  const Eigen::Matrix3Xd& faceFeatures, const IdentityFitOptions& options, const std::vector<bool>& surface)
{
  if (!surface.empty() && static_cast<Eigen::Index>(surface.size()) != face.cols())
  {
    throw std::runtime_error("the face's surface marks " + std::to_string(surface.size()) + " vertices of " +
      std::to_string(face.cols()));
  }
  const Eigen::Index available = model.Components.cols();
  const Eigen::Index l = options.Components > 0 ? std::min<Eigen::Index>(options.Components, available) : available;
  FitProblem problem{ model, model.Components.leftCols(l), Eigen::VectorXd(l), model.Features.PointsOf(model.Mean) };
  if (faceFeatures.cols() != problem.ModelFeatures.cols())
  {
    throw std::runtime_error("the face has " + std::to_string(faceFeatures.cols()) + " features, the model " +
      std::to_string(problem.ModelFeatures.cols()));
  }
  // Degenerate features (all in a line or a point) give no orientation.
  const Eigen::Matrix3Xd centred = faceFeatures.colwise() - faceFeatures.rowwise().mean();
  Eigen::JacobiSVD<Eigen::MatrixXd> spread(centred);
  if (spread.singularValues()[1] < 1e-6 * std::max(1.0, spread.singularValues()[0]))
  {
    throw std::runtime_error("the face's landmarks lie on a line: they cannot place it");
  }
  for (Eigen::Index k = 0; k < l; ++k)
  {
    const double sigma = model.StandardDeviations[k];
    problem.Prior[k] = sigma > 0 ? options.NoiseDeviation * options.NoiseDeviation / (sigma * sigma) : 1e12;
  }
  IdentityFitResult result;
  result.Coefficients = Eigen::VectorXd::Zero(l);
  result.FaceToModel = Eigen::umeyama(faceFeatures, problem.ModelFeatures, options.FitScale);
  for (int round = 0; round <= options.Iterations; ++round)
  {
    // The closest points of the placed face on the current head.
    const Eigen::VectorXd shape = model.Shape(result.Coefficients);
    const Eigen::Matrix3Xd placed = Placed(result.FaceToModel, face);
    const double reach = options.OutlierDistance * (round == 0 ? FirstRoundReach : 1.0);
    std::vector<double> distances;
    result.Mapping = ClosestSurfacePoints(model.Surface, shape, placed, reach, &distances);
    std::vector<Eigen::Index> used;
    double sum = 0.0;
    for (std::size_t j = 0; j < result.Mapping.size(); ++j)
    {
      if (!surface.empty() && !surface[j])
      {
        result.Mapping[j] = SurfacePoint();
      }
      else if (result.Mapping[j].IsValid())
      {
        used.push_back(static_cast<Eigen::Index>(j));
        sum += distances[j] * distances[j];
      }
    }
    if (used.size() < 10)
    {
      throw std::runtime_error("the face lies nowhere near the identity model (" + std::to_string(used.size()) +
        " of " + std::to_string(face.cols()) + " vertices within " + std::to_string(reach) +
        " mm after placing it by its landmarks): wrong landmarks or units?");
    }
    result.MappedVertices = static_cast<Eigen::Index>(used.size());
    result.RMS = std::sqrt(sum / static_cast<double>(used.size()));
    if (round < options.Iterations)
    {
      StepCoefficientsAndPose(problem, shape, placed, Placed(result.FaceToModel, faceFeatures), used, result);
    }
  }
  result.Mahalanobis = MahalanobisDistance(model, result.Coefficients);
  return result;
}
} // namespace articulate
