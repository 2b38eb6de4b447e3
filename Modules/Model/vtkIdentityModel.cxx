#include "vtkIdentityModel.h"

#include "IdentityFit.h"
#include "MorphableModel.h"
#include "WeightedPCA.h"

#include "ArticulateArrayNames.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkIdentityModel);

namespace
{
// The simulator's Region codes above this are the inside of the mouth
// (articulate::FaceRegion: teeth 5, tongue 6, cavity 7).
constexpr int LastSurfaceRegion = 4;
// Variances (of the Gram matrix) below this share of the largest are rounding.
constexpr double RankTolerance = 1e-10;
} // namespace

vtkIdentityModel::vtkIdentityModel() = default;

int vtkIdentityModel::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

int vtkIdentityModel::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  try
  {
    const int m = inputVector[0]->GetNumberOfInformationObjects();
    if (m < 3)
    {
      throw std::runtime_error("an identity model needs at least 3 heads (" + std::to_string(m) + " given)");
    }
    vtkPolyData* first = vtkPolyData::GetData(inputVector[0], 0);
    const vtkIdType n = first ? first->GetNumberOfPoints() : 0;
    if (n == 0 || first->GetNumberOfPolys() == 0)
    {
      throw std::runtime_error("head 1 has no surface (no points or no polygons)");
    }
    Eigen::MatrixXd shapes(3 * n, m);
    for (int j = 0; j < m; ++j)
    {
      vtkPolyData* head = vtkPolyData::GetData(inputVector[0], j);
      if (!head || head->GetNumberOfPoints() != n)
      {
        throw std::runtime_error("head " + std::to_string(j + 1) + " has " +
          std::to_string(head ? head->GetNumberOfPoints() : 0) + " vertices, head 1 " + std::to_string(n) +
          ": the heads are not in correspondence (the same vertices in the same order)");
      }
      shapes.col(j) = articulate::ShapeVectorOf(head);
      if (!shapes.col(j).allFinite())
      {
        throw std::runtime_error("head " + std::to_string(j + 1) + " has NaN or infinite coordinates");
      }
    }
    std::string map = articulate::LandmarkMapText(first, this->LandmarksFileName, "head 1");
    const double toMillimetres =
      articulate::ReadFaceFeatures(map, this->LandmarksFileName.empty() ? "head 1's landmark map" : this->LandmarksFileName, n)
        .ToMillimetres;
    if (toMillimetres != 1.0)
    {
      // The model is in mm, whatever the heads' files were in.
      shapes *= toMillimetres;
      nlohmann::json json = nlohmann::json::parse(map);
      json["units_to_mm"] = 1.0;
      map = json.dump(2);
    }

    articulate::MatrixShapeSource source(shapes);
    articulate::WeightedPCAOptions options;
    // As many components as the heads span (fewer than m - 1 when the heads
    // vary in fewer ways than there are of them).
    const Eigen::MatrixXd centred = shapes.colwise() - shapes.rowwise().mean();
    const Eigen::VectorXd spread = Eigen::JacobiSVD<Eigen::MatrixXd>(centred.transpose() * centred).singularValues();
    int rank = 0;
    for (Eigen::Index k = 0; k < spread.size(); ++k)
    {
      rank += spread[k] > RankTolerance * spread[0] ? 1 : 0;
    }
    if (rank == 0)
    {
      throw std::runtime_error("the heads are all the same: nothing to model");
    }
    options.Components = std::min(this->NumberOfComponents > 0 ? this->NumberOfComponents : m - 1, rank);
    const articulate::WeightedPCABasis basis = articulate::ComputeWeightedPCA(source, Eigen::VectorXd::Ones(n), options);

    // The surface: every polygon, or with Region codes those of the skin.
    vtkNew<vtkPolyData> surface;
    surface->SetPoints(first->GetPoints()); // only the polygons are taken
    vtkNew<vtkCellArray> polys;
    auto* regions = vtkIntArray::SafeDownCast(first->GetPointData()->GetArray(articulate::names::Region));
    vtkIdType count;
    const vtkIdType* ids;
    vtkCellArray* cells = first->GetPolys();
    cells->InitTraversal();
    while (cells->GetNextCell(count, ids))
    {
      bool skin = true;
      for (vtkIdType k = 0; regions && k < count; ++k)
      {
        skin = skin && regions->GetValue(ids[k]) <= LastSurfaceRegion;
      }
      if (skin)
      {
        polys->InsertNextCell(count, ids);
      }
    }
    surface->SetPolys(polys);
    std::vector<articulate::TrainingFrame> training;
    for (int j = 0; j < m; ++j)
    {
      training.push_back({ "head-" + std::to_string(j + 1), 0 });
    }
    articulate::BasisToPolyData(basis, {}, training, surface, output);
    vtkNew<vtkStringArray> landmarks;
    landmarks->SetName(articulate::names::LandmarkMap);
    landmarks->InsertNextValue(map);
    output->GetFieldData()->AddArray(landmarks);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  return 1;
}

void vtkIdentityModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "LandmarksFileName: " << this->LandmarksFileName << "\n";
}
