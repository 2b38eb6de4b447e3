// Beep synchronization on a session's audio made as the scanner records it:
// an unknown lead, the start beep, a still second, speech, the end beep after
// N frames at 40 Hz, background noise. Truth: where the beeps were put.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "BeepSynchronization.h"
#include "EspeakSpeech.h"

#include <cstdio>
#include <random>

namespace
{
struct Session
{
  articulate::AudioSignal Audio;
  double StartBeep, EndBeep, SpeechStart, SpeechEnd;
  int Frames;
};

Session MakeSession(double sampleRate, double lead, int extraFrames, double noise, unsigned seed)
{
  Session s;
  articulate::BeepOptions beep;
  auto spoken = articulate::SpeakText("Bobby ripped the ledger.");
  spoken.Audio = articulate::Resample(spoken.Audio, sampleRate);
  s.StartBeep = lead;
  s.SpeechStart = lead + 1.0; // the still second (thesis 7.1)
  s.SpeechEnd = s.SpeechStart + spoken.Audio.GetDuration();
  s.Frames = static_cast<int>(std::ceil((s.SpeechEnd + 0.5 - lead) * 40.0));
  s.EndBeep = lead + (s.Frames + extraFrames) / 40.0;
  s.Audio.SampleRate = sampleRate;
  s.Audio.Samples.assign(static_cast<std::size_t>((s.EndBeep + 0.5) * sampleRate), 0.0f);
  std::mt19937 random(seed);
  std::normal_distribution<float> gauss(0.0f, static_cast<float>(noise));
  for (auto& x : s.Audio.Samples)
  {
    x = gauss(random);
  }
  articulate::MixInto(s.Audio, articulate::MakeBeep(sampleRate, beep, 0.4), s.StartBeep);
  articulate::MixInto(s.Audio, spoken.Audio, s.SpeechStart);
  articulate::MixInto(s.Audio, articulate::MakeBeep(sampleRate, beep, 0.4), s.EndBeep);
  return s;
}
} // namespace

int TestBeepSynchronization(int, char*[])
{
  int failures = 0;
  double worst = 0.0;
  // Sample rates of real recorders, leads that fall between samples, noise
  // from none to -40 dB.
  const double rates[] = { 16000.0, 22050.0, 44100.0, 48000.0 };
  unsigned seed = 1;
  for (double rate : rates)
  {
    for (double noise : { 0.0, 0.003, 0.01 })
    {
      const double lead = 0.3 + 0.123457 * seed;
      const Session s = MakeSession(rate, lead, 0, noise, seed++);
      const auto sync = articulate::SynchronizeSession(s.Audio, s.Frames, 40.0);
      const double error = std::max(std::abs(sync.StartBeep.Onset - s.StartBeep), std::abs(sync.EndBeep.Onset - s.EndBeep));
      worst = std::max(worst, error);
      ARTICULATE_CHECK(failures, error <= 0.001, rate << " Hz, noise " << noise << ": beep off by " << 1000 * error << " ms");
      ARTICULATE_CHECK(failures, std::abs(sync.MismatchFrames) < 0.05 && sync.Warnings.empty(),
        "mismatch " << sync.MismatchFrames);
      // Frame i of the scans is at this audio time.
      ARTICULATE_CHECK(failures, std::abs(sync.FrameStart(40) - (s.StartBeep + 1.0)) <= 0.001, "");
      double speechStart = 0, speechEnd = 0;
      ARTICULATE_CHECK(failures, articulate::FindSpeechSpan(s.Audio, { sync.StartBeep, sync.EndBeep }, speechStart, speechEnd), "");
      // Speech activity: never more than 30 ms outside the true speech, at
      // most 100 ms inside it (soft first and last phones under the noise).
      ARTICULATE_CHECK(failures, speechStart > s.SpeechStart - 0.03 && speechStart < s.SpeechStart + 0.1 &&
          speechEnd < s.SpeechEnd + 0.03 && speechEnd > s.SpeechEnd - 0.1,
        "speech " << speechStart << "-" << speechEnd << " vs " << s.SpeechStart << "-" << s.SpeechEnd);
      // The frames kept (0.15 s before and after) hold all of the speech.
      int first = 0, last = 0;
      articulate::CropFrames(sync, speechStart, speechEnd, {}, 0.15, 0.15, first, last);
      ARTICULATE_CHECK(failures, sync.FrameStart(first) <= s.SpeechStart && sync.FrameStart(last + 1) >= s.SpeechEnd &&
          sync.FrameStart(first) > s.SpeechStart - 0.3 && last < s.Frames, first << " " << last);
    }
  }
  std::printf("worst beep onset error: %.4f ms\n", 1000 * worst);

  // Lost frames: the end beep 3 frames later than the frame count says.
  {
    const Session s = MakeSession(44100.0, 0.5, 3, 0.003, 99);
    const auto sync = articulate::SynchronizeSession(s.Audio, s.Frames, 40.0);
    ARTICULATE_CHECK(failures, std::abs(sync.MismatchFrames - 3.0) < 0.05 && !sync.Warnings.empty(),
      "mismatch " << sync.MismatchFrames);
  }

  // Speech alone holds no beep; silence and noise have no speech.
  {
    const auto spoken = articulate::SpeakText("She sells sea shells by the sea shore, surely.");
    ARTICULATE_CHECK(failures, articulate::FindBeeps(spoken.Audio).empty(), "a beep found in speech");
    articulate::AudioSignal silence;
    silence.SampleRate = 16000;
    silence.Samples.assign(32000, 0.0f);
    double a, b;
    ARTICULATE_CHECK(failures, !articulate::FindSpeechSpan(silence, {}, a, b), "speech in silence");
    articulate::AudioSignal noise = silence;
    std::mt19937 random(5);
    std::normal_distribution<float> gauss(0.0f, 0.05f);
    for (auto& x : noise.Samples)
    {
      x = gauss(random);
    }
    ARTICULATE_CHECK(failures, !articulate::FindSpeechSpan(noise, {}, a, b), "speech in stationary noise");
  }

  // No beep, or only one: clear errors.
  {
    Session s = MakeSession(16000.0, 0.4, 0, 0.0, 7);
    const auto beeps = articulate::FindBeeps(s.Audio);
    ARTICULATE_CHECK(failures, beeps.size() == 2, beeps.size() << " beeps");
    articulate::AudioSignal cut = s.Audio;
    cut.Samples.resize(static_cast<std::size_t>((s.EndBeep - 0.01) * 16000)); // recording stopped early
    std::string error;
    try
    {
      articulate::SynchronizeSession(cut, s.Frames, 40.0);
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
    ARTICULATE_CHECK(failures, error.find("only one 2000 Hz beep in the audio (at 0.") == 0, error);
    const auto speech = articulate::SpeakText("No beep here.");
    error.clear();
    try
    {
      articulate::SynchronizeSession(speech.Audio, 10, 40.0);
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
    ARTICULATE_CHECK(failures, error.find("no 2000 Hz beep in the audio") == 0, error);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
