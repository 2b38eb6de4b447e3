// Fuzz target: the thesis scanner's raw frames (vtkRawScanReader, as
// `articulate import-raw` reads them). The first two bytes give the frame's
// layout, byte order, header size and size (1-16 x 1-16 pixels); the rest is
// the frame file. An accepted frame has the size asked for, and every pixel
// it calls valid has finite coordinates.
#include "ArticulateFuzzing.h"

#include "ArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkRawScanReader.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace articulate;
  if (size < 2)
    return 0;
  vtkObject::GlobalWarningDisplayOff();
  const int width = 1 + (data[0] & 0x0f), height = 1 + (data[1] & 0x0f);
  fuzzing::InputFile("scan_00000.raw", data + 2, size - 2);
  vtkNew<vtkRawScanReader> reader;
  reader->SetFilePattern((fuzzing::ScratchFolder() + "/scan_%05d.raw").c_str());
  reader->SetFrameSize(width, height);
  reader->SetLayout((data[0] & 0x10) ? vtkRawScanReader::INTERLEAVED : vtkRawScanReader::PLANAR);
  reader->SetBigEndian((data[0] & 0x20) != 0);
  reader->SetHeaderSize((data[0] >> 6) * 4);
  if (data[1] & 0x10)
    reader->SetOrder("x,y,z,texture,mask");
  reader->Update();
  vtkImageData* frame = reader->GetOutput();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    if (frame->GetNumberOfPoints() != 0)
      fuzzing::Broken("a refused frame left an output");
    return 0;
  }
  int dims[3];
  frame->GetDimensions(dims);
  if (dims[0] != width || dims[1] != height)
    fuzzing::Broken("an accepted frame has another size");
  vtkDataArray* valid = frame->GetPointData()->GetArray(names::Valid);
  vtkDataArray* coordinates = frame->GetPointData()->GetArray(names::Coordinates);
  if (!valid || !coordinates)
    fuzzing::Broken("an accepted frame lacks Valid or Coordinates");
  for (vtkIdType p = 0; p < frame->GetNumberOfPoints(); ++p)
  {
    if (valid->GetComponent(p, 0) == 0)
      continue;
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(coordinates->GetComponent(p, c)))
        fuzzing::Broken("a pixel marked valid has coordinates that are not finite");
  }
  return 0;
}
