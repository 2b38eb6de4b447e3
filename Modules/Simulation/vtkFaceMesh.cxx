#include "vtkFaceMesh.h"

#include "ArticulateSubdivision.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"


#include <algorithm>
#include <memory>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace articulate
{
namespace
{
// OBJ files are read here rather than by vtkOBJReader, which splits a vertex
// for every texture coordinate it has, so that vertex ids stay the file's (a
// landmark map names them). Only `v` and `f` lines matter.
std::vector<ParametricHead::Point> ReadOBJ(const std::string& file)
{
  std::ifstream in(file);
  std::vector<ParametricHead::Point> points;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, 2, "v ") == 0)
    {
      ParametricHead::Point p{};
      if (std::sscanf(line.c_str() + 2, "%lf %lf %lf", &p[0], &p[1], &p[2]) != 3)
      {
        throw std::runtime_error(file + ": a vertex line without three numbers: " + line);
      }
      points.push_back(p);
    }
  }
  return points;
}

std::vector<std::vector<long long>> ReadOBJFaces(const std::string& file)
{
  std::ifstream in(file);
  std::vector<std::vector<long long>> faces;
  std::string line;
  long long vertices = 0;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    vertices += line.compare(0, 2, "v ") == 0;
    if (line.compare(0, 2, "f ") != 0)
    {
      continue;
    }
    std::istringstream corners(line.substr(2));
    std::string corner;
    std::vector<long long> face;
    while (corners >> corner)
    {
      // "v", "v/vt", "v//vn" or "v/vt/vn"; 1-based, negative from the end.
      const long long v = std::stoll(corner.substr(0, corner.find('/')));
      const long long id = v > 0 ? v - 1 : vertices + v;
      if (id < 0 || id >= vertices)
      {
        throw std::runtime_error(file + ":" + std::to_string(number) + ": vertex " + std::to_string(v) + " does not exist");
      }
      face.push_back(id);
    }
    if (face.size() >= 3)
    {
      faces.push_back(face);
    }
  }
  return faces;
}
} // namespace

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

ParametricHead LoadFace(const std::string& meshFile, const std::string& landmarkFile, int subdivisions)
{
  if (meshFile.empty())
  {
    if (!landmarkFile.empty())
    {
      throw std::runtime_error(landmarkFile + ": a landmark map needs a face mesh");
    }
    return ParametricHead();
  }
  if (landmarkFile.empty())
  {
    throw std::runtime_error(meshFile + ": a user face mesh needs its landmark map (lip contours, corners, eyes)");
  }
  if (!std::ifstream(meshFile))
  {
    throw std::runtime_error(meshFile + ": cannot open the face mesh");
  }
  std::string extension = meshFile.substr(meshFile.find_last_of('.') + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "obj")
  {
    auto points = ReadOBJ(meshFile);
    auto faces = ReadOBJFaces(meshFile);
    SubdivideMesh(points, faces, subdivisions);
    return ParametricHead::FromMesh(points, faces, landmarkFile);
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == "ply")
  {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(meshFile.c_str());
    reader = ply;
  }
  else if (extension == "vtp")
  {
    auto vtp = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    vtp->SetFileName(meshFile.c_str());
    reader = vtp;
  }
  else
  {
    throw std::runtime_error(meshFile + ": unknown mesh format (use .obj, .ply or .vtp)");
  }
  reader->Update();
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfPolys() == 0)
  {
    throw std::runtime_error(meshFile + ": no polygons in the mesh");
  }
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
} // namespace articulate
