#include "MeshRasterizer.h"

#include <algorithm>
#include <cmath>

namespace articulate
{
Vector3 PinholeView::ToView(const Vector3& p) const
{
  return { R[0] * p[0] + R[1] * p[1] + R[2] * p[2] + T[0], R[3] * p[0] + R[4] * p[1] + R[5] * p[2] + T[1],
    R[6] * p[0] + R[7] * p[1] + R[8] * p[2] + T[2] };
}

void PinholeView::Project(const Vector3& q, double& u, double& v) const
{
  u = this->Fx * q[0] / q[2] + this->Cx;
  v = this->Fy * q[1] / q[2] + this->Cy;
}

std::vector<Triangle> Triangulate(const std::vector<std::vector<long long>>& cells)
{
  std::vector<Triangle> triangles;
  for (const auto& c : cells)
  {
    for (std::size_t k = 1; k + 1 < c.size(); ++k)
    {
      triangles.push_back({ c[0], c[k], c[k + 1] });
    }
  }
  return triangles;
}

RasterImage RasterizeMesh(
  const std::vector<Vector3>& points, const std::vector<Triangle>& triangles, const PinholeView& view)
{
  RasterImage image;
  RasterizeMesh(points, triangles, view, image);
  return image;
}

void RasterizeMesh(const std::vector<Vector3>& points, const std::vector<Triangle>& triangles,
  const PinholeView& view, RasterImage& image)
{
  image.Width = view.Width;
  image.Height = view.Height;
  const std::size_t n = static_cast<std::size_t>(view.Width) * view.Height;
  image.Depth.assign(n, std::numeric_limits<float>::infinity());
  image.Triangle.assign(n, -1);
  image.U.assign(n, 0.0f);
  image.V.assign(n, 0.0f);
  std::vector<Vector3> viewPoints(points.size());
  std::vector<double> pu(points.size()), pv(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    viewPoints[i] = view.ToView(points[i]);
    if (viewPoints[i][2] > 1e-6)
    {
      view.Project(viewPoints[i], pu[i], pv[i]);
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    const double z0 = viewPoints[tri[0]][2], z1 = viewPoints[tri[1]][2], z2 = viewPoints[tri[2]][2];
    if (z0 <= 1e-6 || z1 <= 1e-6 || z2 <= 1e-6)
    {
      continue; // behind the view: not in this scene
    }
    const double x0 = pu[tri[0]], y0 = pv[tri[0]], x1 = pu[tri[1]], y1 = pv[tri[1]], x2 = pu[tri[2]],
                 y2 = pv[tri[2]];
    const double area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if (std::abs(area) < 1e-12)
    {
      continue;
    }
    const int iMin = std::max(0, static_cast<int>(std::ceil(std::min({ x0, x1, x2 }))));
    const int iMax = std::min(view.Width - 1, static_cast<int>(std::floor(std::max({ x0, x1, x2 }))));
    const int jMin = std::max(0, static_cast<int>(std::ceil(std::min({ y0, y1, y2 }))));
    const int jMax = std::min(view.Height - 1, static_cast<int>(std::floor(std::max({ y0, y1, y2 }))));
    // Edge functions are linear in i: step them along a row instead of
    // recomputing them at every pixel.
    const double inverseArea = 1.0 / area;
    const double d1i = (y2 - y0) * inverseArea, d2i = -(y1 - y0) * inverseArea;
    const double inv0 = 1.0 / z0, inv1 = 1.0 / z1, inv2 = 1.0 / z2;
    for (int j = jMin; j <= jMax; ++j)
    {
      double b1 = ((iMin - x0) * (y2 - y0) - (x2 - x0) * (j - y0)) * inverseArea;
      double b2 = ((x1 - x0) * (j - y0) - (iMin - x0) * (y1 - y0)) * inverseArea;
      std::size_t k = static_cast<std::size_t>(j) * view.Width + iMin;
      for (int i = iMin; i <= iMax; ++i, ++k, b1 += d1i, b2 += d2i)
      {
        const double b0 = 1.0 - b1 - b2;
        if (b0 < -1e-9 || b1 < -1e-9 || b2 < -1e-9)
        {
          continue;
        }
        // Perspective-correct weights: interpolate 1/z in screen space.
        const double w0 = b0 * inv0, w1 = b1 * inv1, w2 = b2 * inv2;
        const double z = 1.0 / (w0 + w1 + w2);
        if (z < image.Depth[k])
        {
          image.Depth[k] = static_cast<float>(z);
          image.Triangle[k] = static_cast<int>(t);
          image.U[k] = static_cast<float>(w1 * z);
          image.V[k] = static_cast<float>(w2 * z);
        }
      }
    }
  }
}
} // namespace articulate
