// A speaking sequence decoded against the simulator's truth: the virtual
// scanner's camera images (the thesis schedule: full decode of the still
// start, then tracking through 5-image cycles while the face moves) decode,
// triangulate and stream through vtkScanSequenceWriter to a .pvd that
// vtkScanSequenceReader reads back unchanged. Depth error over the skin and
// lips (not teeth, tongue or mouth cavity) is measured against the true
// coordinates of every frame; inside the mouth the decode is garbage, as the
// thesis's scanner's (7.1). A frame with a missing image is dropped and
// reported; the frames after it are still decoded.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "ParametricHead.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkScanSequenceReader.h"
#include "vtkScanSequenceWriter.h"
#include "vtkSessionSimulator.h"

#include <cmath>
#include <cstdio>

int TestScanSequence(int, char*[])
{
  int failures = 0;
  const std::string corpus = articulate_test::Output("sequence-corpus");
  vtkNew<vtkSessionSimulator> simulator;
  simulator->SetOutputDirectory(corpus.c_str());
  simulator->SetImageSize(160, 120);
  simulator->SetLevelToPatterns();
  simulator->AddSentence("s1", "We were away a year ago.");
  ARTICULATE_CHECK(failures, simulator->Write(), simulator->GetErrorMessage());
  const std::string patterns = corpus + "/sequences/s1/patterns/patterns.json";

  vtkNew<vtkPhaseShiftReader> decoder;
  decoder->SetDescriptionFileName(patterns.c_str());
  decoder->SetCalibrationFileName((corpus + "/calibration.json").c_str());
  vtkNew<vtkScanSequenceWriter> writer;
  writer->SetInputConnection(decoder->GetOutputPort());
  writer->SetFileName(articulate_test::Output("sequence-scans.pvd").c_str());
  ARTICULATE_CHECK(failures, writer->Write(), writer->GetErrorMessage());
  decoder->UpdateInformation();
  const int frames = decoder->GetNumberOfFrames();
  ARTICULATE_CHECK(failures, frames > 40 && writer->GetNumberOfWrittenFrames() == frames && writer->GetDroppedFrames().empty(),
    writer->GetNumberOfWrittenFrames() << " of " << frames << " frames written");

  // Against the truth, frame by frame.
  vtkNew<vtkScanSequenceReader> decoded, truth;
  decoded->SetFileName(writer->GetFileName());
  truth->SetFileName((corpus + "/truth/s1/scans.pvd").c_str());
  decoded->UpdateInformation();
  truth->UpdateInformation();
  ARTICULATE_CHECK(failures, decoded->GetNumberOfFrames() == frames && truth->GetNumberOfFrames() == frames,
    decoded->GetNumberOfFrames() << " decoded, " << truth->GetNumberOfFrames() << " true frames");
  double squares = 0.0, worstFrame = 0.0;
  long surface = 0, valid = 0, gross = 0, mouth = 0, mouthValid = 0, mouthGross = 0;
  double mouthSquares = 0.0;
  int lateTextures = 0;
  bool startDelayed = false;
  for (int f = 0; f < std::min(frames, truth->GetNumberOfFrames()); ++f)
  {
    decoded->UpdateTimeStep(decoded->GetFrameTime(f));
    truth->UpdateTimeStep(truth->GetFrameTime(f));
    vtkDataArray* c = decoded->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
    vtkDataArray* v = decoded->GetOutput()->GetPointData()->GetArray(articulate::names::Valid);
    vtkDataArray* t = truth->GetOutput()->GetPointData()->GetArray(articulate::names::TrueCoordinates);
    vtkDataArray* region = truth->GetOutput()->GetPointData()->GetArray("TrueRegion");
    vtkDataArray* shadow = truth->GetOutput()->GetPointData()->GetArray("Shadow");
    if (!c || !v || !t || !region || !shadow)
    {
      ARTICULATE_CHECK(failures, false, "frame " << f << " lacks arrays");
      break;
    }
    // Each cycle's texture is its fifth image, half a frame after its
    // geometry; the still start's is its fringes' (no delay written). Read
    // from the written files by the name README's formats give.
    vtkDataArray* delay = decoded->GetOutput()->GetFieldData()->GetArray("TextureDelay");
    lateTextures += f > 0 && delay && delay->GetTuple1(0) == 0.5;
    startDelayed = startDelayed || (f == 0 && delay);
    double frameSquares = 0.0;
    long frameValid = 0;
    for (vtkIdType k = 0; k < c->GetNumberOfTuples(); ++k)
    {
      const int r = static_cast<int>(region->GetTuple1(k));
      if (r == articulate::RegionTeeth || r == articulate::RegionTongue || r == articulate::RegionMouthCavity)
      {
        ++mouth;
        if (v->GetTuple1(k))
        {
          double p[3], q[3];
          c->GetTuple(k, p);
          t->GetTuple(k, q);
          const double e = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
          ++mouthValid;
          mouthGross += e > 5.0;
          mouthSquares += e * e;
        }
        continue;
      }
      if (r == 255 || shadow->GetTuple1(k))
      {
        continue;
      }
      ++surface;
      if (!v->GetTuple1(k))
      {
        continue;
      }
      double p[3], q[3];
      c->GetTuple(k, p);
      t->GetTuple(k, q);
      const double e = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (e > 5.0)
      {
        ++gross; // a wrong fringe order: counted, not in the RMS
        continue;
      }
      ++valid;
      ++frameValid;
      squares += e * e;
      frameSquares += e * e;
    }
    worstFrame = std::max(worstFrame, std::sqrt(frameSquares / std::max(1L, frameValid)));
  }
  const double rms = std::sqrt(squares / std::max(1L, valid));
  std::printf("%d frames: %ld lit skin/lip pixels, %.1f %% decoded, %.3f %% gross (> 5 mm); rms %.3f mm "
              "(worst frame %.3f)\n",
    frames, surface, 100.0 * valid / std::max(1L, surface), 100.0 * gross / std::max(1L, valid + gross), rms,
    worstFrame);
  std::printf("inside the mouth (teeth, tongue, cavity): %ld pixels, %.1f %% valid, %.1f %% of those gross, rms %.2f mm\n",
    mouth, 100.0 * mouthValid / std::max(1L, mouth), 100.0 * mouthGross / std::max(1L, mouthValid),
    std::sqrt(mouthSquares / std::max(1L, mouthValid)));
  ARTICULATE_CHECK(failures, lateTextures == std::min(frames, truth->GetNumberOfFrames()) - 1 && !startDelayed,
    lateTextures << " frames with their texture half a frame late of " << frames - 1 << "; the still start's "
                 << (startDelayed ? "delayed" : "not"));
  ARTICULATE_CHECK(failures, valid > 0.8 * surface, valid << " of " << surface << " decoded");
  // Thesis 7.1: the teeth and tongue appear abruptly behind the lips and the
  // fringes there cannot be associated with the skin's: the decoded inside of
  // the mouth is garbage (measured: about three quarters of its valid pixels
  // more than 5 mm off), which Preprocessing removes.
  ARTICULATE_CHECK(failures, mouth > 1000 && mouthGross > 0.25 * mouthValid,
    mouthGross << " gross of " << mouthValid << " valid mouth pixels");
  // At 160 x 120 with camera noise (1.5 grey levels) and defocus: the goal
  // of 0.5 mm is the benchmark's, at 640 x 480. Here a wrong fringe order or
  // a tracking that drifts would show as gross errors far above 2 %, or an
  // RMS far above 1 mm (measured: about 1 % and 0.7 mm).
  ARTICULATE_CHECK(failures, gross < 0.02 * (valid + gross), gross << " gross errors");
  ARTICULATE_CHECK(failures, rms < 1.0, "rms " << rms);

  // A frame with a missing image: dropped, reported; the rest decoded.
  const std::string missing = corpus + "/sequences/s1/patterns/image_00057.png"; // frame 11
  std::remove(missing.c_str());
  vtkObject::GlobalWarningDisplayOff();
  decoder->Modified();
  ARTICULATE_CHECK(failures, writer->Write(), writer->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  const auto& dropped = writer->GetDroppedFrames();
  ARTICULATE_CHECK(failures, dropped.size() == 1 && dropped[0].first == 11 &&
      dropped[0].second.find("image_00057.png: cannot open the image") != std::string::npos &&
      writer->GetNumberOfWrittenFrames() == frames - 1,
    dropped.size() << " dropped" << (dropped.empty() ? std::string() : ": " + dropped[0].second));
  // The frame after the dropped one is tracked from the one before it.
  decoded->Modified();
  decoded->UpdateInformation();
  decoded->UpdateTimeStep(12 / 40.0);
  vtkDataArray* v12 = decoded->GetOutput()->GetPointData()->GetArray(articulate::names::Valid);
  double count = 0;
  for (vtkIdType k = 0; v12 && k < v12->GetNumberOfTuples(); ++k)
  {
    count += v12->GetTuple1(k);
  }
  ARTICULATE_CHECK(failures, decoded->GetNumberOfFrames() == frames - 1 && count > 1000,
    decoded->GetNumberOfFrames() << " frames, " << count << " valid pixels in frame 12");

  // Bad collections.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkScanSequenceReader> bad;
  bad->SetFileName(patterns.c_str());
  bad->UpdateInformation();
  ARTICULATE_CHECK(failures, std::string(bad->GetErrorMessage()).find("not an XML collection") != std::string::npos,
    bad->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
