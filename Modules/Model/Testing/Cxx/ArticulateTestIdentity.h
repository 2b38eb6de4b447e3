// Fixtures shared by the identity test and benchmark (thesis chapter 9):
// people of the simulator's identity family (FaceShape.h), the scanner's
// partial view of their faces, a "viseme model" of one actor's articulated
// faces, and the lip vertex error of an animation against the truth of
// another person speaking the same way. Header-only, for programs that link
// Articulate::Model and Articulate::Simulation.
#ifndef ArticulateTestIdentity_h
#define ArticulateTestIdentity_h

#include "ArticulateArrayNames.h"
#include "CoarticulationModel.h"
#include "IdentityFit.h"
#include "MorphableModel.h"
#include "ParametricHead.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdentityModel.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace articulate_test
{
// The neutral (or articulated) head of an identity: "" the built-in actor,
// a seed, or a JSON file of shape parameters.
inline vtkSmartPointer<vtkPolyData> IdentityHead(const std::string& shape, const articulate::Articulation& a)
{
  vtkNew<vtkParametricHeadSource> source;
  source->SetFaceShape(shape.c_str());
  source->SetArticulation(const_cast<double*>(a.data()));
  source->Update();
  auto head = vtkSmartPointer<vtkPolyData>::New();
  head->DeepCopy(source->GetOutput());
  return head;
}

inline articulate::Articulation RestArticulation()
{
  return articulate::GetArticulationTarget(articulate::SilenceName).Target;
}

// What the scanner sees of the built-in head's topology: the front of the
// face (skin, lips, eyes; not the inside of the mouth), the same vertices for
// every identity, and the cells among them.
struct ScannerView
{
  std::vector<vtkIdType> Kept;           // head vertex of each face vertex
  std::vector<vtkIdType> FaceOf;         // face vertex of each head vertex, -1 unseen
  std::vector<std::vector<vtkIdType>> Cells;
  std::vector<vtkIdType> Lips;           // face vertices on the lips
  std::string LandmarkMap;               // in the face's vertex ids

  explicit ScannerView(vtkPolyData* head)
  {
    auto* rest = head->GetPointData()->GetArray("RestPosition");
    auto* region = vtkIntArray::SafeDownCast(head->GetPointData()->GetArray(articulate::names::Region));
    this->FaceOf.assign(static_cast<std::size_t>(head->GetNumberOfPoints()), -1);
    for (vtkIdType i = 0; i < head->GetNumberOfPoints(); ++i)
    {
      double p[3];
      rest->GetTuple(i, p);
      const int r = region->GetValue(i);
      // The scanner's view: in front of the ears, between chin and forehead.
      if (r <= articulate::RegionEye && p[2] > 35 && std::abs(p[0]) < 62 && p[1] > -112 && p[1] < 72)
      {
        this->FaceOf[static_cast<std::size_t>(i)] = static_cast<vtkIdType>(this->Kept.size());
        if (r == articulate::RegionUpperLip || r == articulate::RegionLowerLip)
        {
          this->Lips.push_back(static_cast<vtkIdType>(this->Kept.size()));
        }
        this->Kept.push_back(i);
      }
    }
    vtkCellArray* polys = head->GetPolys();
    polys->InitTraversal();
    vtkIdType count;
    const vtkIdType* ids;
    while (polys->GetNextCell(count, ids))
    {
      std::vector<vtkIdType> cell;
      for (vtkIdType k = 0; k < count && cell.size() == static_cast<std::size_t>(k); ++k)
      {
        if (this->FaceOf[static_cast<std::size_t>(ids[k])] >= 0)
        {
          cell.push_back(this->FaceOf[static_cast<std::size_t>(ids[k])]);
        }
      }
      if (cell.size() == static_cast<std::size_t>(count))
      {
        this->Cells.push_back(cell);
      }
    }
    auto* map = vtkStringArray::SafeDownCast(head->GetFieldData()->GetAbstractArray("LandmarkMap"));
    nlohmann::json json = nlohmann::json::parse(map->GetValue(0));
    for (auto it = json.begin(); it != json.end(); ++it)
    {
      auto remap = [this](const nlohmann::json& v) { return this->FaceOf[v.get<std::size_t>()]; };
      if (it.value().is_array())
      {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& v : it.value())
        {
          if (remap(v) >= 0)
          {
            list.push_back(remap(v));
          }
        }
        it.value() = list;
      }
      else if (it.value().is_number_integer() && it.key() != "version")
      {
        it.value() = remap(it.value());
      }
    }
    this->LandmarkMap = json.dump();
  }

  // The seen part of a head (its points), with the landmark map.
  vtkSmartPointer<vtkPolyData> Face(vtkPolyData* head) const
  {
    auto face = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (vtkIdType i : this->Kept)
    {
      points->InsertNextPoint(head->GetPoint(i));
    }
    vtkNew<vtkCellArray> polys;
    for (const auto& cell : this->Cells)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    }
    face->SetPoints(points);
    face->SetPolys(polys);
    vtkNew<vtkStringArray> map;
    map->SetName("LandmarkMap");
    map->InsertNextValue(this->LandmarkMap);
    face->GetFieldData()->AddArray(map);
    return face;
  }

  Eigen::Matrix3Xd Points(vtkPolyData* head) const
  {
    Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(this->Kept.size()));
    for (std::size_t j = 0; j < this->Kept.size(); ++j)
    {
      head->GetPoint(this->Kept[j], p.col(static_cast<Eigen::Index>(j)).data());
    }
    return p;
  }
};

