#include "vtkCommonMask.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTimeSteps.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <stdexcept>

vtkStandardNewMacro(vtkCommonMask);

int vtkCommonMask::RequestInformation(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Times = articulate::TimeStepsOf(inputVector[0]->GetInformationObject(0));
  // One map for the whole sequence.
  vtkInformation* out = outputVector->GetInformationObject(0);
  out->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  out->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

int vtkCommonMask::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  if (!this->Times.empty())
  {
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), this->Times[this->Current]);
  }
  return 1;
}

int vtkCommonMask::RequestData(vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int ok = articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    vtkImageData* map = vtkImageData::GetData(inputVector[0], 0);
    vtkDataArray* valid = map ? map->GetPointData()->GetArray(names::Valid) : nullptr;
    if (!valid)
    {
      throw std::runtime_error("frame " + std::to_string(this->Current) + " is not a map (no Valid)");
    }
    if (this->Current == 0)
    {
      this->Mask.assign(static_cast<std::size_t>(valid->GetNumberOfTuples()), 1);
      this->Used = 0;
    }
    if (static_cast<std::size_t>(valid->GetNumberOfTuples()) != this->Mask.size())
    {
      throw std::runtime_error("frame " + std::to_string(this->Current) + " has another number of cells than frame 0");
    }
    if (!map->GetFieldData()->GetAbstractArray(names::RegistrationProblem))
    {
      for (std::size_t c = 0; c < this->Mask.size(); ++c)
      {
        this->Mask[c] &= valid->GetTuple1(static_cast<vtkIdType>(c)) != 0 ? 1 : 0;
      }
      ++this->Used;
    }
    if (this->Current + 1 < this->Times.size())
    {
      ++this->Current;
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      double progress = static_cast<double>(this->Current) / static_cast<double>(this->Times.size());
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
      return;
    }
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    this->Current = 0;
    output->Initialize();
    output->CopyStructure(map);
    vtkNew<vtkUnsignedCharArray> mask;
    mask->SetName(names::Valid);
    mask->SetNumberOfTuples(static_cast<vtkIdType>(this->Mask.size()));
    std::copy(this->Mask.begin(), this->Mask.end(), mask->GetPointer(0));
    output->GetPointData()->AddArray(mask);
    vtkNew<vtkIntArray> used;
    used->SetName("NumberOfFrames");
    used->InsertNextValue(this->Used);
    output->GetFieldData()->AddArray(used);
  });
  if (!ok)
  {
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    this->Current = 0;
  }
  return ok;
}

void vtkCommonMask::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
