// The simulator's true flow between two cylindrical maps, for the
// Registration tests and benchmark (header only). Each scan pixel's
// TrueCorrespondence (triangle, barycentrics) gives the face point it sees;
// the head mesh's RestPosition gives that point a position that does not
// move with articulation or pose. A map cell's rest position is the scan's,
// sampled bilinearly at the cell's ScanPixel; the true flow of cell p from
// map A to map B is the q where B's rest position equals A's at p (a search,
// then Gauss-Newton on B's bilinear rest map).
#ifndef RegistrationTruth_h
#define RegistrationTruth_h

#include "ArticulateArrayNames.h"
#include "MeshRasterizer.h"
#include "ParametricHead.h"
#include "vtkCellArray.h"
#include "vtkCylindricalProjection.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTransform.h"
#include "vtkVirtualScanFrameSource.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <vector>

namespace registration_truth
{
struct RestMap
{
  int Width = 0, Height = 0;
  std::vector<Eigen::Vector3d> Rest;
  std::vector<unsigned char> Known;

  // Bilinear, refusing cells next to an unknown one.
  bool At(double x, double y, Eigen::Vector3d& out) const
  {
    if (x < 0 || y < 0 || x > this->Width - 1 || y > this->Height - 1)
    {
      return false;
    }
    const int i = std::min(this->Width - 2, static_cast<int>(x)), j = std::min(this->Height - 2, static_cast<int>(y));
    const double fx = x - i, fy = y - j;
    const std::size_t c = static_cast<std::size_t>(j) * this->Width + i;
    const std::size_t q[4] = { c, c + 1, c + this->Width, c + this->Width + 1 };
    const double w[4] = { (1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy };
    out.setZero();
    for (int k = 0; k < 4; ++k)
    {
      if (!this->Known[q[k]])
      {
        return false;
      }
      out += w[k] * this->Rest[q[k]];
    }
    return true;
  }
};

// The rest positions of a scan frame's pixels that see skin, lips, rigid
// parts or eyes (not teeth, tongue, cavity: they have no counterpart).
inline RestMap ScanRest(vtkImageData* scan, vtkPolyData* head)
{
  std::vector<std::vector<long long>> cells;
  vtkCellArray* polys = head->GetPolys();
  polys->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  while (polys->GetNextCell(n, ids))
  {
    cells.emplace_back(ids, ids + n);
  }
  const std::vector<articulate::Triangle> triangles = articulate::Triangulate(cells);
  vtkDataArray* rest = head->GetPointData()->GetArray("RestPosition");
  vtkDataArray* c = scan->GetPointData()->GetArray(articulate::names::TrueCorrespondence);
  vtkDataArray* region = scan->GetPointData()->GetArray("TrueRegion");
  RestMap m;
  m.Width = scan->GetDimensions()[0];
  m.Height = scan->GetDimensions()[1];
  m.Rest.assign(static_cast<std::size_t>(m.Width) * m.Height, Eigen::Vector3d::Zero());
  m.Known.assign(m.Rest.size(), 0);
  for (vtkIdType k = 0; k < scan->GetNumberOfPoints(); ++k)
  {
    const int t = static_cast<int>(c->GetComponent(k, 0));
    const int r = static_cast<int>(region->GetTuple1(k));
    if (t < 0 || r == articulate::RegionTeeth || r == articulate::RegionTongue || r == articulate::RegionMouthCavity)
    {
      continue;
    }
    const double b[3] = { 1 - c->GetComponent(k, 1) - c->GetComponent(k, 2), c->GetComponent(k, 1), c->GetComponent(k, 2) };
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int v = 0; v < 3; ++v)
    {
      double x[3];
      rest->GetTuple(static_cast<vtkIdType>(triangles[static_cast<std::size_t>(t)][v]), x);
      p += b[v] * Eigen::Vector3d(x[0], x[1], x[2]);
    }
    m.Rest[static_cast<std::size_t>(k)] = p;
    m.Known[static_cast<std::size_t>(k)] = 1;
  }
  return m;
}

// The map's cells' rest positions through their ScanPixel; a cell whose four
// scan pixels are further apart than `mix` mm (a depth edge) is unknown.
inline RestMap MapRest(vtkImageData* map, const RestMap& scan, double mix = 6.0)
{
  vtkDataArray* pixel = map->GetPointData()->GetArray("ScanPixel");
  vtkDataArray* valid = map->GetPointData()->GetArray(articulate::names::Valid);
  RestMap m;
  m.Width = map->GetDimensions()[0];
  m.Height = map->GetDimensions()[1];
  m.Rest.assign(static_cast<std::size_t>(m.Width) * m.Height, Eigen::Vector3d::Zero());
  m.Known.assign(m.Rest.size(), 0);
  for (vtkIdType k = 0; k < map->GetNumberOfPoints(); ++k)
  {
    if (!valid->GetTuple1(k))
    {
      continue;
    }
    const double x = pixel->GetComponent(k, 0), y = pixel->GetComponent(k, 1);
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    if (i < 0 || j < 0 || i + 1 >= scan.Width || j + 1 >= scan.Height)
    {
      continue;
    }
    const std::size_t c = static_cast<std::size_t>(j) * scan.Width + i;
    const std::size_t q[4] = { c, c + 1, c + scan.Width, c + scan.Width + 1 };
    bool ok = true;
    for (int a = 0; a < 4 && ok; ++a)
    {
      ok = scan.Known[q[a]] && (scan.Rest[q[a]] - scan.Rest[q[0]]).norm() < mix;
    }
    Eigen::Vector3d r;
    if (ok && scan.At(x, y, r))
    {
      m.Rest[static_cast<std::size_t>(k)] = r;
      m.Known[static_cast<std::size_t>(k)] = 1;
    }
  }
  return m;
}

struct TrueFlow
{
  std::vector<double> U, V;
  std::vector<unsigned char> Known;
};

// Where each known cell of A lies in B: the nearest rest position within
// `radius` cells, refined to a residual below `tolerance` mm.
inline TrueFlow FlowBetween(const RestMap& a, const RestMap& b, int radius = 20, double tolerance = 0.3)
{
  TrueFlow f;
  const std::size_t n = a.Rest.size();
  f.U.assign(n, 0.0);
  f.V.assign(n, 0.0);
  f.Known.assign(n, 0);
  for (int j = 0; j < a.Height; ++j)
  {
    for (int i = 0; i < a.Width; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * a.Width + i;
      if (!a.Known[c])
      {
        continue;
      }
      const Eigen::Vector3d& target = a.Rest[c];
      double best = std::numeric_limits<double>::max();
      int bi = -1, bj = -1;
      for (int y = std::max(0, j - radius); y <= std::min(b.Height - 1, j + radius); ++y)
      {
        for (int x = std::max(0, i - radius); x <= std::min(b.Width - 1, i + radius); ++x)
        {
          const std::size_t q = static_cast<std::size_t>(y) * b.Width + x;
          if (b.Known[q])
          {
            const double d = (b.Rest[q] - target).squaredNorm();
            if (d < best)
            {
              best = d;
              bi = x;
              bj = y;
            }
          }
        }
      }
      if (bi < 0)
      {
        continue;
      }
      double x = bi, y = bj;
      bool ok = false;
      for (int it = 0; it < 8; ++it)
      {
        Eigen::Vector3d r, rx0, rx1, ry0, ry1;
        const double h = 0.25;
        if (!(b.At(x, y, r) && b.At(x - h, y, rx0) && b.At(x + h, y, rx1) && b.At(x, y - h, ry0) && b.At(x, y + h, ry1)))
        {
          break;
        }
        Eigen::Matrix<double, 3, 2> J;
        J.col(0) = (rx1 - rx0) / (2 * h);
        J.col(1) = (ry1 - ry0) / (2 * h);
        const Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(J.transpose() * (target - r));
        x += std::max(-1.0, std::min(1.0, step.x()));
        y += std::max(-1.0, std::min(1.0, step.y()));
        Eigen::Vector3d after;
        ok = b.At(x, y, after) && (after - target).norm() < tolerance;
        if (ok && step.norm() < 1e-3)
        {
          break;
        }
      }
      if (ok)
      {
        f.U[c] = x - i;
        f.V[c] = y - j;
        f.Known[c] = 1;
      }
    }
  }
  return f;
}
// A scan frame of the virtual actor and its cylindrical map with the cells'
// rest positions: the face with the given articulation, the head moved by
// `shift` (mm) and turned by `turn` degrees about its vertical axis, mapped
// around the axis through `axis` (nullptr: fitted to the frame), phi within
// +-1.1 rad and heights -120 to 90 mm; the teeth, tongue and cavity pixels
// are made invalid first. The lids `eyelidClosure` down (0 open, 1 shut).
struct Shot
{
  vtkNew<vtkParametricHeadSource> Head;
  vtkNew<vtkVirtualScanFrameSource> Scanner;
  vtkNew<vtkImageData> Scan;
  vtkNew<vtkCylindricalProjection> Map;
  RestMap Rest;

