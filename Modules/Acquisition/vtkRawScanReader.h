/**
 * @class   vtkRawScanReader
 * @brief   Imports the thesis scanner's raw frames: five arrays per 3D frame.
 *
 * Thesis 7.1: the scanner delivers per frame a texture (8 bits), a mask
 * (8 bits, 0 for valid, 1 otherwise) and the X, Y and Z coordinates (32-bit
 * floats), each Width x Height with row 0 at the top. One file per frame,
 * named by FilePattern with a printf number (`scan_%05d.raw`), frames counted
 * from FirstFrame until a file is missing; a later frame's file beside it (a
 * gap) is an error, since it would shift every frame after it against the
 * audio. Inside a file, after HeaderSize
 * bytes: PLANAR (default) - the five arrays one after another in the Order
 * given (default "texture,mask,x,y,z"); INTERLEAVED - one record per pixel
 * holding the five values in that order (14 bytes). Little-endian floats
 * unless BigEndian. A file of the wrong size, or one whose valid pixels have
 * coordinates that are not finite (NaN, infinity), is refused with its name.
 *
 * Output: scan frames (DESIGN.md section 3) as time steps at FrameRate:
 * `Texture` (unsigned char), `Valid` (mask 0 -> 1), `Coordinates` (0 where
 * invalid), upright (VTK row j is raw row Height - 1 - j).
 */
#ifndef vtkRawScanReader_h
#define vtkRawScanReader_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEACQUISITION_EXPORT vtkRawScanReader : public vtkImageAlgorithm
{
public:
  static vtkRawScanReader* New();
  vtkTypeMacro(vtkRawScanReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// printf pattern of the frame files, with one integer (e.g. `raw/scan_%05d.raw`).
  vtkSetStdStringFromCharMacro(FilePattern);
  vtkGetCharFromStdStringMacro(FilePattern);
  ///@}

  ///@{
  /// Number of the first frame file (default 0).
  vtkSetClampMacro(FirstFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(FirstFrame, int);
  ///@}

  ///@{
  /// Frame size in pixels (required).
  vtkSetVector2Macro(FrameSize, int);
  vtkGetVector2Macro(FrameSize, int);
  ///@}

  enum Layouts
  {
    PLANAR = 0,
    INTERLEAVED = 1
  };
  ///@{
  /// PLANAR (default) or INTERLEAVED (see above).
  vtkSetClampMacro(Layout, int, PLANAR, INTERLEAVED);
  vtkGetMacro(Layout, int);
  ///@}

  ///@{
  /// The arrays' order: the five names texture, mask, x, y, z, comma-separated.
  vtkSetStdStringFromCharMacro(Order);
  vtkGetCharFromStdStringMacro(Order);
  ///@}

  ///@{
  /// Bytes to skip at the start of each file (default 0).
  vtkSetClampMacro(HeaderSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(HeaderSize, int);
  ///@}

  ///@{
  /// Big-endian floats (default off: little-endian).
  vtkSetMacro(BigEndian, bool);
  vtkGetMacro(BigEndian, bool);
  vtkBooleanMacro(BigEndian, bool);
  ///@}

  ///@{
  /// Frames per second (default 40, the thesis's scanner).
  vtkSetClampMacro(FrameRate, double, 1e-3, 1e6);
  vtkGetMacro(FrameRate, double);
  ///@}

  /// Frame files found (after UpdateInformation).
  int GetNumberOfFrames() const { return static_cast<int>(this->Files.size()); }

  /// The file of frame i (0 <= i < GetNumberOfFrames()), after UpdateInformation.
  std::string GetFrameFileName(int i) const { return this->Files[static_cast<std::size_t>(i)]; }

  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkRawScanReader();
  ~vtkRawScanReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FilePattern;
  int FirstFrame = 0;
  int FrameSize[2] = { 0, 0 };
  int Layout = PLANAR;
  std::string Order = "texture,mask,x,y,z";
  int HeaderSize = 0;
  bool BigEndian = false;
  double FrameRate = 40.0;
  std::string ErrorMessage;
  std::vector<std::string> Files;
  std::vector<int> ArrayOrder; ///< position of texture, mask, x, y, z

private:
  vtkRawScanReader(const vtkRawScanReader&) = delete;
  void operator=(const vtkRawScanReader&) = delete;
};

#endif
