// A user's face mesh as the virtual actor: MediaPipe's canonical face (468
// vertices, cm, its mouth a little open at rest) rigged by its landmark map
// speaks like the built-in head: the rig closes the lips for P B M, opens
// them for AA, rounds them for UW; teeth sit behind the lips; the scanner sees
// the face. Bad landmark maps are refused with the key that is wrong.
#include "ArticulateTestCheck.h"
#include "CoarticulationModel.h"
#include "FaceMesh.h"
#include "ParametricHead.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkVirtualScanFrameSource.h"

#include <fstream>

int TestUserFaceMesh(int, char*[])
{
  using namespace articulate;
  const std::string mesh = articulate_test::SharedData("faces/mediapipe-canonical/canonical_face_model.obj");
  const std::string landmarks = std::string(ARTICULATE_SOURCE_DIR) + "/Data/landmarks/mediapipe-canonical.json";
  if (!articulate_test::FileExists(mesh))
  {
    std::cout << "Skipping: the shared face mesh is not at " << mesh << "\n";
    return articulate_test::SkipReturnCode;
  }
  int failures = 0;
  const ParametricHead face = LoadFace(mesh, landmarks);
  auto measure = [&face](const char* phoneme, double& gap, double& width, double& protrusion) {
    const auto p = face.Articulate(GetArticulationTarget(phoneme).Target);
    gap = p[face.UpperLipCenter][1] - p[face.LowerLipCenter][1];
    width = p[face.MouthCornerLeft][0] - p[face.MouthCornerRight][0];
    protrusion = p[face.UpperLipCenter][2] - face.GetRestPoints()[face.UpperLipCenter][2];
  };
  double restGap, restWidth, restProtrusion;
  const auto& raw = face.GetRestPoints();
  std::printf("MediaPipe face: %zu vertices (with teeth, tongue, cavity); lips %.1f mm apart at rest\n", raw.size(),
    raw[face.UpperLipCenter][1] - raw[face.LowerLipCenter][1]);
  ARTICULATE_CHECK(failures, raw[face.UpperLipCenter][1] - raw[face.LowerLipCenter][1] > 3.0, "MediaPipe's mouth is open at rest");
  measure("SIL", restGap, restWidth, restProtrusion);
  ARTICULATE_CHECK(failures, std::abs(restGap) < 0.5 && restWidth > 35 && restWidth < 65,
    "rest: gap " << restGap << " mm, width " << restWidth << " mm");
  for (const char* bilabial : { "P", "B", "M" })
  {
    double gap, width, protrusion;
    measure(bilabial, gap, width, protrusion);
    ARTICULATE_CHECK(failures, std::abs(gap) < 0.5, bilabial << ": gap " << gap);
  }
  double gap, width, protrusion;
  measure("AA", gap, width, protrusion);
  ARTICULATE_CHECK(failures, gap > 8.0, "AA gap " << gap);
  measure("UW", gap, width, protrusion);
  ARTICULATE_CHECK(failures, width < 0.85 * restWidth && protrusion > 4.0, "UW width " << width << ", protrusion " << protrusion);

  // Teeth behind the lips, open or closed.
  const auto open = face.Articulate(GetArticulationTarget("AA").Target);
  double teeth = -1e9;
  for (std::size_t i = 0; i < open.size(); ++i)
  {
    if (face.GetRegions()[i] == RegionTeeth)
    {
      teeth = std::max(teeth, open[i][2]);
    }
  }
  ARTICULATE_CHECK(failures, teeth < open[face.UpperLipCenter][2] - 3.0, "teeth " << teeth << " vs lip " << open[face.UpperLipCenter][2]);

  // The scanner sees it.
  vtkNew<vtkParametricHeadSource> source;
  source->SetFaceFileName(mesh.c_str());
  source->SetLandmarksFileName(landmarks.c_str());
  vtkNew<vtkVirtualScanFrameSource> scanner;
  scanner->SetInputConnection(source->GetOutputPort());
  scanner->SetImageSize(160, 120);
  scanner->Update();
  vtkDataArray* valid = scanner->GetOutput()->GetPointData()->GetArray("Valid");
  double count = 0;
  for (vtkIdType k = 0; valid && k < valid->GetNumberOfTuples(); ++k)
  {
    count += valid->GetTuple1(k);
  }
  ARTICULATE_CHECK(failures, count > 0.2 * 160 * 120, count << " valid pixels");

  // Bad maps: a missing key, an id out of range, no map at all.
  const std::string bad = articulate_test::Output("bad-landmarks.json");
  std::ofstream(bad) << "{ \"units_to_mm\": 10, \"upper_lip_inner\": [13], \"lower_lip_inner\": [14, 99999],"
                        " \"mouth_corners\": [291, 61] }";
  for (const auto& [map, expected] : { std::pair<std::string, std::string>{ bad, "lower_lip_inner holds 99999, not a vertex id of the" },
         { "", "needs its landmark map" } })
  {
    std::string error;
    try
    {
      LoadFace(mesh, map);
    }
    catch (const std::exception& e)
    {
      error = e.what();
    }
    ARTICULATE_CHECK(failures, error.find(expected) != std::string::npos, error);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
