/**
 * @file ArticulateImageFiles.h
 * @brief Checks of image files before a VTK reader sees them.
 *
 * VTK 9.1's vtkPNGReader crashes on a truncated or damaged PNG (libpng's
 * error handler returns into a reader that has no jump buffer), so the
 * toolkit walks a PNG's chunks first: the signature, every chunk's length and
 * CRC, an IHDR first and an IEND last. A file that passes holds every byte
 * its chunks announce. Whole chunks can still hold a damaged image (a bad
 * header, broken compressed data, too few rows), which crashes vtkPNGReader
 * just the same, so the toolkit reads PNGs with ReadPNGImage, which catches
 * libpng's errors. Not wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateImageFiles_h
#define ArticulateImageFiles_h

#include "ArticulateCoreModule.h" // For export macro

#include "vtkSmartPointer.h" // For the image returned

#include <cstddef> // For std::size_t
#include <cstdint> // For std::uint32_t
#include <string>  // For std::string

class vtkImageData;

namespace articulate
{
/// The CRC-32 of PNG chunks (ISO 3309, PNG specification section 5.5).
ARTICULATECORE_EXPORT std::uint32_t PNGCRC32(const unsigned char* bytes, std::size_t count);

/// True when `file` starts with the PNG signature.
ARTICULATECORE_EXPORT bool HasPNGSignature(const std::string& file);

/// Throws std::runtime_error "FILE: reason" unless the PNG file is whole:
/// signature, IHDR first, every chunk complete with a correct CRC, IEND last.
ARTICULATECORE_EXPORT void CheckPNGFile(const std::string& file);

/**
 * Reads a PNG image as vtkPNGReader does (same layout: VTK row 0 at the
 * bottom, unsigned char or unsigned short scalars named "PNGImage", one
 * component per channel: grey, grey+alpha, RGB or RGBA; palettes, low bit
 * depths and tRNS expanded), but every libpng error becomes a
 * std::runtime_error "FILE: reason" instead of a crash. CheckPNGFile runs
 * first; an image whose header announces more pixels than its compressed
 * data can hold is refused before memory is taken for it.
 */
ARTICULATECORE_EXPORT vtkSmartPointer<vtkImageData> ReadPNGImage(const std::string& file);

/// Writes an image (unsigned char or short, 1-4 components) as a PNG
/// through vtkPNGWriter; the file appears whole or not at all
/// (ArticulateAtomicFile.h). Throws std::runtime_error "FILE: cannot write
/// (disk full?)".
ARTICULATECORE_EXPORT void WritePNGImage(vtkImageData* image, const std::string& file);
} // namespace articulate

#endif
