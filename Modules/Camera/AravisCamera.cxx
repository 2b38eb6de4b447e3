#include "AravisCamera.h"

#include <algorithm>
#include <arv.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace articulate
{
struct AravisCamera::Internals
{
  CameraSettings Settings;
  ArvCamera* Camera = nullptr;
  ArvStream* Stream = nullptr;
  std::string Name;
  int Width = 0, Height = 0, Bits = 8;
  std::thread Worker;
  std::atomic<bool> Running{ false };
  std::atomic<bool> ControlLost{ false };
  mutable std::mutex Mutex;
  std::condition_variable Ready;
  std::deque<CameraFrame> Ring;
  CameraStatistics Statistics;
  std::uint64_t LastRawId = 0, IdOffset = 0;
  bool HaveId = false;
  std::chrono::steady_clock::time_point LastFrame;
  std::string LostReason;
  gulong Handler = 0;

  [[noreturn]] void Fail(const std::string& what, GError* error)
  {
    std::string message = this->Settings.Id + ": " + what;
    if (error)
    {
      message += ": " + std::string(error->message);
      g_error_free(error);
    }
    throw std::runtime_error(message);
  }

  static void OnControlLost(ArvDevice*, gpointer data)
  {
    static_cast<Internals*>(data)->ControlLost = true;
  }

  void Run()
  {
    while (this->Running)
    {
      ArvBuffer* buffer = arv_stream_timeout_pop_buffer(this->Stream, 100000); // 0.1 s
      if (!buffer)
      {
        continue;
      }
      const ArvBufferStatus status = arv_buffer_get_status(buffer);
      if (status == ARV_BUFFER_STATUS_SUCCESS)
      {
        CameraFrame frame;
        frame.Width = arv_buffer_get_image_width(buffer);
        frame.Height = arv_buffer_get_image_height(buffer);
        frame.Bits = this->Bits;
        std::size_t size = 0;
        const auto* data = static_cast<const std::uint8_t*>(arv_buffer_get_data(buffer, &size));
        frame.Pixels.assign(data, data + size);
        const std::uint64_t raw = arv_buffer_get_frame_id(buffer);
        // GigE Vision's ids are 16 bits (1 to 65535): unwrap them.
        if (this->HaveId && raw < this->LastRawId && this->LastRawId - raw > 32768)
        {
          this->IdOffset += 65536;
        }
        this->LastRawId = raw;
        this->HaveId = true;
        frame.FrameId = this->IdOffset + raw;
        frame.Timestamp = arv_buffer_get_timestamp(buffer);
        frame.SystemTimestamp = arv_buffer_get_system_timestamp(buffer);
        std::lock_guard<std::mutex> lock(this->Mutex);
        ++this->Statistics.Completed;
        this->LastFrame = std::chrono::steady_clock::now();
        if (static_cast<int>(this->Ring.size()) >= this->Settings.RingSize)
        {
          this->Ring.pop_front();
          ++this->Statistics.Dropped;
        }
        this->Ring.push_back(std::move(frame));
        this->Ready.notify_one();
      }
      else
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        ++this->Statistics.Failed;
        this->Statistics.MissingPackets += status == ARV_BUFFER_STATUS_MISSING_PACKETS;
      }
      arv_stream_push_buffer(this->Stream, buffer);
    }
  }
};

