/**
 * @file ImageFile.h
 * @brief Any 2D image file the toolkit is given (camera images, maps for `flow`), read the one way.
 *
 * PNG goes through Core's checked reader (ReadPNGImage: a truncated or
 * corrupt file is an error, never a crash, which vtkPNGReader cannot
 * promise); BMP, JPEG, TIFF and PNM (8 or 16 bits) through VTK's readers
 * (vtkImageReader2Factory). Rows come out as VTK stores them, row 0 at the
 * bottom, for every format: VTK 9.1's TIFF reader hands a standard top-left
 * TIFF over top row first (checked with files of Pillow and of
 * vtkTIFFWriter), and its rows are put the other way here. Components are as
 * the file has them (grey, grey + alpha, RGB, RGBA).
 */
#ifndef ImageFile_h
#define ImageFile_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkSmartPointer.h"             // For vtkSmartPointer

#include <string> // For std::string

class vtkImageData;

namespace articulate
{
/// Reads the image; std::runtime_error "FILE: reason" (no such file, not an
/// image VTK can read, damaged).
ARTICULATEACQUISITION_EXPORT vtkSmartPointer<vtkImageData> ReadImageFile(const std::string& file);
}

#endif
