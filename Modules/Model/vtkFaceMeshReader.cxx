#include "vtkFaceMeshReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "SurfaceDefects.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkFaceMeshReader);

namespace
{
void ReadOBJ(const std::string& file, vtkPolyData* mesh)
{
  std::ifstream in(file);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::string line;
  long long vertices = 0;
  int number = 0;
  std::vector<vtkIdType> face;
  // Faces may come before all the vertices they name are read (ids from
  // the end count from the vertices so far, as the format says).
  std::vector<std::vector<long long>> faces;
  while (std::getline(in, line))
  {
    ++number;
    if (line.compare(0, 2, "v ") == 0)
    {
      double p[3];
      if (std::sscanf(line.c_str() + 2, "%lf %lf %lf", &p[0], &p[1], &p[2]) != 3)
      {
        throw std::runtime_error(file + ":" + std::to_string(number) + ": a vertex line without three numbers");
      }
      points->InsertNextPoint(p);
      ++vertices;
      continue;
    }
    if (line.compare(0, 2, "f ") != 0)
    {
      continue;
    }
    std::istringstream corners(line.substr(2));
    std::string corner;
    std::vector<long long> ids;
    while (corners >> corner)
    {
      long long v = 0;
      try
      {
        v = std::stoll(corner.substr(0, corner.find('/')));
      }
      catch (const std::exception&)
      {
        throw std::runtime_error(file + ":" + std::to_string(number) + ": '" + corner + "' is not a vertex of a face");
      }
      const long long id = v > 0 ? v - 1 : vertices + v;
      if (v == 0 || id < 0)
      {
        throw std::runtime_error(file + ":" + std::to_string(number) + ": vertex " + std::to_string(v) + " does not exist");
      }
      ids.push_back(id);
    }
    if (ids.size() >= 3)
    {
      faces.push_back(ids);
    }
  }
  for (const auto& ids : faces)
  {
    face.clear();
    for (long long id : ids)
    {
      if (id >= vertices)
      {
        throw std::runtime_error(file + ": a face names vertex " + std::to_string(id + 1) + " of " +
          std::to_string(vertices));
      }
      face.push_back(static_cast<vtkIdType>(id));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
}
} // namespace

namespace
{
// More polygons without area than this share: a broken export, nothing to fit.
constexpr double MaximumDegenerateShare = 0.5;
} // namespace

double vtkFaceMeshReader::GetMaximumDegenerateShare()
{
  return MaximumDegenerateShare;
}

vtkFaceMeshReader::vtkFaceMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkFaceMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Warning.clear();
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    const std::string& file = this->FileName;
    if (file.empty() || !std::ifstream(file))
    {
      throw std::runtime_error((file.empty() ? std::string("(no file name)") : file) + ": cannot open the face mesh");
    }
    std::string extension = file.substr(file.find_last_of('.') + 1);
    std::transform(extension.begin(), extension.end(), extension.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == "obj")
    {
      ReadOBJ(file, output);
    }
    else if (extension == "ply" || extension == "vtp")
    {
      vtkSmartPointer<vtkAlgorithm> reader;
      if (extension == "ply")
      {
        auto ply = vtkSmartPointer<vtkPLYReader>::New();
        ply->SetFileName(file.c_str());
        reader = ply;
      }
      else
      {
        auto vtp = vtkSmartPointer<vtkXMLPolyDataReader>::New();
        vtp->SetFileName(file.c_str());
        reader = vtp;
      }
      articulate::QuietMessages(reader); // a file it cannot read is our one line below
      reader->Update();
      output->ShallowCopy(reader->GetOutputDataObject(0));
    }
    else
    {
      throw std::runtime_error(file + ": unknown mesh format (use .obj, .ply or .vtp)");
    }
    if (output->GetNumberOfPoints() == 0 || output->GetNumberOfPolys() == 0)
    {
      throw std::runtime_error(file + ": no polygons in the mesh");
    }
    for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
    {
      double p[3];
      output->GetPoint(i, p);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        throw std::runtime_error(file + ": vertex " + std::to_string(i) + " has NaN or infinite coordinates");
      }
    }
    const articulate::SurfaceDefects defects = articulate::FindSurfaceDefects(output);
    const std::string noArea = std::to_string(defects.Degenerate) + " of " + std::to_string(defects.Polygons) +
      " polygons have no area";
    if (defects.Degenerate > MaximumDegenerateShare * defects.Polygons)
    {
      throw std::runtime_error(file + ": a degenerate surface (" + noArea + ")");
    }
    // A few polygons without area (slivers, a grid's poles) do no harm: only
    // non-manifold edges are said.
    if (defects.NonManifoldEdges > 0)
    {
      this->Warning = file + ": " + std::to_string(defects.NonManifoldEdges) +
        " edges are shared by more than two polygons (non-manifold)" +
        (defects.Degenerate > 0 ? "; " + noArea : std::string()) + "; used as given";
    }
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  return 1;
}

void vtkFaceMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
