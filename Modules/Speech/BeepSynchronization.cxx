#include "BeepSynchronization.h"

#include "ArticulateArrayNames.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace articulate
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string Seconds(double t)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f s", t);
  return text;
}
} // namespace

AudioSignal MakeBeep(double sampleRate, const BeepOptions& o, double amplitude)
{
  AudioSignal beep;
  beep.SampleRate = sampleRate;
  const auto n = static_cast<std::size_t>(std::lround(o.Duration * sampleRate));
  beep.Samples.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double t = static_cast<double>(i) / sampleRate;
    double gain = 1.0;
    if (t < o.Ramp)
    {
      gain = 0.5 - 0.5 * std::cos(Pi * t / o.Ramp);
    }
    else if (t > o.Duration - o.Ramp)
    {
      gain = 0.5 - 0.5 * std::cos(Pi * (o.Duration - t) / o.Ramp);
    }
    beep.Samples[i] = static_cast<float>(amplitude * gain * std::sin(2 * Pi * o.Frequency * t));
  }
  return beep;
}

void MixInto(AudioSignal& target, const AudioSignal& source, double at)
{
  if (source.SampleRate != target.SampleRate)
  {
    throw std::runtime_error("mixing signals of different sample rates");
  }
  const auto first = static_cast<std::size_t>(std::lround(std::max(0.0, at) * target.SampleRate));
  if (target.Samples.size() < first + source.Samples.size())
  {
    target.Samples.resize(first + source.Samples.size(), 0.0f);
  }
  for (std::size_t i = 0; i < source.Samples.size(); ++i)
  {
    target.Samples[first + i] += source.Samples[i];
  }
}

std::vector<Beep> FindBeeps(const AudioSignal& audio, const BeepOptions& o)
{
  const double fs = audio.SampleRate;
  const std::size_t n = audio.Samples.size();
  std::vector<Beep> beeps;
  if (fs <= 0 || n == 0 || o.Frequency >= fs / 2)
  {
    return beeps;
  }
  // Complex demodulation, smoothed by a centred boxcar one ramp long (its
  // nulls at multiples of 1/ramp also remove the 2f image when f*ramp is whole).
  const auto window = static_cast<std::size_t>(std::max(4.0, std::round(o.Ramp * fs)));
  const std::size_t half = window / 2;
  std::vector<std::complex<double>> prefix(n + 1);
  std::vector<double> power(n + 1, 0.0);
  const double w = 2 * Pi * o.Frequency / fs;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double x = audio.Samples[i];
    prefix[i + 1] = prefix[i] + x * std::polar(1.0, -w * static_cast<double>(i));
    power[i + 1] = power[i] + x * x;
  }
  std::vector<double> envelope(n, 0.0), purity(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t a = i >= half ? i - half : 0;
    const std::size_t b = std::min(n, a + window);
    const double count = static_cast<double>(b - a);
    envelope[i] = 2.0 * std::abs(prefix[b] - prefix[a]) / count;
    const double meanPower = (power[b] - power[a]) / count;
    purity[i] = meanPower > 0 ? std::min(1.0, envelope[i] * envelope[i] / 2.0 / meanPower) : 0.0;
  }
  const auto minimum = static_cast<std::size_t>(o.MinimumShare * o.Duration * fs);
  std::size_t i = 0;
  while (i < n)
  {
    if (!(purity[i] >= o.MinimumPurity && envelope[i] > 1e-3))
    {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && purity[j] >= o.MinimumPurity && envelope[j] > 1e-3)
    {
      ++j;
    }
    if (j - i >= minimum)
    {
      // Plateau: the median envelope over the middle half of the region.
      std::vector<double> middle(envelope.begin() + static_cast<long>(i + (j - i) / 4),
        envelope.begin() + static_cast<long>(j - (j - i) / 4));
      std::nth_element(middle.begin(), middle.begin() + static_cast<long>(middle.size() / 2), middle.end());
      const double plateau = middle[middle.size() / 2];
      const double level = plateau / 2;
      // The half-plateau crossings near the region's ends, interpolated.
      auto rising = [&](std::size_t from) {
        std::size_t k = from;
        while (k > 0 && envelope[k] >= level)
        {
          --k;
        }
        while (k + 1 < n && envelope[k + 1] < level)
        {
          ++k;
        }
        const double frac = (level - envelope[k]) / (envelope[k + 1] - envelope[k]);
        return (static_cast<double>(k) + frac) / fs;
      };
      auto falling = [&](std::size_t from) {
        std::size_t k = from;
        while (k + 1 < n && envelope[k] >= level)
        {
          ++k;
        }
        while (k > 0 && envelope[k - 1] < level)
        {
          --k;
        }
        const double frac = (envelope[k - 1] - level) / (envelope[k - 1] - envelope[k]);
        return (static_cast<double>(k - 1) + frac) / fs;
      };
      Beep beep;
      // Our boxcar starts `half` samples before the sample it is stored at.
      const double centring = (static_cast<double>(window) / 2.0 - static_cast<double>(half)) / fs;
      beep.Onset = rising(i + (j - i) / 4) + centring - o.Ramp / 2;
      beep.Offset = falling(j - (j - i) / 4) + centring + o.Ramp / 2;
      beep.Amplitude = plateau;
      double p = 0.0;
      for (std::size_t k = i; k < j; ++k)
      {
        p += purity[k];
      }
      beep.Purity = p / static_cast<double>(j - i);
      beeps.push_back(beep);
    }
    i = j;
  }
  return beeps;
}

