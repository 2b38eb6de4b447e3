#include "ArticulateImageFiles.h"

#include "ArticulateAtomicFile.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace articulate
{
namespace
{
const unsigned char PNGSignature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n' };

// The CRC-32 of PNG (ISO 3309, polynomial 0xEDB88320), as its specification
// (section 5.5) defines it for every chunk's type and data.
std::uint32_t CRC32Table(const unsigned char* bytes, std::size_t count)
{
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n)
    {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k)
      {
        c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      }
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < count; ++i)
  {
    c = table[(c ^ bytes[i]) & 0xFF] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t BigEndian32(const unsigned char* p)
{
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

// zlib's deflate never compresses better than about 1032:1, so compressed
// data of n bytes cannot hold more than this many times n bytes of rows.
constexpr double MaximumDeflateRatio = 1100.0;

// What a decoding needs across libpng's longjmp: everything lives here,
// made before setjmp, so the jump skips no constructor or destructor.
struct PNGDecoding
{
  png_structp PNG = nullptr;
  png_infop Info = nullptr;
  std::FILE* File = nullptr;
  std::size_t FileSize = 0;
  std::vector<unsigned char> Pixels;
  std::vector<png_bytep> Rows;
  png_uint_32 Width = 0, Height = 0;
  int Channels = 0, Depth = 0;
  char Message[256] = "";
  bool TooLarge = false;
};

void OnPNGError(png_structp png, png_const_charp message)
{
  auto* d = static_cast<PNGDecoding*>(png_get_error_ptr(png));
  std::snprintf(d->Message, sizeof(d->Message), "%s", message);
  png_longjmp(png, 1);
}

void OnPNGWarning(png_structp, png_const_charp) {}

// libpng's reading between setjmp and the end; false with d->Message set on
// an error. No automatic object with a destructor is made in here.
bool DecodePNG(PNGDecoding* d)
{
  if (setjmp(png_jmpbuf(d->PNG)))
  {
    return false;
  }
  png_init_io(d->PNG, d->File);
  png_read_info(d->PNG, d->Info);
  // As vtkPNGReader: palettes to RGB, grey below 8 bits to 8, tRNS to alpha,
  // 16-bit samples to the machine's byte order.
  const int colour = png_get_color_type(d->PNG, d->Info);
  if (colour == PNG_COLOR_TYPE_PALETTE)
  {
    png_set_palette_to_rgb(d->PNG);
  }
  if (colour == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(d->PNG, d->Info) < 8)
  {
    png_set_expand_gray_1_2_4_to_8(d->PNG);
  }
  if (png_get_valid(d->PNG, d->Info, PNG_INFO_tRNS))
  {
    png_set_tRNS_to_alpha(d->PNG);
  }
  if (png_get_bit_depth(d->PNG, d->Info) > 8)
  {
    png_set_swap(d->PNG);
  }
  png_read_update_info(d->PNG, d->Info);
  d->Width = png_get_image_width(d->PNG, d->Info);
  d->Height = png_get_image_height(d->PNG, d->Info);
  d->Channels = png_get_channels(d->PNG, d->Info);
  d->Depth = png_get_bit_depth(d->PNG, d->Info);
  const std::size_t rowBytes = png_get_rowbytes(d->PNG, d->Info);
  if (static_cast<double>(rowBytes) * d->Height > MaximumDeflateRatio * static_cast<double>(d->FileSize) + 4096.0)
  {
    d->TooLarge = true;
    return false;
  }
  d->Pixels.resize(rowBytes * d->Height);
  d->Rows.resize(d->Height);
  for (png_uint_32 r = 0; r < d->Height; ++r)
  {
    d->Rows[r] = d->Pixels.data() + (d->Height - 1 - r) * rowBytes; // VTK rows bottom up
  }
  png_read_image(d->PNG, d->Rows.data());
  png_read_end(d->PNG, nullptr);
  return true;
}
} // namespace

std::uint32_t PNGCRC32(const unsigned char* bytes, std::size_t count)
{
  return CRC32Table(bytes, count);
}

bool HasPNGSignature(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  unsigned char head[8] = { 0 };
  return in.read(reinterpret_cast<char*>(head), 8) && std::equal(head, head + 8, PNGSignature);
}

void CheckPNGFile(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error(file + ": cannot open the image");
  }
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 8 || !std::equal(bytes.begin(), bytes.begin() + 8, PNGSignature))
  {
    throw std::runtime_error(file + ": not a PNG image");
  }
  std::size_t at = 8;
  bool first = true;
  while (true)
  {
    if (bytes.size() - at < 12)
    {
      throw std::runtime_error(file + ": the PNG image is truncated (" + std::to_string(bytes.size()) +
        " bytes, no IEND chunk)");
    }
    const std::uint32_t length = BigEndian32(&bytes[at]);
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    if (length > bytes.size() - at - 12)
    {
      throw std::runtime_error(file + ": the PNG image is truncated (chunk " + type + " at byte " +
        std::to_string(at) + " announces " + std::to_string(length) + " bytes)");
    }
    if (first && type != "IHDR")
    {
      throw std::runtime_error(file + ": damaged PNG image (the first chunk is not IHDR)");
    }
    first = false;
    if (CRC32Table(&bytes[at + 4], length + 4) != BigEndian32(&bytes[at + 8 + length]))
    {
      throw std::runtime_error(file + ": damaged PNG image (chunk " + type + " at byte " + std::to_string(at) +
        " fails its CRC)");
    }
    at += 12 + length;
    if (type == "IEND")
    {
      return;
    }
  }
}

