#include "vtkFlowWarp.h"

#include "ArticulateArrayNames.h"
#include "FlowMapArrays.h"
#include "OpticalFlowEstimation.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <stdexcept>

vtkStandardNewMacro(vtkFlowWarp);

vtkFlowWarp::vtkFlowWarp()
{
  this->SetNumberOfInputPorts(2);
}

int vtkFlowWarp::RequestInformation(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The output lives on the flow's grid.
  vtkInformation* flow = inputVector[1]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (flow)
  {
    out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), flow->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    if (flow->Has(vtkDataObject::SPACING()))
    {
      out->Set(vtkDataObject::SPACING(), flow->Get(vtkDataObject::SPACING()), 3);
    }
    if (flow->Has(vtkDataObject::ORIGIN()))
    {
      out->Set(vtkDataObject::ORIGIN(), flow->Get(vtkDataObject::ORIGIN()), 3);
    }
  }
  return 1;
}

int vtkFlowWarp::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  articulate::RequestWholeExtents(inputVector, 2);
  return 1;
}

int vtkFlowWarp::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* map = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* flowImage = vtkImageData::GetData(inputVector[1], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  try
  {
    if (!map || !flowImage)
    {
      throw std::runtime_error("a map (port 0) and a flow field (port 1) are needed");
    }
    const articulate::FlowField flow = articulate::ReadFlowField(flowImage, "the flow field");
    output->CopyStructure(flowImage);
    output->GetPointData()->Initialize();
    if (this->Compose)
    {
      const articulate::FlowField second = articulate::ReadFlowField(map, "the map (a flow field, for composition)");
      std::vector<std::uint8_t> inside;
      const articulate::FlowField composed = articulate::ComposeFlows(flow, second, &inside);
      articulate::WriteFlowField(output, composed);
      articulate::FlowMap validity;
      validity.Width = flow.Width;
      validity.Height = flow.Height;
      validity.Valid = inside;
      articulate::WriteFlowMapArrays(output, validity, {}, {});
    }
    else
    {
      std::vector<std::string> names;
      std::vector<int> components;
      const articulate::FlowMap m = articulate::ReadAllArrays(map, names, components, "the map");
      const articulate::FlowMap warped = articulate::WarpBack(m, flow);
      articulate::WriteFlowMapArrays(output, warped, names, components);
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkFlowWarp::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Compose: " << this->Compose << "\n";
}
