// vtkMarkerTracker (thesis 8.1) on a simulated sentence (640x480 scans):
// the markers found in the first frame are the simulator's (each within a
// few mm of a true marker), their tracked 3D positions follow the true ones
// through the sequence, and its markers.tsv (with the rigid markers it
// picks) aligns the head as the true markers do. A frame without a texture
// is refused with a message.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "ArticulateTSV.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMarkerTracker.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRigidHeadAlignment.h"
#include "vtkScanSequenceReader.h"
#include "vtkSessionSimulator.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <map>

int TestMarkerTracker(int, char*[])
{
  int failures = 0;
  const std::string corpus = articulate_test::Output("marker-corpus");
  vtkNew<vtkSessionSimulator> simulator;
  simulator->SetOutputDirectory(corpus.c_str());
  simulator->SetImageSize(640, 480);
  simulator->AddSentence("a", "Bob bit the apple.");
  ARTICULATE_CHECK(failures, simulator->Write(), simulator->GetErrorMessage());

  vtkNew<vtkScanSequenceReader> scans;
  scans->SetFileName((corpus + "/sequences/a/scans.pvd").c_str());
  vtkNew<vtkMarkerTracker> tracker;
  tracker->SetInputConnection(scans->GetOutputPort());
  tracker->Update();
  ARTICULATE_CHECK(failures, std::string(tracker->GetErrorMessage()).empty(), tracker->GetErrorMessage());
  vtkTable* t = tracker->GetOutput();

  // The truth: frame -> marker -> (x, y, z, rigid).
  const std::string truthFile = corpus + "/truth/a/markers.tsv";
  const auto truth = articulate::ParseTSV(articulate::ReadFileBytes(truthFile), truthFile);
  std::map<int, std::map<int, std::array<double, 4>>> truePoints;
  for (std::size_t r = 0; r < truth.Rows.size(); ++r)
  {
    truePoints[std::stoi(truth.Get(r, "frame"))][std::stoi(truth.Get(r, "marker"))] = { std::stod(truth.Get(r, "x")),
      std::stod(truth.Get(r, "y")), std::stod(truth.Get(r, "z")), std::stod(truth.Get(r, "rigid")) };
  }
  const int frames = static_cast<int>(truePoints.size());
  const int markers = tracker->GetNumberOfMarkers();
  auto at = [&](int frame, int marker, const char* column) {
    return t->GetValueByName(static_cast<vtkIdType>(frame) * markers + marker, column).ToDouble();
  };
  // Each detected marker is the nearest true marker in the first frame.
  std::vector<int> match(static_cast<std::size_t>(markers), -1);
  int matched = 0;
  for (int k = 0; k < markers; ++k)
  {
    double best = 1e9;
    for (const auto& m : truePoints[0])
    {
      const double d = std::hypot(at(0, k, "x") - m.second[0], at(0, k, "y") - m.second[1], at(0, k, "z") - m.second[2]);
      if (d < best)
      {
        best = d;
        match[static_cast<std::size_t>(k)] = m.first;
      }
    }
    if (best > 3.0)
    {
      match[static_cast<std::size_t>(k)] = -1;
    }
    matched += best <= 3.0;
  }
  std::vector<double> errors;
  int rigidPicked = 0, rigidRight = 0;
  for (int k = 0; k < markers; ++k)
  {
    const int m = match[static_cast<std::size_t>(k)];
    if (m < 0)
    {
      continue;
    }
    if (at(0, k, "rigid") == 1)
    {
      ++rigidPicked;
      rigidRight += truePoints[0][m][3] == 1;
    }
    for (int f = 0; f < frames; ++f)
    {
      if (at(f, k, "lost") == 0)
      {
        const auto& p = truePoints[f][m];
        errors.push_back(std::hypot(at(f, k, "x") - p[0], at(f, k, "y") - p[1], at(f, k, "z") - p[2]));
      }
    }
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors.empty() ? 1e9 : errors[errors.size() / 2], p90 = errors.empty() ? 1e9 : errors[errors.size() * 9 / 10];
  std::printf("%d markers found in the first frame, %d of them true markers (of %zu); over %d frames the tracked 3D "
              "positions are %.2f mm off (median), %.2f (90 %%), %d marker-frames lost; %d picked as rigid, %d of them "
              "on rigid regions\n",
    markers, matched, truePoints[0].size(), frames, median, p90, tracker->GetNumberOfLostPositions(), rigidPicked, rigidRight);
  ARTICULATE_CHECK(failures, matched >= 20 && matched >= 0.7 * markers, matched << " of " << markers << " markers are true ones");
  ARTICULATE_CHECK(failures, median < 1.0 && p90 < 3.0, "tracked markers off by " << median << " (median), " << p90 << " (90 %)");

  // Its markers drive the rigid alignment of the sequence to its first
  // frame as the true markers do: the two transforms move the face's points
  // to within a millimetre of each other (RMS).
  const std::string file = articulate_test::Output("tracked-markers.tsv");
  ARTICULATE_CHECK(failures, tracker->WriteMarkers(file.c_str()), tracker->GetErrorMessage());
  double worst = 0;
  for (int frame : { frames / 2, frames - 1 })
  {
    double m[2][12];
    int which = 0;
    for (const std::string& markersFile : { file, truthFile })
    {
      vtkNew<vtkRigidHeadAlignment> align;
      align->SetInputConnection(scans->GetOutputPort());
      align->SetMarkersFileName(markersFile.c_str());
      align->SetReferenceMarkersFileName(markersFile.c_str());
      align->UpdateTimeStep(frame / 40.0);
      ARTICULATE_CHECK(failures, std::string(align->GetErrorMessage()).empty(), align->GetErrorMessage());
      vtkDataArray* a = align->GetOutput()->GetFieldData()->GetArray("RigidAlignment");
      for (int c = 0; c < 12; ++c)
      {
        m[which][c] = a ? a->GetTuple1(c) : 0.0;
      }
      ++which;
    }
    // Over the face's own points (the first frame's valid pixels).
    scans->UpdateTimeStep(0.0);
    vtkImageData* first = scans->GetOutput();
    vtkDataArray* xyz = first->GetPointData()->GetArray(articulate::names::Coordinates);
    vtkDataArray* valid = first->GetPointData()->GetArray(articulate::names::Valid);
    double sum = 0;
    long n = 0;
    for (vtkIdType k = 0; k < first->GetNumberOfPoints(); k += 7)
    {
      if (!valid->GetTuple1(k))
      {
        continue;
      }
      double p[3], d2 = 0;
      xyz->GetTuple(k, p);
      for (int r = 0; r < 3; ++r)
      {
        const double a = m[0][4 * r] * p[0] + m[0][4 * r + 1] * p[1] + m[0][4 * r + 2] * p[2] + m[0][4 * r + 3];
        const double b = m[1][4 * r] * p[0] + m[1][4 * r + 1] * p[1] + m[1][4 * r + 2] * p[2] + m[1][4 * r + 3];
        d2 += (a - b) * (a - b);
      }
      sum += d2;
      ++n;
    }
    worst = std::max(worst, std::sqrt(sum / std::max(1L, n)));
  }
  std::printf("frames aligned to the first by the tracked rigid markers and by the true ones: %.2f mm apart (RMS over "
              "the face's points)\n", worst);
  ARTICULATE_CHECK(failures, worst < 1.0, "the alignments differ by " << worst << " mm");

  // A frame that is not a scan frame.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(8, 8, 1);
  vtkNew<vtkMarkerTracker> bad;
  bad->SetInputData(empty);
  bad->Update();
  ARTICULATE_CHECK(failures, std::string(bad->GetErrorMessage()) == "frame 0 is not a scan frame (no Texture or Coordinates)",
    bad->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