vtkSmartPointer<vtkImageData> ReadPNGImage(const std::string& file)
{
  CheckPNGFile(file);
  PNGDecoding d;
  d.File = std::fopen(file.c_str(), "rb");
  if (!d.File)
  {
    throw std::runtime_error(file + ": cannot open the image");
  }
  std::fseek(d.File, 0, SEEK_END);
  d.FileSize = static_cast<std::size_t>(std::max(0L, std::ftell(d.File)));
  std::rewind(d.File);
  d.PNG = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d, OnPNGError, OnPNGWarning);
  d.Info = d.PNG ? png_create_info_struct(d.PNG) : nullptr;
  bool decoded = false;
  if (d.Info)
  {
    try
    {
      decoded = DecodePNG(&d);
    }
    catch (const std::bad_alloc&)
    {
      std::snprintf(d.Message, sizeof(d.Message), "not enough memory for its pixels");
    }
  }
  png_destroy_read_struct(d.PNG ? &d.PNG : nullptr, d.Info ? &d.Info : nullptr, nullptr);
  std::fclose(d.File);
  if (!decoded)
  {
    throw std::runtime_error(file + ": damaged PNG image (" +
      (d.TooLarge ? "its header announces " + std::to_string(d.Width) + "x" + std::to_string(d.Height) +
          " pixels, more than its " + std::to_string(d.FileSize) + " bytes can hold"
                  : std::string(d.Message[0] ? d.Message : "libpng could not read it")) +
      ")");
  }
  vtkSmartPointer<vtkDataArray> scalars;
  const vtkIdType values = static_cast<vtkIdType>(d.Width) * d.Height * d.Channels;
  if (d.Depth > 8)
  {
    auto shorts = vtkSmartPointer<vtkUnsignedShortArray>::New();
    shorts->SetNumberOfComponents(d.Channels);
    shorts->SetNumberOfTuples(static_cast<vtkIdType>(d.Width) * d.Height);
    std::memcpy(shorts->GetPointer(0), d.Pixels.data(), static_cast<std::size_t>(values) * 2);
    scalars = shorts;
  }
  else
  {
    auto bytes = vtkSmartPointer<vtkUnsignedCharArray>::New();
    bytes->SetNumberOfComponents(d.Channels);
    bytes->SetNumberOfTuples(static_cast<vtkIdType>(d.Width) * d.Height);
    std::memcpy(bytes->GetPointer(0), d.Pixels.data(), static_cast<std::size_t>(values));
    scalars = bytes;
  }
  scalars->SetName("PNGImage");
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(d.Width), static_cast<int>(d.Height), 1);
  image->GetPointData()->SetScalars(scalars);
  return image;
}
void WritePNGImage(vtkImageData* image, const std::string& file)
{
  AtomicFile atomic(file);
  vtkNew<vtkImageData> copy; // the writer must not keep or re-execute the caller's pipeline
  copy->ShallowCopy(image);
  vtkNew<vtkPNGWriter> png;
  png->SetInputData(copy);
  png->SetFileName(atomic.GetTemporaryPath().c_str());
  png->Write();
  if (png->GetErrorCode() != 0)
  {
    throw std::runtime_error(file + ": cannot write (disk full?)");
  }
  atomic.Commit();
}
} // namespace articulate