AravisCamera::AravisCamera(const CameraSettings& s)
  : Impl(new Internals)
{
  auto& m = *this->Impl;
  m.Settings = s;
  if (s.PixelFormat != "Mono8" && s.PixelFormat != "Mono16")
  {
    throw std::runtime_error(s.Id + ": pixel format '" + s.PixelFormat +
      "' is not supported (the scanner's camera is greyscale: Mono8 or Mono16)");
  }
  if (s.Id.rfind("Fake", 0) == 0)
  {
    arv_enable_interface("Fake");
  }
  GError* error = nullptr;
  m.Camera = arv_camera_new(s.Id.c_str(), &error);
  if (!m.Camera)
  {
    m.Fail("cannot open the camera (wrong id or address, or no camera answering there)", error);
  }
  auto check = [&m](const std::string& what, GError* e) {
    if (e)
    {
      m.Fail(what, e);
    }
  };
  // The pixel format must be one the camera offers.
  guint n = 0;
  const char** formats = arv_camera_dup_available_pixel_formats_as_strings(m.Camera, &n, &error);
  check("cannot list the pixel formats", error);
  bool offered = false;
  std::string list;
  for (guint i = 0; i < n; ++i)
  {
    offered = offered || s.PixelFormat == formats[i];
    list += (i ? ", " : "") + std::string(formats[i]);
  }
  g_free(formats);
  if (!offered)
  {
    throw std::runtime_error(s.Id + ": the camera does not offer pixel format " + s.PixelFormat + " (it has " + list + ")");
  }
  arv_camera_set_pixel_format_from_string(m.Camera, s.PixelFormat.c_str(), &error);
  check("cannot set pixel format " + s.PixelFormat, error);
  m.Bits = s.PixelFormat == "Mono16" ? 16 : 8;
  if (s.Region[2] > 0 && s.Region[3] > 0)
  {
    // Checked against the camera's own bounds first: a region the camera
    // cannot hold is refused with its limits, never passed on (a fake camera
    // accepts 100000x100000 and the frames then overrun their buffers).
    gint minimum = 0, maximum = 0;
    arv_camera_get_width_bounds(m.Camera, &minimum, &maximum, &error);
    check("cannot read the camera's width limits", error);
    gint minimumHeight = 0, maximumHeight = 0;
    arv_camera_get_height_bounds(m.Camera, &minimumHeight, &maximumHeight, &error);
    check("cannot read the camera's height limits", error);
    gint sensorWidth = 0, sensorHeight = 0;
    arv_camera_get_sensor_size(m.Camera, &sensorWidth, &sensorHeight, &error);
    g_clear_error(&error); // not every camera tells its sensor size
    if (sensorWidth > 0 && sensorHeight > 0)
    {
      maximum = std::min(maximum, sensorWidth);
      maximumHeight = std::min(maximumHeight, sensorHeight);
    }
    if (s.Region[2] < minimum || s.Region[2] > maximum || s.Region[3] < minimumHeight ||
      s.Region[3] > maximumHeight || s.Region[0] < 0 || s.Region[1] < 0 ||
      (sensorWidth > 0 && s.Region[0] + s.Region[2] > sensorWidth) ||
      (sensorHeight > 0 && s.Region[1] + s.Region[3] > sensorHeight))
    {
      throw std::runtime_error(s.Id + ": the region " + std::to_string(s.Region[2]) + "x" +
        std::to_string(s.Region[3]) + " at " + std::to_string(s.Region[0]) + "," + std::to_string(s.Region[1]) +
        " does not fit the camera (width " + std::to_string(minimum) + " to " + std::to_string(maximum) +
        ", height " + std::to_string(minimumHeight) + " to " + std::to_string(maximumHeight) + ")");
    }
    arv_camera_set_region(m.Camera, s.Region[0], s.Region[1], s.Region[2], s.Region[3], &error);
    check("cannot set the region " + std::to_string(s.Region[2]) + "x" + std::to_string(s.Region[3]), error);
  }
  if (s.ExposureTime > 0)
  {
    arv_camera_set_exposure_time(m.Camera, s.ExposureTime, &error);
    check("cannot set the exposure time", error);
  }
  if (s.FrameRate > 0)
  {
    arv_camera_set_frame_rate(m.Camera, s.FrameRate, &error);
    check("cannot set the frame rate", error);
  }
  if (s.Trigger.empty())
  {
    arv_camera_clear_triggers(m.Camera, &error);
    g_clear_error(&error); // cameras without triggers have nothing to clear
  }
  else
  {
    arv_camera_set_trigger(m.Camera, s.Trigger.c_str(), &error);
    check("cannot set trigger source " + s.Trigger, error);
  }
  gint x, y;
  arv_camera_get_region(m.Camera, &x, &y, &m.Width, &m.Height, &error);
  check("cannot read the region", error);
  const char* vendor = arv_camera_get_vendor_name(m.Camera, nullptr);
  const char* model = arv_camera_get_model_name(m.Camera, nullptr);
  m.Name = std::string(vendor ? vendor : "?") + " " + (model ? model : "?") + " (" + s.Id + ")";
  m.Handler = g_signal_connect(arv_camera_get_device(m.Camera), "control-lost",
    G_CALLBACK(&Internals::OnControlLost), &m);
}

