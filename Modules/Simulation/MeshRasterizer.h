/**
 * @file MeshRasterizer.h
 * @brief A z-buffer for triangle meshes seen by a pinhole camera (or projector).
 *
 * Plain C++ kernel of the virtual scanner: which triangle each pixel sees,
 * where on it (perspective-correct barycentric coordinates) and how far
 * (camera z). The camera follows OpenCV's convention: x right, y down, z
 * forward; pixel (i, j) is sampled at image coordinates (i, j), so a point
 * X in camera coordinates lands at u = fx X/Z + cx, v = fy Y/Z + cy.
 */
#ifndef MeshRasterizer_h
#define MeshRasterizer_h

#include "ArticulateSimulationModule.h" // For export macro

#include <array>  // For std::array
#include <limits> // For infinity
#include <vector> // For std::vector

namespace articulate
{
using Vector3 = std::array<double, 3>;
using Triangle = std::array<long long, 3>;

struct ARTICULATESIMULATION_EXPORT PinholeView
{
  int Width = 640;
  int Height = 480;
  double Fx = 800.0, Fy = 800.0, Cx = 319.5, Cy = 239.5;
  /// World to view: X_view = R X_world + T (R row major).
  std::array<double, 9> R{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  Vector3 T{ { 0, 0, 0 } };

  Vector3 ToView(const Vector3& world) const;
  /// Image coordinates of a view point (Z > 0).
  void Project(const Vector3& view, double& u, double& v) const;
};

struct ARTICULATESIMULATION_EXPORT RasterImage
{
  int Width = 0, Height = 0;
  /// View-space depth per pixel; infinity where nothing is seen.
  std::vector<float> Depth;
  /// Index of the triangle seen, -1 for none.
  std::vector<int> Triangle;
  /// Barycentric weights of the triangle's 2nd and 3rd vertex.
  std::vector<float> U, V;
};

/// Rasterizes triangles of world points; nearest surface wins.
ARTICULATESIMULATION_EXPORT RasterImage RasterizeMesh(const std::vector<Vector3>& points,
  const std::vector<Triangle>& triangles, const PinholeView& view);
/// The same into `image`, reusing its memory (many frames, no allocation churn).
ARTICULATESIMULATION_EXPORT void RasterizeMesh(const std::vector<Vector3>& points,
  const std::vector<Triangle>& triangles, const PinholeView& view, RasterImage& image);

/// Triangles of a polygon list (fans: quads give two).
ARTICULATESIMULATION_EXPORT std::vector<Triangle> Triangulate(const std::vector<std::vector<long long>>& cells);
} // namespace articulate

#endif
