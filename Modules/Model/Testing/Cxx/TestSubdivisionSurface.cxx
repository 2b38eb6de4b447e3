// Subdivision surfaces against what subdivision is: Loop on a triangle grid
// gives V + E vertices and 4F triangles, Catmull-Clark on a quad grid V + E
// + F vertices and 4F quads; a plane stays a plane; a coarse sphere becomes
// smooth (its largest crease between faces less than halved); and, since subdivision is linear, a refined morphable model
// reconstructs exactly the refined face of the same coefficients (every
// component refined as the mean is); levels 0 passes the mesh through.
#include "ArticulateTestCheck.h"
#include "MorphableModel.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkSubdivisionSurfaceFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkTrivialProducer.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
using namespace articulate;

vtkSmartPointer<vtkPolyData> Refined(vtkPolyData* mesh, int levels)
{
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(mesh);
  vtkNew<vtkSubdivisionSurfaceFilter> subdivide;
  subdivide->SetInputConnection(source->GetOutputPort());
  subdivide->SetLevels(levels);
  subdivide->Update();
  return subdivide->GetOutput();
}

/// The largest angle (degrees) between the normals of two faces that share a vertex: 0 on a smooth surface.
double Crease(vtkPolyData* mesh)
{
  std::vector<std::vector<Eigen::Vector3d>> around(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    double p[3][3];
    for (int i = 0; i < 3; ++i)
    {
      mesh->GetPoint(ids[i], p[i]);
    }
    const Eigen::Vector3d a(p[0]), b(p[1]), c(p[2]);
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    for (vtkIdType i = 0; i < count; ++i)
    {
      around[static_cast<std::size_t>(ids[i])].push_back(normal);
    }
  }
  double worst = 0.0;
  for (const auto& normals : around)
  {
    for (std::size_t i = 0; i < normals.size(); ++i)
    {
      for (std::size_t j = i + 1; j < normals.size(); ++j)
      {
        worst = std::max(worst, std::acos(std::clamp(normals[i].dot(normals[j]), -1.0, 1.0)) * 180.0 / M_PI);
      }
    }
  }
  return worst;
}
} // namespace

int TestSubdivisionSurface(int, char*[])
{
  int failures = 0;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(10, 10);
  plane->Update();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  // 11 x 11 vertices; quads: 100 faces, 220 edges; triangles: 200 faces, 320 edges.
  vtkSmartPointer<vtkPolyData> loop = Refined(triangles->GetOutput(), 1);
  ARTICULATE_CHECK(failures, loop->GetNumberOfPoints() == 121 + 320 && loop->GetNumberOfPolys() == 800,
    "Loop: " << loop->GetNumberOfPoints() << " vertices, " << loop->GetNumberOfPolys() << " triangles");
  vtkSmartPointer<vtkPolyData> catmark = Refined(plane->GetOutput(), 1);
  ARTICULATE_CHECK(failures, catmark->GetNumberOfPoints() == 121 + 220 + 100 && catmark->GetNumberOfPolys() == 400 &&
      catmark->GetPolys()->GetMaxCellSize() == 4,
    "Catmull-Clark: " << catmark->GetNumberOfPoints() << " vertices, " << catmark->GetNumberOfPolys() << " quads");
  double bounds[6];
  catmark->GetBounds(bounds);
  ARTICULATE_CHECK(failures, bounds[4] == 0.0 && bounds[5] == 0.0, "a plane stays a plane");
  ARTICULATE_CHECK(failures, Refined(plane->GetOutput(), 0)->GetNumberOfPoints() == 121, "levels 0 passes through");

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(8);
  sphere->SetPhiResolution(6);
  sphere->Update();
  const double before = Crease(sphere->GetOutput());
  const double after = Crease(Refined(sphere->GetOutput(), 2));
  ARTICULATE_CHECK(failures, after < 0.5 * before, "smoother: the largest crease " << before << " -> " << after << " degrees");

  // A morphable model on the quad grid: refined model, refined face.
  vtkPolyData* mesh = plane->GetOutput();
  const vtkIdType n = mesh->GetNumberOfPoints();
  WeightedPCABasis basis;
  basis.Mean.resize(3 * n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    basis.Mean.segment<3>(3 * v) << 100 * p[0], 100 * p[1], 300 - 20 * std::exp(-(p[0] * p[0] + p[1] * p[1]) * 8);
  }
  std::mt19937 random(3);
  std::normal_distribution<double> gaussian;
  Eigen::MatrixXd raw(3 * n, 3);
  for (Eigen::Index i = 0; i < raw.size(); ++i)
  {
    raw.data()[i] = gaussian(random);
  }
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(raw);
  basis.Components = qr.householderQ() * Eigen::MatrixXd::Identity(3 * n, 3);
  basis.VertexWeights = Eigen::VectorXd::Ones(n);
  basis.Variances = Eigen::Vector3d(25, 9, 1);
  basis.SingularValues = (basis.Variances * 10).cwiseSqrt();
  basis.TotalVariance = basis.Variances.sum();
  basis.NumberOfSamples = 10;
  basis.UpdateReducedComponents();
  vtkNew<vtkPolyData> model;
  BasisToPolyData(basis, std::vector<double>(n, 100.0), {}, mesh, model);
  vtkSmartPointer<vtkPolyData> refinedModel = Refined(model, 2);
  const WeightedPCABasis fine = PolyDataToBasis(refinedModel);
  const Eigen::Vector3d a(4.0, -2.0, 0.5);
  vtkNew<vtkPolyData> face;
  ShapeToPolyData(model, basis.Reconstruct(a), face);
  vtkSmartPointer<vtkPolyData> refinedFace = Refined(face, 2);
  const Eigen::VectorXd expected = ShapeVectorOf(refinedFace);
  const Eigen::VectorXd got = fine.Reconstruct(a);
  ARTICULATE_CHECK(failures, got.size() == expected.size() && (got - expected).cwiseAbs().maxCoeff() < 1e-9,
    "the refined model reconstructs the refined face: " << (got - expected).cwiseAbs().maxCoeff());
  ARTICULATE_CHECK(failures, refinedModel->GetPointData()->GetArray("MeanTexture") &&
      std::abs(refinedModel->GetPointData()->GetArray("MeanTexture")->GetRange()[1] - 100.0) < 1e-9 &&
      refinedModel->GetFieldData()->GetArray("Variances"),
    "the texture refined, the statistics kept");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
