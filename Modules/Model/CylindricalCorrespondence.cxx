#include "CylindricalCorrespondence.h"

#include "OpticalFlowEstimation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace articulate
{
namespace
{
// The map's grid: phi (radians) along x, height (mm) along y.
struct Grid
{
  double Phi0 = 0.0, PhiStep = 0.0, H0 = 0.0, HStep = 0.0;
  int Width = 0, Height = 0;
  Eigen::Vector2d Axis = Eigen::Vector2d::Zero();

  // Cell coordinates (continuous) and radius of a point.
  Eigen::Vector3d Project(const Eigen::Vector3d& p) const
  {
    const double dx = p[0] - this->Axis[0], dz = p[2] - this->Axis[1];
    return { (std::atan2(dx, dz) - this->Phi0) / this->PhiStep, (p[1] - this->H0) / this->HStep, std::hypot(dx, dz) };
  }
};

// A surface rasterized into the grid: per cell the outermost surface's
// radius and its triangle.
struct Raster
{
  std::vector<float> Radius;
  std::vector<std::uint8_t> Valid;
  std::vector<int> Triangle;
};

Raster Rasterize(const Grid& grid, const Triangles& triangles, const Eigen::Matrix3Xd& points)
{
  const std::size_t cells = static_cast<std::size_t>(grid.Width) * static_cast<std::size_t>(grid.Height);
  Raster r;
  r.Radius.assign(cells, 0.0f);
  r.Valid.assign(cells, 0);
  r.Triangle.assign(cells, -1);
  std::vector<Eigen::Vector3d> projected(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i)
  {
    projected[static_cast<std::size_t>(i)] = grid.Project(points.col(i));
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Eigen::Vector3d& a = projected[static_cast<std::size_t>(triangles[t][0])];
    const Eigen::Vector3d& b = projected[static_cast<std::size_t>(triangles[t][1])];
    const Eigen::Vector3d& c = projected[static_cast<std::size_t>(triangles[t][2])];
    // A triangle across the back seam (phi jumping by 2 pi) is not drawn.
    if (std::max({ a[0], b[0], c[0] }) - std::min({ a[0], b[0], c[0] }) > 0.25 * grid.Width)
    {
      continue;
    }
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (std::abs(area) < 1e-12)
    {
      continue;
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({ a[0], b[0], c[0] }))));
    const int x1 = std::min(grid.Width - 1, static_cast<int>(std::ceil(std::max({ a[0], b[0], c[0] }))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({ a[1], b[1], c[1] }))));
    const int y1 = std::min(grid.Height - 1, static_cast<int>(std::ceil(std::max({ a[1], b[1], c[1] }))));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        const double wb = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / area;
        const double wc = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / area;
        const double wa = 1.0 - wb - wc;
        if (wa < 0 || wb < 0 || wc < 0)
        {
          continue;
        }
        const double radius = wa * a[2] + wb * b[2] + wc * c[2];
        const std::size_t cell = static_cast<std::size_t>(y) * static_cast<std::size_t>(grid.Width) +
          static_cast<std::size_t>(x);
        if (!r.Valid[cell] || radius > r.Radius[cell])
        {
          r.Radius[cell] = static_cast<float>(radius);
          r.Valid[cell] = 1;
          r.Triangle[cell] = static_cast<int>(t);
        }
      }
    }
  }
  return r;
}

double Sample(const std::vector<float>& channel, int width, int height, double x, double y)
{
  x = std::min(std::max(x, 0.0), width - 1.0);
  y = std::min(std::max(y, 0.0), height - 1.0);
  const int x0 = std::min(static_cast<int>(x), width - 2 < 0 ? 0 : width - 2);
  const int y0 = std::min(static_cast<int>(y), height - 2 < 0 ? 0 : height - 2);
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int i, int j) {
    return static_cast<double>(channel[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
      static_cast<std::size_t>(i)]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}
} // namespace