SessionSync SynchronizeSession(
  const AudioSignal& audio, int numberOfFrames, double frameRate, const BeepOptions& options)
{
  if (numberOfFrames <= 0 || frameRate <= 0)
  {
    throw std::runtime_error("synchronization needs a positive frame count and frame rate");
  }
  const auto beeps = FindBeeps(audio, options);
  const std::string tone = std::to_string(static_cast<int>(options.Frequency)) + " Hz";
  if (beeps.empty())
  {
    throw std::runtime_error("no " + tone + " beep in the audio: cannot align it with the scans");
  }
  if (beeps.size() == 1)
  {
    throw std::runtime_error("only one " + tone + " beep in the audio (at " +
      Seconds(beeps[0].Onset) + "): the start and the end beep are both needed");
  }
  SessionSync sync;
  sync.StartBeep = beeps.front();
  sync.EndBeep = beeps.back();
  sync.NumberOfFrames = numberOfFrames;
  sync.FrameRate = frameRate;
  if (beeps.size() > 2)
  {
    sync.Warnings.push_back(std::to_string(beeps.size()) + " beeps found; the first and last are taken");
  }
  sync.MeasuredDuration = sync.EndBeep.Onset - sync.StartBeep.Onset;
  sync.ExpectedDuration = numberOfFrames / frameRate;
  sync.Mismatch = sync.MeasuredDuration - sync.ExpectedDuration;
  sync.MismatchFrames = sync.Mismatch * frameRate;
  if (std::abs(sync.MismatchFrames) > 0.5)
  {
    sync.Warnings.push_back("beep to beep is " + Seconds(sync.MeasuredDuration) + " but " +
      std::to_string(numberOfFrames) + " frames at " + std::to_string(frameRate) + " Hz last " +
      Seconds(sync.ExpectedDuration) + ": " + std::to_string(sync.MismatchFrames) + " frames off");
  }
  return sync;
}

