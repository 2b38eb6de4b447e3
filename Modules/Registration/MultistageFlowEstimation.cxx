#include "MultistageFlowEstimation.h"

#include "RegistrationQuality.h"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace articulate
{
namespace
{
FlowField ZeroFlow(int w, int h)
{
  return ConstantFlow(w, h, 0.0, 0.0);
}

void CheckSize(const FlowMap& m, const FlowMap& k, int i)
{
  if (m.Width != k.Width || m.Height != k.Height || m.Channels.size() != k.Channels.size())
  {
    throw std::runtime_error("frame " + std::to_string(i) + " is a " + std::to_string(m.Width) + "x" +
      std::to_string(m.Height) + " map, the local reference " + std::to_string(k.Width) + "x" + std::to_string(k.Height));
  }
}

bool IsValid(const FlowMap& m, std::size_t c)
{
  return m.Valid.empty() || m.Valid[c];
}

// The texture of `m` brought to the mean and spread of `reference`'s over
// the cells both see (the light differs from frame to frame).
void EqualizeLuminosity(FlowMap& m, const FlowMap& reference, int channel)
{
  if (channel < 0 || static_cast<std::size_t>(channel) >= m.Channels.size())
  {
    return;
  }
  const std::vector<float>& x = m.Channels[static_cast<std::size_t>(channel)];
  const std::vector<float>& y = reference.Channels[static_cast<std::size_t>(channel)];
  double sx = 0, sxx = 0, sy = 0, syy = 0;
  long n = 0;
  for (std::size_t c = 0; c < x.size(); ++c)
  {
    if (IsValid(m, c) && IsValid(reference, c))
    {
      sx += x[c];
      sxx += static_cast<double>(x[c]) * x[c];
      sy += y[c];
      syy += static_cast<double>(y[c]) * y[c];
      ++n;
    }
  }
  if (n < 16)
  {
    return;
  }
  const double mx = sx / n, my = sy / n;
  const double dx = std::sqrt(std::max(1e-12, sxx / n - mx * mx)), dy = std::sqrt(std::max(1e-12, syy / n - my * my));
  std::vector<float>& out = m.Channels[static_cast<std::size_t>(channel)];
  for (float& v : out)
  {
    v = static_cast<float>((v - mx) * dy / dx + my);
  }
}

// The map blurred with a Gaussian of sigma cells over its valid cells.
FlowMap BlurMap(const FlowMap& m, double sigma)
{
  if (sigma <= 0)
  {
    return m;
  }
  const int radius = static_cast<int>(std::ceil(3 * sigma)), w = m.Width, h = m.Height;
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  for (int d = -radius; d <= radius; ++d)
  {
    kernel[static_cast<std::size_t>(d + radius)] = std::exp(-0.5 * d * d / (sigma * sigma));
  }
  FlowMap out = m;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<double> value(n), weight(n);
  for (std::size_t ch = 0; ch < m.Channels.size(); ++ch)
  {
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        double s = 0, sw = 0;
        for (int d = -radius; d <= radius; ++d)
        {
          const int x = i + d;
          const std::size_t c = static_cast<std::size_t>(j) * w + x;
          if (x >= 0 && x < w && IsValid(m, c))
          {
            s += kernel[static_cast<std::size_t>(d + radius)] * m.Channels[ch][c];
            sw += kernel[static_cast<std::size_t>(d + radius)];
          }
        }
        value[static_cast<std::size_t>(j) * w + i] = s;
        weight[static_cast<std::size_t>(j) * w + i] = sw;
      }
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
      {
        const std::size_t c0 = static_cast<std::size_t>(j) * w + i;
        if (!IsValid(m, c0))
        {
          continue;
        }
        double s = 0, sw = 0;
        for (int d = -radius; d <= radius; ++d)
        {
          const int y = j + d;
          if (y >= 0 && y < h)
          {
            s += kernel[static_cast<std::size_t>(d + radius)] * value[static_cast<std::size_t>(y) * w + i];
            sw += kernel[static_cast<std::size_t>(d + radius)] * weight[static_cast<std::size_t>(y) * w + i];
          }
        }
        out.Channels[ch][c0] = sw > 0 ? static_cast<float>(s / sw) : m.Channels[ch][c0];
      }
  }
  return out;
}

// In-place 2D FFT (rows, then columns) of a W x H complex image.
void Fft2(std::vector<std::complex<double>>& data, int w, int h, bool inverse)
{
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> line, out;
  for (int j = 0; j < h; ++j)
  {
    line.assign(data.begin() + static_cast<std::ptrdiff_t>(j) * w, data.begin() + static_cast<std::ptrdiff_t>(j + 1) * w);
    inverse ? fft.inv(out, line) : fft.fwd(out, line);
    std::copy(out.begin(), out.end(), data.begin() + static_cast<std::ptrdiff_t>(j) * w);
  }
  line.resize(static_cast<std::size_t>(h));
  for (int i = 0; i < w; ++i)
  {
    for (int j = 0; j < h; ++j)
    {
      line[static_cast<std::size_t>(j)] = data[static_cast<std::size_t>(j) * w + i];
    }
    inverse ? fft.inv(out, line) : fft.fwd(out, line);
    for (int j = 0; j < h; ++j)
    {
      data[static_cast<std::size_t>(j) * w + i] = out[static_cast<std::size_t>(j)];
    }
  }
}

std::vector<std::complex<double>> Windowed(const FlowMap& m, int channel)
{
  const std::vector<float>& x = m.Channels[static_cast<std::size_t>(channel)];
  double sum = 0;
  long n = 0;
  for (std::size_t c = 0; c < x.size(); ++c)
  {
    if (IsValid(m, c))
    {
      sum += x[c];
      ++n;
    }
  }
  const double mean = n ? sum / n : 0.0;
  std::vector<std::complex<double>> out(x.size());
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < m.Height; ++j)
  {
    const double wy = 0.5 - 0.5 * std::cos(2 * pi * (j + 0.5) / m.Height);
    for (int i = 0; i < m.Width; ++i)
    {
      const double wx = 0.5 - 0.5 * std::cos(2 * pi * (i + 0.5) / m.Width);
      const std::size_t c = static_cast<std::size_t>(j) * m.Width + i;
      out[c] = wx * wy * ((IsValid(m, c) ? x[c] : mean) - mean);
    }
  }
  return out;
}
} // namespace