  Shot(const double articulation[8], const double shift[3], double turn, const double* axis, unsigned seed, int scanWidth,
    int scanHeight, int mapWidth, int mapHeight, double eyelidClosure = 0.0)
  {
    this->Head->SetArticulation(const_cast<double*>(articulation));
    this->Head->SetEyelidClosure(eyelidClosure);
    this->Scanner->SetInputConnection(this->Head->GetOutputPort());
    this->Scanner->SetImageSize(scanWidth, scanHeight);
    this->Scanner->SetSeed(seed);
    vtkNew<vtkMatrix4x4> pose;
    vtkVirtualScanFrameSource::GetDefaultHeadPose(pose);
    vtkNew<vtkTransform> t;
    t->PostMultiply();
    t->RotateY(turn);
    t->Concatenate(pose);
    t->Translate(shift);
    this->Scanner->SetHeadPose(t->GetMatrix());
    this->Scanner->Update();
    // The inside of the mouth out, as the preprocessing would leave it (its
    // own accuracy is measured there): registration sees skin and lips.
    this->Scan->DeepCopy(this->Scanner->GetOutput());
    vtkDataArray* valid = this->Scan->GetPointData()->GetArray(articulate::names::Valid);
    vtkDataArray* region = this->Scan->GetPointData()->GetArray("TrueRegion");
    for (vtkIdType k = 0; k < valid->GetNumberOfTuples(); ++k)
    {
      const int r = static_cast<int>(region->GetTuple1(k));
      if (r == articulate::RegionTeeth || r == articulate::RegionTongue || r == articulate::RegionMouthCavity)
      {
        valid->SetTuple1(k, 0);
      }
    }
    this->Map->SetInputData(this->Scan);
    this->Map->SetMapSize(mapWidth, mapHeight);
    this->Map->SetPhiRange(-1.1, 1.1);
    this->Map->SetHeightRange(-120, 90);
    if (axis)
    {
      this->Map->AutomaticAxisOff();
      this->Map->SetAxisOrigin(const_cast<double*>(axis));
    }
    this->Map->Update();
    this->Rest = MapRest(this->Map->GetOutput(), ScanRest(this->Scan, this->Head->GetOutput()));
  }
  vtkImageData* Output() { return this->Map->GetOutput(); }
};
} // namespace registration_truth

#endif
