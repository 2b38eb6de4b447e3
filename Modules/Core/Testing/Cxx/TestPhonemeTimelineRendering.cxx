// Rendering through the project's image-test path (Xvfb, baseline in
// Testing/Data/Baseline): a phoneme segment table drawn as a timeline, one bar
// per segment, its width the duration, its height and colour the phoneme class
// (vowel tall red, consonant blue, silence low grey).
#include "PhonemeSegmentFormats.h"
#include "PhonemeSegmentTable.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkPhonemeInventory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

int TestPhonemeTimelineRendering(int argc, char* argv[])
{
  const std::string tsv = "0 0.12 SIL\n0.12 0.2 B\n0.2 0.35 AA1\n0.35 0.41 B\n0.41 0.52 IY0\n"
                          "0.52 0.6 R\n0.6 0.7 IH1\n0.7 0.8 P\n0.8 0.86 T\n0.86 1.0 SIL\n";
  auto segments = articulate::ParseSegments(tsv, articulate::SegmentFormat::TSV, "timeline");
  articulate::NormalizePhonemeLabels(segments, "timeline");
  vtkNew<vtkTable> table;
  articulate::SegmentsToTable(segments, table);

  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("Colour");
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    // 3.2 units per second: the 1 s sentence spans the 400 x 120 window.
    const double start = 3.2 * table->GetValueByName(r, "Start").ToDouble();
    const double end = 3.2 * table->GetValueByName(r, "End").ToDouble();
    const std::string phoneme = table->GetValueByName(r, "Phoneme").ToString();
    const double height = vtkPhonemeInventory::IsVowel(phoneme) ? 1.0
      : vtkPhonemeInventory::IsConsonant(phoneme)              ? 0.6
                                                               : 0.2;
    const vtkIdType first = points->GetNumberOfPoints();
    const double gap = 0.012;
    points->InsertNextPoint(start + gap, 0, 0);
    points->InsertNextPoint(end - gap, 0, 0);
    points->InsertNextPoint(end - gap, height, 0);
    points->InsertNextPoint(start + gap, height, 0);
    const vtkIdType ids[4] = { first, first + 1, first + 2, first + 3 };
    quads->InsertNextCell(4, ids);
    const unsigned char vowel[3] = { 220, 60, 50 }, consonant[3] = { 50, 90, 220 },
                        silence[3] = { 150, 150, 150 };
    colours->InsertNextTypedTuple(height == 1.0 ? vowel : height == 0.6 ? consonant : silence);
  }
  vtkNew<vtkPolyData> timeline;
  timeline->SetPoints(points);
  timeline->SetPolys(quads);
  timeline->GetCellData()->SetScalars(colours);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(timeline);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 120);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->SetParallelScale(0.55);
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
