// vtkAravisCameraSource against Aravis's fake cameras, in process (Fake_1)
// and over the real GigE Vision protocol on loopback (arv-fake-gv-camera-0.8,
// started and stopped here by its process id): sizes, monotonic frame ids
// and timestamps, the fake camera's known pixels ((x + y + frame id) mod 255
// at unit gain and 10 ms exposure); a software trigger; a camera that never
// answers (the GigE fake camera frozen with SIGSTOP) is refused after the
// protocol's timeout; an unsupported pixel format and a wrong address are
// refused; the GigE camera killed while streaming is
// reported lost, and after a restart the source reconnects.
#include "ArticulateTestCheck.h"
#include "vtkAravisCameraSource.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <chrono>
#include <dirent.h>
#include <fstream>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace
{
// Grabs n frames; checks size, ids, timestamps and pixels. Returns failures.
int CheckFrames(vtkAravisCameraSource* source, int n, int width, int height, const char* what)
{
  int failures = 0;
  unsigned long long lastId = 0, lastTime = 0;
  int wrongPixels = 0;
  for (int f = 0; f < n; ++f)
  {
    if (!source->Grab())
    {
      ARTICULATE_CHECK(failures, false, what << ": frame " << f << ": " << source->GetErrorMessage());
      return failures;
    }
    vtkImageData* image = source->GetOutput();
    const int* d = image->GetDimensions();
    const auto id = static_cast<unsigned long long>(image->GetFieldData()->GetArray("FrameId")->GetTuple1(0));
    const auto time = static_cast<unsigned long long>(image->GetFieldData()->GetArray("Timestamp")->GetTuple1(0));
    ARTICULATE_CHECK(failures, d[0] == width && d[1] == height, what << ": " << d[0] << "x" << d[1]);
    ARTICULATE_CHECK(failures, f == 0 || (id > lastId && time > lastTime),
      what << ": frame " << f << " id " << id << " after " << lastId << ", time " << time << " after " << lastTime);
    vtkDataArray* pixels = image->GetPointData()->GetScalars();
    for (int j = 0; pixels && j < height; j += 7)
    {
      for (int i = 0; i < width; i += 5)
      {
        // Camera row y is VTK row height - 1 - y.
        const int y = height - 1 - j;
        const unsigned expected = static_cast<unsigned>((i + y + (id % 65536)) % 255);
        wrongPixels += static_cast<unsigned>(pixels->GetTuple1(static_cast<vtkIdType>(j) * width + i)) != expected;
      }
    }
    lastId = id;
    lastTime = time;
  }
  ARTICULATE_CHECK(failures, wrongPixels == 0, what << ": " << wrongPixels << " pixels are not the fake camera's ramp");
  return failures;
}

pid_t StartGigECamera()
{
  const pid_t pid = fork();
  if (pid == 0)
  {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execlp("arv-fake-gv-camera-0.8", "arv-fake-gv-camera-0.8", "-i", "127.0.0.1", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Until it answers on the GigE Vision control port (a busy machine starts
  // it slowly).
  for (int attempt = 0; attempt < 40; ++attempt)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    if (std::system("arv-tool-0.8 -a 127.0.0.1 control Width 2>/dev/null | grep -q 'Width ='") == 0)
    {
      break;
    }
  }
  return pid;
}

// SIGSTOP takes effect asynchronously: on a busy machine the camera's
// threads may still answer a request or two. Wait until every thread of it
// is stopped ('T' in /proc/PID/task/TID/stat).
void FreezeGigECamera(pid_t pid)
{
  kill(pid, SIGSTOP);
  const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
  for (int attempt = 0; attempt < 200; ++attempt)
  {
    bool stopped = true;
    if (DIR* dir = opendir(tasks.c_str()))
    {
      while (dirent* entry = readdir(dir))
      {
        if (entry->d_name[0] == '.')
        {
          continue;
        }
        std::ifstream stat(tasks + "/" + entry->d_name + "/stat");
        std::string line;
        std::getline(stat, line);
        const std::size_t close = line.rfind(')');
        stopped = stopped && close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'T';
      }
      closedir(dir);
    }
    if (stopped)
    {
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void StopGigECamera(pid_t pid)
{
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}
} // namespace

int TestAravisCamera(int, char*[])
{
  int failures = 0;
  vtkObject::GlobalWarningDisplayOff();
  {
    vtkNew<vtkAravisCameraSource> source;
    source->SetCameraId("Fake_1");
    source->SetRegion(0, 0, 320, 240);
    source->SetExposureTime(10000);
    source->SetFrameRate(100);
    ARTICULATE_CHECK(failures, source->Start(), source->GetErrorMessage());
    failures += CheckFrames(source, 20, 320, 240, "Fake_1");
    std::printf("Fake_1: %s; %llu completed, %llu failed, %llu dropped\n", source->GetDescription(),
      static_cast<unsigned long long>(source->GetNumberOfCompletedBuffers()),
      static_cast<unsigned long long>(source->GetNumberOfFailedBuffers()),
      static_cast<unsigned long long>(source->GetNumberOfDroppedBuffers()));
    ARTICULATE_CHECK(failures, source->GetNumberOfCompletedBuffers() >= 20 && source->GetNumberOfFailedBuffers() == 0,
      "buffers counted");
    source->Stop();
  }
  {
    // Triggered by software: frames keep coming (the fake camera also
    // triggers itself at its trigger frequency), and the trigger is accepted.
    vtkNew<vtkAravisCameraSource> source;
    source->SetTriggerSource("Software");
    ARTICULATE_CHECK(failures, source->Start() && source->SoftwareTrigger() && source->Grab(),
      "software trigger: " << source->GetErrorMessage());
    source->Stop();
  }
  {
    vtkNew<vtkAravisCameraSource> source;
    source->SetPixelFormat("RGB8");
    ARTICULATE_CHECK(failures, !source->Start() && std::string(source->GetErrorMessage()).find("pixel format 'RGB8' is not supported") != std::string::npos,
      source->GetErrorMessage());
    // A region the camera cannot hold is refused with the camera's limits
    // (the fake camera took 100000x100000 once, and the frames overran).
    source->SetPixelFormat("Mono8");
    source->SetRegion(0, 0, 100000, 100000);
    ARTICULATE_CHECK(failures, !source->Start() && std::string(source->GetErrorMessage()).find("does not fit the camera (width") != std::string::npos,
      source->GetErrorMessage());
    source->SetRegion(100000, 0, 320, 240);
    ARTICULATE_CHECK(failures, !source->Start() && std::string(source->GetErrorMessage()).find("does not fit the camera") != std::string::npos,
      "a region past the sensor's edge: " << source->GetErrorMessage());
    source->Stop();
    source->SetRegion(0, 0, 0, 0);
    source->SetPixelFormat("Mono16");
    source->SetCameraId("10.9.9.9");
    ARTICULATE_CHECK(failures, !source->Start() && std::string(source->GetErrorMessage()).find("10.9.9.9: cannot open the camera") != std::string::npos,
      source->GetErrorMessage());
  }

  // The real protocol on loopback (no other camera may answer there).
  if (std::system("arv-tool-0.8 -a 127.0.0.1 control Width 2>/dev/null | grep -q 'Width ='") == 0)
  {
    std::printf("a GigE camera already answers on 127.0.0.1 (a fake camera left running?)\n");
    return EXIT_FAILURE;
  }
  const pid_t camera = StartGigECamera();
  {
    // Frozen (SIGSTOP): a camera that never answers.
    FreezeGigECamera(camera);
    vtkNew<vtkAravisCameraSource> frozen;
    frozen->SetCameraId("127.0.0.1");
    const auto t0 = std::chrono::steady_clock::now();
    const bool opened = frozen->Start();
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("a camera that never answers: %s (after %.1f s)\n", frozen->GetErrorMessage(), waited);
    ARTICULATE_CHECK(failures, !opened && std::string(frozen->GetErrorMessage()).find("127.0.0.1: cannot open the camera") != std::string::npos && waited < 30,
      frozen->GetErrorMessage());
    kill(camera, SIGCONT);
  }
  {
    vtkNew<vtkAravisCameraSource> source;
    source->SetCameraId("127.0.0.1");
    source->SetRegion(0, 0, 256, 128);
    source->SetExposureTime(10000);
    source->SetFrameRate(50);
    source->SetTimeout(1.0);
    ARTICULATE_CHECK(failures, source->Start(), source->GetErrorMessage());
    failures += CheckFrames(source, 15, 256, 128, "GigE 127.0.0.1");
    // Killed while streaming: lost, reported.
    StopGigECamera(camera);
    bool lost = false;
    for (int f = 0; f < 200 && !lost; ++f)
    {
      lost = !source->Grab();
    }
    std::printf("after the kill: %s\n", source->GetErrorMessage());
    ARTICULATE_CHECK(failures, lost && source->GetLost() && std::string(source->GetErrorMessage()).find("camera lost") != std::string::npos,
      source->GetErrorMessage());
    // Restarted: the source opens it again.
    const pid_t again = StartGigECamera();
    ARTICULATE_CHECK(failures, source->Start(), "reconnect: " << source->GetErrorMessage());
    failures += CheckFrames(source, 5, 256, 128, "GigE after the restart");
    source->Stop();
    StopGigECamera(again);
  }
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
