// ReadPNGImage against VTK's own vtkPNGReader on every kind of PNG the
// toolkit meets (grey 1 and 8 bits, grey+alpha, 16 bits, RGB, RGBA, palette
// with transparency, and the real camera images of ../shared/data), and on
// images whose chunks are whole but whose contents are damaged (each of
// which crashed vtkPNGReader): a one-line reason instead.
#include "ArticulateImageFiles.h"
#include "ArticulateTestCheck.h"
#include "vtkDataArray.h"
#include "vtkDirectory.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

using articulate_test::ErrorOf;

namespace
{
using Bytes = std::vector<std::uint8_t>;

void Write(const std::string& file, const Bytes& bytes)
{
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

void Put32(Bytes& b, std::uint32_t v)
{
  for (int k = 3; k >= 0; --k)
    b.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

void Chunk(Bytes& png, const std::string& type, const Bytes& data)
{
  Put32(png, static_cast<std::uint32_t>(data.size()));
  const std::size_t at = png.size();
  png.insert(png.end(), type.begin(), type.end());
  png.insert(png.end(), data.begin(), data.end());
  Put32(png, articulate::PNGCRC32(&png[at], data.size() + 4));
}

// zlib data of one stored (uncompressed) block, RFC 1950/1951.
Bytes Stored(const Bytes& raw)
{
  Bytes z = { 0x78, 0x01, 0x01, static_cast<std::uint8_t>(raw.size() & 0xff),
    static_cast<std::uint8_t>(raw.size() >> 8), static_cast<std::uint8_t>(~raw.size() & 0xff),
    static_cast<std::uint8_t>((~raw.size() >> 8) & 0xff) };
  z.insert(z.end(), raw.begin(), raw.end());
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t x : raw)
  {
    a = (a + x) % 65521;
    b = (b + a) % 65521;
  }
  Put32(z, (b << 16) | a);
  return z;
}

// A PNG from its header fields, extra chunks before IDAT and filtered rows.
Bytes MakePNG(std::uint32_t width, std::uint32_t height, int depth, int colour, const Bytes& rows,
  const std::vector<std::pair<std::string, Bytes>>& extra = {})
{
  Bytes png = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
  Bytes ihdr;
  Put32(ihdr, width);
  Put32(ihdr, height);
  ihdr.insert(ihdr.end(), { static_cast<std::uint8_t>(depth), static_cast<std::uint8_t>(colour), 0, 0, 0 });
  Chunk(png, "IHDR", ihdr);
  for (const auto& c : extra)
    Chunk(png, c.first, c.second);
  Chunk(png, "IDAT", Stored(rows));
  Chunk(png, "IEND", {});
  return png;
}

// Same size, type, components and every value as vtkPNGReader's output.
bool SameAsVTK(const std::string& file, std::string& why)
{
  vtkNew<vtkPNGReader> vtk;
  vtk->SetFileName(file.c_str());
  vtk->Update();
  vtkSmartPointer<vtkImageData> ours = articulate::ReadPNGImage(file);
  vtkDataArray* a = vtk->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* b = ours->GetPointData()->GetScalars();
  const int* da = vtk->GetOutput()->GetDimensions();
  const int* db = ours->GetDimensions();
  if (!a || !b || da[0] != db[0] || da[1] != db[1] || a->GetDataType() != b->GetDataType() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() || a->GetNumberOfTuples() != b->GetNumberOfTuples())
  {
    why = "another size, type or number of components";
    return false;
  }
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      if (a->GetComponent(t, c) != b->GetComponent(t, c))
      {
        why = "value " + std::to_string(t) + "/" + std::to_string(c) + " differs";
        return false;
      }
  return true;
}

Bytes Written(int width, int height, int components, int type)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(type, components);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < s->GetNumberOfTuples(); ++t)
    for (int c = 0; c < components; ++c)
      s->SetComponent(t, c, (t * 37 + c * 101) % (type == VTK_UNSIGNED_SHORT ? 65536 : 256));
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  auto* r = writer->GetResult();
  return Bytes(r->GetPointer(0), r->GetPointer(0) + r->GetNumberOfTuples());
}
} // namespace

