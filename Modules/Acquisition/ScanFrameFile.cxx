#include "ScanFrameFile.h"

#include "vtkImageData.h"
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
}