FlowField ConstantFlow(int width, int height, double du, double dv)
{
  FlowField f;
  f.Width = width;
  f.Height = height;
  f.U.assign(static_cast<std::size_t>(width) * height, static_cast<float>(du));
  f.V.assign(f.U.size(), static_cast<float>(dv));
  return f;
}

void PhaseCorrelation(const FlowMap& a, const FlowMap& b, int channel, double& du, double& dv)
{
  if (a.Width != b.Width || a.Height != b.Height || channel < 0 ||
    static_cast<std::size_t>(channel) >= a.Channels.size() || static_cast<std::size_t>(channel) >= b.Channels.size())
  {
    throw std::runtime_error("phase correlation needs two maps of the same size with channel " + std::to_string(channel));
  }
  const int w = a.Width, h = a.Height;
  std::vector<std::complex<double>> fa = Windowed(a, channel), fb = Windowed(b, channel);
  Fft2(fa, w, h, false);
  Fft2(fb, w, h, false);
  // B = A moved by d: FB conj(FA) = |FA|^2 exp(-i w.d), whose inverse peaks at +d.
  // The whitened spectrum weighted by a Gaussian (sigma 1 cell in space): the
  // highest frequencies, whose phase the maps' resampling distorts, would
  // otherwise pull the peak to the nearest whole cell.
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < h; ++j)
  {
    const double fy = (j <= h / 2 ? j : j - h) / static_cast<double>(h);
    for (int i = 0; i < w; ++i)
    {
      const double fx = (i <= w / 2 ? i : i - w) / static_cast<double>(w);
      const std::size_t c = static_cast<std::size_t>(j) * w + i;
      const std::complex<double> r = fb[c] * std::conj(fa[c]);
      const double magnitude = std::abs(r);
      fa[c] = magnitude > 1e-12 ? r / magnitude * std::exp(-2 * pi * pi * (fx * fx + fy * fy)) : 0.0;
    }
  }
  Fft2(fa, w, h, true);
  std::size_t best = 0;
  for (std::size_t c = 1; c < fa.size(); ++c)
  {
    if (fa[c].real() > fa[best].real())
    {
      best = c;
    }
  }
  const int bi = static_cast<int>(best % static_cast<std::size_t>(w)), bj = static_cast<int>(best / static_cast<std::size_t>(w));
  auto at = [&](int i, int j) { return fa[static_cast<std::size_t>((j + h) % h) * w + static_cast<std::size_t>((i + w) % w)].real(); };
  // A parabola through the peak and its neighbours, along each axis.
  auto vertex = [](double l, double c, double r) {
    const double d = l - 2 * c + r;
    return std::abs(d) > 1e-12 ? std::max(-0.5, std::min(0.5, 0.5 * (l - r) / d)) : 0.0;
  };
  double x = bi + vertex(at(bi - 1, bj), at(bi, bj), at(bi + 1, bj));
  double y = bj + vertex(at(bi, bj - 1), at(bi, bj), at(bi, bj + 1));
  du = x >= w / 2.0 ? x - w : x;
  dv = y >= h / 2.0 ? y - h : y;
}

FlowField AlignToReference(const FlowMap& reference, const FlowMap& local, const FlowField* pre, const MultistageOptions& o)
{
  if (local.Width != reference.Width || local.Height != reference.Height || local.Channels.size() != reference.Channels.size())
  {
    throw std::runtime_error("the local reference is a " + std::to_string(local.Width) + "x" + std::to_string(local.Height) +
      " map, the global reference " + std::to_string(reference.Width) + "x" + std::to_string(reference.Height));
  }
  FlowField preAlignment;
  if (pre)
  {
    preAlignment = *pre;
  }
  else
  {
    double du = 0, dv = 0;
    if (o.TextureChannel >= 0)
    {
      PhaseCorrelation(reference, local, o.TextureChannel, du, dv);
    }
    preAlignment = ConstantFlow(reference.Width, reference.Height, du, dv);
  }
  FlowMap warped = WarpBack(local, preAlignment);
  if (o.EqualizeLuminosity)
  {
    EqualizeLuminosity(warped, reference, o.TextureChannel);
  }
  FlowOptions between = o.Flow;
  between.Smoothness = o.AlignmentSmoothness;
  const FlowField remaining = EstimateFlow(reference, warped, between);
  return ComposeFlows(remaining, preAlignment);
}

