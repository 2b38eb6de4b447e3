/**
 * @file ScanFrameArrays.h
 * @brief A scan frame's arrays as plain vectors for the Preprocessing kernels, and back.
 *
 * The filters of the module copy the input frame, take `Coordinates` apart
 * into x, y, z images, `Valid` and `Texture`, run a kernel (HoleFilling.h,
 * MouthInterior.h, StripeSmoothing.h), and put the results back into the
 * copy. Errors
 * (a frame without these arrays) are std::runtime_error.
 */
#ifndef ScanFrameArrays_h
#define ScanFrameArrays_h

#include "ArticulatePreprocessingModule.h" // For export macro

#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

class vtkImageData;

namespace articulate
{
struct ARTICULATEPREPROCESSING_EXPORT ScanFrameArrays
{
  int Width = 0, Height = 0;
  std::vector<float> X, Y, Z, Texture;
  std::vector<std::uint8_t> Valid;

  /// Reads Coordinates, Valid and Texture (Texture optional: zeros).
  void Read(vtkImageData* frame);
  /// Writes Coordinates and Valid back (the arrays are replaced by copies).
  void Write(vtkImageData* frame) const;
  /// x, y, z as the kernels' channels.
  std::vector<std::vector<float>*> Channels() { return { &this->X, &this->Y, &this->Z }; }
};

/// The frame's one-value-per-pixel array `name` (the first component) as
/// floats: float and unsigned char arrays copied, any other type through the
/// generic API; empty where the frame has no such array. Throws where it has
/// not one value per pixel.
ARTICULATEPREPROCESSING_EXPORT std::vector<float> ReadScalarArray(vtkImageData* frame, const char* name);

/// Adds (or replaces) an unsigned char array of the frame's size.
ARTICULATEPREPROCESSING_EXPORT void SetMaskArray(vtkImageData* frame, const char* name, const std::vector<std::uint8_t>& mask);
} // namespace articulate

#endif
