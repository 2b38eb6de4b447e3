/**
 * @class   vtkScanPointCloudWriter
 * @brief   Writes a scan frame as a PCL point cloud (`.pcd`, x y z intensity).
 *
 * For PCL users: the frame's `Coordinates` (mm) as x y z and its `Texture` as
 * intensity (grey value 0-255), PCL's `pcl::PointXYZI` layout, in the PCD
 * format version 0.7. Organized (default): WIDTH x HEIGHT = the camera image,
 * row 0 at the top as the camera sees it, NaN where `Valid` is 0 (PCL's
 * convention for a structured-light scan); otherwise only the valid pixels,
 * HEIGHT 1. DATA binary (default) or ascii. Written atomically.
 *
 * A scan sequence (an input with time steps, as vtkScanSequenceReader's)
 * goes to a folder with WriteSequence: one `frame_NNNNN.pcd` a time step,
 * NNNNN the step's index. The folder is written under a temporary name and
 * replaced as a whole once every frame is written; an existing folder that
 * the toolkit did not write is refused unless Force is on, and so, always,
 * is a folder that is or holds the vtkScanSequenceReader's own files.
 */
#ifndef vtkScanPointCloudWriter_h
#define vtkScanPointCloudWriter_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkWriter.h"

#include <string> // For std::string

class vtkImageData;

class ARTICULATEACQUISITION_EXPORT vtkScanPointCloudWriter : public vtkWriter
{
public:
  static vtkScanPointCloudWriter* New();
  vtkTypeMacro(vtkScanPointCloudWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The `.pcd` file to write.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Organized cloud, one point per pixel with NaN where invalid (default on).
  vtkSetMacro(Organized, bool);
  vtkGetMacro(Organized, bool);
  vtkBooleanMacro(Organized, bool);
  ///@}

  ///@{
  /// DATA binary (default on) or ascii.
  vtkSetMacro(Binary, bool);
  vtkGetMacro(Binary, bool);
  vtkBooleanMacro(Binary, bool);
  ///@}

  ///@{
  /// Replace an existing folder that the toolkit did not write (default off).
  vtkSetMacro(Force, bool);
  vtkGetMacro(Force, bool);
  vtkBooleanMacro(Force, bool);
  ///@}

  /// Every time step of the input to `folder` (see above); false with
  /// ErrorMessage. ProgressEvent per frame. After it, GetNumberOfWrittenFrames.
  bool WriteSequence(const std::string& folder);
  vtkGetMacro(NumberOfWrittenFrames, int);

  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkScanPointCloudWriter() = default;
  ~vtkScanPointCloudWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  bool Organized = true;
  bool Binary = true;
  bool Force = false;
  int NumberOfWrittenFrames = 0;
  std::string ErrorMessage;

private:
  vtkScanPointCloudWriter(const vtkScanPointCloudWriter&) = delete;
  void operator=(const vtkScanPointCloudWriter&) = delete;
};

#endif
