#include "SurfaceDefects.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <Eigen/Dense>

#include <algorithm>
#include <map>
#include <utility>

namespace articulate
{
namespace
{
// Below this share of the squared bounding-box diagonal a polygon has no area
// (rounding of coordinates that coincide).
constexpr double NoAreaShare = 1e-12;
} // namespace

SurfaceDefects FindSurfaceDefects(vtkPolyData* mesh)
{
  SurfaceDefects defects;
  double bounds[6];
  mesh->GetBounds(bounds);
  const double diagonal2 = (bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]);
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    const vtkIdType n = ids->GetNumberOfIds();
    if (n < 3)
    {
      continue;
    }
    ++defects.Polygons;
    Eigen::Vector3d first, a, b, area = Eigen::Vector3d::Zero();
    mesh->GetPoint(ids->GetId(0), first.data());
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      mesh->GetPoint(ids->GetId(k), a.data());
      mesh->GetPoint(ids->GetId(k + 1), b.data());
      area += (a - first).cross(b - first);
    }
    defects.Degenerate += 0.5 * area.norm() <= NoAreaShare * diagonal2;
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType u = ids->GetId(k), v = ids->GetId((k + 1) % n);
      ++edges[{ std::min(u, v), std::max(u, v) }];
    }
  }
  for (const auto& edge : edges)
  {
    defects.NonManifoldEdges += edge.second > 2;
  }
  return defects;
}
} // namespace articulate
