#include "FaceMesh.h"

#include "ArticulateSubdivision.h"

#include "ArticulateAlgorithmErrors.h"
#include "vtkCellArray.h"
#include "vtkFaceMeshReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"


#include <algorithm>
#include <memory>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace articulate
{
void SubdivideMesh(std::vector<ParametricHead::Point>& points, std::vector<std::vector<long long>>& polygons, int levels)
{
  if (levels <= 0 || polygons.empty())
  {
    return;
  }
  const Subdivision subdivision = SubdivideUniformly(static_cast<long long>(points.size()), polygons, levels);
  points = Refine(subdivision, points);
  polygons = subdivision.Polygons;
}

namespace
{
// The mesh of a file, rigged by its landmark map.
ParametricHead LoadUserFace(const std::string& meshFile, const std::string& landmarkFile, int subdivisions);
} // namespace

FaceShape FaceShapeOf(const std::string& seedOrFile)
{
  if (seedOrFile.empty())
  {
    return FaceShape();
  }
  if (seedOrFile.find_first_not_of("0123456789") == std::string::npos && seedOrFile.size() < 10)
  {
    return DrawFaceShape(static_cast<unsigned>(std::stoul(seedOrFile)));
  }
  std::ifstream in(seedOrFile);
  if (!in)
  {
    throw std::runtime_error(seedOrFile + ": cannot open the face shape (a seed or a JSON file of parameters)");
  }
  std::stringstream text;
  text << in.rdbuf();
  return FaceShapeFromJSON(text.str(), seedOrFile);
}

ParametricHead LoadFace(
  const std::string& meshFile, const std::string& landmarkFile, int subdivisions, const FaceShape& shape)
{
  if (meshFile.empty())
  {
    if (!landmarkFile.empty())
    {
      throw std::runtime_error(landmarkFile + ": a landmark map needs a face mesh");
    }
    HeadOptions options;
    options.Shape = shape;
    return ParametricHead(options);
  }
  ParametricHead head = LoadUserFace(meshFile, landmarkFile, subdivisions);
  head.SetShape(shape);
  return head;
}

namespace
{
ParametricHead LoadUserFace(const std::string& meshFile, const std::string& landmarkFile, int subdivisions)
{
  if (landmarkFile.empty())
  {
    throw std::runtime_error(meshFile + ": a user face mesh needs its landmark map (lip contours, corners, eyes)");
  }
  vtkNew<vtkFaceMeshReader> reader;
  QuietMessages(reader); // its one line is thrown below
  reader->SetFileName(meshFile.c_str());
  reader->Update();
  if (*reader->GetErrorMessage())
  {
    throw std::runtime_error(reader->GetErrorMessage());
  }
  vtkPolyData* mesh = reader->GetOutput();
  std::vector<ParametricHead::Point> points(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, points[static_cast<std::size_t>(i)].data());
  }
  std::vector<std::vector<long long>> polygons;
  vtkCellArray* polys = mesh->GetPolys();
  polys->InitTraversal();
  vtkIdType count;
  const vtkIdType* ids;
  while (polys->GetNextCell(count, ids))
  {
    polygons.emplace_back(ids, ids + count);
  }
  SubdivideMesh(points, polygons, subdivisions);
  return ParametricHead::FromMesh(points, polygons, landmarkFile);
}
} // namespace
} // namespace articulate
