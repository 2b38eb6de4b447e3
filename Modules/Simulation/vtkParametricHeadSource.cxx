#include "vtkParametricHeadSource.h"

#include "ArticulateArrayNames.h"
#include "CoarticulationModel.h"
#include "FaceMesh.h"
#include "ParametricHead.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <memory>
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(vtkParametricHeadSource);

vtkParametricHeadSource::vtkParametricHeadSource()
{
  this->SetNumberOfInputPorts(0);
  const auto& rest = articulate::GetArticulationTarget(articulate::SilenceName).Target;
  for (int p = 0; p < 8; ++p)
  {
    this->Articulation[p] = rest[p];
  }
}

int vtkParametricHeadSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  articulate::HeadOptions options;
  options.PhiStep = this->PhiStep;
  options.HeightStep = this->HeightStep;
  std::unique_ptr<articulate::ParametricHead> built;
  try
  {
    options.Shape = articulate::FaceShapeOf(this->FaceShape);
    built = std::make_unique<articulate::ParametricHead>(this->FaceFileName.empty()
        ? articulate::ParametricHead(options)
        : articulate::LoadFace(this->FaceFileName, this->LandmarksFileName, 2, options.Shape));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const articulate::ParametricHead& head = *built;
  articulate::Articulation a{};
  for (int p = 0; p < 8; ++p)
  {
    a[p] = this->Articulation[p];
  }
  const auto moved = head.Articulate(a, this->EyelidClosure);
  const auto albedo = head.Albedo(this->EyelidClosure);
  vtkNew<vtkFloatArray> albedoArray;
  albedoArray->SetName("Albedo");
  vtkNew<vtkIntArray> marker;
  marker->SetName(articulate::names::Marker);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkFloatArray> rest;
  rest->SetName("RestPosition");
  rest->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> region;
  region->SetName(articulate::names::Region);
  for (std::size_t i = 0; i < moved.size(); ++i)
  {
    points->InsertNextPoint(moved[i].data());
    rest->InsertNextTuple(head.GetRestPoints()[i].data());
    region->InsertNextValue(head.GetRegions()[i]);
    albedoArray->InsertNextValue(static_cast<float>(albedo[i]));
    marker->InsertNextValue(head.GetMarkerOf(static_cast<long long>(i)));
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& cell : head.GetCells())
  {
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()));
    for (long long id : cell)
    {
      polys->InsertCellPoint(static_cast<vtkIdType>(id));
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(rest);
  output->GetPointData()->AddArray(region);
  output->GetPointData()->AddArray(albedoArray);
  output->GetPointData()->AddArray(marker);
  for (const auto& entry : { std::make_pair(articulate::names::FaceShape, head.GetShape().ToJSON()),
         std::make_pair(articulate::names::LandmarkMap, this->FaceFileName.empty() ? head.LandmarkMap() : std::string()) })
  {
    if (!entry.second.empty())
    {
      vtkNew<vtkStringArray> text;
      text->SetName(entry.first);
      text->InsertNextValue(entry.second);
      output->GetFieldData()->AddArray(text);
    }
  }
  return 1;
}

void vtkParametricHeadSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Articulation:";
  for (double v : this->Articulation)
  {
    os << " " << v;
  }
  os << "\n" << indent << "EyelidClosure: " << this->EyelidClosure << "\n";
  os << indent << "FaceShape: " << (this->FaceShape.empty() ? "(the built-in actor)" : this->FaceShape) << "\n";
  os << indent << "PhiStep: " << this->PhiStep << "\n";
  os << indent << "HeightStep: " << this->HeightStep << "\n";
}
