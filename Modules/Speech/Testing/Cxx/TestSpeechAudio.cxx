// Audio files and resampling: WAV and FLAC round trips to 16-bit precision,
// OGG Vorbis close, the sample rate kept; resampling keeps times (a beep found
// at the same instant at every rate); the periodicity high in a voice-like
// tone, low in noise, zero in silence and where the window leaves the audio.
#include "ArticulateTestCheck.h"
#include "BeepSynchronization.h"
#include "EspeakSpeech.h"

#include <cmath>
#include <cstdio>
#include <random>

int TestSpeechAudio(int, char*[])
{
  int failures = 0;
  const auto speech = articulate::SpeakText("Rice is often served in round bowls.").Audio;
  for (const char* extension : { "wav", "flac", "ogg" })
  {
    const std::string file = articulate_test::Output(std::string("roundtrip.") + extension);
    std::remove(file.c_str());
    articulate::WriteAudio(file, speech);
    const auto back = articulate::ReadAudio(file);
    ARTICULATE_CHECK(failures, back.SampleRate == speech.SampleRate, extension);
    const bool lossy = std::string(extension) == "ogg";
    // Vorbis may pad the end; the lossless formats give every sample back.
    ARTICULATE_CHECK(failures, lossy ? back.Samples.size() >= speech.Samples.size() - 2048
                                     : back.Samples.size() == speech.Samples.size(),
      extension << ": " << back.Samples.size() << " samples of " << speech.Samples.size());
    double worst = 0.0, error = 0.0, energy = 0.0;
    for (std::size_t i = 0; i < std::min(back.Samples.size(), speech.Samples.size()); ++i)
    {
      const double d = back.Samples[i] - speech.Samples[i];
      worst = std::max(worst, std::abs(d));
      error += d * d;
      energy += static_cast<double>(speech.Samples[i]) * speech.Samples[i];
    }
    if (lossy)
    {
      const double snr = 10 * std::log10(energy / error);
      ARTICULATE_CHECK(failures, snr > 15.0, "ogg SNR " << snr << " dB");
    }
    else
    {
      ARTICULATE_CHECK(failures, worst <= 1.0 / 32767, extension << ": worst error " << worst);
    }
  }
  ARTICULATE_CHECK(failures, [] {
    try
    {
      articulate::WriteAudio(articulate_test::Output("x.mp4"), articulate::AudioSignal{ 16000, { 0.0f } });
    }
    catch (const std::exception& e)
    {
      return std::string(e.what()).find("unknown audio extension") != std::string::npos;
    }
    return false;
  }(), "unknown extension");

  // Resampling keeps time: the same beep, found at the same instant.
  articulate::AudioSignal session;
  session.SampleRate = 48000;
  session.Samples.assign(48000, 0.0f);
  articulate::MixInto(session, articulate::MakeBeep(48000), 0.4321);
  for (double rate : { 16000.0, 22050.0, 44100.0, 8000.0 })
  {
    const auto resampled = articulate::Resample(session, rate);
    ARTICULATE_CHECK(failures, std::abs(resampled.GetDuration() - session.GetDuration()) < 2.0 / rate, rate);
    const auto beeps = articulate::FindBeeps(resampled);
    ARTICULATE_CHECK(failures, beeps.size() == 1 && std::abs(beeps[0].Onset - 0.4321) < 1e-4,
      rate << " Hz: " << (beeps.empty() ? -1.0 : beeps[0].Onset));
  }
  // Periodicity: 0.3 s of a 150 Hz tone with harmonics, 0.3 s of white noise,
  // 0.3 s of silence, at 16 kHz; frames every 10 ms.
  articulate::AudioSignal parts;
  parts.SampleRate = 16000;
  std::mt19937 random(5);
  std::normal_distribution<float> noise(0.0f, 0.1f);
  for (int i = 0; i < 14400; ++i)
  {
    const double t = i / parts.SampleRate;
    parts.Samples.push_back(i < 4800 ? static_cast<float>(0.3 * std::sin(2 * M_PI * 150 * t) + 0.1 * std::sin(2 * M_PI * 450 * t))
        : i < 9600                   ? noise(random)
                                     : 0.0f);
  }
  const auto periodicity = articulate::Periodicity(parts, 0.005, 0.01, 90);
  ARTICULATE_CHECK(failures, periodicity.size() == 90, periodicity.size());
  ARTICULATE_CHECK(failures, periodicity[0] == 0.0f, "the first window leaves the audio: " << periodicity[0]);
  for (int f : { 5, 15, 25 })
  {
    ARTICULATE_CHECK(failures, periodicity[f] > 0.95, "tone, frame " << f << ": " << periodicity[f]);
  }
  for (int f : { 35, 45, 55 })
  {
    ARTICULATE_CHECK(failures, periodicity[f] < 0.4, "noise, frame " << f << ": " << periodicity[f]);
  }
  for (int f : { 65, 75 })
  {
    ARTICULATE_CHECK(failures, periodicity[f] == 0.0f, "silence, frame " << f << ": " << periodicity[f]);
  }
  std::printf("periodicity: tone %.3f, noise %.3f, silence %.3f\n", periodicity[15], periodicity[45], periodicity[75]);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
