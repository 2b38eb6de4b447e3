/**
 * @file AravisCamera.h
 * @brief A GigE Vision (or Aravis fake) camera streaming into a bounded ring of frames.
 *
 * Plain C++ kernel of the Camera module; Aravis stays behind it. A camera is
 * opened by id (`Fake_1` for Aravis's in-process fake camera, a device name
 * like `Aravis-Fake-GV01`, or an IP address), configured through GenICam
 * features (pixel format Mono8 or Mono16, region, exposure, frame rate,
 * trigger), and streamed by a worker thread: completed buffers are copied
 * into a ring of RingSize frames (the oldest is dropped, and counted, when
 * the reader falls behind) and given back to the stream at once. Each frame
 * carries the camera's frame id (GigE Vision's 16-bit ids unwrapped into a
 * monotonic 64-bit count), the camera's timestamp and the host's. Errors are
 * std::runtime_error with the camera named; a camera that stops answering
 * (GigE Vision control lost, or the stream silent for longer than the
 * timeout) makes Next() throw "lost".
 */
#ifndef AravisCamera_h
#define AravisCamera_h

#include "ArticulateCameraModule.h" // For export macro

#include <cstdint> // For uint64_t
#include <memory>  // For std::unique_ptr
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATECAMERA_EXPORT CameraSettings
{
  std::string Id = "Fake_1";
  std::string PixelFormat = "Mono8"; ///< Mono8 or Mono16
  int Region[4] = { 0, 0, 0, 0 };    ///< x, y, width, height; width 0: the camera's
  double ExposureTime = 0.0;         ///< microseconds; 0: the camera's
  double FrameRate = 0.0;            ///< frames per second; 0: the camera's
  std::string Trigger;               ///< empty: free running; else a trigger source ("Software", "Line1")
  int Buffers = 16;                  ///< stream buffers handed to Aravis
  int RingSize = 256;                ///< frames held for the reader
  double Timeout = 2.0;              ///< seconds without a frame after which the camera is lost
};

struct ARTICULATECAMERA_EXPORT CameraFrame
{
  int Width = 0, Height = 0, Bits = 8;
  std::vector<std::uint8_t> Pixels; ///< row 0 at the top, 1 or 2 bytes a pixel (little-endian)
  std::uint64_t FrameId = 0;        ///< the camera's, unwrapped
  std::uint64_t Timestamp = 0;      ///< the camera's, ns
  std::uint64_t SystemTimestamp = 0; ///< the host's at arrival, ns
};

struct ARTICULATECAMERA_EXPORT CameraStatistics
{
  std::uint64_t Completed = 0, Failed = 0, MissingPackets = 0, Dropped = 0;
};

class ARTICULATECAMERA_EXPORT AravisCamera
{
public:
  /// Opens and configures the camera; throws with the reason.
  explicit AravisCamera(const CameraSettings& settings);
  ~AravisCamera();
  AravisCamera(const AravisCamera&) = delete;
  AravisCamera& operator=(const AravisCamera&) = delete;

  void Start();
  void Stop();
  /// The next frame; false after `timeout` seconds without one (the camera
  /// is not lost before Settings.Timeout); throws once the camera is lost.
  bool Next(CameraFrame& frame, double timeout);
  /// Fires the software trigger (with Trigger "Software").
  void SoftwareTrigger();
  CameraStatistics GetStatistics() const;
  /// "vendor model (id)", the region and the pixel format in use.
  std::string Describe() const;
  int GetWidth() const;
  int GetHeight() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
} // namespace articulate

#endif
