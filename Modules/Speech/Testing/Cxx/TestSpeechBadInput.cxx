// Bad input to the Speech stage: silence, noise, clipping, unreadable or
// too-low-rate audio, a wrong transcript, unknown words. A clear error or a
// low-confidence flag, never a crash, never a label file claiming more.
#include "ArticulateTestCheck.h"
#include "BeepSynchronization.h"
#include "EspeakSpeech.h"
#include "PocketsphinxAligner.h"
#include "vtkForcedAligner.h"
#include "vtkNew.h"
#include "vtkPronunciationDictionary.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <vector>
#include <random>

namespace
{
std::string AlignError(articulate::PhoneAligner& aligner, const articulate::AudioSignal& audio,
  const std::vector<articulate::WordPronunciation>& words)
{
  try
  {
    aligner.Align(audio, words);
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

int TestSpeechBadInput(int, char*[])
{
  int failures = 0;
  vtkNew<vtkPronunciationDictionary> dictionary;
  ARTICULATE_CHECK(failures, dictionary->Load(), dictionary->GetErrorMessage());
  articulate::PhoneAligner aligner;
  const auto words = articulate::Transcribe("bobby ripped the ledger", dictionary);

  articulate::AudioSignal silence;
  silence.SampleRate = 16000;
  silence.Samples.assign(32000, 0.0f);
  ARTICULATE_CHECK(failures, AlignError(aligner, silence, words).find("the audio is silent") == 0,
    AlignError(aligner, silence, words));

  // Noise only: a path through the grammar exists, and the phone loop fits
  // noise no better than the transcript, so the error comes from the
  // speech-activity check.
  articulate::AudioSignal noise = silence;
  std::mt19937 random(3);
  std::normal_distribution<float> gauss(0.0f, 0.1f);
  for (auto& x : noise.Samples)
  {
    x = gauss(random);
  }
  ARTICULATE_CHECK(failures, AlignError(aligner, noise, words).find("no speech in the audio") == 0,
    AlignError(aligner, noise, words));

  // Too low a sample rate.
  articulate::AudioSignal phone = articulate::Resample(articulate::SpeakText("Bobby ripped the ledger.").Audio, 4000);
  ARTICULATE_CHECK(failures, AlignError(aligner, phone, words).find("a sample rate of 4000 Hz is too low") == 0,
    AlignError(aligner, phone, words));

  // Clipped speech is measured (label reports it) and still aligns.
  {
    auto loud = articulate::SpeakText("Bobby ripped the ledger.").Audio;
    for (auto& x : loud.Samples)
    {
      x = std::max(-1.0f, std::min(1.0f, 8.0f * x));
    }
    ARTICULATE_CHECK(failures, articulate::ClippedFraction(loud) > 0.01, articulate::ClippedFraction(loud));
    ARTICULATE_CHECK(failures, AlignError(aligner, loud, words).empty(), AlignError(aligner, loud, words));
  }

  // Not audio at all, and a missing file: errors naming the file.
  const std::string text = articulate_test::Output("not-audio.wav");
  std::ofstream(text) << "this is not a wave file\n";
  for (const std::string& file : { text, articulate_test::Output("no-such-file.flac") })
  {
    std::string error;
    try
    {
      articulate::ReadAudio(file);
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
    ARTICULATE_CHECK(failures, error.find(file + ": cannot read audio") == 0, error);
  }

  // A WAV cut in half reads as far as it goes, with a warning saying so; a
  // float WAV holding NaN is refused, naming the sample.
  {
    articulate::AudioSignal said = articulate::SpeakText("Bobby ripped the ledger.").Audio;
    const std::string whole = articulate_test::Output("whole.wav"), cut = articulate_test::Output("cut.wav");
    articulate::WriteAudio(whole, said);
    std::ifstream in(whole, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const auto back = articulate::ReadAudio(whole);
    const auto half = articulate::ReadAudio(cut);
    ARTICULATE_CHECK(failures, back.Warnings.empty() && back.Samples.size() == said.Samples.size(), "the whole file");
    ARTICULATE_CHECK(failures, half.Warnings.size() == 1 && half.Warnings[0].find(cut + ": the header announces") == 0 &&
        std::abs(half.GetDuration() - 0.5 * said.GetDuration()) < 0.01,
      (half.Warnings.empty() ? std::string("no warning") : half.Warnings[0]));

    const std::string nan = articulate_test::Output("nan.wav");
    std::vector<float> samples(1600, 0.25f);
    samples[800] = std::numeric_limits<float>::quiet_NaN();
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [](std::uint16_t v) { return std::string(reinterpret_cast<const char*>(&v), 2); };
    const std::string payload(reinterpret_cast<const char*>(samples.data()), samples.size() * 4);
    std::ofstream(nan, std::ios::binary) << "RIFF" << u32(36 + payload.size()) << "WAVEfmt " << u32(16) << u16(3)
                                         << u16(1) << u32(16000) << u32(64000) << u16(4) << u16(32) << "data"
                                         << u32(payload.size()) << payload;
    std::string error;
    try
    {
      articulate::ReadAudio(nan);
    }
    catch (const std::runtime_error& e)
    {
      error = e.what();
    }
    ARTICULATE_CHECK(failures, error.find(nan + ": sample 800 (at 0.05") == 0 && error.find("not a finite number") != std::string::npos, error);
  }

  // Words no dictionary has: with espeak-ng they are guessed (and said so);
  // without it, an error naming them.
  {
    const auto guessed = articulate::Transcribe("the blorptastic ledger", dictionary);
    ARTICULATE_CHECK(failures, guessed.size() == 3 && guessed[1].Guessed && !guessed[0].Guessed, "");
    const auto spoken = articulate::SpeakText("the blorptastic ledger");
    const auto a = aligner.Align(spoken.Audio, guessed);
    bool warned = false;
    for (const auto& w : a.Warnings)
    {
      warned = warned || w.find("'blorptastic' is not in the dictionary") == 0;
    }
    ARTICULATE_CHECK(failures, warned, "no warning for the guessed word");
    dictionary->UseEspeakOff();
    std::string error;
    try
    {
      articulate::Transcribe("the blorptastic ledger of zzxq", dictionary);
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
    ARTICULATE_CHECK(failures, error.find("no pronunciation for 'blorptastic', 'zzxq'") == 0, error);
    dictionary->UseEspeakOn();
    error.clear();
    try
    {
      articulate::Transcribe(" ... !? ", dictionary);
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
    ARTICULATE_CHECK(failures, error.find("the transcript has no words") == 0, error);
  }

  // The filter fails cleanly (empty outputs, one message) on bad input.
  {
    vtkObject::GlobalWarningDisplayOff();
    vtkNew<vtkForcedAligner> filter;
    filter->SetFileName(text.c_str());
    filter->SetText("hello");
    filter->Update();
    ARTICULATE_CHECK(failures, std::string(filter->GetErrorMessage()).find("cannot read audio") != std::string::npos &&
        filter->GetPhones()->GetNumberOfRows() == 0, filter->GetErrorMessage());
    vtkObject::GlobalWarningDisplayOn();
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
