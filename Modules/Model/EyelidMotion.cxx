#include "EyelidMotion.h"

#include "ArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace articulate
{
namespace
{
using names::EyelidBlinks;
using names::EyelidDisplacement;
using names::EyelidOrder;
using names::EyelidTextureChange;
constexpr double Degree = 3.14159265358979323846 / 180.0;
// Opening vertices whose open texture a displaced one is drawn from (inverse distance weights).
constexpr int TextureNeighbours = 3;
// The white of an eye: this quantile of its open texture.
constexpr double ScleraQuantile = 0.9;

// The frame of a blink most closed: the largest summed texture change.
std::size_t MostClosedFrame(const RecordedBlink& b, const std::vector<bool>& excluded)
{
  std::size_t best = 0;
  double largest = -1.0;
  for (std::size_t f = 0; f < b.ClosedTextures.size(); ++f)
  {
    double change = 0.0;
    for (Eigen::Index v = 0; v < b.OpenTexture.size(); ++v)
    {
      const double d = b.ClosedTextures[f](v) - b.OpenTexture(v);
      if ((excluded.empty() || !excluded[static_cast<std::size_t>(v)]) && std::isfinite(d))
      {
        change += std::abs(d);
      }
    }
    if (change > largest)
    {
      largest = change;
      best = f;
    }
  }
  return best;
}
// The opening's vertices, their positions about their centre, and which eye
// (the side of the centre along the longest axis: from one eye to the other)
// each is of.
struct OpeningGeometry
{
  std::vector<Eigen::Index> Vertices;
  Eigen::MatrixX3d Positions;
  Eigen::Vector3d Horizontal;
  Eigen::Vector3d Across;
  std::vector<int> EyeOf;
};

OpeningGeometry GeometryOf(const Eigen::VectorXd& order, const Eigen::VectorXd& shape)
{
  OpeningGeometry g;
  for (Eigen::Index v = 0; v < order.size(); ++v)
  {
    if (order(v) >= 0)
    {
      g.Vertices.push_back(v);
    }
  }
  const Eigen::Index m = static_cast<Eigen::Index>(g.Vertices.size());
  g.Positions.resize(m, 3);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    g.Positions.row(i) = shape.segment<3>(3 * g.Vertices[static_cast<std::size_t>(i)]).transpose();
  }
  g.Positions = g.Positions.rowwise() - g.Positions.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(g.Positions.transpose() * g.Positions);
  g.Horizontal = axes.eigenvectors().col(2);
  if (g.Horizontal.x() < 0)
  {
    g.Horizontal = -g.Horizontal;
  }
  g.Across = axes.eigenvectors().col(1);
  g.EyeOf.resize(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i)
  {
    g.EyeOf[static_cast<std::size_t>(i)] = g.Positions.row(i).dot(g.Horizontal.transpose()) < 0 ? 0 : 1;
  }
  return g;
}

// The lid's edge as a straight line sweeping each eye: the order fitted by a
// plane per eye, rescaled to 0..1.
void StraightenLid(Eigen::VectorXd& order, const Eigen::VectorXd& shape)
{
  const OpeningGeometry g = GeometryOf(order, shape);
  const Eigen::Index m = static_cast<Eigen::Index>(g.Vertices.size());
  Eigen::VectorXd fitted(m);
  for (int eye = 0; eye < 2; ++eye)
  {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < m; ++i)
    {
      if (g.EyeOf[static_cast<std::size_t>(i)] == eye)
      {
        rows.push_back(i);
      }
    }
    if (rows.size() < 4)
    {
      for (Eigen::Index i : rows)
      {
        fitted(i) = order(g.Vertices[static_cast<std::size_t>(i)]);
      }
      continue;
    }
    Eigen::MatrixXd a(static_cast<Eigen::Index>(rows.size()), 4);
    Eigen::VectorXd h(a.rows());
    for (Eigen::Index r = 0; r < a.rows(); ++r)
    {
      const Eigen::Index i = rows[static_cast<std::size_t>(r)];
      a.row(r) << g.Positions.row(i), 1.0;
      h(r) = order(g.Vertices[static_cast<std::size_t>(i)]);
    }
    const Eigen::VectorXd plane = a.colPivHouseholderQr().solve(h);
    for (Eigen::Index r = 0; r < a.rows(); ++r)
    {
      fitted(rows[static_cast<std::size_t>(r)]) = a.row(r).dot(plane);
    }
  }
  const double least = fitted.minCoeff(), most = fitted.maxCoeff();
  for (Eigen::Index i = 0; i < m; ++i)
  {
    order(g.Vertices[static_cast<std::size_t>(i)]) = most > least ? (fitted(i) - least) / (most - least) : 0.0;
  }
}
} // namespace

