#include "ImageFile.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateImageFiles.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkPointData.h"
#include "vtkTIFFReader.h"

#include <cstring>
#include <stdexcept>
#include <sys/stat.h>

namespace articulate
{
namespace
{
// The image's rows in the other order (whole rows copied).
void FlipRows(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int w = image->GetDimensions()[0], h = image->GetDimensions()[1];
  const std::size_t row = static_cast<std::size_t>(w) * scalars->GetNumberOfComponents() * scalars->GetDataTypeSize();
  auto* bytes = static_cast<unsigned char*>(scalars->GetVoidPointer(0));
  std::vector<unsigned char> swap(row);
  for (int j = 0; j < h / 2; ++j)
  {
    unsigned char* a = bytes + static_cast<std::size_t>(j) * row;
    unsigned char* b = bytes + static_cast<std::size_t>(h - 1 - j) * row;
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
  scalars->Modified();
}
}

vtkSmartPointer<vtkImageData> ReadImageFile(const std::string& file)
{
  struct stat s;
  if (::stat(file.c_str(), &s) != 0)
  {
    throw std::runtime_error(file + ": no such file");
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (HasPNGSignature(file))
  {
    image->ShallowCopy(ReadPNGImage(file));
    return image;
  }
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    throw std::runtime_error(file + ": not an image VTK can read (PNG, JPEG, TIFF, PNM, BMP)");
  }
  // The reader's complaints would only repeat the one error line below.
  QuietMessages(reader);
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0 || reader->GetOutput()->GetNumberOfPoints() == 0 ||
    !reader->GetOutput()->GetPointData()->GetScalars())
  {
    throw std::runtime_error(file + ": could not be read (empty or damaged " + reader->GetDescriptiveName() + ")");
  }
  image->ShallowCopy(reader->GetOutput()); // the reader goes with this function: the rows are ours to flip
  if (vtkTIFFReader::SafeDownCast(reader))
  {
    FlipRows(image);
  }
  return image;
}
}
