#include "vtkSubdivisionSurfaceFilter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateSubdivision.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkSubdivisionSurfaceFilter);

int vtkSubdivisionSurfaceFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    if (this->Levels == 0)
    {
      output->ShallowCopy(input);
      return;
    }
    std::vector<std::vector<long long>> polygons;
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = input->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
    {
      polygons.emplace_back(ids, ids + count);
    }
    if (polygons.empty())
    {
      throw std::runtime_error("the mesh has no polygons to subdivide");
    }
    const Subdivision subdivision = SubdivideUniformly(input->GetNumberOfPoints(), polygons, this->Levels);
    const vtkIdType n = input->GetNumberOfPoints();
    const vtkIdType refined = static_cast<vtkIdType>(subdivision.Weights.rows());

    // Points and every point array through the same weights.
    auto refine = [&](vtkDataArray* coarse, vtkDataArray* fine) {
      const int components = coarse->GetNumberOfComponents();
      Eigen::MatrixXd values(n, components);
      for (vtkIdType v = 0; v < n; ++v)
      {
        for (int c = 0; c < components; ++c)
        {
          values(v, c) = coarse->GetComponent(v, c);
        }
      }
      const Eigen::MatrixXd result = subdivision.Weights * values;
      fine->SetNumberOfComponents(components);
      fine->SetNumberOfTuples(refined);
      for (vtkIdType v = 0; v < refined; ++v)
      {
        for (int c = 0; c < components; ++c)
        {
          fine->SetComponent(v, c, result(v, c));
        }
      }
    };
    vtkNew<vtkPoints> points;
    points->SetDataType(input->GetPoints()->GetDataType());
    refine(input->GetPoints()->GetData(), points->GetData());
    vtkNew<vtkCellArray> cells;
    for (const auto& polygon : subdivision.Polygons)
    {
      const std::vector<vtkIdType> cell(polygon.begin(), polygon.end());
      cells->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    }
    output->SetPoints(points);
    output->SetPolys(cells);
    vtkPointData* inputData = input->GetPointData();
    for (int a = 0; a < inputData->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* coarse = inputData->GetArray(a);
      if (!coarse)
      {
        continue; // not numeric: not interpolated
      }
      vtkSmartPointer<vtkDataArray> fine;
      fine.TakeReference(coarse->NewInstance());
      fine->SetName(coarse->GetName());
      refine(coarse, fine);
      output->GetPointData()->AddArray(fine);
    }
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
  });
}

void vtkSubdivisionSurfaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Levels: " << this->Levels << "\n";
}
