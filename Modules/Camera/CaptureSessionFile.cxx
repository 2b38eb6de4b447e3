#include "CaptureSessionFile.h"

#include "ArticulateJSON.h"

#include <stdexcept>

namespace articulate
{
namespace
{
constexpr const char* FormatName = "articulate-capture";
constexpr int FormatVersion = 1;
}

void WriteCaptureSession(const CaptureSession& s, const std::string& fileName)
{
  json::Value frames = json::Value::array();
  for (const CaptureSession::Image& image : s.Images)
  {
    frames.push_back({ { "index", image.Index }, { "file", image.File },
      { "pattern", image.Pattern < 0 ? json::Value() : json::Value(image.Pattern) }, { "frame_id", image.FrameId },
      { "timestamp_ns", image.TimestampNs }, { "system_ns", image.SystemNs } });
  }
  json::Value value = { { "format", FormatName }, { "version", FormatVersion }, { "camera", s.Camera },
    { "frame_rate", s.FrameRate }, { "status", s.Complete ? "complete" : "stopped" },
    { "frames_requested", s.FramesRequested }, { "frames_recorded", s.FramesRecorded } };
  if (!s.Complete)
  {
    value["stopped_at"] = s.FramesRecorded;
    value["reason"] = s.Reason;
  }
  value["beeps"] = { { "start", s.StartBeep }, { "end", s.EndBeep }, { "played", s.BeepsPlayed } };
  value["statistics"] = { { "completed", s.Completed }, { "failed", s.Failed },
    { "missing_packets", s.MissingPackets }, { "dropped", s.Dropped } };
  value["frames"] = frames;
  json::WriteFile(fileName, value);
}

CaptureSession ReadCaptureSession(const std::string& fileName)
{
  const json::Value value = json::ReadFile(fileName);
  const json::Object root(value, fileName, "");
  if (root.String("format") != FormatName)
  {
    root.Fail("format", std::string("is not ") + FormatName);
  }
  if (root.Integer("version", 1) > FormatVersion)
  {
    root.Fail("version", "is newer than this toolkit reads (" + std::to_string(FormatVersion) + ")");
  }
  CaptureSession s;
  s.Camera = root.String("camera", "");
  s.FrameRate = root.Number("frame_rate", 0.0);
  const std::string status = root.String("status");
  if (status != "complete" && status != "stopped")
  {
    root.Fail("status", "is not complete or stopped");
  }
  s.Complete = status == "complete";
  s.Reason = root.String("reason", "");
  s.FramesRequested = root.Bounded("frames_requested", 0, 1 << 30);
  s.FramesRecorded = root.Bounded("frames_recorded", 0, 1 << 30);
  if (root.Has("beeps"))
  {
    const json::Object beeps = root.Child("beeps");
    s.StartBeep = beeps.Number("start", 0.0);
    s.EndBeep = beeps.Number("end", 0.0);
    s.BeepsPlayed = beeps.Boolean("played", false);
  }
  if (root.Has("statistics"))
  {
    const json::Object stats = root.Child("statistics");
    s.Completed = static_cast<std::uint64_t>(stats.Integer("completed", 0, 0));
    s.Failed = static_cast<std::uint64_t>(stats.Integer("failed", 0, 0));
    s.MissingPackets = static_cast<std::uint64_t>(stats.Integer("missing_packets", 0, 0));
    s.Dropped = static_cast<std::uint64_t>(stats.Integer("dropped", 0, 0));
  }
  for (const json::Object& frame : root.Children("frames"))
  {
    CaptureSession::Image image;
    image.Index = frame.Bounded("index", 0, 1 << 30);
    image.File = frame.String("file");
    image.Pattern = frame.Has("pattern") && !frame.Get().at("pattern").is_null() ? frame.Bounded("pattern", 0, 1 << 30) : -1;
    image.FrameId = static_cast<std::uint64_t>(frame.Integer("frame_id", 0));
    image.TimestampNs = static_cast<std::uint64_t>(frame.Integer("timestamp_ns", 0));
    image.SystemNs = static_cast<std::uint64_t>(frame.Integer("system_ns", 0));
    s.Images.push_back(image);
  }
  if (s.Images.size() != static_cast<std::size_t>(s.FramesRecorded))
  {
    root.Fail("frames", "lists " + std::to_string(s.Images.size()) + " images for " +
      std::to_string(s.FramesRecorded) + " frames recorded");
  }
  return s;
}
} // namespace articulate