int TestPNGImages(int, char*[])
{
  int failures = 0;
  const std::string root = std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/png-images";
  vtkDirectory::MakeDirectory(root.c_str());

  // Kinds the toolkit meets, written by VTK and by hand.
  struct Kind
  {
    std::string Name;
    Bytes PNG;
  };
  std::vector<Kind> kinds = { { "grey8", Written(7, 5, 1, VTK_UNSIGNED_CHAR) },
    { "grey-alpha8", Written(6, 4, 2, VTK_UNSIGNED_CHAR) }, { "rgb8", Written(5, 3, 3, VTK_UNSIGNED_CHAR) },
    { "rgba8", Written(4, 4, 4, VTK_UNSIGNED_CHAR) }, { "grey16", Written(9, 2, 1, VTK_UNSIGNED_SHORT) },
    { "rgb16", Written(3, 3, 3, VTK_UNSIGNED_SHORT) } };
  // Grey 1 bit, 10x2 (two bytes a row after the filter byte).
  kinds.push_back({ "grey1", MakePNG(10, 2, 1, 0, { 0, 0xa5, 0xc0, 0, 0x5a, 0x40 }) });
  // Palette of three colours, the second half transparent (tRNS), 4x2.
  kinds.push_back({ "palette", MakePNG(4, 2, 8, 3, { 0, 0, 1, 2, 1, 0, 2, 2, 0, 1 },
                                 { { "PLTE", { 255, 0, 0, 0, 255, 0, 0, 0, 255 } }, { "tRNS", { 255, 128 } } }) });
  for (const auto& kind : kinds)
  {
    const std::string file = root + "/" + kind.Name + ".png";
    Write(file, kind.PNG);
    std::string why;
    ARTICULATE_CHECK(failures, SameAsVTK(file, why), kind.Name << " read as vtkPNGReader reads it: " << why);
  }

  // Real camera images of another scanner (8-bit grey and colour).
  const std::string real = std::string(ARTICULATE_SHARED_DATA_DIR) + "/structured-light/kamino410-object2";
  vtkNew<vtkDirectory> folder;
  if (folder->Open(real.c_str()))
  {
    int compared = 0;
    for (vtkIdType i = 0; i < folder->GetNumberOfFiles() && compared < 4; ++i)
    {
      const std::string name = folder->GetFile(i);
      if (name.size() > 4 && name.substr(name.size() - 4) == ".png")
      {
        std::string why;
        ARTICULATE_CHECK(failures, SameAsVTK(real + "/" + name, why), name << ": " << why);
        ++compared;
      }
    }
    ARTICULATE_CHECK(failures, compared > 0, "no PNG in " << real);
  }
  else
  {
    std::cout << "shared data absent (" << real << "): the real camera images are not compared\n";
  }

  // Whole chunks, damaged contents (vtkPNGReader crashed on each).
  const Bytes rows = { 0, 10, 20, 30, 40, 0, 50, 60, 70, 80 }; // 4x2 grey
  // An IDAT of bytes that are not zlib data, its CRC correct.
  Bytes garbage = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
  Bytes ihdr;
  Put32(ihdr, 4);
  Put32(ihdr, 2);
  ihdr.insert(ihdr.end(), { 8, 0, 0, 0, 0 });
  Chunk(garbage, "IHDR", ihdr);
  Chunk(garbage, "IDAT", { 0x78, 0x9c, 0xff, 0xff, 0xff, 0xff, 0x00, 0x11 });
  Chunk(garbage, "IEND", {});
  const struct
  {
    std::string Name;
    Bytes PNG;
    std::string Expected;
  } damaged[] = {
    { "bad-zlib", garbage, "damaged PNG image (" },
    { "bad-depth", MakePNG(4, 2, 7, 0, rows), "damaged PNG image (" },
    { "bad-colour", MakePNG(4, 2, 8, 5, rows), "damaged PNG image (" },
    { "too-few-rows", MakePNG(4, 6, 8, 0, rows), "damaged PNG image (" },
    { "zero-width", MakePNG(0, 2, 8, 0, rows), "damaged PNG image (" },
    { "huge", MakePNG(60000, 60000, 16, 6, rows), "more than its" },
  };
  for (const auto& d : damaged)
  {
    const std::string file = root + "/" + d.Name + ".png";
    Write(file, d.PNG);
    const std::string error = ErrorOf([&] { articulate::ReadPNGImage(file); });
    ARTICULATE_CHECK(failures, error.find(file + ": ") == 0 && error.find(d.Expected) != std::string::npos &&
        error.find('\n') == std::string::npos,
      d.Name << " refused in one line naming the file: '" << error << "'");
  }
  // The chunk check still comes first (a truncated file).
  Bytes truncated = kinds[0].PNG;
  truncated.resize(truncated.size() - 10);
  Write(root + "/truncated.png", truncated);
  ARTICULATE_CHECK(failures,
    ErrorOf([&] { articulate::ReadPNGImage(root + "/truncated.png"); }).find("truncated") != std::string::npos,
    "a truncated PNG");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
