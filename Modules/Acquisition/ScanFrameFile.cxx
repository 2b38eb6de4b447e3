#include "ScanFrameFile.h"

#include "ArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkXMLImageDataWriter.h"

#include <stdexcept>

namespace articulate
{
void WriteScanFrame(vtkImageData* frame, const std::string& file)
{
  // A shallow copy: the writer's input connection must not keep the
  // caller's pipeline alive or re-execute it.
  vtkNew<vtkImageData> copy;
  copy->ShallowCopy(frame);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(copy);
  writer->SetCompressorTypeToLZ4();
  writer->EncodeAppendedDataOff();
  writer->SetFileName(file.c_str());
  if (!writer->Write())
  {
    throw std::runtime_error(file + ": cannot write (disk full?)");
  }
}

long CountValidPixels(vtkImageData* frame)
{
  vtkDataArray* valid = frame->GetPointData()->GetArray(names::Valid);
  long count = 0;
  for (vtkIdType k = 0; valid && k < valid->GetNumberOfTuples(); ++k)
  {
    count += valid->GetTuple1(k) != 0;
  }
  return count;
}
}