EyelidMotion LearnEyelidMotion(const std::vector<RecordedBlink>& blinks, const std::vector<bool>& excluded,
  const Eigen::VectorXd& normals, const EyelidMotionOptions& options)
{
  EyelidMotion m;
  std::vector<const RecordedBlink*> used;
  for (const RecordedBlink& b : blinks)
  {
    if (!b.ClosedShapes.empty())
    {
      used.push_back(&b);
    }
  }
  if (used.empty())
  {
    return m;
  }
  const Eigen::Index n = used.front()->OpenTexture.size();
  for (const RecordedBlink* b : used)
  {
    bool same = b->OpenTexture.size() == n && b->OpenShape.size() == 3 * n &&
      b->ClosedShapes.size() == b->ClosedTextures.size();
    for (std::size_t f = 0; same && f < b->ClosedShapes.size(); ++f)
    {
      same = b->ClosedShapes[f].size() == 3 * n && b->ClosedTextures[f].size() == n;
    }
    if (!same || (!excluded.empty() && static_cast<Eigen::Index>(excluded.size()) != n) ||
      (normals.size() != 0 && normals.size() != 3 * n))
    {
      throw std::runtime_error("the recorded blinks' frames differ in their number of vertices");
    }
  }
  // The shut lid: each blink's most closed frame less its open face, averaged
  // over the blinks where the vertex was seen in both.
  Eigen::VectorXd change = Eigen::VectorXd::Zero(n), displacement = Eigen::VectorXd::Zero(3 * n);
  Eigen::VectorXd seen = Eigen::VectorXd::Zero(n);
  for (const RecordedBlink* b : used)
  {
    const std::size_t f = MostClosedFrame(*b, excluded);
    for (Eigen::Index v = 0; v < n; ++v)
    {
      const double dt = b->ClosedTextures[f](v) - b->OpenTexture(v);
      const Eigen::Vector3d ds = b->ClosedShapes[f].segment<3>(3 * v) - b->OpenShape.segment<3>(3 * v);
      if (std::isfinite(dt) && ds.allFinite())
      {
        change(v) += dt;
        displacement.segment<3>(3 * v) += ds;
        seen(v) += 1.0;
      }
    }
  }
  m.TextureChange = Eigen::VectorXd::Zero(n);
  m.Displacement = Eigen::VectorXd::Zero(3 * n);
  m.Order = Eigen::VectorXd::Constant(n, -1.0);
  // How long each vertex of the opening is covered over the recorded blinks:
  // the lid covers the top first and leaves it last.
  Eigen::VectorXd covered = Eigen::VectorXd::Zero(n), frames = Eigen::VectorXd::Zero(n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (seen(v) == 0 || (!excluded.empty() && excluded[static_cast<std::size_t>(v)]))
    {
      continue;
    }
    const double dt = change(v) / seen(v);
    if (std::abs(dt) < options.MinimumTextureChange)
    {
      continue;
    }
    m.TextureChange(v) = dt;
    m.Displacement.segment<3>(3 * v) = displacement.segment<3>(3 * v) / seen(v);
    if (normals.size() != 0)
    {
      const Eigen::Vector3d normal = normals.segment<3>(3 * v);
      m.Displacement.segment<3>(3 * v) = m.Displacement.segment<3>(3 * v).dot(normal) * normal;
    }
    for (const RecordedBlink* b : used)
    {
      for (const Eigen::VectorXd& texture : b->ClosedTextures)
      {
        const double share = (texture(v) - b->OpenTexture(v)) / dt;
        if (std::isfinite(share))
        {
          covered(v) += std::clamp(share, 0.0, 1.0);
          frames(v) += 1.0;
        }
      }
    }
    m.Order(v) = 0.0;
  }
  double least = 1.0, most = 0.0;
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (m.Order(v) >= 0 && frames(v) > 0)
    {
      covered(v) /= frames(v);
      least = std::min(least, covered(v));
      most = std::max(most, covered(v));
    }
  }
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (m.Order(v) >= 0)
    {
      m.Order(v) = most > least ? (most - covered(v)) / (most - least) : 0.0;
    }
  }
  if (options.StraightLid && !m.IsEmpty())
  {
    // The open face where the blinks saw it: the opening's geometry.
    Eigen::VectorXd openSum = Eigen::VectorXd::Zero(3 * n), openCount = openSum;
    for (const RecordedBlink* b : used)
    {
      for (Eigen::Index i = 0; i < 3 * n; ++i)
      {
        if (std::isfinite(b->OpenShape(i)))
        {
          openSum(i) += b->OpenShape(i);
          openCount(i) += 1.0;
        }
      }
    }
    StraightenLid(m.Order, openSum.cwiseQuotient(openCount.cwiseMax(1.0)));
  }
  m.Blinks = m.IsEmpty() ? 0 : static_cast<int>(used.size());
  return m;
}