// A "viseme model" of one actor: the PCA of its seen faces in the given
// articulations (vtkIdentityModel's plain PCA serves: the same format).
inline vtkSmartPointer<vtkPolyData> VisemeModel(
  const ScannerView& view, const std::string& actor, const std::vector<articulate::Articulation>& frames)
{
  vtkNew<vtkIdentityModel> pca;
  for (const auto& a : frames)
  {
    pca->AddInputData(view.Face(IdentityHead(actor, a)));
  }
  pca->Update();
  auto model = vtkSmartPointer<vtkPolyData>::New();
  model->DeepCopy(pca->GetOutput());
  return model;
}

// A model's shape for coefficients, as 3 x n points.
inline Eigen::Matrix3Xd ModelShape(vtkPolyData* model, const Eigen::VectorXd& coefficients)
{
  const articulate::WeightedPCABasis basis = articulate::PolyDataToBasis(model);
  return articulate::PointsOf(basis.Reconstruct(coefficients));
}

// Least-squares coefficients of a face in a model (every vertex counts).
inline Eigen::VectorXd ProjectFace(vtkPolyData* model, const Eigen::Matrix3Xd& face)
{
  const articulate::WeightedPCABasis basis = articulate::PolyDataToBasis(model);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(face.data(), face.size()) - basis.Mean;
  return basis.Components.colPivHouseholderQr().solve(x);
}

// The rigid motion that puts `predicted` onto `truth` (the pose of a face
// brought into another frame is the fit's, not the person's).
inline Eigen::Matrix4d RigidOnto(const Eigen::Matrix3Xd& predicted, const Eigen::Matrix3Xd& truth)
{
  return Eigen::umeyama(predicted, truth, false);
}

inline Eigen::Matrix3Xd Moved(const Eigen::Matrix4d& motion, const Eigen::Matrix3Xd& points)
{
  return (motion.topLeftCorner<3, 3>() * points).colwise() + motion.topRightCorner<3, 1>();
}

// The largest lip vertex error of a frame (mm): the per-frame term of LVE.
inline double LipVertexError(const ScannerView& view, const Eigen::Matrix3Xd& predicted, const Eigen::Matrix3Xd& truth)
{
  double worst = 0.0;
  for (vtkIdType j : view.Lips)
  {
    worst = std::max(worst, (predicted.col(j) - truth.col(j)).norm());
  }
  return worst;
}
} // namespace articulate_test

#endif
