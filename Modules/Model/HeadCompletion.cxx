#include "HeadCompletion.h"

#include "ArticulateSmoothstep.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace articulate
{
namespace
{
// The border is sampled at least this densely (mm) for its distances.
constexpr double BorderSampling = 0.5;

Eigen::Index Find(std::vector<Eigen::Index>& parent, Eigen::Index i)
{
  while (parent[static_cast<std::size_t>(i)] != i)
  {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}
} // namespace

std::vector<Eigen::Index> OuterBoundary(const Triangles& triangles)
{
  std::map<std::pair<Eigen::Index, Eigen::Index>, int> edges;
  Eigen::Index n = 0;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Index a = t[k], b = t[(k + 1) % 3];
      ++edges[{ std::min(a, b), std::max(a, b) }];
      n = std::max(n, std::max(a, b) + 1);
    }
  }
  std::vector<Eigen::Index> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::pair<Eigen::Index, Eigen::Index>> boundary;
  for (const auto& e : edges)
  {
    if (e.second == 1)
    {
      boundary.push_back(e.first);
      parent[static_cast<std::size_t>(Find(parent, e.first.first))] = Find(parent, e.first.second);
    }
  }
  std::map<Eigen::Index, int> loopEdges;
  for (const auto& e : boundary)
  {
    ++loopEdges[Find(parent, e.first)];
  }
  Eigen::Index outer = -1;
  int most = 0;
  for (const auto& l : loopEdges)
  {
    if (l.second > most)
    {
      most = l.second;
      outer = l.first;
    }
  }
  std::vector<Eigen::Index> out;
  for (const auto& e : boundary)
  {
    if (Find(parent, e.first) == outer)
    {
      out.push_back(e.first);
      out.push_back(e.second);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

HeadCompletionWeights CompletionWeights(const Eigen::Ref<const Eigen::VectorXd>& head, const Eigen::Matrix3Xd& face,
  const Triangles& faceTriangles, const HeadCompletionOptions& options)
{
  if (faceTriangles.empty())
  {
    throw std::runtime_error("the face has no triangles to complete");
  }
  // The outer border, sampled along its edges.
  const std::vector<Eigen::Index> border = OuterBoundary(faceTriangles);
  std::vector<bool> onBorder(static_cast<std::size_t>(face.cols()), false);
  for (Eigen::Index b : border)
  {
    onBorder[static_cast<std::size_t>(b)] = true;
  }
  vtkNew<vtkPoints> samples;
  samples->SetDataTypeToDouble();
  for (const auto& t : faceTriangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Index a = t[k], b = t[(k + 1) % 3];
      if (!onBorder[static_cast<std::size_t>(a)] || !onBorder[static_cast<std::size_t>(b)])
      {
        continue;
      }
      const Eigen::Vector3d pa = face.col(a), pb = face.col(b);
      const int steps = std::max(1, static_cast<int>(std::ceil((pb - pa).norm() / BorderSampling)));
      for (int s = 0; s <= steps; ++s)
      {
        const Eigen::Vector3d p = pa + (pb - pa) * (static_cast<double>(s) / steps);
        samples->InsertNextPoint(p.data());
      }
    }
  }
  vtkNew<vtkPolyData> borderSet;
  borderSet->SetPoints(samples);
  vtkNew<vtkStaticPointLocator> borderLocator;
  const bool hasBorder = samples->GetNumberOfPoints() > 0;
  if (hasBorder)
  {
    borderLocator->SetDataSet(borderSet);
    borderLocator->BuildLocator();
  }
  const Eigen::Index n = head.size() / 3;
  const Eigen::Matrix3Xd headPoints = PointsOf(head);
  Eigen::VectorXd faceShape = Eigen::Map<const Eigen::VectorXd>(face.data(), face.size());
  std::vector<double> distances;
  HeadCompletionWeights out;
  const double reach = std::max(options.ProjectionTolerance, options.BorderWidth + options.BackBlendDistance) +
    options.BackBlendDistance;
  out.OnFace = ClosestSurfacePoints(faceTriangles, faceShape, headPoints, reach, &distances);
  out.FaceShare.assign(static_cast<std::size_t>(n), 0.0);
  out.MeanShare.assign(static_cast<std::size_t>(n), 0.0);
  for (Eigen::Index j = 0; j < n; ++j)
  {
    const auto u = static_cast<std::size_t>(j);
    const double d = distances[u];
    if (options.BackBlendDistance > 0)
    {
      out.MeanShare[u] = std::isfinite(d) ? Smoothstep((d - options.BorderWidth) / options.BackBlendDistance) : 1.0;
    }
    if (!out.OnFace[u].IsValid() || d > options.ProjectionTolerance)
    {
      out.OnFace[u] = SurfacePoint();
      continue;
    }
    double toBorder = options.BorderWidth;
    if (hasBorder)
    {
      const Eigen::Vector3d p = out.OnFace[u].On(faceShape);
      double q[3];
      const vtkIdType nearest = borderLocator->FindClosestPoint(p.data());
      samples->GetPoint(nearest, q);
      toBorder = (p - Eigen::Vector3d(q[0], q[1], q[2])).norm();
    }
    out.FaceShare[u] = Smoothstep(toBorder / options.BorderWidth);
  }
  return out;
}
} // namespace articulate
