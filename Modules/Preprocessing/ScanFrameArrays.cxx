#include "ScanFrameArrays.h"

#include "ArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace articulate
{
void ScanFrameArrays::Read(vtkImageData* frame)
{
  if (!frame || frame->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("the input has no scan frame (no pixels)");
  }
  const int* d = frame->GetDimensions();
  this->Width = d[0];
  this->Height = d[1];
  vtkDataArray* c = frame->GetPointData()->GetArray(names::Coordinates);
  vtkDataArray* v = frame->GetPointData()->GetArray(names::Valid);
  vtkDataArray* t = frame->GetPointData()->GetArray(names::Texture);
  if (!c || c->GetNumberOfComponents() != 3 || !v)
  {
    throw std::runtime_error("the input is not a scan frame: it needs Coordinates (3 components) and Valid");
  }
  const vtkIdType n = frame->GetNumberOfPoints();
  if (c->GetNumberOfTuples() != n || v->GetNumberOfTuples() != n || (t && t->GetNumberOfTuples() != n))
  {
    throw std::runtime_error("the scan frame's arrays do not have one value per pixel (" + std::to_string(n) + ")");
  }
  this->X.resize(static_cast<std::size_t>(n));
  this->Y.resize(static_cast<std::size_t>(n));
  this->Z.resize(static_cast<std::size_t>(n));
  this->Valid.resize(static_cast<std::size_t>(n));
  // The usual types directly; any other through the generic API.
  auto* cf = vtkFloatArray::SafeDownCast(c);
  auto* vu = vtkUnsignedCharArray::SafeDownCast(v);
  if (cf && vu)
  {
    const float* xyz = cf->GetPointer(0);
    const unsigned char* ok = vu->GetPointer(0);
    for (vtkIdType k = 0; k < n; ++k)
    {
      this->X[static_cast<std::size_t>(k)] = xyz[3 * k];
      this->Y[static_cast<std::size_t>(k)] = xyz[3 * k + 1];
      this->Z[static_cast<std::size_t>(k)] = xyz[3 * k + 2];
      this->Valid[static_cast<std::size_t>(k)] = ok[k] != 0;
    }
  }
  else
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3];
      c->GetTuple(k, p);
      this->X[static_cast<std::size_t>(k)] = static_cast<float>(p[0]);
      this->Y[static_cast<std::size_t>(k)] = static_cast<float>(p[1]);
      this->Z[static_cast<std::size_t>(k)] = static_cast<float>(p[2]);
      this->Valid[static_cast<std::size_t>(k)] = v->GetTuple1(k) != 0;
    }
  }
  this->Texture = ReadScalarArray(frame, names::Texture);
  this->Texture.resize(static_cast<std::size_t>(n), 0.0f); // none: zeros
}

std::vector<float> ReadScalarArray(vtkImageData* frame, const char* name)
{
  vtkDataArray* a = frame->GetPointData()->GetArray(name);
  if (!a)
  {
    return {};
  }
  const vtkIdType n = frame->GetNumberOfPoints();
  if (a->GetNumberOfTuples() != n)
  {
    throw std::runtime_error(std::string("the scan frame's ") + name + " has " + std::to_string(a->GetNumberOfTuples()) +
      " values for " + std::to_string(n) + " pixels");
  }
  std::vector<float> values(static_cast<std::size_t>(n));
  auto* af = vtkFloatArray::SafeDownCast(a);
  auto* au = vtkUnsignedCharArray::SafeDownCast(a);
  if (af && af->GetNumberOfComponents() == 1)
  {
    std::copy(af->GetPointer(0), af->GetPointer(0) + n, values.begin());
  }
  else if (au && au->GetNumberOfComponents() == 1)
  {
    std::copy(au->GetPointer(0), au->GetPointer(0) + n, values.begin());
  }
  else
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      values[static_cast<std::size_t>(k)] = static_cast<float>(a->GetComponent(k, 0));
    }
  }
  return values;
}

void ScanFrameArrays::Write(vtkImageData* frame) const
{
  const std::size_t n = this->X.size();
  vtkNew<vtkFloatArray> c;
  c->SetName(names::Coordinates);
  c->SetNumberOfComponents(3);
  c->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* xyz = c->GetPointer(0);
  for (std::size_t k = 0; k < n; ++k)
  {
    xyz[3 * k] = this->X[k];
    xyz[3 * k + 1] = this->Y[k];
    xyz[3 * k + 2] = this->Z[k];
  }
  frame->GetPointData()->AddArray(c);
  SetMaskArray(frame, names::Valid, this->Valid);
}

void SetMaskArray(vtkImageData* frame, const char* name, const std::vector<std::uint8_t>& mask)
{
  vtkNew<vtkUnsignedCharArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(mask.size()));
  std::copy(mask.begin(), mask.end(), a->GetPointer(0));
  frame->GetPointData()->AddArray(a);
}
} // namespace articulate
