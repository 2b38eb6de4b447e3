// Core's small shared pieces, each against what it must give: path parts,
// the corpus layout's paths (each stage's files inside its folder), the
// time steps of a pipeline information and the nearest step, and uniform
// subdivision (the counts of Loop and Catmull-Clark refinement, rows that
// sum to one, a planar mesh staying planar, a sphere's points pulled
// inside it, bad topology refused).
#include "ArticulateAtomicFile.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateJSON.h"
#include "ArticulateNameIndex.h"
#include "ArticulateSubdivision.h"
#include "ArticulateTestCheck.h"
#include "ArticulateTimeSteps.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
bool StartsWith(const std::string& s, const std::string& start)
{
  return s.compare(0, start.size(), start) == 0;
}
} // namespace

int TestCoreHelpers(int, char*[])
{
  using namespace articulate;
  int failures = 0;

  // Paths.
  ARTICULATE_CHECK(failures, ParentFolder("a/b/") == "a" && ParentFolder("a/b") == "a" && ParentFolder("b") == "." &&
      ParentFolder("/b") == "/", ParentFolder("a/b/") << " " << ParentFolder("b") << " " << ParentFolder("/b"));
  ARTICULATE_CHECK(failures, LastPathPart("a/b/") == "b" && LastPathPart("a/b") == "b" && LastPathPart("b") == "b",
    LastPathPart("a/b/"));

  // The layout: each stage's files in its own folder of the corpus.
  const std::string c = "corpus";
  ARTICULATE_CHECK(failures, layout::PreprocessedScans(c, "s1") == layout::PreprocessedFolder(c, "s1") + "/scans.pvd" &&
      StartsWith(layout::PreprocessedFolder(c, "s1"), c + "/preprocessed/"), layout::PreprocessedScans(c, "s1"));
  ARTICULATE_CHECK(failures, layout::RegisteredFrames(c, "s1") == layout::RegisteredSequenceFolder(c, "s1") + "/frames.pvd" &&
      ParentFolder(layout::RegisteredSequenceFolder(c, "s1")) == layout::RegisteredFolder(c) &&
      ParentFolder(layout::CommonMask(c)) == layout::RegisteredFolder(c) &&
      ParentFolder(layout::RegistrationSummary(c)) == layout::RegisteredFolder(c), layout::RegisteredFrames(c, "s1"));
  // The files beside the model and in an animation's folder (the triphone
  // database, the expression keyframes): in their folder, distinct from the
  // files already there.
  const std::string m = layout::ModelFolder(c), a = "anim";
  ARTICULATE_CHECK(failures, ParentFolder(layout::TriphoneDatabase(m)) == m &&
      layout::TriphoneDatabase(m) != layout::Coefficients(m) && layout::TriphoneDatabase(m) != layout::ModelMesh(m) &&
      ParentFolder(layout::AnimationExpressions(a)) == a &&
      layout::AnimationExpressions(a) != layout::AnimationTriphones(a) &&
      layout::AnimationExpressions(a) != layout::AnimationTrajectory(a),
    layout::TriphoneDatabase(m) << " " << layout::AnimationExpressions(a));
  ARTICULATE_CHECK(failures, layout::SequenceScans(c, "s1") != layout::PreprocessedScans(c, "s1") &&
      layout::PreprocessedScans(c, "s1") != layout::RegisteredFrames(c, "s1"), "stages share a file");

  // Time steps.
  vtkNew<vtkInformation> info;
  ARTICULATE_CHECK(failures, TimeStepsOf(info.Get()).empty() && TimeStepsOf(static_cast<vtkInformation*>(nullptr)).empty(),
    "no TIME_STEPS: none");
  const double steps[4] = { 0.0, 0.025, 0.05, 0.075 };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps, 4);
  const std::vector<double> times = TimeStepsOf(info.Get());
  ARTICULATE_CHECK(failures, times.size() == 4 && times[3] == 0.075, times.size() << " steps");
  ARTICULATE_CHECK(failures, NearestTimeStep(times, 0.026) == 1 && NearestTimeStep(times, -5) == 0 &&
      NearestTimeStep(times, 9) == 3 && NearestTimeStep({}, 1.0) == 0, "nearest " << NearestTimeStep(times, 0.026));
  ARTICULATE_CHECK(failures, std::abs(SamplePeriodOf(times, 1.0) - 0.025) < 1e-12 && SamplePeriodOf({ 2.0 }, 0.04) == 0.04,
    "period " << SamplePeriodOf(times, 1.0));

  // Loop: a tetrahedron (4 vertices, 6 edges, 4 faces) -> 10 vertices, 16 triangles.
  const std::vector<std::vector<long long>> tetrahedron = { { 0, 1, 2 }, { 0, 3, 1 }, { 1, 3, 2 }, { 2, 3, 0 } };
  const Subdivision loop = SubdivideUniformly(4, tetrahedron, 1);
  bool rowsSumToOne = true;
  for (int r = 0; r < loop.Weights.rows(); ++r)
  {
    rowsSumToOne &= std::abs(loop.Weights.row(r).sum() - 1.0) < 1e-12;
  }
  ARTICULATE_CHECK(failures, loop.Weights.rows() == 10 && loop.Weights.cols() == 4 && loop.Polygons.size() == 16 &&
      loop.Polygons[0].size() == 3 && rowsSumToOne, loop.Weights.rows() << " vertices, " << loop.Polygons.size() << " polygons");
  // Points on a unit sphere: refined points lie inside it (subdivision smooths by averaging).
  const double k = 1.0 / std::sqrt(3.0);
  const std::vector<std::array<double, 3>> corners = { { { k, k, k } }, { { k, -k, -k } }, { { -k, k, -k } }, { { -k, -k, k } } };
  bool inside = true;
  for (const auto& p : Refine(loop, corners))
  {
    inside &= std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) < 1.0 - 1e-6;
  }
  ARTICULATE_CHECK(failures, inside, "refined tetrahedron points outside the sphere through its corners");

  // Catmull-Clark: a 2 x 2 grid of quads (9 vertices, 12 edges, 4 faces) -> 25 vertices, 16 quads, all in its plane.
  const std::vector<std::vector<long long>> grid = { { 0, 1, 4, 3 }, { 1, 2, 5, 4 }, { 3, 4, 7, 6 }, { 4, 5, 8, 7 } };
  std::vector<std::array<double, 3>> plane;
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      plane.push_back({ { static_cast<double>(i), static_cast<double>(j), 0.0 } });
    }
  }
  const Subdivision cc = SubdivideUniformly(9, grid, 1);
  double off = 0.0;
  for (const auto& p : Refine(cc, plane))
  {
    off = std::max(off, std::abs(p[2]));
  }
  ARTICULATE_CHECK(failures, cc.Weights.rows() == 25 && cc.Polygons.size() == 16 && cc.Polygons[0].size() == 4 && off < 1e-12,
    cc.Weights.rows() << " vertices, " << cc.Polygons.size() << " polygons, " << off << " off the plane");
  const Subdivision identity = SubdivideUniformly(9, grid, 0);
  ARTICULATE_CHECK(failures, identity.Weights.rows() == 9 && identity.Polygons == grid, "level 0 is the mesh itself");

  // Bad topology.
  bool refused = false;
  try
  {
    SubdivideUniformly(3, { { 0, 1, 7 } }, 1);
  }
  catch (const std::runtime_error&)
  {
    refused = true;
  }
  ARTICULATE_CHECK(failures, refused, "a vertex id out of range was accepted");

  // A choice's value from its name.
  static const char* const kinds[] = { "first", "second", "third" };
  ARTICULATE_CHECK(failures, NameIndex("first", kinds) == 0 && NameIndex("third", kinds) == 2 && NameIndex("Third", kinds) == -1 &&
      NameIndex("", kinds) == -1, "NameIndex");

  // A JSON file's header: the format and a version this reader knows.
  auto header = [](const std::string& text) {
    try
    {
      const json::Value value = json::Value::parse(text);
      return std::to_string(json::Object(value, "f.json", "").FormatVersion("articulate-thing", 2));
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
  };
  const std::string plain = header(R"({"format": "articulate-thing"})"), newer = header(R"({"format": "articulate-thing", "version": 3})"),
                    other = header(R"({"format": "articulate-other", "version": 1})");
  ARTICULATE_CHECK(failures, plain == "1" && header(R"({"format": "articulate-thing", "version": 2})") == "2" &&
      newer.find("version") != std::string::npos && newer.find("newer than this reader (2)") != std::string::npos &&
      other.find("is 'articulate-other', expected 'articulate-thing'") != std::string::npos,
    "FormatVersion: " << plain << " | " << newer << " | " << other);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
