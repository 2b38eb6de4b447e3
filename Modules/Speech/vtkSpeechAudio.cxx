#include "vtkSpeechAudio.h"

#include "vtkArticulateAtomicFile.h"

#include <samplerate.h>
#include <sndfile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace articulate
{
AudioSignal ReadAudio(const std::string& fileName)
{
  SF_INFO info{};
  SNDFILE* file = sf_open(fileName.c_str(), SFM_READ, &info);
  if (!file)
  {
    throw std::runtime_error(fileName + ": cannot read audio (" + sf_strerror(nullptr) + ")");
  }
  AudioSignal signal;
  signal.SampleRate = info.samplerate;
  if (info.channels < 1 || info.samplerate <= 0)
  {
    sf_close(file);
    throw std::runtime_error(fileName + ": no audio channels");
  }
  std::vector<float> interleaved(static_cast<std::size_t>(info.frames) * info.channels);
  const sf_count_t read = sf_readf_float(file, interleaved.data(), info.frames);
  sf_close(file);
  if (read <= 0)
  {
    throw std::runtime_error(fileName + ": the audio file holds no samples");
  }
  signal.Samples.resize(static_cast<std::size_t>(read));
  for (sf_count_t i = 0; i < read; ++i)
  {
    double sum = 0.0;
    for (int c = 0; c < info.channels; ++c)
    {
      sum += interleaved[static_cast<std::size_t>(i * info.channels + c)];
    }
    signal.Samples[static_cast<std::size_t>(i)] = static_cast<float>(sum / info.channels);
  }
  return signal;
}

void WriteAudio(const std::string& fileName, const AudioSignal& signal)
{
  std::string extension = fileName.substr(fileName.find_last_of('.') + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  SF_INFO info{};
  info.samplerate = static_cast<int>(std::lround(signal.SampleRate));
  info.channels = 1;
  if (extension == "wav")
  {
    info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  }
  else if (extension == "flac")
  {
    info.format = SF_FORMAT_FLAC | SF_FORMAT_PCM_16;
  }
  else if (extension == "ogg")
  {
    info.format = SF_FORMAT_OGG | SF_FORMAT_VORBIS;
  }
  else
  {
    throw std::runtime_error(fileName + ": unknown audio extension (use .wav, .flac or .ogg)");
  }
  if (!sf_format_check(&info))
  {
    throw std::runtime_error(fileName + ": libsndfile cannot write this format at " +
      std::to_string(info.samplerate) + " Hz");
  }
  AtomicFile atomic(fileName);
  SNDFILE* file = sf_open(atomic.GetTemporaryPath().c_str(), SFM_WRITE, &info);
  if (!file)
  {
    throw std::runtime_error(fileName + ": cannot write (" + sf_strerror(nullptr) + ")");
  }
  std::vector<float> clipped(signal.Samples.size());
  std::transform(signal.Samples.begin(), signal.Samples.end(), clipped.begin(),
    [](float x) { return std::min(1.0f, std::max(-1.0f, x)); });
  const sf_count_t written =
    sf_writef_float(file, clipped.data(), static_cast<sf_count_t>(clipped.size()));
  sf_close(file);
  if (written != static_cast<sf_count_t>(clipped.size()))
  {
    throw std::runtime_error(fileName + ": write failed (disk full?)");
  }
  atomic.Commit();
}

AudioSignal Resample(const AudioSignal& signal, double sampleRate)
{
  if (sampleRate <= 0 || signal.SampleRate <= 0)
  {
    throw std::runtime_error("resampling needs positive sample rates");
  }
  if (sampleRate == signal.SampleRate || signal.Samples.empty())
  {
    AudioSignal copy = signal;
    copy.SampleRate = sampleRate;
    return copy;
  }
  AudioSignal out;
  out.SampleRate = sampleRate;
  const double ratio = sampleRate / signal.SampleRate;
  out.Samples.resize(static_cast<std::size_t>(std::ceil(signal.Samples.size() * ratio)) + 16);
  SRC_DATA data{};
  data.data_in = signal.Samples.data();
  data.input_frames = static_cast<long>(signal.Samples.size());
  data.data_out = out.Samples.data();
  data.output_frames = static_cast<long>(out.Samples.size());
  data.src_ratio = ratio;
  const int error = src_simple(&data, SRC_SINC_BEST_QUALITY, 1);
  if (error != 0)
  {
    throw std::runtime_error(std::string("resampling failed: ") + src_strerror(error));
  }
  out.Samples.resize(static_cast<std::size_t>(data.output_frames_gen));
  return out;
}

std::vector<int16_t> ToInt16(const AudioSignal& signal)
{
  std::vector<int16_t> out(signal.Samples.size());
  std::transform(signal.Samples.begin(), signal.Samples.end(), out.begin(), [](float x) {
    return static_cast<int16_t>(std::lround(std::min(1.0f, std::max(-1.0f, x)) * 32767.0f));
  });
  return out;
}

double Peak(const AudioSignal& signal)
{
  double peak = 0.0;
  for (float x : signal.Samples)
  {
    peak = std::max(peak, static_cast<double>(std::abs(x)));
  }
  return peak;
}

double ClippedFraction(const AudioSignal& signal)
{
  if (signal.Samples.empty())
  {
    return 0.0;
  }
  const auto n = std::count_if(
    signal.Samples.begin(), signal.Samples.end(), [](float x) { return std::abs(x) >= 0.999f; });
  return static_cast<double>(n) / static_cast<double>(signal.Samples.size());
}
} // namespace articulate
