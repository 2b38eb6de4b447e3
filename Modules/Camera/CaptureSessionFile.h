/**
 * @file CaptureSessionFile.h
 * @brief A recording's session file (`capture.json`, format `articulate-capture`): its reader and writer.
 *
 * What vtkCaptureRecorder writes beside the camera images of a sequence:
 * the camera, the frame rate, whether the recording completed or where and
 * why it stopped, the start and end beeps (thesis 7.1: host seconds since the
 * epoch, and whether they were played), the stream's buffer counts, and per
 * image its file, its pattern in `patterns.json` (-1: none), the camera's
 * frame id (GigE Vision's 16-bit ids unwrapped) and the camera's and host's
 * times. Written through ArticulateJSON.h, so every string is escaped.
 */
#ifndef CaptureSessionFile_h
#define CaptureSessionFile_h

#include "ArticulateCameraModule.h" // For export macro

#include <cstdint> // For std::uint64_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
struct ARTICULATECAMERA_EXPORT CaptureSession
{
  struct Image
  {
    int Index = 0;
    std::string File;  ///< relative to the sequence folder, e.g. patterns/image_00000.png
    int Pattern = -1;  ///< its index in patterns.json; -1: none
    std::uint64_t FrameId = 0;
    std::uint64_t TimestampNs = 0; ///< the camera's
    std::uint64_t SystemNs = 0;    ///< the host's
  };
  std::string Camera;
  double FrameRate = 0.0;
  bool Complete = true;  ///< false: stopped at FramesRecorded, for Reason
  std::string Reason;
  int FramesRequested = 0;
  int FramesRecorded = 0;
  double StartBeep = 0.0, EndBeep = 0.0; ///< host seconds since the epoch
  bool BeepsPlayed = false;
  std::uint64_t Completed = 0, Failed = 0, MissingPackets = 0, Dropped = 0; ///< stream buffers
  std::vector<Image> Images;
};

/// Writes the session atomically; throws std::runtime_error on failure.
ARTICULATECAMERA_EXPORT void WriteCaptureSession(const CaptureSession& session, const std::string& fileName);
/// Reads a session file; throws std::runtime_error "FILE: reason".
ARTICULATECAMERA_EXPORT CaptureSession ReadCaptureSession(const std::string& fileName);
} // namespace articulate

#endif
