#include "MeshNormals.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace articulate
{
namespace
{
Eigen::Vector3d Vertex(const std::vector<float>& positions, std::uint32_t v)
{
  return Eigen::Vector3d(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
}
} // namespace

std::vector<float> VertexNormals(const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles)
{
  const std::size_t n = positions.size() / 3;
  std::vector<Eigen::Vector3d> sums(n, Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const Eigen::Vector3d a = Vertex(positions, triangles[t]);
    // Twice the area times the unit normal: the area weighting comes free.
    const Eigen::Vector3d cross =
      (Vertex(positions, triangles[t + 1]) - a).cross(Vertex(positions, triangles[t + 2]) - a);
    for (int c = 0; c < 3; ++c)
    {
      sums[triangles[t + c]] += cross;
    }
  }
  std::vector<float> normals(3 * n);
  for (std::size_t v = 0; v < n; ++v)
  {
    const double length = sums[v].norm();
    const Eigen::Vector3d unit = length > 0.0 ? Eigen::Vector3d(sums[v] / length) : Eigen::Vector3d::UnitZ();
    for (int c = 0; c < 3; ++c)
    {
      normals[3 * v + c] = static_cast<float>(unit(c));
    }
  }
  return normals;
}

bool FacingAwayFromOrigin(const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles)
{
  double facing = 0.0;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const Eigen::Vector3d a = Vertex(positions, triangles[t]);
    const Eigen::Vector3d b = Vertex(positions, triangles[t + 1]);
    const Eigen::Vector3d c = Vertex(positions, triangles[t + 2]);
    facing += (b - a).cross(c - a).dot((a + b + c) / 3.0);
  }
  return facing > 0.0;
}
} // namespace articulate
