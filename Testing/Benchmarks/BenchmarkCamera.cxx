// Camera benchmark: does the background writer keep up with the camera?
//  - the writer alone: 640x480 Mono8 frames offered at 300 frames/s by a
//    producer thread into a ring of 256 (the camera's), drained into
//    FrameWriter (2 threads, PNG without compression) - frames dropped, rate;
//  - the whole path: Aravis's in-process fake camera at 640x480, 250
//    frames/s, through AravisCamera's ring into FrameWriter.
// The goal: sustained >= 250 frames/s to disk with no dropped frame.
//
//   ArticulateCameraBenchmark WORK_DIR [FRAMES]
#include "AravisCamera.h"
#include "ArticulateAtomicFile.h"
#include "FrameWriter.h"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

using namespace articulate;
using Clock = std::chrono::steady_clock;

int main(int argc, char* argv[])
{
  const std::string work = (argc > 1 ? std::string(argv[1]) : std::string("/tmp")) + "/camera-benchmark";
  const int frames = argc > 2 ? std::atoi(argv[2]) : 2000;
  RemoveDirectory(work);
  MakeDirectories(work + "/a");
  MakeDirectories(work + "/b");
  std::printf("Camera: the background writer against 640x480 Mono8 frames, %d frames\n", frames);

  // (a) The writer alone, frames offered at 300/s.
  {
    std::mutex mutex;
    std::condition_variable ready;
    std::deque<CameraFrame> ring;
    long dropped = 0;
    bool done = false;
    std::thread producer([&] {
      const auto t0 = Clock::now();
      for (int i = 0; i < frames; ++i)
      {
        std::this_thread::sleep_until(t0 + std::chrono::microseconds(static_cast<long>(i * 1e6 / 300.0)));
        CameraFrame f;
        f.Width = 640;
        f.Height = 480;
        f.FrameId = static_cast<std::uint64_t>(i);
        f.Pixels.assign(640 * 480, static_cast<std::uint8_t>(i));
        for (std::size_t k = 0; k < f.Pixels.size(); k += 97)
        {
          f.Pixels[k] = static_cast<std::uint8_t>(k * 31 + i); // not all one value
        }
        std::lock_guard<std::mutex> lock(mutex);
        if (ring.size() >= 256)
        {
          ring.pop_front();
          ++dropped;
        }
        ring.push_back(std::move(f));
        ready.notify_one();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      ready.notify_one();
    });
    FrameWriter writer;
    const auto t0 = Clock::now();
    long written = 0;
    for (;;)
    {
      CameraFrame f;
      {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait(lock, [&] { return done || !ring.empty(); });
        if (ring.empty())
        {
          break;
        }
        f = std::move(ring.front());
        ring.pop_front();
      }
      char name[64];
      std::snprintf(name, sizeof(name), "/a/image_%05ld.png", written++);
      writer.Write(work + name, std::move(f));
    }
    writer.Finish();
    producer.join();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("  writer alone, offered at 300 frames/s: %ld written, %ld dropped, %.1f frames/s over %.2f s "
                "(goal >= 250, none dropped)\n", writer.GetNumberOfWrittenFrames(), dropped, written / seconds, seconds);
  }

  // (b) The fake camera through the whole path.
  try
  {
    CameraSettings s;
    s.Id = "Fake_1";
    s.Region[2] = 640;
    s.Region[3] = 480;
    s.FrameRate = 250;
    AravisCamera camera(s);
    FrameWriter writer;
    camera.Start();
    const auto t0 = Clock::now();
    int got = 0;
    for (; got < frames / 2; ++got)
    {
      CameraFrame f;
      if (!camera.Next(f, 2.0))
      {
        break;
      }
      char name[64];
      std::snprintf(name, sizeof(name), "/b/image_%05d.png", got);
      writer.Write(work + name, std::move(f));
    }
    camera.Stop();
    writer.Finish();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto stats = camera.GetStatistics();
    std::printf("  Fake_1 at 250 frames/s: %d frames to disk at %.1f frames/s; camera buffers %llu completed, %llu "
                "failed, %llu dropped\n", got, got / seconds, static_cast<unsigned long long>(stats.Completed),
      static_cast<unsigned long long>(stats.Failed), static_cast<unsigned long long>(stats.Dropped));
  }
  catch (const std::exception& e)
  {
    std::printf("  Fake_1: %s\n", e.what());
  }
  RemoveDirectory(work);
  return 0;
}