EyeAnimator::EyeAnimator(const EyelidMotion& motion, const Eigen::VectorXd& meanShape, const EyelidMotionOptions& options)
  : Motion(motion)
  , Options(options)
{
  if (motion.IsEmpty())
  {
    return;
  }
  if (meanShape.size() != 3 * motion.Order.size())
  {
    throw std::runtime_error("the eyelid motion has " + std::to_string(motion.Order.size()) +
      " vertices and the face " + std::to_string(meanShape.size() / 3));
  }
  const OpeningGeometry g = GeometryOf(motion.Order, meanShape);
  this->Opening = g.Vertices;
  this->EyeOf = g.EyeOf;
  this->Horizontal = g.Horizontal;
  const Eigen::Index m = static_cast<Eigen::Index>(this->Opening.size());
  // Down: where the lid's order grows (least squares h = c + g.p), across
  // Horizontal; the opening's second axis where the order says nothing.
  Eigen::MatrixXd a(m, 4);
  a << g.Positions, Eigen::VectorXd::Ones(m);
  Eigen::VectorXd h(m);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    h(i) = motion.Order(this->Opening[static_cast<std::size_t>(i)]);
  }
  Eigen::Vector3d down = a.colPivHouseholderQr().solve(h).head<3>();
  down -= down.dot(this->Horizontal) * this->Horizontal;
  if (down.norm() < 1e-9)
  {
    down = -g.Across;
  }
  this->Up = -down.normalized();
  this->Plane.resize(m, 2);
  this->Plane.col(0) = g.Positions * this->Horizontal;
  this->Plane.col(1) = g.Positions * this->Up;
  // The spacing of the opening's vertices: a displaced point farther than it
  // from every vertex of its eye lies outside the opening.
  std::vector<double> nearest;
  for (Eigen::Index i = 0; i < m; ++i)
  {
    double d = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < m; ++j)
    {
      if (j != i)
      {
        d = std::min(d, (this->Plane.row(i) - this->Plane.row(j)).norm());
      }
    }
    nearest.push_back(d);
  }
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
  this->Spacing = nearest[nearest.size() / 2];
}

void EyeAnimator::Apply(const EyeState& state, Eigen::Ref<Eigen::VectorXd> shape, Eigen::Ref<Eigen::VectorXd> texture) const
{
  const Eigen::Index m = static_cast<Eigen::Index>(this->Opening.size());
  if (m == 0)
  {
    return;
  }
  const EyelidMotionOptions& o = this->Options;
  const double followed = o.LidFollowsGaze * std::clamp(-state.GazeY / o.GazeDownForLid, 0.0, 1.0);
  const double closure = std::clamp(std::max(state.Closure, followed), 0.0, 1.0);
  // The open eyes moved by the gaze: each vertex takes the open texture of
  // where the iris was before it moved, from the same eye's vertices.
  const Eigen::Vector2d shift(o.EyeRadius * std::sin(state.GazeX * Degree), o.EyeRadius * std::sin(state.GazeY * Degree));
  Eigen::VectorXd open(m);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    open(i) = texture(this->Opening[static_cast<std::size_t>(i)]);
  }
  Eigen::VectorXd moved = open;
  if (shift.norm() > 1e-9)
  {
    // What shows where the iris has left the opening: the white of that eye.
    double sclera[2];
    for (int eye = 0; eye < 2; ++eye)
    {
      std::vector<double> values;
      for (Eigen::Index i = 0; i < m; ++i)
      {
        if (this->EyeOf[static_cast<std::size_t>(i)] == eye)
        {
          values.push_back(open(i));
        }
      }
      const std::size_t k = values.empty() ? 0 : static_cast<std::size_t>(ScleraQuantile * (values.size() - 1));
      if (!values.empty())
      {
        std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
      }
      sclera[eye] = values.empty() ? 0.0 : values[k];
    }
    std::vector<std::pair<double, Eigen::Index>> nearest;
    for (Eigen::Index i = 0; i < m; ++i)
    {
      const Eigen::Vector2d from = this->Plane.row(i).transpose() - shift;
      nearest.clear();
      for (Eigen::Index j = 0; j < m; ++j)
      {
        if (this->EyeOf[static_cast<std::size_t>(j)] == this->EyeOf[static_cast<std::size_t>(i)])
        {
          nearest.emplace_back((this->Plane.row(j).transpose() - from).squaredNorm(), j);
        }
      }
      const std::size_t k = std::min<std::size_t>(TextureNeighbours, nearest.size());
      std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(k), nearest.end());
      if (std::sqrt(nearest.front().first) > this->Spacing)
      {
        moved(i) = sclera[this->EyeOf[static_cast<std::size_t>(i)]];
        continue;
      }
      double sum = 0.0, weights = 0.0;
      for (std::size_t c = 0; c < k; ++c)
      {
        const double w = 1.0 / (std::sqrt(nearest[c].first) + 1e-6);
        sum += w * open(nearest[c].second);
        weights += w;
      }
      moved(i) = sum / weights;
    }
  }
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const Eigen::Index v = this->Opening[static_cast<std::size_t>(i)];
    const double h = this->Motion.Order(v);
    const double lid = o.LidEdge > 0 ? std::clamp((closure - h * (1.0 - o.LidEdge)) / o.LidEdge, 0.0, 1.0)
                                     : (closure >= h && closure > 0 ? 1.0 : 0.0);
    shape.segment<3>(3 * v) += lid * this->Motion.Displacement.segment<3>(3 * v);
    texture(v) = (1.0 - lid) * moved(i) + lid * (open(i) + this->Motion.TextureChange(v));
  }
}

