#include "SessionSyncFile.h"

#include "ArticulateJSON.h"

namespace articulate
{
void WriteSessionSync(const std::string& fileName, const SessionSyncRecord& r)
{
  json::Value v;
  v["start_beep"] = r.StartBeep;
  v["end_beep"] = r.EndBeep;
  v["frames"] = r.Frames;
  v["frame_rate"] = r.FrameRate;
  v["mismatch_seconds"] = r.MismatchSeconds;
  v["mismatch_frames"] = r.MismatchFrames;
  v["speech"] = r.Heard ? json::Value::array({ r.SpeechStart, r.SpeechEnd }) : json::Value();
  v["kept_frames"] = json::Value::array({ r.FirstKept, r.LastKept });
  v["match"] = r.Match >= 0.0 ? json::Value(r.Match) : json::Value();
  v["warnings"] = r.Warnings;
  json::WriteFile(fileName, v);
}

SessionSyncRecord ReadSessionSync(const std::string& fileName)
{
  const json::Value value = json::ReadFile(fileName);
  const json::Object o(value, fileName, "");
  SessionSyncRecord r;
  r.StartBeep = o.Number("start_beep");
  r.EndBeep = o.Number("end_beep");
  r.Frames = static_cast<int>(o.Integer("frames", 0));
  r.FrameRate = o.Number("frame_rate");
  if (!(r.FrameRate > 0.0))
  {
    o.Fail("frame_rate", "must be positive");
  }
  r.MismatchSeconds = o.Number("mismatch_seconds", 0.0);
  r.MismatchFrames = o.Number("mismatch_frames", 0.0);
  if (o.Has("speech") && o.Get()["speech"].is_array())
  {
    const std::vector<double> speech = o.Numbers("speech", 2);
    r.Heard = true;
    r.SpeechStart = speech[0];
    r.SpeechEnd = speech[1];
  }
  if (o.Has("kept_frames"))
  {
    const std::vector<double> kept = o.Numbers("kept_frames", 2);
    r.FirstKept = static_cast<int>(kept[0]);
    r.LastKept = static_cast<int>(kept[1]);
  }
  r.Match = o.Has("match") && o.Get()["match"].is_number() ? o.Number("match") : -1.0;
  if (o.Has("warnings") && o.Get()["warnings"].is_array())
  {
    for (const auto& w : o.Get()["warnings"])
    {
      if (w.is_string())
      {
        r.Warnings.push_back(w.get<std::string>());
      }
    }
  }
  return r;
}
} // namespace articulate
