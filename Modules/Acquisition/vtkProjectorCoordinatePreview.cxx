#include "vtkProjectorCoordinatePreview.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkProjectorCoordinatePreview);

namespace
{
/// Blue where decoded: dark enough that the red and green stripes dominate.
constexpr unsigned char DecodedBlue = 128;

unsigned char Modulo256(double coordinate)
{
  const long whole = static_cast<long>(std::floor(coordinate));
  return static_cast<unsigned char>(((whole % 256) + 256) % 256);
}
}

int vtkProjectorCoordinatePreview::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkProjectorCoordinatePreview::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    namespace names = articulate::names;
    vtkDataArray* x = input->GetPointData()->GetArray(names::ProjectorX);
    vtkDataArray* y = input->GetPointData()->GetArray(names::ProjectorY);
    vtkDataArray* valid = input->GetPointData()->GetArray(names::Valid);
    if (!x && !y)
    {
      throw std::runtime_error("vtkProjectorCoordinatePreview: the frame has no ProjectorX or ProjectorY");
    }
    output->SetOrigin(input->GetOrigin());
    output->SetSpacing(input->GetSpacing());
    output->SetExtent(input->GetExtent());
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetName("Preview");
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(input->GetNumberOfPoints());
    for (vtkIdType k = 0; k < input->GetNumberOfPoints(); ++k)
    {
      // Only a decoded pixel's coordinates mean anything (and a NaN must not
      // reach the integer conversion).
      const bool decoded = valid && valid->GetTuple1(k) != 0;
      const double u = x ? x->GetTuple1(k) : 0.0, v = y ? y->GetTuple1(k) : 0.0;
      rgb->SetTypedComponent(k, 0, decoded && x && std::isfinite(u) ? Modulo256(u) : 0);
      rgb->SetTypedComponent(k, 1, decoded && y && std::isfinite(v) ? Modulo256(v) : 0);
      rgb->SetTypedComponent(k, 2, decoded ? DecodedBlue : 0);
    }
    output->GetPointData()->SetScalars(rgb);
  });
}

void vtkProjectorCoordinatePreview::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
