// Frame labels (thesis 8.4.2): segments to 40 Hz frames, visemes as the first
// frame of a span, triphones with their frame ranges; and the VTK filter.
#include "ArticulateTestCheck.h"
#include "BeepSynchronization.h"
#include "PhonemeSegmentTable.h"
#include "vtkFrameLabeler.h"
#include "vtkNew.h"
#include "vtkTable.h"
#include "vtkVariant.h"

int TestFrameLabels(int, char*[])
{
  int failures = 0;
  // Frames stand for t = 1.0 + (i + 0.5) / 40: 1.0125, 1.0375, 1.0625, ...
  const std::vector<articulate::PhonemeSegment> segments = { { 0.9, 1.03, "SIL" },
    { 1.03, 1.065, "M" },   // frames 1, 2 (1.0375, 1.0625)
    { 1.065, 1.085, "AH" }, // holds no frame time: no frame
    { 1.085, 1.2, "AA" },   // frames 3..7
    { 1.2, 1.25, "AA" } }; // the same phoneme again: a span of its own
  const auto frames = articulate::LabelFrames(segments, 1.0, 40.0, 12);
  const char* expected[] = { "SIL", "M", "M", "AA", "AA", "AA", "AA", "AA", "AA", "AA", "SIL", "SIL" };
  const bool visemes[] = { true, true, false, true, false, false, false, false, true, false, true, false };
  for (int i = 0; i < 12; ++i)
  {
    ARTICULATE_CHECK(failures, frames[i].Phoneme == expected[i] && frames[i].IsViseme == visemes[i],
      "frame " << i << ": " << frames[i].Phoneme << " viseme " << frames[i].IsViseme);
    ARTICULATE_CHECK(failures, std::abs(frames[i].Time - (1.0 + (i + 0.5) / 40.0)) < 1e-12, "");
  }
  const auto triphones = articulate::ExtractTriphones(frames);
  ARTICULATE_CHECK(failures, triphones.size() == 5, triphones.size());
  if (triphones.size() == 5)
  {
    ARTICULATE_CHECK(failures, triphones[1].Previous == "SIL" && triphones[1].Phoneme == "M" &&
        triphones[1].Next == "AA" && triphones[1].FirstFrame == 1 && triphones[1].LastFrame == 2, "M");
    ARTICULATE_CHECK(failures, triphones[2].Previous == "M" && triphones[2].Next == "AA" &&
        triphones[2].FirstFrame == 3 && triphones[2].LastFrame == 7, "AA");
    ARTICULATE_CHECK(failures, triphones[4].Phoneme == "SIL" && triphones[4].Next == "SIL" &&
        triphones[4].FirstFrame == 10 && triphones[4].LastFrame == 11, "final silence");
  }

  // The same through the pipeline.
  vtkNew<vtkTable> table;
  articulate::SegmentsToTable(segments, table);
  vtkNew<vtkFrameLabeler> labeler;
  labeler->SetInputData(table);
  labeler->SetFirstFrameTime(1.0);
  labeler->Update();
  vtkTable* out = labeler->GetFrames();
  // 0 frames asked: as many as cover the segments, (1.25 - 1.0) * 40 = 10.
  ARTICULATE_CHECK(failures, out->GetNumberOfRows() == 10, out->GetNumberOfRows());
  ARTICULATE_CHECK(failures, out->GetValueByName(3, "Phoneme").ToString() == "AA" &&
      out->GetValueByName(3, "IsViseme").ToInt() == 1 && out->GetValueByName(4, "IsViseme").ToInt() == 0, "");
  ARTICULATE_CHECK(failures, labeler->GetTriphones()->GetNumberOfRows() == 4, labeler->GetTriphones()->GetNumberOfRows());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
