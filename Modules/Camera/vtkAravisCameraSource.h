/**
 * @class   vtkAravisCameraSource
 * @brief   Frames of a GigE Vision camera (Aravis 0.8) as vtkImageData.
 *
 * Opens the camera CameraId (`Fake_1`: Aravis's in-process fake camera; a
 * device name; an IP address) on Start(), configures pixel format (Mono8,
 * Mono16), region, exposure, frame rate and trigger through GenICam, and
 * streams on a worker thread into a bounded ring (AravisCamera.h). Each
 * update outputs the next frame: unsigned char or unsigned short scalars
 * `Pixels`, stored upright (VTK row j is camera row height - 1 - j), with
 * field data `FrameId`, `Timestamp` (camera, ns) and `SystemTimestamp`
 * (host, ns). An update without a frame within Timeout seconds fails with
 * ErrorMessage; a camera that stops answering is reported as lost (IsLost),
 * and Start() after that opens it again (reconnect). The counts of
 * completed, failed, missing-packet and dropped buffers are kept.
 */
#ifndef vtkAravisCameraSource_h
#define vtkAravisCameraSource_h

#include "ArticulateCameraModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

namespace articulate
{
class AravisCamera;
struct CameraFrame;
}

class ARTICULATECAMERA_EXPORT vtkAravisCameraSource : public vtkImageAlgorithm
{
public:
  static vtkAravisCameraSource* New();
  vtkTypeMacro(vtkAravisCameraSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The camera: `Fake_1` (default), a device name or an IP address.
  vtkSetStdStringFromCharMacro(CameraId);
  vtkGetCharFromStdStringMacro(CameraId);
  ///@}

  ///@{
  /// Mono8 (default) or Mono16.
  vtkSetStdStringFromCharMacro(PixelFormat);
  vtkGetCharFromStdStringMacro(PixelFormat);
  ///@}

  ///@{
  /// x, y, width, height of the sensor region; width 0 (default): the camera's.
  vtkSetVector4Macro(Region, int);
  vtkGetVector4Macro(Region, int);
  ///@}

  ///@{
  /// Exposure in microseconds and frames per second; 0 (default): the camera's.
  vtkSetClampMacro(ExposureTime, double, 0.0, 1e9);
  vtkGetMacro(ExposureTime, double);
  vtkSetClampMacro(FrameRate, double, 0.0, 1e6);
  vtkGetMacro(FrameRate, double);
  ///@}

  ///@{
  /// Trigger source ("Software", "Line1"); empty (default): free running.
  vtkSetStdStringFromCharMacro(TriggerSource);
  vtkGetCharFromStdStringMacro(TriggerSource);
  ///@}

  ///@{
  /// Seconds to wait for a frame (default 2): longer, and the camera is lost.
  vtkSetClampMacro(Timeout, double, 0.01, 3600.0);
  vtkGetMacro(Timeout, double);
  ///@}

  ///@{
  /// Frames held between the camera and the reader (default 256).
  vtkSetClampMacro(RingSize, int, 1, 100000);
  vtkGetMacro(RingSize, int);
  ///@}

  /// Opens (or, after a loss, reopens) the camera and starts streaming; false with ErrorMessage.
  bool Start();
  /// Stops streaming (the camera stays open).
  void Stop();
  bool IsStreaming() const;
  /// True once the camera stopped answering (until the next Start()).
  vtkGetMacro(Lost, bool);
  /// Fires the software trigger.
  bool SoftwareTrigger();
  /// The next frame into the output (Modified + Update); false with ErrorMessage.
  bool Grab();

  ///@{
  /// The frame size in use once open (0 before).
  int GetFrameWidth() const;
  int GetFrameHeight() const;
  ///@}

#ifndef __VTK_WRAP__
  /// The last frame grabbed as the camera sent it (row 0 on top, the bytes
  /// the sensor gave): what a recorder writes without converting it back
  /// from the upright output. Null before the first frame.
  const articulate::CameraFrame* GetLastFrame() const { return this->LastFrame.get(); }
  /// The last frame handed over (moved out; GetLastFrame is null after it):
  /// a recorder at 200 Hz should not copy every image.
  std::unique_ptr<articulate::CameraFrame> TakeLastFrame();
#endif

  /// "vendor model (id), WxH format" once open.
  vtkGetCharFromStdStringMacro(Description);

  ///@{
  /// Buffers counted since Start(): completed, failed, with missing packets,
  /// and dropped because the reader fell behind.
  vtkTypeUInt64 GetNumberOfCompletedBuffers() const;
  vtkTypeUInt64 GetNumberOfFailedBuffers() const;
  vtkTypeUInt64 GetNumberOfMissingPacketBuffers() const;
  vtkTypeUInt64 GetNumberOfDroppedBuffers() const;
  ///@}

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkAravisCameraSource();
  ~vtkAravisCameraSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string CameraId = "Fake_1";
  std::string PixelFormat = "Mono8";
  int Region[4] = { 0, 0, 0, 0 };
  double ExposureTime = 0.0;
  double FrameRate = 0.0;
  std::string TriggerSource;
  double Timeout = 2.0;
  int RingSize = 256;
  bool Lost = false;
  std::string Description;
  std::string ErrorMessage;
  std::unique_ptr<articulate::AravisCamera> Camera;
  std::unique_ptr<articulate::CameraFrame> LastFrame;

private:
  vtkAravisCameraSource(const vtkAravisCameraSource&) = delete;
  void operator=(const vtkAravisCameraSource&) = delete;
};

#endif
