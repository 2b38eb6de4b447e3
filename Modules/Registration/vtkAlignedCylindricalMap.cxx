#include "vtkAlignedCylindricalMap.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "vtkCylindricalProjection.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRigidHeadAlignment.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkAlignedCylindricalMap);

struct vtkAlignedCylindricalMap::Inner
{
  vtkNew<vtkImageData> Frame;
  vtkNew<vtkRigidHeadAlignment> Align;
  vtkNew<vtkCylindricalProjection> Project;
};

vtkAlignedCylindricalMap::vtkAlignedCylindricalMap()
  : Internal(new Inner)
{
  this->SetNumberOfInputPorts(5);
  // A frame's failure is its flag, not an error of the sequence.
  articulate::QuietMessages(this->Internal->Align);
  articulate::QuietMessages(this->Internal->Project);
  this->Internal->Align->SetInputData(this->Internal->Frame);
  this->Internal->Project->SetInputConnection(this->Internal->Align->GetOutputPort());
}

vtkAlignedCylindricalMap::~vtkAlignedCylindricalMap() = default;

int vtkAlignedCylindricalMap::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 1 || port == 2 ? "vtkTable" : "vtkImageData");
  if (port >= 3)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkAlignedCylindricalMap::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int extent[6] = { 0, this->MapSize[0] - 1, 0, this->MapSize[1] - 1, 0, 0 };
  outputVector->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkAlignedCylindricalMap::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Whole scans and masks, whatever part of the map is asked for.
  for (int port : { 0, 3, 4 })
  {
    if (vtkInformation* in = inputVector[port]->GetInformationObject(0))
    {
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

namespace
{
// A map without any valid cell, its reason in field data, and the axis it
// would have had (registered vertices of the frame are placed from it).
void EmptyMap(vtkImageData* output, const int size[2], const std::string& reason, vtkCylindricalProjection* projection)
{
  output->Initialize();
  output->SetExtent(0, size[0] - 1, 0, size[1] - 1, 0, 0);
  const vtkIdType cells = static_cast<vtkIdType>(size[0]) * size[1];
  for (const char* name : { articulate::names::Radius, articulate::names::Texture })
  {
    vtkNew<vtkFloatArray> zero;
    zero->SetName(name);
    zero->SetNumberOfTuples(cells);
    zero->Fill(0.0);
    output->GetPointData()->AddArray(zero);
  }
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(articulate::names::Valid);
  valid->SetNumberOfTuples(cells);
  valid->Fill(0);
  output->GetPointData()->AddArray(valid);
  vtkNew<vtkStringArray> problem;
  problem->SetName(articulate::names::RegistrationProblem);
  problem->InsertNextValue(reason);
  output->GetFieldData()->AddArray(problem);
  auto addField = [output](const char* name, const double* values, int n) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    for (int k = 0; k < n; ++k)
    {
      array->InsertNextValue(values[k]);
    }
    output->GetFieldData()->AddArray(array);
  };
  double direction[3];
  projection->GetAxisDirection(direction);
  const double norm = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
  for (double& d : direction)
  {
    d /= norm > 0 ? norm : 1.0;
  }
  addField(articulate::names::AxisOrigin, projection->GetAxisOrigin(), 3);
  addField(articulate::names::AxisDirection, direction, 3);
  addField(articulate::names::PhiRange, projection->GetPhiRange(), 2);
  addField(articulate::names::HeightRange, projection->GetHeightRange(), 2);
}
} // namespace

int vtkAlignedCylindricalMap::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    vtkImageData* scan = vtkImageData::GetData(inputVector[0], 0);
    vtkTable* markers = vtkTable::GetData(inputVector[1], 0);
    vtkTable* referenceMarkers = vtkTable::GetData(inputVector[2], 0);
    vtkImageData* referenceScan = vtkImageData::GetData(inputVector[3], 0);
    vtkImageData* mask = vtkImageData::GetData(inputVector[4], 0);
    if (!scan || !markers || !referenceMarkers)
    {
      throw std::runtime_error("vtkAlignedCylindricalMap needs the scans (port 0), their markers (1) and the reference's (2)");
    }
    if (mask && mask->GetNumberOfPoints() != static_cast<vtkIdType>(this->MapSize[0]) * this->MapSize[1])
    {
      throw std::runtime_error("the mask is not a " + std::to_string(this->MapSize[0]) + "x" +
        std::to_string(this->MapSize[1]) + " map");
    }
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    double time = 0.0;
    if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      time = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
    Inner& in = *this->Internal;
    in.Frame->ShallowCopy(scan);
    in.Align->SetMarkersData(markers);
    in.Align->SetReferenceMarkersData(referenceMarkers);
    in.Align->SetReferenceFrame(this->ReferenceFrame);
    in.Align->SetRefineWithICP(this->RefineWithICP);
    in.Align->SetInputData(1, referenceScan);
    in.Project->SetMapSize(this->MapSize);
    in.Project->SetPhiRange(this->PhiRange);
    in.Project->SetAutomaticAxis(this->AutomaticAxis);
    in.Project->SetAxisOrigin(this->AxisOrigin);
    in.Project->SetHeightRange(this->HeightRange);
    in.Frame->Modified(); // another frame under the same object
    in.Project->UpdateTimeStep(time);
    const std::string problem = *in.Align->GetErrorMessage() ? in.Align->GetErrorMessage() : in.Project->GetErrorMessage();
    if (!problem.empty())
    {
      EmptyMap(output, this->MapSize, problem, in.Project);
      return;
    }
    output->ShallowCopy(in.Project->GetOutput());
    vtkNew<vtkDoubleArray> residual;
    residual->SetName(articulate::names::AlignmentResidual);
    residual->InsertNextValue(in.Align->GetOutput()->GetFieldData()->GetArray(articulate::names::AlignmentResidual)->GetTuple1(0));
    output->GetFieldData()->AddArray(residual);
    if (vtkDataArray* delay = scan->GetFieldData()->GetArray(articulate::names::TextureDelay))
    {
      output->GetFieldData()->AddArray(delay); // when the texture was seen (vtkRegistrationQuality)
    }
    if (mask)
    {
      // Cropped to the common mask (thesis 8.2): a deep copy of Valid, the projection's own stays.
      vtkDataArray* keep = mask->GetPointData()->GetArray(articulate::names::Valid);
      vtkDataArray* projected = output->GetPointData()->GetArray(articulate::names::Valid);
      if (!keep || !projected)
      {
        throw std::runtime_error("the mask or the map has no Valid array");
      }
      vtkNew<vtkUnsignedCharArray> valid;
      valid->SetName(articulate::names::Valid);
      valid->SetNumberOfTuples(projected->GetNumberOfTuples());
      for (vtkIdType c = 0; c < projected->GetNumberOfTuples(); ++c)
      {
        valid->SetValue(c, projected->GetTuple1(c) != 0 && keep->GetTuple1(c) != 0 ? 1 : 0);
      }
      output->GetPointData()->AddArray(valid);
    }
  });
}

void vtkAlignedCylindricalMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReferenceFrame: " << this->ReferenceFrame << "\n";
  os << indent << "RefineWithICP: " << this->RefineWithICP << "\n";
  os << indent << "MapSize: " << this->MapSize[0] << " x " << this->MapSize[1] << "\n";
  os << indent << "PhiRange: " << this->PhiRange[0] << " " << this->PhiRange[1] << "\n";
  os << indent << "AutomaticAxis: " << this->AutomaticAxis << "\n";
  os << indent << "AxisOrigin: " << this->AxisOrigin[0] << " " << this->AxisOrigin[1] << " " << this->AxisOrigin[2] << "\n";
  os << indent << "HeightRange: " << this->HeightRange[0] << " " << this->HeightRange[1] << "\n";
}
