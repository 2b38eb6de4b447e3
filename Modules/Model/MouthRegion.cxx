#include "MouthRegion.h"

#include "vtkArticulateArrayNames.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace articulate
{
namespace
{
vtkIdType Root(std::vector<vtkIdType>& parent, vtkIdType v)
{
  while (parent[static_cast<std::size_t>(v)] != v)
  {
    parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    v = parent[static_cast<std::size_t>(v)];
  }
  return v;
}
} // namespace

Eigen::VectorXd FindLipstickRegion(vtkPolyData* face, const LipstickRegionOptions& options)
{
  vtkDataArray* texture = face ? face->GetPointData()->GetArray(names::Texture) : nullptr;
  if (!texture || !face->GetPolys() || face->GetPolys()->GetNumberOfCells() == 0)
  {
    throw std::runtime_error("the reference face has no Texture or no polygons: the mouth region cannot be found "
                             "(give --region face or a region file)");
  }
  const vtkIdType n = face->GetNumberOfPoints();
  std::vector<double> values(static_cast<std::size_t>(n));
  for (vtkIdType v = 0; v < n; ++v)
  {
    values[static_cast<std::size_t>(v)] = texture->GetTuple1(v);
  }
  std::vector<double> sorted = values;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double threshold = options.Contrast * sorted[sorted.size() / 2];
  // Bright vertices joined along the edges of the polygons they share.
  std::vector<vtkIdType> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto bright = [&](vtkIdType v) { return values[static_cast<std::size_t>(v)] > threshold; };
  vtkCellArray* polys = face->GetPolys();
  vtkNew<vtkIdList> cell;
  for (polys->InitTraversal(); polys->GetNextCell(cell);)
  {
    for (vtkIdType i = 0; i < cell->GetNumberOfIds(); ++i)
    {
      const vtkIdType a = cell->GetId(i), b = cell->GetId((i + 1) % cell->GetNumberOfIds());
      if (bright(a) && bright(b))
      {
        parent[static_cast<std::size_t>(Root(parent, a))] = Root(parent, b);
      }
    }
  }
  std::vector<vtkIdType> size(static_cast<std::size_t>(n), 0);
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (bright(v))
    {
      ++size[static_cast<std::size_t>(Root(parent, v))];
    }
  }
  const vtkIdType largest = static_cast<vtkIdType>(std::max_element(size.begin(), size.end()) - size.begin());
  if (size[static_cast<std::size_t>(largest)] < options.MinimumVertices)
  {
    throw std::runtime_error("no lipstick on the reference face (no bright patch of " +
      std::to_string(options.MinimumVertices) + " vertices or more): give --region face or a region file");
  }
  // The largest patch, and the other bright patches within Margin of it:
  // the lipstick of the other lip, or of a lip the mesh's grid cuts in two.
  auto point = [face](vtkIdType v) {
    double p[3];
    face->GetPoint(v, p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  std::vector<Eigen::Vector3d> core;
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (bright(v) && Root(parent, v) == largest)
    {
      core.push_back(point(v));
    }
  }
  const double margin2 = options.Margin * options.Margin;
  auto nearCore = [&](const Eigen::Vector3d& q) {
    for (const auto& c : core)
    {
      if ((c - q).squaredNorm() <= margin2)
      {
        return true;
      }
    }
    return false;
  };
  std::vector<char> joined(static_cast<std::size_t>(n), 0);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const vtkIdType r = bright(v) ? Root(parent, v) : -1;
    if (r >= 0 && !joined[static_cast<std::size_t>(r)] && nearCore(point(v)))
    {
      joined[static_cast<std::size_t>(r)] = 1;
    }
  }
  std::vector<Eigen::Vector3d> lips;
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (bright(v) && joined[static_cast<std::size_t>(Root(parent, v))])
    {
      lips.push_back(point(v));
    }
  }
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const Eigen::Vector3d q = point(v);
    for (const auto& l : lips)
    {
      if ((l - q).squaredNorm() <= margin2)
      {
        weights(v) = 1.0;
        break;
      }
    }
  }
  return weights;
}
} // namespace articulate
