// The CGAL peer of the Preprocessing benchmark: a scan frame's valid pixels
// as a triangle mesh (two triangles per 2x2 block of valid pixels), each hole
// the frame encloses closed by
// CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole, and the
// filled surface rasterized back into the hole's pixels through the camera.
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <set>
#include <vector>

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<float> FillHolesWithCGAL(const std::vector<float>& x, const std::vector<float>& y,
  const std::vector<float>& z, const std::vector<std::uint8_t>& valid, const std::vector<std::uint8_t>& hole, int w,
  int h, double fx, double fy, double cx, double cy, double& seconds)
{
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<float> out(n, std::numeric_limits<float>::quiet_NaN());
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex(n, Mesh::null_vertex());
  for (std::size_t k = 0; k < n; ++k)
  {
    if (valid[k] && !hole[k])
    {
      vertex[k] = mesh.add_vertex(Kernel::Point_3(x[k], y[k], z[k]));
    }
  }
  for (int j = 0; j + 1 < h; ++j)
  {
    for (int i = 0; i + 1 < w; ++i)
    {
      const std::size_t a = static_cast<std::size_t>(j) * w + i, b = a + 1, c = a + w, d = c + 1;
      if (vertex[a] != Mesh::null_vertex() && vertex[b] != Mesh::null_vertex() && vertex[c] != Mesh::null_vertex() &&
        vertex[d] != Mesh::null_vertex())
      {
        mesh.add_face(vertex[a], vertex[b], vertex[d]); // null where it would be non-manifold: left out
        mesh.add_face(vertex[a], vertex[d], vertex[c]);
      }
    }
  }
  // The border cycles next to a hole pixel are the holes' rims.
  std::vector<std::size_t> pixelOf(mesh.number_of_vertices());
  for (std::size_t k = 0; k < n; ++k)
  {
    if (vertex[k] != Mesh::null_vertex())
    {
      pixelOf[vertex[k]] = k;
    }
  }
  auto nextToHole = [&](std::size_t k) {
    const int i = static_cast<int>(k % w), j = static_cast<int>(k / w);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
      {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < w && b < h && hole[static_cast<std::size_t>(b) * w + a])
        {
          return true;
        }
      }
    return false;
  };
  std::set<Mesh::Halfedge_index> seen;
  std::vector<Mesh::Halfedge_index> rims;
  for (auto he : mesh.halfedges())
  {
    if (!mesh.is_border(he) || seen.count(he))
    {
      continue;
    }
    bool rim = false;
    std::size_t length = 0;
    for (auto c : CGAL::halfedges_around_face(he, mesh))
    {
      seen.insert(c);
      rim = rim || nextToHole(pixelOf[mesh.source(c)]);
      ++length;
    }
    if (rim && length < 4000)
    {
      rims.push_back(he);
    }
  }
  std::vector<Mesh::Face_index> added;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto he : rims)
  {
    if (!mesh.is_border(he))
    {
      continue; // closed by an earlier rim's filling
    }
    std::vector<Mesh::Face_index> faces;
    std::vector<Mesh::Vertex_index> vertices;
    PMP::triangulate_refine_and_fair_hole(mesh, he, std::back_inserter(faces), std::back_inserter(vertices));
    added.insert(added.end(), faces.begin(), faces.end());
  }
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Rasterize the added faces into the hole pixels (VTK row j is camera row h - 1 - j).
  for (auto f : added)
  {
    double u[3], v[3], d[3];
    int q = 0;
    for (auto vi : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      const auto& p = mesh.point(vi);
      u[q] = fx * p.x() / p.z() + cx;
      v[q] = fy * p.y() / p.z() + cy;
      d[q] = p.z();
      if (++q == 3)
      {
        break;
      }
    }
    const double area = (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]);
    if (q < 3 || std::abs(area) < 1e-12)
    {
      continue;
    }
    const int u0 = std::max(0, static_cast<int>(std::floor(std::min({ u[0], u[1], u[2] }))));
    const int u1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({ u[0], u[1], u[2] }))));
    const int v0 = std::max(0, static_cast<int>(std::floor(std::min({ v[0], v[1], v[2] }))));
    const int v1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({ v[0], v[1], v[2] }))));
    for (int cv = v0; cv <= v1; ++cv)
    {
      for (int cu = u0; cu <= u1; ++cu)
      {
        const double b1 = ((cu - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (cv - v[0])) / area;
        const double b2 = ((u[1] - u[0]) * (cv - v[0]) - (cu - u[0]) * (v[1] - v[0])) / area;
        const double b0 = 1 - b1 - b2;
        if (b0 < -1e-9 || b1 < -1e-9 || b2 < -1e-9)
        {
          continue;
        }
        const std::size_t k = static_cast<std::size_t>(h - 1 - cv) * w + cu;
        if (hole[k])
        {
          out[k] = static_cast<float>(b0 * d[0] + b1 * d[1] + b2 * d[2]);
        }
      }
    }
  }
  return out;
}