void EyelidMotionToPolyData(const EyelidMotion& motion, vtkPolyData* model)
{
  const Eigen::Index n = motion.Order.size();
  if (n != model->GetNumberOfPoints())
  {
    throw std::runtime_error("the eyelid motion has " + std::to_string(n) + " vertices and the model " +
      std::to_string(model->GetNumberOfPoints()));
  }
  vtkNew<vtkDoubleArray> displacement, change, order;
  displacement->SetName(EyelidDisplacement);
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  change->SetName(EyelidTextureChange);
  change->SetNumberOfTuples(n);
  order->SetName(EyelidOrder);
  order->SetNumberOfTuples(n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      displacement->SetComponent(v, c, motion.Displacement(3 * v + c));
    }
    change->SetValue(v, motion.TextureChange(v));
    order->SetValue(v, motion.Order(v));
  }
  model->GetPointData()->AddArray(displacement);
  model->GetPointData()->AddArray(change);
  model->GetPointData()->AddArray(order);
  vtkNew<vtkIntArray> blinks;
  blinks->SetName(EyelidBlinks);
  blinks->InsertNextValue(motion.Blinks);
  model->GetFieldData()->AddArray(blinks);
}

EyelidMotion EyelidMotionOf(vtkPolyData* model)
{
  EyelidMotion m;
  vtkDataArray* displacement = model->GetPointData()->GetArray(EyelidDisplacement);
  vtkDataArray* change = model->GetPointData()->GetArray(EyelidTextureChange);
  vtkDataArray* order = model->GetPointData()->GetArray(EyelidOrder);
  if (!displacement && !change && !order)
  {
    return m;
  }
  const vtkIdType n = model->GetNumberOfPoints();
  if (!displacement || !change || !order || displacement->GetNumberOfComponents() != 3 ||
    change->GetNumberOfComponents() != 1 || order->GetNumberOfComponents() != 1 ||
    displacement->GetNumberOfTuples() != n || change->GetNumberOfTuples() != n || order->GetNumberOfTuples() != n)
  {
    throw std::runtime_error(std::string("the model's eyelid motion is incomplete (") + EyelidDisplacement + ", " +
      EyelidTextureChange + " and " + EyelidOrder + ", one value per vertex)");
  }
  m.Displacement.resize(3 * n);
  m.TextureChange.resize(n);
  m.Order.resize(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      m.Displacement(3 * v + c) = displacement->GetComponent(v, c);
    }
    m.TextureChange(v) = change->GetComponent(v, 0);
    m.Order(v) = order->GetComponent(v, 0);
  }
  vtkDataArray* blinks = vtkDataArray::SafeDownCast(model->GetFieldData()->GetAbstractArray(EyelidBlinks));
  m.Blinks = blinks && blinks->GetNumberOfTuples() > 0 ? static_cast<int>(blinks->GetTuple1(0)) : 0;
  return m;
}
} // namespace articulate