bool FindSpeechSpan(const AudioSignal& audio, const std::vector<Beep>& beeps, double& start, double& end,
  double margin, double from, double to)
{
  const auto frame = static_cast<std::size_t>(std::max(1.0, std::round(0.01 * audio.SampleRate)));
  std::vector<double> energy;
  std::vector<double> times;
  for (std::size_t i = 0; i + frame <= audio.Samples.size(); i += frame)
  {
    const double t0 = static_cast<double>(i) / audio.SampleRate;
    const double t1 = static_cast<double>(i + frame) / audio.SampleRate;
    bool inBeep = t0 < from || t1 > to;
    for (const auto& b : beeps)
    {
      inBeep = inBeep || (t1 > b.Onset - 0.01 && t0 < b.Offset + 0.01);
    }
    if (inBeep)
    {
      continue;
    }
    double e = 0.0;
    for (std::size_t k = i; k < i + frame; ++k)
    {
      e += static_cast<double>(audio.Samples[k]) * audio.Samples[k];
    }
    energy.push_back(e / frame);
    times.push_back(t0);
  }
  if (energy.empty())
  {
    return false;
  }
  std::vector<double> sorted = energy;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 10), sorted.end());
  const double floor = std::max(sorted[sorted.size() / 10], 1e-10);
  const double threshold = std::max(std::pow(10.0, margin / 10.0) * floor, 1e-6);
  int first = -1, last = -1;
  for (std::size_t k = 0; k < energy.size(); ++k)
  {
    if (energy[k] > threshold)
    {
      first = first < 0 ? static_cast<int>(k) : first;
      last = static_cast<int>(k);
    }
  }
  if (first < 0)
  {
    return false;
  }
  start = times[static_cast<std::size_t>(first)];
  end = times[static_cast<std::size_t>(last)] + static_cast<double>(frame) / audio.SampleRate;
  return true;
}

void CropFrames(const SessionSync& sync, double speechStart, double speechEnd,
  const std::vector<double>& motion, double lead, double lag, int& firstFrame, int& lastFrame)
{
  const int n = sync.NumberOfFrames;
  firstFrame = static_cast<int>(std::floor((speechStart - lead - sync.StartBeep.Onset) * sync.FrameRate));
  lastFrame = static_cast<int>(std::ceil((speechEnd + lag - sync.StartBeep.Onset) * sync.FrameRate)) - 1;
  firstFrame = std::max(0, std::min(n - 1, firstFrame));
  lastFrame = std::max(firstFrame, std::min(n - 1, lastFrame));
  if (motion.size() == static_cast<std::size_t>(n) && n > 0)
  {
    const double threshold = 0.1 * *std::max_element(motion.begin(), motion.end());
    while (firstFrame > 0 && motion[static_cast<std::size_t>(firstFrame - 1)] > threshold)
    {
      --firstFrame;
    }
    while (lastFrame + 1 < n && motion[static_cast<std::size_t>(lastFrame + 1)] > threshold)
    {
      ++lastFrame;
    }
  }
}

std::vector<FrameLabel> LabelFrames(const std::vector<PhonemeSegment>& segments,
  double firstFrameTime, double frameRate, int numberOfFrames)
{
  std::vector<FrameLabel> frames;
  int previousSegment = -2;
  std::size_t k = 0;
  for (int i = 0; i < numberOfFrames; ++i)
  {
    FrameLabel f;
    f.Frame = i;
    f.Time = firstFrameTime + (i + 0.5) / frameRate;
    while (k < segments.size() && segments[k].End <= f.Time)
    {
      ++k;
    }
    if (k < segments.size() && segments[k].Start <= f.Time)
    {
      f.Segment = static_cast<int>(k);
      f.Phoneme = segments[k].Label;
    }
    else
    {
      f.Phoneme = SilenceName;
    }
    // A new span starts where the segment changes (frames outside every
    // segment, Segment -1, form one silence span).
    f.IsViseme = i == 0 || f.Segment != previousSegment;
    previousSegment = f.Segment;
    frames.push_back(f);
  }
  return frames;
}

std::vector<Triphone> ExtractTriphones(const std::vector<FrameLabel>& frames)
{
  std::vector<Triphone> spans;
  for (const auto& f : frames)
  {
    if (f.IsViseme || spans.empty())
    {
      Triphone t;
      t.Phoneme = f.Phoneme;
      t.FirstFrame = f.Frame;
      t.Start = f.Time;
      spans.push_back(t);
    }
    spans.back().LastFrame = f.Frame;
    spans.back().End = f.Time;
  }
  for (std::size_t i = 0; i < spans.size(); ++i)
  {
    spans[i].Previous = i > 0 ? spans[i - 1].Phoneme : std::string(SilenceName);
    spans[i].Next = i + 1 < spans.size() ? spans[i + 1].Phoneme : std::string(SilenceName);
  }
  return spans;
}
} // namespace articulate