std::vector<SurfacePoint> CylindricalCorrespondence(const Eigen::Matrix3Xd& face, const Triangles& faceSurface,
  const Eigen::Ref<const Eigen::VectorXd>& head, const Triangles& headSurface, const Eigen::Vector2d& axis,
  const CylindricalCorrespondenceOptions& options)
{
  if (face.cols() == 0 || faceSurface.empty() || headSurface.empty())
  {
    throw std::runtime_error("no surface to put in correspondence");
  }
  // The grid spans the face with a margin; phi steps of CellSize at the
  // face's mean radius.
  Grid grid;
  grid.Axis = axis;
  double phiMin = std::numeric_limits<double>::infinity(), phiMax = -phiMin, hMin = phiMin, hMax = -phiMin, radius = 0.0;
  for (Eigen::Index j = 0; j < face.cols(); ++j)
  {
    const double dx = face(0, j) - axis[0], dz = face(2, j) - axis[1];
    const double phi = std::atan2(dx, dz);
    phiMin = std::min(phiMin, phi);
    phiMax = std::max(phiMax, phi);
    hMin = std::min(hMin, face(1, j));
    hMax = std::max(hMax, face(1, j));
    radius += std::hypot(dx, dz) / static_cast<double>(face.cols());
  }
  const double margin = 10.0 * options.CellSize;
  grid.HStep = options.CellSize;
  grid.PhiStep = options.CellSize / std::max(radius, 1.0);
  grid.Phi0 = phiMin - margin / std::max(radius, 1.0);
  grid.H0 = hMin - margin;
  grid.Width = static_cast<int>(std::ceil((phiMax - phiMin) / grid.PhiStep + 2 * margin / options.CellSize)) + 1;
  grid.Height = static_cast<int>(std::ceil((hMax - hMin + 2 * margin) / grid.HStep)) + 1;

  const Eigen::Matrix3Xd headPoints = PointsOf(head);
  const Raster faceMap = Rasterize(grid, faceSurface, face), headMap = Rasterize(grid, headSurface, headPoints);
  FlowMap a, b;
  a.Width = b.Width = grid.Width;
  a.Height = b.Height = grid.Height;
  a.Channels = { faceMap.Radius };
  a.Valid = faceMap.Valid;
  b.Channels = { headMap.Radius };
  b.Valid = headMap.Valid;
  FlowOptions flowOptions;
  flowOptions.Levels = options.Levels;
  flowOptions.Laplacian = options.Laplacian;
  const FlowField flow = EstimateFlow(a, b, flowOptions);

  std::vector<SurfacePoint> out(static_cast<std::size_t>(face.cols()));
  for (Eigen::Index j = 0; j < face.cols(); ++j)
  {
    const Eigen::Vector3d p = grid.Project(face.col(j));
    const double x = p[0] + Sample(flow.U, grid.Width, grid.Height, p[0], p[1]);
    const double y = p[1] + Sample(flow.V, grid.Width, grid.Height, p[0], p[1]);
    const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
    if (cx < 0 || cy < 0 || cx >= grid.Width || cy >= grid.Height)
    {
      continue;
    }
    const int t = headMap.Triangle[static_cast<std::size_t>(cy) * static_cast<std::size_t>(grid.Width) +
      static_cast<std::size_t>(cx)];
    if (t < 0)
    {
      continue;
    }
    // The barycentric weights of the landing point in the triangle's projection.
    const auto& tri = headSurface[static_cast<std::size_t>(t)];
    const Eigen::Vector3d pa = grid.Project(headPoints.col(tri[0])), pb = grid.Project(headPoints.col(tri[1])),
                          pc = grid.Project(headPoints.col(tri[2]));
    const double area = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pc[0] - pa[0]) * (pb[1] - pa[1]);
    double wb = ((x - pa[0]) * (pc[1] - pa[1]) - (pc[0] - pa[0]) * (y - pa[1])) / area;
    double wc = ((pb[0] - pa[0]) * (y - pa[1]) - (x - pa[0]) * (pb[1] - pa[1])) / area;
    wb = std::min(1.0, std::max(0.0, wb));
    wc = std::min(1.0 - wb, std::max(0.0, wc));
    SurfacePoint& s = out[static_cast<std::size_t>(j)];
    s.Vertices = { tri[0], tri[1], tri[2] };
    s.Weights = { 1.0 - wb - wc, wb, wc };
  }
  return out;
}
} // namespace articulate
