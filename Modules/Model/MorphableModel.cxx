#include "MorphableModel.h"

#include "ArticulateArrayNames.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cstdio>
#include <stdexcept>

namespace articulate
{
namespace
{
constexpr const char* Variances = "Variances";
constexpr const char* SingularValues = "SingularValues";
constexpr const char* TotalVariance = "TotalVariance";
constexpr const char* NumberOfSamples = "NumberOfSamples";
constexpr const char* TrainingSequence = "TrainingSequence";
constexpr const char* TrainingFrameArray = "TrainingFrame";

vtkNew<vtkDoubleArray> FieldVector(const char* name, const Eigen::VectorXd& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfValues(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    a->SetValue(i, values(i));
  }
  return a;
}

Eigen::VectorXd FieldValues(vtkPolyData* model, const char* name)
{
  vtkDataArray* a = model->GetFieldData()->GetArray(name);
  if (!a)
  {
    throw std::runtime_error(std::string("the model has no field data '") + name + "'");
  }
  Eigen::VectorXd values(a->GetNumberOfTuples());
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    values(i) = a->GetTuple1(i);
  }
  return values;
}
} // namespace

std::string ComponentArrayName(int k)
{
  char name[32];
  std::snprintf(name, sizeof(name), "%s%02d", names::ComponentPrefix, k + 1);
  return name;
}

void BasisToPolyData(const WeightedPCABasis& basis, const std::vector<double>& meanTexture,
  const std::vector<TrainingFrame>& training, vtkPolyData* mesh, vtkPolyData* model)
{
  const vtkIdType n = basis.Mean.size() / 3;
  model->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    points->SetPoint(v, basis.Mean(3 * v), basis.Mean(3 * v + 1), basis.Mean(3 * v + 2));
  }
  model->SetPoints(points);
  if (mesh && mesh->GetPolys())
  {
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(mesh->GetPolys());
    model->SetPolys(polys);
  }
  if (static_cast<vtkIdType>(meanTexture.size()) == n)
  {
    vtkNew<vtkDoubleArray> texture;
    texture->SetName(names::MeanTexture);
    texture->SetNumberOfValues(n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      texture->SetValue(v, meanTexture[static_cast<std::size_t>(v)]);
    }
    model->GetPointData()->AddArray(texture);
  }
  vtkNew<vtkDoubleArray> region;
  region->SetName(names::Region);
  region->SetNumberOfValues(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    region->SetValue(v, basis.VertexWeights(v));
  }
  model->GetPointData()->AddArray(region);
  for (Eigen::Index k = 0; k < basis.Components.cols(); ++k)
  {
    vtkNew<vtkDoubleArray> component;
    component->SetName(ComponentArrayName(static_cast<int>(k)).c_str());
    component->SetNumberOfComponents(3);
    component->SetNumberOfTuples(n);
    for (vtkIdType v = 0; v < n; ++v)
    {
      component->SetTypedTuple(v, basis.Components.col(k).data() + 3 * v);
    }
    model->GetPointData()->AddArray(component);
  }
  model->GetFieldData()->AddArray(FieldVector(Variances, basis.Variances));
  model->GetFieldData()->AddArray(FieldVector(SingularValues, basis.SingularValues));
  Eigen::VectorXd total(1), samples(1);
  total << basis.TotalVariance;
  samples << static_cast<double>(basis.NumberOfSamples);
  model->GetFieldData()->AddArray(FieldVector(TotalVariance, total));
  model->GetFieldData()->AddArray(FieldVector(NumberOfSamples, samples));
  vtkNew<vtkStringArray> sequences;
  sequences->SetName(TrainingSequence);
  vtkNew<vtkIntArray> frames;
  frames->SetName(TrainingFrameArray);
  for (const auto& t : training)
  {
    sequences->InsertNextValue(t.Sequence);
    frames->InsertNextValue(t.Frame);
  }
  model->GetFieldData()->AddArray(sequences);
  model->GetFieldData()->AddArray(frames);
}

WeightedPCABasis PolyDataToBasis(vtkPolyData* model)
{
  if (!model || model->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("the model has no mean mesh");
  }
  WeightedPCABasis basis;
  const vtkIdType n = model->GetNumberOfPoints();
  basis.Mean = ShapeVectorOf(model);
  vtkDataArray* region = model->GetPointData()->GetArray(names::Region);
  if (!region || region->GetNumberOfTuples() != n)
  {
    throw std::runtime_error("the model has no 'Region' array of its vertices' weights");
  }
  basis.VertexWeights.resize(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    basis.VertexWeights(v) = region->GetTuple1(v);
  }
  int components = 0;
  while (model->GetPointData()->GetArray(ComponentArrayName(components).c_str()))
  {
    ++components;
  }
  if (components == 0)
  {
    throw std::runtime_error("the model has no component arrays (PC01, ...)");
  }
  basis.Components.resize(3 * n, components);
  for (int k = 0; k < components; ++k)
  {
    vtkDataArray* a = model->GetPointData()->GetArray(ComponentArrayName(k).c_str());
    if (a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != n)
    {
      throw std::runtime_error("the model's " + ComponentArrayName(k) + " is not a 3-component array of its vertices");
    }
    for (vtkIdType v = 0; v < n; ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        basis.Components(3 * v + c, k) = a->GetComponent(v, c);
      }
    }
  }
  basis.Variances = FieldValues(model, Variances);
  basis.SingularValues = FieldValues(model, SingularValues);
  if (basis.Variances.size() != components || basis.SingularValues.size() != components)
  {
    throw std::runtime_error("the model has " + std::to_string(components) + " components but " +
      std::to_string(basis.Variances.size()) + " variances");
  }
  basis.TotalVariance = FieldValues(model, TotalVariance)(0);
  basis.NumberOfSamples = static_cast<Eigen::Index>(FieldValues(model, NumberOfSamples)(0));
  basis.UpdateReducedComponents();
  return basis;
}

std::vector<TrainingFrame> TrainingFramesOf(vtkPolyData* model)
{
  std::vector<TrainingFrame> training;
  auto* sequences = vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray(TrainingSequence));
  vtkDataArray* frames = model->GetFieldData()->GetArray(TrainingFrameArray);
  if (sequences && frames)
  {
    for (vtkIdType i = 0; i < sequences->GetNumberOfValues() && i < frames->GetNumberOfTuples(); ++i)
    {
      training.push_back({ sequences->GetValue(i), static_cast<int>(frames->GetTuple1(i)) });
    }
  }
  return training;
}

Eigen::VectorXd ShapeVectorOf(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  Eigen::VectorXd shape(3 * n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    mesh->GetPoint(v, shape.data() + 3 * v);
  }
  return shape;
}

void ShapeToPolyData(vtkPolyData* model, const Eigen::VectorXd& shape, vtkPolyData* face)
{
  const vtkIdType n = model->GetNumberOfPoints();
  face->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    points->SetPoint(v, shape.data() + 3 * v);
  }
  face->SetPoints(points);
  face->SetPolys(model->GetPolys());
  if (vtkDataArray* texture = model->GetPointData()->GetArray(names::MeanTexture))
  {
    vtkNew<vtkDoubleArray> copy;
    copy->DeepCopy(texture);
    copy->SetName(names::Texture);
    face->GetPointData()->AddArray(copy);
  }
}
} // namespace articulate
