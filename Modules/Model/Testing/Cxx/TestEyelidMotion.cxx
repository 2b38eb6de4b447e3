// The eyelid motion (thesis 12.2, Fig. 12.2) learned from blinks of the
// virtual actor, against the actor's own lids: the opening found, the order
// the lid covers it in, the shut lid's displacement, a half-closed eye drawn
// from them against the actor's half-closed eye, gaze by texture
// displacement, the lid following a downward gaze, the model arrays' round
// trip and bad input.
#include "ArticulateArrayNames.h"
#include "ArticulateEyeSchedule.h"
#include "ArticulateTestCheck.h"
#include "EyelidMotion.h"
#include "MeshNormals.h"
#include "ParametricHead.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <random>

namespace
{
using articulate::ParametricHead;

Eigen::VectorXd ShapeOf(const std::vector<ParametricHead::Point>& points)
{
  Eigen::VectorXd s(3 * static_cast<Eigen::Index>(points.size()));
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      s(3 * static_cast<Eigen::Index>(v) + c) = points[v][static_cast<std::size_t>(c)];
    }
  }
  return s;
}

Eigen::VectorXd TextureOf(const std::vector<double>& albedo)
{
  Eigen::VectorXd t(static_cast<Eigen::Index>(albedo.size()));
  for (std::size_t v = 0; v < albedo.size(); ++v)
  {
    t(static_cast<Eigen::Index>(v)) = 255.0 * albedo[v];
  }
  return t;
}

double RMSOver(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::vector<Eigen::Index>& vertices, int dim)
{
  double sum = 0.0;
  for (Eigen::Index v : vertices)
  {
    sum += (a.segment(dim * v, dim) - b.segment(dim * v, dim)).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(vertices.size()));
}

// The darkness-weighted centre of the pupil (the opening's darkest texture:
// the iris fills the opening's height, so it leaves it as it moves up or down).
Eigen::Vector3d DarkCentre(const Eigen::VectorXd& texture, const Eigen::VectorXd& shape, const std::vector<Eigen::Index>& opening, int eye, const std::vector<int>& eyeOf)
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double weights = 0.0;
  for (std::size_t i = 0; i < opening.size(); ++i)
  {
    if (eyeOf[i] != eye)
    {
      continue;
    }
    const double w = std::max(0.0, 60.0 - texture(opening[i]));
    centre += w * shape.segment<3>(3 * opening[i]);
    weights += w;
  }
  return centre / weights;
}
} // namespace

