// The mesh inspector against a baseline image (Testing/Data/Baseline): a
// mouth of two lips beside a second one, the waveform of a tone, the
// phonemes of "ambit" as bars and labels, at 1.0 s, inside the closure of
// the lips (B), the cursor there and the clock saying so. Also: the time is
// clamped to the duration (the longest of faces, segments and audio), the
// faces shown are the input's at that time, and an input without time steps
// is refused.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateTestCheck.h"
#include "ArticulateTestMouth.h"
#include "PhonemeSegmentTable.h"
#include "vtkMeshInspector.h"
#include "vtkModelReconstruction.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkSphereSource.h"
#include "vtkTrivialProducer.h"

int TestMeshInspector(int argc, char* argv[])
{
  using namespace articulate_test;
  int failures = 0;
  MouthAnimation mouth, other;
  vtkModelReconstruction* faces = mouth.Faces;
  vtkModelReconstruction* again = other.Faces;

  const std::string tone = articulate_test::Output("TestMeshInspector.wav");
  WriteTone(tone, Length + 0.5, Closure + 0.5);
  vtkNew<vtkTable> segments;
  SegmentsToTable({ { 0.0, 0.5, "SIL" }, { 0.5, 0.8, "AE" }, { 0.8, 1.2, "B" }, { 1.2, 1.4, "IH" }, { 1.4, 1.5, "T" },
                    { 1.5, 2.0, "SIL" } },
    segments);

  vtkNew<vtkMeshInspector> inspector;
  inspector->SetMeshConnection(faces->GetOutputPort());
  inspector->SetComparisonConnection(again->GetOutputPort());
  inspector->SetTitle("recording");
  inspector->SetComparisonTitle("synthesis");
  inspector->SetSegments(segments);
  inspector->SetAudioFile(tone.c_str());
  inspector->SetAudioOffset(0.5);
  inspector->SetSize(480, 320);
  ARTICULATE_CHECK(failures, inspector->SetTime(5.0) && inspector->GetTime() == Length, "clamped to the duration: "
      << inspector->GetTime() << " " << inspector->GetErrorMessage());
  ARTICULATE_CHECK(failures, inspector->SetTime(1.0), inspector->GetErrorMessage());
  // The lips closed at 1.0 s: the gap between them 0 (4 mm at rest, 20 mm open).
  auto* shown = vtkPolyData::SafeDownCast(faces->GetOutputDataObject(0));
  double lower[3], upper[3];
  shown->GetPoint(0, upper);
  shown->GetPoint(10 * 31, lower);
  ARTICULATE_CHECK(failures, std::abs(lower[1] - upper[1]) < 1e-9, "the face at 1.0 s, lips closed: gap " << lower[1] - upper[1]);

  vtkRenderWindow* window = inspector->GetRenderWindow();
  window->Render();
  const int result = vtkRegressionTestImage(window);
  ARTICULATE_CHECK(failures, result != vtkTesting::FAILED, "the image differs from the baseline");

  vtkNew<vtkSphereSource> still;
  vtkNew<vtkMeshInspector> refused;
  articulate::QuietMessages(refused);
  refused->SetMeshConnection(still->GetOutputPort());
  ARTICULATE_CHECK(failures, !refused->SetTime(0.0) && std::string(refused->GetErrorMessage()).find("time steps") != std::string::npos,
    "no time steps: " << refused->GetErrorMessage());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
