#include "ArticulateImageFiles.h"

#include <algorithm>
#include <array>
#include <cstdint>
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
std::uint32_t CRC32(const unsigned char* bytes, std::size_t count)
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
} // namespace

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
    if (CRC32(&bytes[at + 4], length + 4) != BigEndian32(&bytes[at + 8 + length]))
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
} // namespace articulate
