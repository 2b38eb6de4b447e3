// Fuzz target: camera images and maps as PNG, read the way vtkPhaseShiftReader
// and vtkMapImageReader read them (ReadPNGImage; VTK's vtkPNGReader crashed
// on any damaged image whose chunks were whole). Random bytes rarely carry
// correct chunk CRCs, so the target writes each chunk's CRC as it should be
// (the first byte chooses whether to) and so reaches libpng with damaged
// contents whose chunks are whole, what a bad disk or a broken copy gives.
#include "ArticulateFuzzing.h"

#include "ArticulateImageFiles.h"
#include "vtkImageData.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkDataArray.h"

#include <vector>

namespace
{
// Sets every whole chunk's CRC after the 8-byte signature.
void RepairCRCs(std::vector<std::uint8_t>& png)
{
  std::size_t at = 8;
  while (at + 12 <= png.size())
  {
    const std::size_t length = (std::size_t(png[at]) << 24) | (std::size_t(png[at + 1]) << 16) |
      (std::size_t(png[at + 2]) << 8) | png[at + 3];
    if (length > png.size() - at - 12)
      return;
    const std::uint32_t crc = articulate::PNGCRC32(&png[at + 4], length + 4);
    for (int k = 0; k < 4; ++k)
      png[at + 8 + length + k] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
    at += 12 + length;
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace articulate;
  if (size < 1)
    return 0;
  vtkObject::GlobalWarningDisplayOff();
  std::vector<std::uint8_t> png(data + 1, data + size);
  if (data[0] & 1)
    RepairCRCs(png);
  const std::string file = fuzzing::InputFile("image.png", png.data(), png.size());
  vtkSmartPointer<vtkImageData> image;
  if (!fuzzing::Accepted([&] { image = ReadPNGImage(file); }))
    return 0;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int components = scalars ? scalars->GetNumberOfComponents() : 0;
  if (!scalars || components < 1 || components > 4 || scalars->GetNumberOfTuples() != image->GetNumberOfPoints() ||
    image->GetNumberOfPoints() < 1)
    fuzzing::Broken("an accepted PNG gives no pixels, or pixels of another count than its size");
  return 0;
}
