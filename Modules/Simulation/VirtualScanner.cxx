#include "VirtualScanner.h"

#include "ArticulateArrayNames.h"
#include "ParametricHead.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkScannerCalibration.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace articulate
{
ScannerGeometry MakeScannerGeometry(int width, int height)
{
  ScannerGeometry g;
  g.Camera.Width = width;
  g.Camera.Height = height;
  g.Camera.Fx = g.Camera.Fy = 800.0 * width / 640.0;
  g.Camera.Cx = (width - 1) / 2.0;
  g.Camera.Cy = (height - 1) / 2.0;
  g.Projector.Width = 1024;
  g.Projector.Height = 768;
  g.Projector.Fx = g.Projector.Fy = 1400.0;
  g.Projector.Cx = 511.5;
  g.Projector.Cy = 383.5;
  // 200 mm to the right, turned about y to look at (0, 0, 400): X_p = R X_c + t.
  const double beta = std::atan2(200.0, 400.0);
  const double c = std::cos(beta), s = std::sin(beta);
  g.Projector.R = { c, 0, s, 0, 1, 0, -s, 0, c };
  const Vector3 centre = { 200.0, 0.0, 0.0 };
  for (int r = 0; r < 3; ++r)
  {
    g.Projector.T[r] = -(g.Projector.R[3 * r] * centre[0] + g.Projector.R[3 * r + 1] * centre[1] +
      g.Projector.R[3 * r + 2] * centre[2]);
  }
  return g;
}

void WriteCalibration(const ScannerGeometry& g, vtkScannerCalibration* calibration)
{
  calibration->SetCameraSize(g.Camera.Width, g.Camera.Height);
  calibration->SetCameraFocalLength(g.Camera.Fx, g.Camera.Fy);
  calibration->SetCameraPrincipalPoint(g.Camera.Cx, g.Camera.Cy);
  calibration->SetProjectorSize(g.Projector.Width, g.Projector.Height);
  calibration->SetProjectorFocalLength(g.Projector.Fx, g.Projector.Fy);
  calibration->SetProjectorPrincipalPoint(g.Projector.Cx, g.Projector.Cy);
  calibration->SetCodedAxis(vtkScannerCalibration::CODED_X);
  calibration->SetProjectorRotation(g.Projector.R.data());
  calibration->SetProjectorTranslation(g.Projector.T[0], g.Projector.T[1], g.Projector.T[2]);
}

double DefaultAlbedo(int region)
{
  static const double byRegion[] = { 0.6, 0.5, 0.5, 0.6, 0.6, 0.9, 0.45, 0.12 };
  return byRegion[std::min(7, std::max(0, region))];
}

namespace
{
template <typename Array, typename Value>
void AddArray(vtkImageData* image, const char* name, int components, const std::vector<Value>& values)
{
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  image->GetPointData()->AddArray(a);
}
} // namespace

void ScanFrameToImage(const ScanFrame& frame, vtkImageData* image)
{
  image->Initialize();
  image->SetExtent(0, frame.Width - 1, 0, frame.Height - 1, 0, 0);
  image->SetSpacing(1, 1, 1);
  image->SetOrigin(0, 0, 0);
  AddArray<vtkUnsignedCharArray>(image, names::Texture, 1, frame.Texture);
  AddArray<vtkUnsignedCharArray>(image, names::Valid, 1, frame.Valid);
  AddArray<vtkFloatArray>(image, names::Coordinates, 3, frame.Coordinates);
  AddArray<vtkFloatArray>(image, names::TrueCoordinates, 3, frame.TrueCoordinates);
  AddArray<vtkFloatArray>(image, names::TrueCorrespondence, 3, frame.TrueCorrespondence);
  AddArray<vtkUnsignedCharArray>(image, articulate::names::TrueRegion, 1, frame.TrueRegion);
  AddArray<vtkUnsignedCharArray>(image, articulate::names::Shadow, 1, frame.Shadow);
  image->GetPointData()->SetActiveScalars(names::Texture);
}

namespace
{
// The standard normal quantile (Acklam's rational approximation, relative
// error below 1.2e-9), for the noise table below.
double NormalQuantile(double p)
{
  static const double a[] = { -3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
    1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00 };
  static const double b[] = { -5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
    6.680131188771972e+01, -1.328068155288572e+01 };
  static const double c[] = { -7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
    -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00 };
  static const double d[] = { 7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
    3.754408661907416e+00 };
  if (p < 0.02425 || p > 1 - 0.02425)
  {
    const double q = std::sqrt(-2 * std::log(p < 0.5 ? p : 1 - p));
    const double x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
      ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    return p < 0.5 ? x : -x;
  }
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
    (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

// Camera noise for every pixel of every frame: splitmix64, and Gaussian
// values from a table of 65,536 normal quantiles (tails cut at 4.3 sigma;
// grey-level noise needs no more), four per random number. Box-Muller's
// logarithm and sine took a tenth of a pattern-level frame; before that,
// std::normal_distribution over mt19937 took half of a scan frame's time.
// Seeded, so frames are reproducible.
class PixelNoise
{
public:
  explicit PixelNoise(unsigned seed)
    : State(0x9E3779B97F4A7C15ull * (seed + 1ull))
  {
  }
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform()
  {
    return (static_cast<double>(this->Next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); // (0, 1)
  }
  double Gauss()
  {
    static const std::vector<float> quantiles = [] {
      std::vector<float> q(65536);
      for (std::size_t i = 0; i < q.size(); ++i)
      {
        q[i] = static_cast<float>(NormalQuantile((i + 0.5) / 65536.0));
      }
      return q;
    }();
    if (this->Left == 0)
    {
      this->Bits = this->Next();
      this->Left = 4;
    }
    --this->Left;
    const float x = quantiles[this->Bits & 0xFFFFu];
    this->Bits >>= 16;
    return x;
  }

private:
  std::uint64_t State;
  std::uint64_t Bits = 0;
  int Left = 0;
};
} // namespace

SurfaceView ViewSurface(const std::vector<Vector3>& points, const std::vector<Triangle>& triangles,
  const std::vector<int>& regions, const std::vector<double>& albedo, const ScannerGeometry& g)
{
  SurfaceView view;
  ViewSurface(points, triangles, regions, albedo, g, view);
  return view;
}

void ViewSurface(const std::vector<Vector3>& points, const std::vector<Triangle>& triangles,
  const std::vector<int>& regions, const std::vector<double>& albedo, const ScannerGeometry& g, SurfaceView& view)
{
  // Each thread keeps its raster buffers from view to view.
  thread_local RasterImage camera, projector;
  RasterizeMesh(points, triangles, g.Camera, camera);
  // The projector's shadow map needs no more detail than the camera resolves:
  // its focal length no longer than the camera's (0.57 of the projector's
  // 1400 px at 640 wide, less for smaller cameras).
  PinholeView lamp = g.Projector;
  const double scale = std::min(1.0, g.Camera.Fx / g.Projector.Fx);
  lamp.Width = std::max(16, static_cast<int>(std::lround(g.Projector.Width * scale)));
  lamp.Height = std::max(12, static_cast<int>(std::lround(g.Projector.Height * scale)));
  lamp.Fx *= scale;
  lamp.Fy *= scale;
  lamp.Cx = (g.Projector.Cx + 0.5) * scale - 0.5;
  lamp.Cy = (g.Projector.Cy + 0.5) * scale - 0.5;
  RasterizeMesh(points, triangles, lamp, projector);
  view.Width = g.Camera.Width;
  view.Height = g.Camera.Height;
  const std::size_t n = static_cast<std::size_t>(view.Width) * view.Height;
  view.Triangle.assign(n, -1);
  view.B1.assign(n, 0.0f);
  view.B2.assign(n, 0.0f);
  view.Point.assign(n, Vector3{ 0.0, 0.0, 0.0 });
  view.Lit.assign(n, 0);
  view.Incidence.assign(n, 0.0f);
  view.Albedo.assign(n, 0.0f);
  view.ProjectorU.assign(n, -1.0f);
  view.ProjectorV.assign(n, -1.0f);
  view.Region.assign(n, 255);
  // The projector's centre in camera coordinates: C = -R^T t.
  const auto& R = g.Projector.R;
  const auto& T = g.Projector.T;
  const Vector3 lampCentre = { -(R[0] * T[0] + R[3] * T[1] + R[6] * T[2]),
    -(R[1] * T[0] + R[4] * T[1] + R[7] * T[2]), -(R[2] * T[0] + R[5] * T[1] + R[8] * T[2]) };
  for (int v = 0; v < view.Height; ++v)
  {
    for (int u = 0; u < view.Width; ++u)
    {
      const std::size_t c = static_cast<std::size_t>(v) * view.Width + u; // camera image order
      const std::size_t k = static_cast<std::size_t>(view.Height - 1 - v) * view.Width + u; // VTK order
      const int t = camera.Triangle[c];
      if (t < 0)
      {
        continue;
      }
      const auto& tri = triangles[static_cast<std::size_t>(t)];
      const double b1 = camera.U[c], b2 = camera.V[c], b0 = 1.0 - b1 - b2;
      Vector3 p, e1, e2;
      for (int a = 0; a < 3; ++a)
      {
        p[a] = b0 * points[tri[0]][a] + b1 * points[tri[1]][a] + b2 * points[tri[2]][a];
        e1[a] = points[tri[1]][a] - points[tri[0]][a];
        e2[a] = points[tri[2]][a] - points[tri[0]][a];
      }
      Vector3 normal = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0] };
      double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
      length = length > 0 ? length : 1.0;
      // Facing the camera (at the origin).
      const double facing = -(normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2]);
      for (auto& x : normal)
      {
        x = (facing < 0 ? -x : x) / length;
      }
      // Lit by the projector? Seen from it, nearest, and not at grazing light.
      const Vector3 q = lamp.ToView(p);
      bool lit = false;
      if (q[2] > 0)
      {
        double pu, pv;
        lamp.Project(q, pu, pv);
        const int iu = static_cast<int>(std::lround(pu)), iv = static_cast<int>(std::lround(pv));
        if (iu >= 0 && iv >= 0 && iu < lamp.Width && iv < lamp.Height)
        {
          // 1 mm over the shadow map's depth, scaled with its pixel size: more
          // than a map pixel's depth step on a face at 40 cm.
          lit = q[2] <= projector.Depth[static_cast<std::size_t>(iv) * lamp.Width + iu] + 1.0 / scale;
        }
        double fu, fv;
        g.Projector.Project(g.Projector.ToView(p), fu, fv);
        view.ProjectorU[k] = static_cast<float>(fu);
        view.ProjectorV[k] = static_cast<float>(fv);
      }
      Vector3 toLamp = { lampCentre[0] - p[0], lampCentre[1] - p[1], lampCentre[2] - p[2] };
      const double d = std::sqrt(toLamp[0] * toLamp[0] + toLamp[1] * toLamp[1] + toLamp[2] * toLamp[2]);
      const double incidence = (normal[0] * toLamp[0] + normal[1] * toLamp[1] + normal[2] * toLamp[2]) / d;
      view.Triangle[k] = t;
      view.B1[k] = static_cast<float>(b1);
      view.B2[k] = static_cast<float>(b2);
      view.Point[k] = p;
      view.Lit[k] = lit ? 1 : 0;
      view.Incidence[k] = static_cast<float>(lit ? std::max(0.0, incidence) : 0.0);
      view.Albedo[k] = static_cast<float>(b0 * albedo[tri[0]] + b1 * albedo[tri[1]] + b2 * albedo[tri[2]]);
      view.Region[k] = static_cast<std::uint8_t>(regions[tri[0]]);
    }
  }
}

ScanFrame SimulateScanFrame(const std::vector<Vector3>& points, const std::vector<Triangle>& triangles,
  const std::vector<int>& regions, const std::vector<double>& albedo, const ScannerGeometry& g,
  const ScanOptions& o)
{
  return SimulateScanFrame(ViewSurface(points, triangles, regions, albedo, g), o);
}

ScanFrame SimulateScanFrame(const SurfaceView& view, const ScanOptions& o)
{
  ScanFrame f;
  f.Width = view.Width;
  f.Height = view.Height;
  const std::size_t n = static_cast<std::size_t>(f.Width) * f.Height;
  f.Texture.assign(n, 0);
  f.Valid.assign(n, 0);
  f.Coordinates.assign(3 * n, 0.0f);
  f.TrueCoordinates.assign(3 * n, 0.0f);
  f.TrueCorrespondence.assign(3 * n, 0.0f);
  f.TrueRegion.assign(n, 255);
  f.Shadow.assign(n, 0);
  PixelNoise noise(o.Seed);
  // In camera image order, as the noise has always been drawn.
  for (int v = 0; v < f.Height; ++v)
  {
    for (int u = 0; u < f.Width; ++u)
    {
      const std::size_t k = static_cast<std::size_t>(f.Height - 1 - v) * f.Width + u; // VTK order
      const int t = view.Triangle[k];
      // Background: black, like the room behind the actor.
      if (t < 0)
      {
        f.TrueCorrespondence[3 * k] = -1.0f;
        f.Texture[k] = static_cast<std::uint8_t>(std::min(255.0, std::max(0.0, 4.0 + o.TextureNoise * noise.Gauss())));
        continue;
      }
      const auto& p = view.Point[k];
      const bool lit = view.Lit[k] != 0;
      const double incidence = view.Incidence[k];
      const double shade = o.Ambient + (1.0 - o.Ambient) * incidence;
      f.Texture[k] = static_cast<std::uint8_t>(std::min(
        255.0, std::max(0.0, std::round(255.0 * view.Albedo[k] * shade + o.TextureNoise * noise.Gauss()))));
      const int region = view.Region[k];
      f.TrueRegion[k] = static_cast<std::uint8_t>(region);
      f.Shadow[k] = lit ? 0 : 1;
      for (int x = 0; x < 3; ++x)
      {
        f.TrueCoordinates[3 * k + x] = static_cast<float>(p[x]);
      }
      f.TrueCorrespondence[3 * k] = static_cast<float>(t); // exact below 2^24 triangles
      f.TrueCorrespondence[3 * k + 1] = view.B1[k];
      f.TrueCorrespondence[3 * k + 2] = view.B2[k];
      if (!lit || incidence < o.MinimumIncidence)
      {
        continue;
      }
      const bool mouth = region == RegionTeeth || region == RegionTongue || region == RegionMouthCavity;
      const double error = mouth ? (noise.Uniform() < 0.5 ? -1.0 : 1.0) * (5.0 + 20.0 * noise.Uniform())
                                 : o.DepthNoise * noise.Gauss();
      const double range = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      for (int x = 0; x < 3; ++x)
      {
        f.Coordinates[3 * k + x] = static_cast<float>(p[x] + error * p[x] / range);
      }
      f.Valid[k] = 1;
    }
  }
  return f;
}

std::vector<std::uint8_t> RenderCameraImage(const SurfaceView& view, const std::vector<float>& pattern,
  int projectorWidth, int projectorHeight, const CameraOptions& o)
{
  const int w = view.Width, h = view.Height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  thread_local std::vector<float> radiance, rows; // kept from image to image
  radiance.assign(n, 4.0f);                        // the dark room behind the actor
  for (std::size_t k = 0; k < n; ++k)
  {
    if (view.Triangle[k] < 0)
    {
      continue;
    }
    double light = 0.0;
    if (view.Lit[k])
    {
      // Bilinear in the projector image (its pixels are centred on integers).
      const double pu = std::min(projectorWidth - 1.0, std::max(0.0, static_cast<double>(view.ProjectorU[k])));
      const double pv = std::min(projectorHeight - 1.0, std::max(0.0, static_cast<double>(view.ProjectorV[k])));
      const int iu = std::min(projectorWidth - 2, static_cast<int>(pu)), iv = std::min(projectorHeight - 2, static_cast<int>(pv));
      const double fu = pu - iu, fv = pv - iv;
      const float* row = pattern.data() + static_cast<std::size_t>(iv) * projectorWidth + iu;
      const double top = (1 - fu) * row[0] + fu * row[1];
      const double bottom = (1 - fu) * row[projectorWidth] + fu * row[projectorWidth + 1];
      light = view.Incidence[k] * ((1 - fv) * top + fv * bottom) / 255.0;
    }
    radiance[k] = static_cast<float>(255.0 * view.Albedo[k] * (o.Ambient + (1.0 - o.Ambient) * light));
  }
  if (o.Defocus > 0)
  {
    // Separable Gaussian, 3 sigma each side, edges clamped.
    const int r = std::max(1, static_cast<int>(std::ceil(3 * o.Defocus)));
    std::vector<float> kernel(static_cast<std::size_t>(2 * r + 1));
    float sum = 0.0f;
    for (int i = -r; i <= r; ++i)
    {
      kernel[static_cast<std::size_t>(i + r)] = static_cast<float>(std::exp(-0.5 * i * i / (o.Defocus * o.Defocus)));
      sum += kernel[static_cast<std::size_t>(i + r)];
    }
    for (auto& x : kernel)
    {
      x /= sum;
    }
    rows.resize(n);
    for (int j = 0; j < h; ++j)
    {
      const float* in = radiance.data() + static_cast<std::size_t>(j) * w;
      float* out = rows.data() + static_cast<std::size_t>(j) * w;
      for (int i = 0; i < w; ++i)
      {
        float acc = 0.0f;
        for (int q = -r; q <= r; ++q)
        {
          acc += kernel[static_cast<std::size_t>(q + r)] * in[std::min(w - 1, std::max(0, i + q))];
        }
        out[i] = acc;
      }
    }
    for (int j = 0; j < h; ++j)
    {
      float* out = radiance.data() + static_cast<std::size_t>(j) * w;
      for (int i = 0; i < w; ++i)
      {
        float acc = 0.0f;
        for (int q = -r; q <= r; ++q)
        {
          acc += kernel[static_cast<std::size_t>(q + r)] * rows[static_cast<std::size_t>(std::min(h - 1, std::max(0, j + q))) * w + i];
        }
        out[i] = acc;
      }
    }
  }
  PixelNoise noise(o.Seed);
  std::vector<std::uint8_t> image(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    image[k] = static_cast<std::uint8_t>(std::min(255.0, std::max(0.0, std::round(radiance[k] + o.Noise * noise.Gauss()))));
  }
  return image;
}
} // namespace articulate
