/**
 * @file FrameWriter.h
 * @brief A background writer that keeps up with a 200 Hz camera.
 *
 * Plain C++ kernel of the Camera module: frames handed to Write() are put
 * in a bounded queue and written by worker threads as PNG without
 * compression (8 or 16 bits, row 0 at the top), each to a temporary name
 * renamed when complete, so that a frame on disk is always whole. Write()
 * waits when the queue is full (the camera's ring absorbs the wait, and
 * counts what it must drop). Finish() waits for every frame and reports the
 * first failure.
 */
#ifndef FrameWriter_h
#define FrameWriter_h

#include "AravisCamera.h"        // For CameraFrame
#include "ArticulateCameraModule.h" // For export macro

#include <memory> // For std::unique_ptr
#include <string> // For std::string

namespace articulate
{
class ARTICULATECAMERA_EXPORT FrameWriter
{
public:
  explicit FrameWriter(int threads = 2, int queueSize = 512);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Queues a frame for `fileName` (.png); throws once a write has failed.
  void Write(const std::string& fileName, CameraFrame frame);
  /// Waits for every queued frame; throws the first failure.
  void Finish();
  /// Frames completely on disk.
  long GetNumberOfWrittenFrames() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
} // namespace articulate

#endif
