// Optical flow against known displacements: two-channel maps (a smooth
// "radius" and a textured "texture", as the cylindrical maps of thesis 8.2)
// moved by a translation and by a small rotation-and-scale about the centre;
// the coarse-to-fine estimate finds the true flow (end-point error), warping
// B back by it reproduces A, composition adds flows; the .flo file round-trips
// with the Middlebury layout (tag, size, rows from the top, v downwards).
#include "ArticulateTestCheck.h"
#include "OpticalFlowEstimation.h"

#include <cmath>
#include <cstring>
#include <fstream>

using namespace articulate;

namespace
{
double Radius(double x, double y)
{
  return 80 + 6 * std::exp(-((x - 40) * (x - 40) + (y - 30) * (y - 30)) / 300.0) + 3 * std::sin(x / 9.0) * std::cos(y / 11.0);
}
double Texture(double x, double y)
{
  return 120 + 40 * std::sin(x / 3.1 + 0.7 * std::sin(y / 5.0)) * std::cos(y / 3.7) + 20 * std::sin((x + 2 * y) / 7.0);
}

// B(q) = A(M^-1 (q - c) + c - t): A moved by the similarity M about c, then by t.
FlowMap Make(int w, int h, double angle, double scale, double tx, double ty)
{
  FlowMap m;
  m.Width = w;
  m.Height = h;
  m.Channels.assign(2, std::vector<float>(static_cast<std::size_t>(w) * h));
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0, c = std::cos(angle), s = std::sin(angle);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const double qx = i - cx - tx, qy = j - cy - ty;
      const double x = (c * qx + s * qy) / scale + cx, y = (-s * qx + c * qy) / scale + cy;
      m.Channels[0][static_cast<std::size_t>(j) * w + i] = static_cast<float>(Radius(x, y));
      m.Channels[1][static_cast<std::size_t>(j) * w + i] = static_cast<float>(Texture(x, y));
    }
  return m;
}
} // namespace

int TestOpticalFlow(int, char*[])
{
  int failures = 0;
  const int w = 96, h = 72;
  const FlowMap a = Make(w, h, 0, 1, 0, 0);
  struct Case
  {
    const char* Name;
    double Angle, Scale, Tx, Ty;
  };
  for (const Case& k : { Case{ "translation (2.6, -1.3)", 0, 1, 2.6, -1.3 }, Case{ "rotation 2 deg, scale 1.02, shift 1.5", 0.0349, 1.02, 1.5, 0.8 } })
  {
    const FlowMap b = Make(w, h, k.Angle, k.Scale, k.Tx, k.Ty);
    FlowOptions options;
    const FlowField f = EstimateFlow(a, b, options);
    // The true flow: where A's cell p lies in B.
    const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0, c = std::cos(k.Angle), s = std::sin(k.Angle);
    double epe = 0;
    long n = 0;
    for (int j = 8; j < h - 8; ++j)
      for (int i = 8; i < w - 8; ++i)
      {
        const double px = i - cx, py = j - cy;
        const double qx = k.Scale * (c * px - s * py) + cx + k.Tx, qy = k.Scale * (s * px + c * py) + cy + k.Ty;
        const std::size_t cell = static_cast<std::size_t>(j) * w + i;
        epe += std::hypot(f.U[cell] - (qx - i), f.V[cell] - (qy - j));
        ++n;
      }
    epe /= n;
    const FlowMap back = WarpBack(b, f);
    double residue = 0;
    long m = 0;
    for (int j = 8; j < h - 8; ++j)
      for (int i = 8; i < w - 8; ++i)
      {
        const std::size_t cell = static_cast<std::size_t>(j) * w + i;
        if (back.Valid[cell])
        {
          residue += std::abs(back.Channels[1][cell] - a.Channels[1][cell]);
          ++m;
        }
      }
    std::printf("%s: mean end-point error %.4f px; B warped back differs from A by %.3f grey levels\n", k.Name, epe,
      residue / std::max(1L, m));
    // A window solves one translation: in the rotation-and-scale case the
    // flow varies by about 0.1 px across 5 x 5 cells, a bias it cannot follow.
    ARTICULATE_CHECK(failures, epe < 0.08 && residue / m < 1.0, k.Name << ": EPE " << epe << ", residue " << residue / m);
  }

  // Composition: (2, 1) then (0.5, -3) is (2.5, -2).
  FlowField ab, bc;
  ab.Width = bc.Width = w;
  ab.Height = bc.Height = h;
  ab.U.assign(static_cast<std::size_t>(w) * h, 2.0f);
  ab.V.assign(ab.U.size(), 1.0f);
  bc.U.assign(ab.U.size(), 0.5f);
  bc.V.assign(ab.U.size(), -3.0f);
  const FlowField ac = ComposeFlows(ab, bc);
  const std::size_t middle = static_cast<std::size_t>(h / 2) * w + w / 2;
  ARTICULATE_CHECK(failures, std::abs(ac.U[middle] - 2.5f) < 1e-5 && std::abs(ac.V[middle] + 2.0f) < 1e-5,
    "composition " << ac.U[middle] << ", " << ac.V[middle]);

  // .flo: round trip, and the layout as Middlebury specifies it.
  FlowField f;
  f.Width = 3;
  f.Height = 2;
  f.U = { 1, 2, 3, 4, 5, 6 };
  f.V = { -1, -2, -3, -4, -5, -6 };
  const std::string file = articulate_test::Output("flow.flo");
  WriteFlo(file, f);
  const FlowField back = ReadFlo(file);
  ARTICULATE_CHECK(failures, back.Width == 3 && back.Height == 2 && back.U == f.U && back.V == f.V, ".flo round trip");
  std::ifstream in(file, std::ios::binary);
  char tag[4];
  std::int32_t size[2];
  float first[2];
  in.read(tag, 4);
  in.read(reinterpret_cast<char*>(size), 8);
  in.read(reinterpret_cast<char*>(first), 8);
  // The file's first cell is the top-left: VTK row 1 (the top of 2), column 0; v downwards.
  ARTICULATE_CHECK(failures, std::memcmp(tag, "PIEH", 4) == 0 && size[0] == 3 && size[1] == 2 && first[0] == 4 && first[1] == 4,
    ".flo layout: " << std::string(tag, 4) << " " << size[0] << "x" << size[1] << " first (" << first[0] << ", " << first[1] << ")");
  bool refused = false;
  try
  {
    std::ofstream(articulate_test::Output("not.flo")) << "hello, world";
    ReadFlo(articulate_test::Output("not.flo"));
  }
  catch (const std::exception& e)
  {
    refused = std::string(e.what()).find("not a Middlebury .flo file") != std::string::npos;
  }
  ARTICULATE_CHECK(failures, refused, "a file that is not .flo");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