int TestEyelidMotion(int, char*[])
{
  int failures = 0;
  using namespace articulate;
  // A grid of 1.25 mm, finer than the default's 2.5, so that an eye opening
  // is several vertices high and a vertical gaze can be seen.
  articulate::HeadOptions fine;
  fine.PhiStep = fine.HeightStep = 1.25;
  const ParametricHead head(fine);
  const articulate::Articulation rest{};
  const Eigen::VectorXd open = ShapeOf(head.Articulate(rest, 0.0)), shut = ShapeOf(head.Articulate(rest, 1.0));
  const Eigen::VectorXd openTexture = TextureOf(head.Albedo(0.0));
  const Eigen::Index n = openTexture.size();

  // The truth: the opening is what the shut lid moves; a vertex is covered
  // from the closure where the actor's lid first moves it.
  std::vector<Eigen::Index> truthOpening;
  std::vector<double> truthOrder(static_cast<std::size_t>(n), -1.0);
  for (double c = 0.0; c <= 1.0 + 1e-9; c += 0.01)
  {
    const Eigen::VectorXd s = ShapeOf(head.Articulate(rest, c));
    for (Eigen::Index v = 0; v < n; ++v)
    {
      if (truthOrder[static_cast<std::size_t>(v)] < 0 && (s.segment<3>(3 * v) - open.segment<3>(3 * v)).norm() > 1e-6)
      {
        truthOrder[static_cast<std::size_t>(v)] = c;
        truthOpening.push_back(v);
      }
    }
  }
  std::printf("the actor's eye openings: %zu vertices of %lld\n", truthOpening.size(), static_cast<long long>(n));

  // Recorded blinks: 40 frames a second around each blink, the mouth
  // speaking (random articulations), the texture with camera noise; a frame
  // is closed where the registration would flag it (over a third covered).
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 3.0), jitter(0.0, 0.05);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<RecordedBlink> blinks;
  std::vector<bool> mouth(static_cast<std::size_t>(n), false);
  for (int b = 0; b < 6; ++b)
  {
    const double start = 0.0113 * b; // blinks caught at other phases of the frame clock
    RecordedBlink blink;
    int opens = 0;
    blink.OpenShape = Eigen::VectorXd::Zero(3 * n);
    blink.OpenTexture = Eigen::VectorXd::Zero(n);
    for (double t = start - 0.1; t < start + BlinkDuration + 0.1; t += 0.025)
    {
      articulate::Articulation a{};
      a[0] = 0.4 * unit(random);
      a[1] = 0.6 * unit(random);
      const double c = EyelidClosureAt(t, { start });
      Eigen::VectorXd s = ShapeOf(head.Articulate(a, c));
      Eigen::VectorXd texture = TextureOf(head.Albedo(c));
      const Eigen::VectorXd speaking = ShapeOf(head.Articulate(a, 0.0));
      for (Eigen::Index v = 0; v < n; ++v)
      {
        texture(v) += noise(random);
        for (int k = 0; k < 3; ++k)
        {
          s(3 * v + k) += jitter(random);
        }
        mouth[static_cast<std::size_t>(v)] =
          mouth[static_cast<std::size_t>(v)] || (speaking.segment<3>(3 * v) - open.segment<3>(3 * v)).norm() > 1e-6;
      }
      if (c > 1.0 / 3.0)
      {
        blink.ClosedShapes.push_back(s);
        blink.ClosedTextures.push_back(texture);
      }
      else if (c == 0.0)
      {
        blink.OpenShape += s;
        blink.OpenTexture += texture;
        ++opens;
      }
    }
    blink.OpenShape /= opens;
    blink.OpenTexture /= opens;
    blinks.push_back(blink);
  }

  // The face's normals: the lid's displacement is learned along them.
  std::vector<float> positions(open.data(), open.data() + open.size());
  std::vector<std::uint32_t> triangles;
  for (const auto& cell : head.GetCells())
  {
    for (std::size_t k = 1; k + 1 < cell.size(); ++k)
    {
      triangles.insert(triangles.end(), { static_cast<std::uint32_t>(cell[0]), static_cast<std::uint32_t>(cell[k]),
                                          static_cast<std::uint32_t>(cell[k + 1]) });
    }
  }
  const std::vector<float> faceNormals = VertexNormals(positions, triangles);
  const Eigen::VectorXd normals = Eigen::Map<const Eigen::VectorXf>(faceNormals.data(), static_cast<Eigen::Index>(faceNormals.size())).cast<double>();
  // The actor's lid moves along z, not along the normals: the motion drawn
  // below is learned without them, and checked along them apart.
  const EyelidMotion motion = LearnEyelidMotion(blinks, mouth);
  const EyelidMotion alongNormals = LearnEyelidMotion(blinks, mouth, normals);
  std::vector<Eigen::Index> opening;
  for (Eigen::Index v = 0; v < n; ++v)
  {
    if (motion.Order(v) >= 0)
    {
      opening.push_back(v);
    }
  }
  int both = 0;
  for (Eigen::Index v : opening)
  {
    both += truthOrder[static_cast<std::size_t>(v)] >= 0;
  }
  const double iou = static_cast<double>(both) / static_cast<double>(opening.size() + truthOpening.size() - both);
  std::printf("learned opening: %zu vertices, IoU with the actor's %.3f; %d blinks\n", opening.size(), iou, motion.Blinks);
  ARTICULATE_CHECK(failures, motion.Blinks == 6 && iou >= 0.9, "the opening is the actor's: IoU " << iou);

  // The order: correlation with the closure at which the actor's lid covers each vertex.
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, m = 0, lift = 0;
  for (Eigen::Index v : opening)
  {
    const double x = motion.Order(v), y = truthOrder[static_cast<std::size_t>(v)];
    if (y < 0)
    {
      continue;
    }
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y, m += 1;
    // The actor's lid moves 1.5 mm along z; learned is its part along the normal.
    const Eigen::Vector3d normal = normals.segment<3>(3 * v), along = alongNormals.Displacement.segment<3>(3 * v);
    lift += std::abs(along.dot(normal) - 1.5 * normal.z()) + (along - along.dot(normal) * normal).norm();
  }
  const double correlation = (m * sxy - sx * sy) / std::sqrt((m * sxx - sx * sx) * (m * syy - sy * sy));
  lift /= m;
  std::printf("order against the actor's: correlation %.3f; along the normals, the shut lid is %.3f mm off the actor's there\n",
    correlation, lift);
  ARTICULATE_CHECK(failures, correlation >= 0.9, "the lid covers the top first: correlation " << correlation);
  ARTICULATE_CHECK(failures, lift < 0.1, "along the normals, the lid's displacement is the actor's there: " << lift << " mm off");

  // A half-closed eye drawn on the open face against the actor's half-closed eye.
  const EyeAnimator eyes(motion, open);
  for (double c : { 0.5, 0.8 })
  {
    Eigen::VectorXd s = open, texture = openTexture;
    eyes.Apply({ c, 0.0, 0.0 }, s, texture);
    const Eigen::VectorXd truthShape = ShapeOf(head.Articulate(rest, c)), truthTexture = TextureOf(head.Albedo(c));
    const double shapeError = RMSOver(s, truthShape, truthOpening, 3), still = RMSOver(open, truthShape, truthOpening, 3);
    const double textureError = RMSOver(texture, truthTexture, truthOpening, 1),
                 stillTexture = RMSOver(openTexture, truthTexture, truthOpening, 1);
    std::printf("closure %.1f: lid %.3f mm RMS (open eye %.3f), texture %.1f grey levels RMS (open eye %.1f)\n", c,
      shapeError, still, textureError, stillTexture);
    ARTICULATE_CHECK(failures, shapeError <= 0.4 * still && textureError <= 0.4 * stillTexture,
      "closure " << c << ": " << shapeError << " / " << still << " mm, " << textureError << " / " << stillTexture);
  }

  // Gaze: the iris moves by EyeRadius sin(angle) along the eyes' axes.
  const double up = eyes.GetUp().dot(Eigen::Vector3d::UnitY()), across = eyes.GetHorizontal().dot(Eigen::Vector3d::UnitX());
  ARTICULATE_CHECK(failures, up > 0.9 && across > 0.9, "the eyes' axes: up . y " << up << ", horizontal . x " << across);
  for (const EyeState& gaze : { EyeState{ 0.0, 10.0, 0.0 }, EyeState{ 0.0, -8.0, 6.0 } })
  {
    Eigen::VectorXd s = open, texture = openTexture;
    eyes.Apply(gaze, s, texture);
    for (int eye = 0; eye < 2; ++eye)
    {
      const Eigen::Vector3d moved = DarkCentre(texture, open, eyes.GetOpening(), eye, eyes.GetEyeOf()) -
        DarkCentre(openTexture, open, eyes.GetOpening(), eye, eyes.GetEyeOf());
      const double dx = moved.dot(eyes.GetHorizontal()), dy = moved.dot(eyes.GetUp());
      const double wantX = 12.0 * std::sin(gaze.GazeX * 3.14159265358979 / 180.0);
      const double wantY = 12.0 * std::sin(gaze.GazeY * 3.14159265358979 / 180.0);
      std::printf("gaze (%.0f, %.0f) degrees, eye %d: the iris moved %.2f, %.2f mm (%.2f, %.2f wanted)\n", gaze.GazeX,
        gaze.GazeY, eye, dx, dy, wantX, wantY);
      ARTICULATE_CHECK(failures, std::abs(dx - wantX) < 0.6 && std::abs(dy - wantY) < 0.6,
        "iris displacement " << dx << ", " << dy);
    }
  }

  // Looking down, the upper lid follows: its first vertices covered, the lower ones not.
  {
    Eigen::VectorXd s = open, texture = openTexture;
    eyes.Apply({ 0.0, 0.0, -30.0 }, s, texture);
    int top = 0, topMoved = 0, bottom = 0, bottomMoved = 0;
    for (Eigen::Index v : opening)
    {
      const bool moved = (s.segment<3>(3 * v) - open.segment<3>(3 * v)).norm() > 0.5;
      if (motion.Order(v) < 0.1)
      {
        ++top;
        topMoved += moved;
      }
      else if (motion.Order(v) > 0.5)
      {
        ++bottom;
        bottomMoved += moved;
      }
    }
    ARTICULATE_CHECK(failures, top > 0 && topMoved == top && bottom > 0 && bottomMoved == 0,
      "the lid follows the gaze down: " << topMoved << " of " << top << " top, " << bottomMoved << " of " << bottom << " bottom");
  }

  // The model's arrays and back.
  vtkNew<vtkPolyData> model;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(n);
  model->SetPoints(points);
  EyelidMotionToPolyData(motion, model);
  const EyelidMotion back = EyelidMotionOf(model);
  ARTICULATE_CHECK(failures, back.Blinks == 6 && back.Order == motion.Order && back.Displacement == motion.Displacement &&
      back.TextureChange == motion.TextureChange, "model arrays round trip");

  // No blink, and blinks of other meshes.
  ARTICULATE_CHECK(failures, LearnEyelidMotion({}, {}).IsEmpty() && EyelidMotionOf(vtkNew<vtkPolyData>()).IsEmpty(), "no blink");
  std::vector<RecordedBlink> mixed{ blinks[0], blinks[1] };
  mixed[1].ClosedTextures[0].resize(n - 1);
  bool refused = false;
  try
  {
    LearnEyelidMotion(mixed, mouth);
  }
  catch (const std::runtime_error& e)
  {
    refused = std::string(e.what()).find("number of vertices") != std::string::npos;
  }
  ARTICULATE_CHECK(failures, refused, "blinks of meshes of other sizes are refused");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
