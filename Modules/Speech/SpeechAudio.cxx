#include "SpeechAudio.h"

#include "ArticulateAtomicFile.h"

#include <samplerate.h>
#include <sndfile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace articulate
{
namespace
{
// The bytes a RIFF/WAVE file's header gives its data chunk; -1 when the file
// is not RIFF/WAVE or has no data chunk header. libsndfile reads a cut WAV up
// to its end without a word, so the header is read here.
long long DeclaredWAVDataBytes(const std::string& fileName)
{
  std::FILE* f = std::fopen(fileName.c_str(), "rb");
  if (!f)
  {
    return -1;
  }
  unsigned char head[12];
  long long declared = -1;
  if (std::fread(head, 1, 12, f) == 12 && std::memcmp(head, "RIFF", 4) == 0 && std::memcmp(head + 8, "WAVE", 4) == 0)
  {
    unsigned char chunk[8];
    while (std::fread(chunk, 1, 8, f) == 8)
    {
      const unsigned long size = chunk[4] | (chunk[5] << 8) | (chunk[6] << 16) | (static_cast<unsigned long>(chunk[7]) << 24);
      if (std::memcmp(chunk, "data", 4) == 0)
      {
        declared = static_cast<long long>(size);
        break;
      }
      if (std::fseek(f, static_cast<long>(size + (size & 1)), SEEK_CUR) != 0)
      {
        break;
      }
    }
  }
  std::fclose(f);
  return declared;
}

// A streaming writer's placeholder size ("as long as the file").
constexpr long long StreamingDataSize = 0xFFFFFFFFLL;
} // namespace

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
    // A float file can hold NaN or infinity; either would silence the
    // voice-activity and the aligner's features without a word.
    if (!std::isfinite(sum))
    {
      throw std::runtime_error(fileName + ": sample " + std::to_string(static_cast<long long>(i)) + " (at " +
        std::to_string(static_cast<double>(i) / info.samplerate) + " s) is not a finite number");
    }
    signal.Samples[static_cast<std::size_t>(i)] = static_cast<float>(sum / info.channels);
  }
  const int major = info.format & SF_FORMAT_TYPEMASK;
  const long long declared = major == SF_FORMAT_WAV || major == SF_FORMAT_WAVEX ? DeclaredWAVDataBytes(fileName) : -1;
  const int bytesPerFrame = [&] {
    switch (info.format & SF_FORMAT_SUBMASK)
    {
      case SF_FORMAT_PCM_S8:
      case SF_FORMAT_PCM_U8:
      case SF_FORMAT_ULAW:
      case SF_FORMAT_ALAW:
        return info.channels;
      case SF_FORMAT_PCM_16:
        return 2 * info.channels;
      case SF_FORMAT_PCM_24:
        return 3 * info.channels;
      case SF_FORMAT_PCM_32:
      case SF_FORMAT_FLOAT:
        return 4 * info.channels;
      case SF_FORMAT_DOUBLE:
        return 8 * info.channels;
      default:
        return 0; // compressed: no fixed size a frame
    }
  }();
  if (declared > 0 && declared != StreamingDataSize && bytesPerFrame > 0 && declared / bytesPerFrame > read)
  {
    char message[256];
    std::snprintf(message, sizeof(message),
      "%s: the header announces %.2f s of audio but the file holds %.2f s (cut short?); read as far as it goes",
      fileName.c_str(), static_cast<double>(declared / bytesPerFrame) / info.samplerate,
      static_cast<double>(read) / info.samplerate);
    signal.Warnings.emplace_back(message);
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
  return Resample(signal, sampleRate, ResamplingQuality::Best);
}

AudioSignal Resample(const AudioSignal& signal, double sampleRate, ResamplingQuality quality)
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
  const int error =
    src_simple(&data, quality == ResamplingQuality::Medium ? SRC_SINC_MEDIUM_QUALITY : SRC_SINC_BEST_QUALITY, 1);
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

std::vector<float> Periodicity(
  const AudioSignal& signal, double firstCentre, double shift, int frames, double window, double minPitch, double maxPitch)
{
  std::vector<float> periodicity(static_cast<std::size_t>(std::max(0, frames)), 0.0f);
  const double rate = signal.SampleRate;
  const long long length = static_cast<long long>(std::lround(window * rate));
  const long long shortest = static_cast<long long>(std::floor(rate / maxPitch));
  const long long longest = static_cast<long long>(std::ceil(rate / minPitch));
  if (rate <= 0 || length <= longest || shortest < 1)
  {
    return periodicity;
  }
  const auto& x = signal.Samples;
  std::vector<double> frame(static_cast<std::size_t>(length + longest));
  for (int f = 0; f < frames; ++f)
  {
    const long long begin = std::lround((firstCentre + f * shift) * rate) - length / 2;
    if (begin < 0 || begin + length + longest > static_cast<long long>(x.size()))
    {
      continue;
    }
    double mean = 0.0;
    for (std::size_t i = 0; i < frame.size(); ++i)
    {
      frame[i] = x[static_cast<std::size_t>(begin) + i];
      mean += frame[i];
    }
    mean /= static_cast<double>(frame.size());
    for (double& v : frame)
    {
      v -= mean;
    }
    // Normalized cross-correlation of the window with itself `lag` later.
    double energy = 0.0;
    for (long long i = 0; i < length; ++i)
    {
      energy += frame[static_cast<std::size_t>(i)] * frame[static_cast<std::size_t>(i)];
    }
    double best = 0.0;
    for (long long lag = shortest; lag <= longest; ++lag)
    {
      double cross = 0.0, later = 0.0;
      for (long long i = 0; i < length; ++i)
      {
        const double b = frame[static_cast<std::size_t>(i + lag)];
        cross += frame[static_cast<std::size_t>(i)] * b;
        later += b * b;
      }
      if (energy > 0.0 && later > 0.0)
      {
        best = std::max(best, cross / std::sqrt(energy * later));
      }
    }
    periodicity[static_cast<std::size_t>(f)] = static_cast<float>(best);
  }
  return periodicity;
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