FlowField MultistageStep(const FlowMap& fk, const FlowMap& previous, const FlowField& previousFlow, const FlowMap& fi,
  const MultistageOptions& o)
{
  FlowField flow;
  if (o.Mode == MultistageOptions::AbsoluteOnly)
  {
    flow = EstimateFlow(fk, fi, o.Flow);
  }
  else
  {
    const FlowField relative = EstimateFlow(previous, fi, o.Flow);
    const FlowField approximation = ComposeFlows(previousFlow, relative); // P_i, Eq. 8.7
    if (o.Mode == MultistageOptions::RelativeOnly)
    {
      flow = approximation;
    }
    else if (o.Mode == MultistageOptions::Literal)
    {
      FlowMap prewarped = BlurMap(WarpBack(fi, approximation), o.Blur); // f_i^(1)
      if (o.EqualizeLuminosity)
      {
        EqualizeLuminosity(prewarped, fk, o.TextureChannel);
      }
      const FlowField correction = EstimateFlow(fk, prewarped, o.Flow); // F_{k->i}
      flow = ComposeFlows(correction, approximation);                   // Eq. 8.10
    }
    else
    {
      // The correction F_{k->i} from f_k to f_i^(1) (f_i warped back by
      // P_i) is what the finest levels' warping iterations find when
      // they start at P_i (FlowOptions::RefinementLevels), and they
      // compose it with P_i exactly (Eq. 8.10) without resampling f_i
      // twice.
      FlowMap equalized = fi;
      if (o.EqualizeLuminosity)
      {
        EqualizeLuminosity(equalized, fk, o.TextureChannel);
      }
      flow = EstimateFlow(fk, equalized, o.Flow, &approximation);
    }
  }
  return flow;
}

InductionState StartInduction(const FlowMap& fk)
{
  InductionState state;
  state.Last = fk;
  state.LastFlow = ZeroFlow(fk.Width, fk.Height);
  return state;
}

FlowField InductionStep(const FlowMap& fk, const std::vector<EyeVertex>& eyes, InductionState& state, FlowMap fi,
  const MultistageOptions& o)
{
  auto looksClosed = [&](const FlowField& flow) {
    return !eyes.empty() && EyesLookClosed(fk, eyes, fi, flow, o.TextureChannel, o.Eyes);
  };
  FlowField flow = state.Holding ? MultistageStep(fk, state.Held, state.HeldFlow, fi, o)
                                 : MultistageStep(fk, state.Last, state.LastFlow, fi, o);
  bool closed = looksClosed(flow);
  if (closed && state.Holding)
  {
    FlowField fromLast = MultistageStep(fk, state.Last, state.LastFlow, fi, o);
    if (!looksClosed(fromLast))
    {
      flow = std::move(fromLast);
      closed = false;
    }
  }
  if (closed && !state.Holding)
  {
    // The hold begins: the frame just before is the last open one.
    state.Held = std::move(state.Last);
    state.HeldFlow = std::move(state.LastFlow);
  }
  else if (!closed && state.Holding)
  {
    state.Held = FlowMap();
    state.HeldFlow = FlowField();
  }
  state.Holding = closed;
  state.Last = std::move(fi);
  state.LastFlow = flow;
  return flow;
}

bool HasValidCell(const FlowMap& map)
{
  return map.Valid.empty() || std::any_of(map.Valid.begin(), map.Valid.end(), [](std::uint8_t v) { return v != 0; });
}

void RegisterSequence(int first, int last, int k, const std::function<FlowMap(int)>& frame,
  const std::function<void(int, const FlowField&)>& done, const MultistageOptions& o)
{
  if (first > last || k < first || k > last)
  {
    throw std::runtime_error("the local reference " + std::to_string(k) + " is not a frame of " + std::to_string(first) +
      ".." + std::to_string(last));
  }
  const FlowMap fk = frame(k);
  const std::vector<EyeVertex> eyes =
    o.HoldAcrossClosedEyes && o.TextureChannel >= 0 ? FindEyeVertices(fk, o.TextureChannel, o.Eyes) : std::vector<EyeVertex>();
  done(k, ZeroFlow(fk.Width, fk.Height)); // Eq. 8.8
  for (const int step : { +1, -1 })
  {
    InductionState state = StartInduction(fk);
    for (int i = k + step; i >= first && i <= last; i += step)
    {
      FlowMap fi = frame(i);
      CheckSize(fi, fk, i);
      if (!HasValidCell(fi))
      {
        done(i, state.GroundFlow()); // nothing to follow: the next frame steps from the last one seen
        continue;
      }
      done(i, InductionStep(fk, eyes, state, std::move(fi), o));
    }
  }
}
} // namespace articulate
