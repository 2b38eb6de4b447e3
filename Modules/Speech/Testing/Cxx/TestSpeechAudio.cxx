// Audio files and resampling: WAV and FLAC round trips to 16-bit precision,
// OGG Vorbis close, the sample rate kept; resampling keeps times (a beep found
// at the same instant at every rate).
#include "ArticulateTestCheck.h"
#include "BeepSynchronization.h"
#include "EspeakSpeech.h"

#include <cstdio>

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
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
