/**
 * @file ArticulateImageFiles.h
 * @brief Checks of image files before a VTK reader sees them.
 *
 * VTK 9.1's vtkPNGReader crashes on a truncated or damaged PNG (libpng's
 * error handler returns into a reader that has no jump buffer), so the
 * toolkit walks a PNG's chunks first: the signature, every chunk's length and
 * CRC, an IHDR first and an IEND last. A file that passes holds every byte
 * its chunks announce. Not wrapped: a plain C++ helper of Core.
 */
#ifndef ArticulateImageFiles_h
#define ArticulateImageFiles_h

#include "ArticulateCoreModule.h" // For export macro

#include <string> // For std::string

namespace articulate
{
/// True when `file` starts with the PNG signature.
ARTICULATECORE_EXPORT bool HasPNGSignature(const std::string& file);

/// Throws std::runtime_error "FILE: reason" unless the PNG file is whole:
/// signature, IHDR first, every chunk complete with a correct CRC, IEND last.
ARTICULATECORE_EXPORT void CheckPNGFile(const std::string& file);
} // namespace articulate

#endif
