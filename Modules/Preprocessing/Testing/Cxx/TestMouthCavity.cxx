// Teeth and tongue removal and hole filling against the virtual scanner's
// truth: frames of the actor with the mouth open (AA, EH, OW) and closed (M),
// as the scanner decodes them (garbage inside the mouth, shadows beside the
// nose); vtkMouthCavityFilter with its automatic region of interest removes
// the inside of the mouth: intersection over union with the true teeth,
// tongue and cavity pixels, and the share of true skin and lip pixels
// removed; the cavity surface lies behind the lips. vtkHoleFillFilter fills
// the remaining enclosed holes near the true surface; vtkStripeSmoothingFilter
// keeps the surface. The three filters keep a frame's field data (a decoded
// frame's TextureDelay). Bad frames give a message.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "CoarticulationModel.h"
#include "ParametricHead.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkHoleFillFilter.h"
#include "vtkImageData.h"
#include "vtkMouthCavityFilter.h"
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPointData.h"
#include "vtkStripeSmoothingFilter.h"
#include "vtkVirtualScanFrameSource.h"

#include <cmath>
#include <cstdio>

int TestMouthCavity(int, char*[])
{
  int failures = 0;
  const int width = 320, height = 240;
  for (const char* phoneme : { "AA", "EH", "OW", "M" })
  {
    vtkNew<vtkParametricHeadSource> head;
    const auto target = articulate::GetArticulationTarget(phoneme).Target;
    head->SetArticulation(target.data());
    vtkNew<vtkVirtualScanFrameSource> scanner;
    scanner->SetInputConnection(head->GetOutputPort());
    scanner->SetImageSize(width, height);
    vtkNew<vtkMouthCavityFilter> mouth;
    mouth->SetInputConnection(scanner->GetOutputPort());
    vtkNew<vtkHoleFillFilter> holes;
    holes->SetInputConnection(mouth->GetOutputPort());
    holes->Update();
    ARTICULATE_CHECK(failures, std::string(mouth->GetErrorMessage()).empty(), mouth->GetErrorMessage());
    vtkImageData* raw = scanner->GetOutput();
    vtkImageData* out = holes->GetOutput();
    vtkDataArray* region = raw->GetPointData()->GetArray("TrueRegion");
    vtkDataArray* valid = raw->GetPointData()->GetArray(articulate::names::Valid);
    vtkDataArray* truth = raw->GetPointData()->GetArray(articulate::names::TrueCoordinates);
    vtkDataArray* removed = out->GetPointData()->GetArray("Removed");
    vtkDataArray* cavity = out->GetPointData()->GetArray("MouthCavity");
    vtkDataArray* filled = out->GetPointData()->GetArray("Filled");
    vtkDataArray* coordinates = out->GetPointData()->GetArray(articulate::names::Coordinates);
    long both = 0, either = 0, mouthPixels = 0, skin = 0, skinRemoved = 0, filledCount = 0, cavityCount = 0, lipCount = 0;
    double filledSquares = 0, cavityDepth = 0, lipDepth = 0;
    for (vtkIdType k = 0; region && removed && k < region->GetNumberOfTuples(); ++k)
    {
      const int r = static_cast<int>(region->GetTuple1(k));
      const bool inMouth = r == articulate::RegionTeeth || r == articulate::RegionTongue || r == articulate::RegionMouthCavity;
      const bool gone = removed->GetTuple1(k) != 0;
      if (valid->GetTuple1(k))
      {
        mouthPixels += inMouth;
        both += inMouth && gone;
        either += inMouth || gone;
        if (!inMouth && r != 255)
        {
          ++skin;
          skinRemoved += gone;
        }
      }
      if (filled->GetTuple1(k) && r != 255 && !inMouth)
      {
        double p[3], q[3];
        coordinates->GetTuple(k, p);
        truth->GetTuple(k, q);
        filledSquares += (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
        ++filledCount;
      }
      if (cavity->GetTuple1(k))
      {
        ++cavityCount;
        cavityDepth += coordinates->GetComponent(k, 2);
      }
      // The kept pixels around the cavity: the lips' inner border.
      if (!cavity->GetTuple1(k) && out->GetPointData()->GetArray(articulate::names::Valid)->GetTuple1(k))
      {
        const vtkIdType i = k % width, j = k / width;
        const bool borders = (i > 0 && cavity->GetTuple1(k - 1)) || (i + 1 < width && cavity->GetTuple1(k + 1)) ||
          (j > 0 && cavity->GetTuple1(k - width)) || (j + 1 < height && cavity->GetTuple1(k + width));
        if (borders)
        {
          ++lipCount;
          lipDepth += coordinates->GetComponent(k, 2);
        }
      }
    }
    const double iou = either ? static_cast<double>(both) / either : 1.0;
    const int* roi = mouth->GetUsedRegionOfInterest();
    std::printf("%s: region %d-%d x %d-%d; %ld valid mouth pixels, IoU %.3f, %.2f %% of skin and lips removed; %ld "
                "hole pixels filled, rms %.2f mm; cavity %ld pixels\n",
      phoneme, roi[0], roi[1], roi[2], roi[3], mouthPixels, iou, 100.0 * skinRemoved / std::max(1L, skin), filledCount,
      std::sqrt(filledSquares / std::max(1L, filledCount)), cavityCount);
    if (mouthPixels > 50)
    {
      ARTICULATE_CHECK(failures, iou >= 0.9, phoneme << ": IoU " << iou);
    }
    else
    {
      ARTICULATE_CHECK(failures, both + (either - both) <= 50, phoneme << ": closed mouth, yet " << either << " pixels removed");
    }
    ARTICULATE_CHECK(failures, skinRemoved <= 0.01 * skin, phoneme << ": " << skinRemoved << " skin pixels removed");
    // The cavity's surface lies behind the border it meets (z grows away
    // from the camera): concave.
    ARTICULATE_CHECK(failures, cavityCount == 0 || cavityDepth / cavityCount > lipDepth / std::max(1L, lipCount),
      phoneme << ": cavity at " << cavityDepth / std::max(1L, cavityCount) << " mm, its border at " << lipDepth / std::max(1L, lipCount));
    ARTICULATE_CHECK(failures, filledCount > 20 && std::sqrt(filledSquares / filledCount) < 2.0,
      phoneme << ": filled " << filledCount << " rms " << std::sqrt(filledSquares / std::max(1L, filledCount)));

    // The stripe filter keeps the surface; its passes along columns bring the
    // skin's depth closer to the truth than the rows' alone.
    double stripeRms[2] = { 0, 0 };
    for (int columns : { 0, 2 })
    {
      vtkNew<vtkStripeSmoothingFilter> stripes;
      stripes->SetInputConnection(holes->GetOutputPort());
      stripes->SetColumnPasses(columns);
      stripes->Update();
      vtkDataArray* smoothed = stripes->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
      double squares = 0;
      long count = 0;
      for (vtkIdType k = 0; k < region->GetNumberOfTuples(); ++k)
      {
        const int r = static_cast<int>(region->GetTuple1(k));
        const double e = smoothed->GetComponent(k, 2) - truth->GetComponent(k, 2);
        if (valid->GetTuple1(k) && !removed->GetTuple1(k) && (r == articulate::RegionSkin || r == articulate::RegionEye) &&
          std::abs(e) < 5.0)
        {
          squares += e * e;
          ++count;
        }
      }
      stripeRms[columns / 2] = std::sqrt(squares / std::max(1L, count));
    }
    std::printf("%s: skin and eyes after the stripe filter %.3f mm, with 2 passes along columns %.3f mm\n", phoneme,
      stripeRms[0], stripeRms[1]);
    ARTICULATE_CHECK(failures, stripeRms[0] < 1.0 && stripeRms[1] < stripeRms[0],
      phoneme << ": stripes " << stripeRms[0] << " / " << stripeRms[1]);
  }

  // The decoder's reliability through the filter (MinimumRelativeModulation,
  // off by default): a frame's Modulation array with a dim patch in the
  // region of interest; the patch is removed with the reliability asked for,
  // not without it, nor where the frame has no Modulation array.
  {
    vtkNew<vtkParametricHeadSource> head;
    vtkNew<vtkVirtualScanFrameSource> scanner;
    scanner->SetInputConnection(head->GetOutputPort());
    scanner->SetImageSize(160, 120);
    scanner->Update();
    vtkNew<vtkImageData> frame;
    frame->DeepCopy(scanner->GetOutput());
    vtkDataArray* v = frame->GetPointData()->GetArray(articulate::names::Valid);
    vtkNew<vtkFloatArray> modulation;
    modulation->SetName(articulate::names::Modulation);
    modulation->SetNumberOfTuples(v->GetNumberOfTuples());
    modulation->Fill(50.0); // of the 24 patch pixels, those the scanner decoded count
    const int roi[4] = { 60, 100, 40, 70 };
    int patch = 0;
    for (int j = 52; j < 56; ++j)
    {
      for (int i = 77; i < 83; ++i)
      {
        const vtkIdType k = static_cast<vtkIdType>(j) * 160 + i;
        modulation->SetValue(k, 5.0f);
        patch += v->GetTuple1(k) != 0;
      }
    }
    auto removedIn = [&](vtkImageData* input, double relative, double residualMaximum = 0.0) {
      vtkNew<vtkMouthCavityFilter> mouth;
      mouth->SetInputData(input);
      mouth->SetRegionOfInterest(roi);
      mouth->SetMinimumRelativeModulation(relative);
      mouth->SetMaximumFringeResidual(residualMaximum);
      mouth->Update();
      vtkDataArray* removed = mouth->GetOutput()->GetPointData()->GetArray("Removed");
      int total = 0, inPatch = 0;
      for (vtkIdType k = 0; removed && k < removed->GetNumberOfTuples(); ++k)
      {
        const int i = static_cast<int>(k % 160), j = static_cast<int>(k / 160);
        total += removed->GetTuple1(k) != 0;
        inPatch += removed->GetTuple1(k) != 0 && i >= 77 && i < 83 && j >= 52 && j < 56;
      }
      return std::make_pair(total, inPatch);
    };
    const auto without = removedIn(frame, 0.0);
    const auto missing = removedIn(frame, 0.4); // no Modulation array yet
    frame->GetPointData()->AddArray(modulation);
    const auto off = removedIn(frame, 0.0);
    const auto on = removedIn(frame, 0.4);
    std::printf("reliability through the filter: %d removed (%d of the %d dim pixels) against %d without\n", on.first,
      on.second, patch, off.first);
    ARTICULATE_CHECK(failures, patch >= 12 && on.second == patch && on.first >= off.first + patch - off.second &&
        off.second < patch && off == without && missing == without,
      "reliability: " << on.first << "/" << on.second << " with it, " << off.first << "/" << off.second
                      << " without, " << missing.first << " with no Modulation array, " << patch << " dim");
    // The fringe residual alike (MaximumFringeResidual, off by default): the
    // same patch 0.5 where the rest has 0.02; removed above 0.2, not without
    // the setting, nor where the frame has no FringeResidual array.
    const auto noResidual = removedIn(frame, 0.0, 0.2);
    vtkNew<vtkFloatArray> residual;
    residual->SetName(articulate::names::FringeResidual);
    residual->SetNumberOfTuples(v->GetNumberOfTuples());
    for (vtkIdType k = 0; k < residual->GetNumberOfTuples(); ++k)
    {
      residual->SetValue(k, modulation->GetValue(k) < 10.0f ? 0.5f : 0.02f);
    }
    frame->GetPointData()->AddArray(residual);
    const auto residualOff = removedIn(frame, 0.0, 0.0);
    const auto residualOn = removedIn(frame, 0.0, 0.2);
    ARTICULATE_CHECK(failures, residualOn.second == patch && residualOn.first >= off.first + patch - off.second &&
        residualOff == without && noResidual == without,
      "fringe residual: " << residualOn.first << "/" << residualOn.second << " with it, " << residualOff.first << "/"
                          << residualOff.second << " without, " << noResidual.first
                          << " with no FringeResidual array, " << patch << " in the patch");
  }

  // Bad frames: no valid pixel; not a scan frame.
  vtkObject::GlobalWarningDisplayOff();
  {
    vtkNew<vtkParametricHeadSource> head;
    vtkNew<vtkVirtualScanFrameSource> scanner;
    scanner->SetInputConnection(head->GetOutputPort());
    scanner->SetImageSize(64, 48);
    scanner->Update();
    vtkNew<vtkImageData> empty;
    empty->DeepCopy(scanner->GetOutput());
    vtkDataArray* v = empty->GetPointData()->GetArray(articulate::names::Valid);
    for (vtkIdType k = 0; k < v->GetNumberOfTuples(); ++k)
    {
      v->SetTuple1(k, 0);
    }
    vtkNew<vtkMouthCavityFilter> mouth;
    mouth->SetInputData(empty);
    mouth->Update();
    ARTICULATE_CHECK(failures, std::string(mouth->GetErrorMessage()).find("no valid pixel") != std::string::npos,
      mouth->GetErrorMessage());
    vtkNew<vtkImageData> plain;
    plain->SetDimensions(8, 8, 1);
    vtkNew<vtkHoleFillFilter> holes;
    holes->SetInputData(plain);
    holes->Update();
    ARTICULATE_CHECK(failures, std::string(holes->GetErrorMessage()).find("not a scan frame") != std::string::npos,
      holes->GetErrorMessage());
    // A frame with no hole: nothing filled, nothing changed.
    vtkNew<vtkImageData> full;
    full->DeepCopy(scanner->GetOutput());
    v = full->GetPointData()->GetArray(articulate::names::Valid);
    for (vtkIdType k = 0; k < v->GetNumberOfTuples(); ++k)
    {
      v->SetTuple1(k, 1);
    }
    holes->SetInputData(full);
    holes->Update();
    ARTICULATE_CHECK(failures, holes->GetNumberOfFilledPixels() == 0 && std::string(holes->GetErrorMessage()).empty(),
      holes->GetNumberOfFilledPixels() << " filled in a frame without holes");
    // A region of interest reaching past the frame's edge (a heap corruption
    // once): cut to the frame; one wholly outside it is refused.
    vtkNew<vtkMouthCavityFilter> edge;
    edge->SetInputConnection(scanner->GetOutputPort());
    const int small[2] = { 64, 48 }; // this block's scanner
    const int past[4] = { 0, small[0], 0, small[1] };
    edge->SetRegionOfInterest(past);
    edge->Update();
    const int* used = edge->GetUsedRegionOfInterest();
    ARTICULATE_CHECK(failures, std::string(edge->GetErrorMessage()).empty() && used[0] == 0 && used[1] == small[0] - 1 &&
        used[2] == 0 && used[3] == small[1] - 1, "a region past the edge: " << edge->GetErrorMessage() << " " << used[1] << " " << used[3]);
    const int outside[4] = { small[0] + 10, small[0] + 20, 0, 10 };
    edge->SetRegionOfInterest(outside);
    edge->Update();
    ARTICULATE_CHECK(failures, std::string(edge->GetErrorMessage()).find("lies outside the 64x48 frame") != std::string::npos,
      "a region outside the frame: " << edge->GetErrorMessage());
  }
  vtkObject::GlobalWarningDisplayOn();
  // The three filters keep a frame's field data: a decoded frame's
  // TextureDelay (when its texture was seen) reaches the registration.
  {
    vtkNew<vtkParametricHeadSource> head;
    vtkNew<vtkVirtualScanFrameSource> scanner;
    scanner->SetInputConnection(head->GetOutputPort());
    scanner->SetImageSize(160, 120);
    scanner->Update();
    vtkNew<vtkImageData> decoded;
    decoded->DeepCopy(scanner->GetOutput());
    vtkNew<vtkDoubleArray> delay;
    delay->SetName(articulate::names::TextureDelay);
    delay->InsertNextValue(0.5);
    decoded->GetFieldData()->AddArray(delay);
    vtkNew<vtkMouthCavityFilter> mouth;
    mouth->SetInputData(decoded);
    vtkNew<vtkHoleFillFilter> holes;
    holes->SetInputConnection(mouth->GetOutputPort());
    vtkNew<vtkStripeSmoothingFilter> stripes;
    stripes->SetInputConnection(holes->GetOutputPort());
    stripes->Update();
    vtkDataArray* kept = stripes->GetOutput()->GetFieldData()->GetArray(articulate::names::TextureDelay);
    ARTICULATE_CHECK(failures, kept && kept->GetTuple1(0) == 0.5, "the texture's delay through the three filters");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