AravisCamera::~AravisCamera()
{
  this->Stop();
  auto& m = *this->Impl;
  if (m.Camera)
  {
    if (m.Handler)
    {
      g_signal_handler_disconnect(arv_camera_get_device(m.Camera), m.Handler);
    }
    g_object_unref(m.Camera);
  }
}

void AravisCamera::Start()
{
  auto& m = *this->Impl;
  if (m.Running)
  {
    return;
  }
  GError* error = nullptr;
  m.Stream = arv_camera_create_stream(m.Camera, nullptr, nullptr, &error);
  if (!m.Stream)
  {
    m.Fail("cannot open the stream", error);
  }
  const guint payload = arv_camera_get_payload(m.Camera, &error);
  if (error)
  {
    m.Fail("cannot read the payload size", error);
  }
  for (int i = 0; i < m.Settings.Buffers; ++i)
  {
    arv_stream_push_buffer(m.Stream, arv_buffer_new(payload, nullptr));
  }
  arv_camera_start_acquisition(m.Camera, &error);
  if (error)
  {
    g_object_unref(m.Stream);
    m.Stream = nullptr;
    m.Fail("cannot start the acquisition", error);
  }
  m.LastFrame = std::chrono::steady_clock::now();
  m.Running = true;
  m.Worker = std::thread([&m] { m.Run(); });
}

void AravisCamera::Stop()
{
  auto& m = *this->Impl;
  if (!m.Running)
  {
    return;
  }
  m.Running = false;
  m.Worker.join();
  arv_camera_stop_acquisition(m.Camera, nullptr); // a lost camera may not answer
  g_object_unref(m.Stream);
  m.Stream = nullptr;
}

bool AravisCamera::Next(CameraFrame& frame, double timeout)
{
  auto& m = *this->Impl;
  std::unique_lock<std::mutex> lock(m.Mutex);
  const auto until = std::chrono::steady_clock::now() +
    std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout));
  while (m.Ring.empty())
  {
    const auto now = std::chrono::steady_clock::now();
    const double silent = std::chrono::duration<double>(now - m.LastFrame).count();
    // Free running, a silent camera is a lost one; triggered, silence may
    // just mean no trigger (the caller's timeout says so).
    if (m.ControlLost || (m.Running && m.Settings.Trigger.empty() && silent > m.Settings.Timeout))
    {
      throw std::runtime_error(m.Settings.Id + ": camera lost (" +
        (m.ControlLost ? std::string("control lost") : "no frame for " + std::to_string(silent).substr(0, 4) + " s") +
        ") after " + std::to_string(m.Statistics.Completed) + " frames");
    }
    if (now >= until || !m.Running)
    {
      return false;
    }
    const std::chrono::steady_clock::time_point step = now + std::chrono::milliseconds(100);
    m.Ready.wait_until(lock, std::min(until, step));
  }
  frame = std::move(m.Ring.front());
  m.Ring.pop_front();
  return true;
}

void AravisCamera::SoftwareTrigger()
{
  GError* error = nullptr;
  arv_camera_software_trigger(this->Impl->Camera, &error);
  if (error)
  {
    this->Impl->Fail("cannot fire the software trigger", error);
  }
}

CameraStatistics AravisCamera::GetStatistics() const
{
  std::lock_guard<std::mutex> lock(this->Impl->Mutex);
  return this->Impl->Statistics;
}

std::string AravisCamera::Describe() const
{
  const auto& m = *this->Impl;
  return m.Name + ", " + std::to_string(m.Width) + "x" + std::to_string(m.Height) + " " + m.Settings.PixelFormat;
}

int AravisCamera::GetWidth() const
{
  return this->Impl->Width;
}

int AravisCamera::GetHeight() const
{
  return this->Impl->Height;
}
} // namespace articulate
