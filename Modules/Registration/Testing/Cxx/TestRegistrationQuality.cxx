// The registration's quality flags and its aligned maps, piece by piece:
// the eyes are the upper cells of the reference darkest against their
// surround (indexed among its valid cells, as the registered vertices are;
// not a shaded side, dark all around); a frame is flagged for too few
// vertices found, or for lids over the irises (thesis Fig. 8.5: their
// contrast gone), not for the face brightening; reasons reduce to their kind; a scan
// frame without markers becomes an empty map with its reason (and the axis
// the resampler places its vertices from) instead of stopping the sequence; a mask crops a map; vtkRegistrationQuality adds
// Flagged and sums the frames it saw.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "FlowMapArrays.h"
#include "RegistrationQuality.h"
#include "vtkAlignedCylindricalMap.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRegistrationQuality.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <string>
#include <vector>

namespace
{
// A cylinder of 80 mm around a vertical axis 480 mm from the camera, seen
// from the front: 40 x 30 points 2 mm apart.
vtkSmartPointer<vtkImageData> FlatScan()
{
  auto scan = vtkSmartPointer<vtkImageData>::New();
  const int w = 40, h = 30;
  scan->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetName(articulate::names::Coordinates);
  xyz->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> texture;
  texture->SetName(articulate::names::Texture);
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(articulate::names::Valid);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double x = 2.0 * (i - w / 2), y = 2.0 * (j - h / 2);
      xyz->InsertNextTuple3(x, y, 480.0 - std::sqrt(80.0 * 80.0 - x * x));
      texture->InsertNextValue(static_cast<float>(100 + i));
      valid->InsertNextValue(1);
    }
  }
  scan->GetPointData()->AddArray(xyz);
  scan->GetPointData()->AddArray(texture);
  scan->GetPointData()->AddArray(valid);
  return scan;
}

// Four rigid markers of frame 0 (none for any other frame).
vtkSmartPointer<vtkTable> Markers()
{
  auto table = vtkSmartPointer<vtkTable>::New();
  const char* names[] = { "frame", "marker", "rigid", "lost", "x", "y", "z" };
  for (const char* name : names)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
  }
  const double points[4][3] = { { -20, 20, 402.5 }, { 20, 20, 402.5 }, { 0, -20, 400 }, { 10, 0, 400.6 } };
  table->SetNumberOfRows(4);
  for (int m = 0; m < 4; ++m)
  {
    const double row[7] = { 0, static_cast<double>(m), 1, 0, points[m][0], points[m][1], points[m][2] };
    for (int c = 0; c < 7; ++c)
    {
      table->SetValue(m, c, row[c]);
    }
  }
  return table;
}
} // namespace

int TestRegistrationQuality(int, char*[])
{
  using namespace articulate;
  int failures = 0;

  // The eyes: a 20 x 20 map, the first row invalid, three dark cells in the upper half.
  const int w = 20, h = 20;
  std::vector<std::uint8_t> valid(w * h, 1);
  std::vector<double> texture(w * h, 120.0);
  for (int i = 0; i < w; ++i)
  {
    valid[i] = 0;
  }
  const int dark[3] = { 12 * w + 3, 15 * w + 7, 18 * w + 11 };
  for (int c : dark)
  {
    texture[c] = 10.0 + c % 7;
  }
  texture[4 * w + 4] = 0.0; // dark, but in the lower half: not an eye
  // The shaded side of the face: darker than the irises, but as dark as all
  // around it.
  for (int y = 11; y < h; ++y)
  {
    for (int x = 14; x < w; ++x)
    {
      texture[y * w + x] = 5.0;
    }
  }
  // A face has two eyes: of the three dark groups (a cell each) the two of
  // the greatest contrast are kept (dark[1] is the lightest, 16 grey levels);
  // with every group kept (NumberOfEyes 0), all three.
  const std::vector<EyeVertex> twoEyes = FindEyeVertices(valid, texture, w, h);
  ARTICULATE_CHECK(failures,
    twoEyes.size() == 2 && twoEyes[0].Vertex != dark[1] - w && twoEyes[1].Vertex != dark[1] - w &&
      twoEyes[0].Vertex != twoEyes[1].Vertex,
    twoEyes.size() << " eye vertices kept of the three dark cells, the lightest dropped");
  RegistrationQualityOptions everyGroup;
  everyGroup.NumberOfEyes = 0;
  const std::vector<EyeVertex> eyes = FindEyeVertices(valid, texture, w, h, everyGroup);
  ARTICULATE_CHECK(failures, eyes.size() == 3, eyes.size() << " eye vertices, 2 % of the upper half's 160 cells is 3");
  for (std::size_t k = 0; k < eyes.size(); ++k)
  {
    bool found = false;
    for (int c : dark)
    {
      found |= eyes[k].Vertex == c - w && eyes[k].Texture == texture[c]; // the first row is not a vertex
    }
    ARTICULATE_CHECK(failures, found, "eye vertex " << eyes[k].Vertex << " is not one of the dark cells");
  }

  // The flags, against the named thresholds.
  std::vector<std::uint8_t> vertexValid(w * h - w, 1);
  std::vector<double> registered(w * h - w, 120.0);
  for (int c : dark)
  {
    registered[c - w] = texture[c] + 25.0; // brighter, but keeping more than half the contrast
  }
  ARTICULATE_CHECK(failures, RegistrationProblemOf(0.9, vertexValid, registered, eyes).empty(), "open eyes flagged");
  // The shading changes as the head turns: the whole face 60 grey levels
  // brighter leaves the irises as dark against it.
  std::vector<double> shaded = registered;
  for (double& t : shaded)
  {
    t += 60.0;
  }
  ARTICULATE_CHECK(failures, RegistrationProblemOf(0.9, vertexValid, shaded, eyes).empty(), "a brighter face flagged");
  const std::string few = RegistrationProblemOf(0.61, vertexValid, registered, eyes);
  ARTICULATE_CHECK(failures, few == "only 61 % of the reference's vertices found in the frame", few);
  ARTICULATE_CHECK(failures, ProblemKind(few) == "too few of the reference's vertices found in the frame", ProblemKind(few));
  const std::string unaligned = "frame 9: 2 rigid markers in common with the reference, absolute orientation needs 3";
  ARTICULATE_CHECK(failures, ProblemKind(unaligned) == "2 rigid markers in common with the reference, absolute orientation needs 3",
    ProblemKind(unaligned));
  registered[dark[0] - w] += 40.0; // two irises lose more than half their contrast, the third a quarter
  registered[dark[1] - w] += 40.0;
  // What is measured: the eye vertices' mean covered share, each by its
  // definition (the ring is 120 in the frame as in the reference): a share
  // of contrast lost ramps from 0 at 0.25 to 1 at 0.75 (the default
  // ClosedEyeContrastLoss 0.5, +-0.25). The third iris, a quarter of its
  // contrast lost, counts nothing; the two others about 0.7.
  double lost = 0.0;
  for (const EyeVertex& eye : eyes)
  {
    const double loss = 1.0 - (120.0 - registered[static_cast<std::size_t>(eye.Vertex)]) / eye.Contrast;
    lost += std::min(1.0, std::max(0.0, (loss - 0.25) / 0.5));
  }
  lost /= static_cast<double>(eyes.size());
  const std::string lostWords = "the eyes look closed (" + std::to_string(static_cast<int>(100 * lost)) + " %";
  ARTICULATE_CHECK(failures, lost > 0.4 && lost < 0.5 && RegistrationProblemOf(0.9, vertexValid, registered, eyes).find(lostWords) == 0,
    lost << ": " << RegistrationProblemOf(0.9, vertexValid, registered, eyes));
  RegistrationQualityOptions lenient;
  lenient.ClosedEyeShare = 0.7;
  ARTICULATE_CHECK(failures, RegistrationProblemOf(0.9, vertexValid, registered, eyes, lenient).empty(),
    "two lids of three are below a share of 0.7");
  ARTICULATE_CHECK(failures,
    ProblemKind(RegistrationProblemOf(0.9, vertexValid, registered, eyes)) == "the eyes look closed: the mapping breaks there (thesis Fig. 8.5)",
    ProblemKind(RegistrationProblemOf(0.9, vertexValid, registered, eyes)));
  ARTICULATE_CHECK(failures, std::abs(EyeCoverage(vertexValid, registered, eyes) - lost) < 1e-12,
    EyeCoverage(vertexValid, registered, eyes) << " against " << lost);
  ARTICULATE_CHECK(failures, EyeCoverage(std::vector<std::uint8_t>(vertexValid.size(), 0), registered, eyes) == -1.0,
    "no eye seen: -1");
  // Closed eyes where too few vertices were found too: said first, both said.
  const std::string both = RegistrationProblemOf(0.61, vertexValid, registered, eyes);
  ARTICULATE_CHECK(failures, IsClosedEyesProblem(both) && both.find("; only 61 % of the reference's vertices") != std::string::npos,
    both);
  // From a coverage measured already (vtkRegistrationQuality's): the same
  // words; a coverage of -1 (no eye seen) says nothing of the eyes.
  ARTICULATE_CHECK(failures, RegistrationProblemOf(0.9, lost) == RegistrationProblemOf(0.9, vertexValid, registered, eyes) &&
      RegistrationProblemOf(0.61, lost) == both && RegistrationProblemOf(0.9, 0.2).empty() &&
      RegistrationProblemOf(0.61, -1.0) == few && RegistrationProblemOf(0.9, 0.5).find("the eyes look closed (50 %") == 0,
    RegistrationProblemOf(0.9, 0.5) << " / " << RegistrationProblemOf(0.61, -1.0));
  // What the eyelid motion learns from (vtkEyelidMotion): closed eyes, not the other problems.
  ARTICULATE_CHECK(failures, IsClosedEyesProblem(RegistrationProblemOf(0.9, vertexValid, registered, eyes)) &&
      !IsClosedEyesProblem(few) && !IsClosedEyesProblem(unaligned) && !IsClosedEyesProblem(""),
    "closed eyes told from the other problems");

  // Two eyes and the shadow at the nose's bridge between them, darker than
  // the eyes' rims (a square 3 x 3 group, not a strip): the shadow is no
  // eye, so shut lids cover every eye vertex. Kept, it held 9 of 37 eye
  // cells, as the simulator's head held 110 of 562 at 256 x 256.
  {
    const int mw = 60, mh = 40;
    std::vector<std::uint8_t> faceValid(mw * mh, 1);
    std::vector<double> open(mw * mh, 150.0);
    std::vector<std::uint8_t> inEye(mw * mh, 0);
    for (int y = 0; y < mh; ++y)
      for (int x = 0; x < mw; ++x)
      {
        for (const int cx : { 15, 45 })
        {
          const double r = std::hypot((x - cx) / 3.0, (y - 30) / 1.5);
          if (r <= 1.0)
          {
            open[y * mw + x] = 20.0 + 60.0 * r; // the pupil darkest, the iris's rim 80
            inEye[y * mw + x] = 1;
          }
        }
        if (x >= 29 && x <= 31 && y >= 33 && y <= 35)
        {
          open[y * mw + x] = 60.0;
        }
      }
    RegistrationQualityOptions all; // every dark cell a candidate
    all.EyeShare = 0.1;
    std::vector<double> shut = open;
    for (int c = 0; c < mw * mh; ++c)
    {
      shut[c] = inEye[c] ? 150.0 : shut[c];
    }
    const std::vector<EyeVertex> twoEyes = FindEyeVertices(faceValid, open, mw, mh, all);
    all.NumberOfEyes = 0;
    const std::vector<EyeVertex> withShadow = FindEyeVertices(faceValid, open, mw, mh, all);
    int outside = 0;
    for (const EyeVertex& eye : twoEyes)
    {
      outside += !inEye[static_cast<std::size_t>(eye.Cell)];
    }
    const double shutTwo = EyeCoverage(faceValid, shut, twoEyes), shutAll = EyeCoverage(faceValid, shut, withShadow);
    ARTICULATE_CHECK(failures,
      !twoEyes.empty() && outside == 0 && withShadow.size() == twoEyes.size() + 9 && shutTwo == 1.0 && shutAll < 0.8,
      twoEyes.size() << " eye vertices, " << outside << " outside the eyes; every group " << withShadow.size()
                     << "; shut lids cover " << shutTwo << " (every group " << shutAll << ")");
  }

  // A lid half down over an iris, and a flow that followed it: the upper
  // half of the iris's cells flowed 3 cells down onto what is still dark.
  // Through that flow the eye looks open; moved as its surround moved
  // (SurroundFlow), the covered cells are seen. Rigid motion of the whole
  // map, the eye with it, leaves it open.
  {
    const int mw = 40, mh = 40, cx = 20, cy = 28;
    auto eyeMap = [&](int shiftX, int shiftY, bool lid) {
      FlowMap m;
      m.Width = mw;
      m.Height = mh;
      m.Valid.assign(mw * mh, 1);
      m.Channels.assign(1, std::vector<float>(mw * mh, 150.0f));
      for (int y = 0; y < mh; ++y)
        for (int x = 0; x < mw; ++x)
        {
          const double r = std::hypot(x - shiftX - cx, y - shiftY - cy);
          if (r <= 4.0 && !(lid && y - shiftY >= cy))
          {
            m.Channels[0][y * mw + x] = static_cast<float>(20.0 + 5.0 * r);
          }
        }
      return m;
    };
    RegistrationQualityOptions ring;
    ring.EyeSurroundRadius = 6;
    ring.EyeFlowTolerance = 1.0; // a cell: the lid's edge then lies on a row of cells
    const FlowMap open = eyeMap(0, 0, false), lidded = eyeMap(0, 0, true), moved = eyeMap(3, -2, false);
    const std::vector<EyeVertex> irises = FindEyeVertices(open, 0, ring);
    // A dark strip taller than wide (the shadow beside a nose), darker than
    // the iris: not an eye, and the iris keeps its vertices.
    FlowMap striped = open;
    for (int y = 22; y < 36; ++y)
      for (int x = 7; x < 9; ++x)
      {
        striped.Channels[0][y * mw + x] = 10.0f;
      }
    const std::vector<EyeVertex> notStrip = FindEyeVertices(striped, 0, ring);
    int onStrip = 0;
    for (const EyeVertex& eye : notStrip)
    {
      onStrip += eye.Cell % mw < 12;
    }
    ARTICULATE_CHECK(failures, onStrip == 0 && notStrip.size() == irises.size(),
      "a dark vertical strip is no eye: " << onStrip << " of " << notStrip.size() << " eye vertices on it (" << irises.size()
                                          << " without it)");
    FlowField followed;
    followed.Width = mw;
    followed.Height = mh;
    followed.U.assign(mw * mh, 0.0f);
    followed.V.assign(mw * mh, 0.0f);
    int upper = 0, stillUnder = 0; // under the lid, and still under it a cell (the tolerance) lower
    for (const EyeVertex& eye : irises)
    {
      if (eye.Cell / mw >= cy)
      {
        followed.V[static_cast<std::size_t>(eye.Cell)] = -3.0f;
        ++upper;
        stillUnder += eye.Cell / mw - 1 >= cy;
      }
    }
    std::vector<std::uint8_t> seen;
    std::vector<double> seenTexture;
    const FlowMap through = WarpBack(lidded, followed);
    for (std::size_t c = 0; c < through.Valid.size(); ++c)
    {
      seen.push_back(through.Valid[c]);
      seenTexture.push_back(through.Channels[0][c]);
    }
    const double alongFlow = EyeCoverage(seen, seenTexture, irises, ring);
    const double alongSurround = EyeCoverageThroughSurround(open, irises, lidded, followed, 0, ring);
    RegistrationQualityOptions strict = ring;
    strict.EyeFlowTolerance = 0.0;
    const double alongSurroundOnly = EyeCoverageThroughSurround(open, irises, lidded, followed, 0, strict);
    // Whatever the contrast loss that marks a vertex covered, one that lost
    // all of it counts whole (the ramp stays within [0, 1]).
    RegistrationQualityOptions lateLoss = strict;
    lateLoss.ClosedEyeContrastLoss = 0.95;
    ARTICULATE_CHECK(failures, EyeCoverageThroughSurround(open, irises, lidded, followed, 0, lateLoss) == alongSurroundOnly,
      EyeCoverageThroughSurround(open, irises, lidded, followed, 0, lateLoss) << " against " << alongSurroundOnly);
    FlowField rigid = followed;
    std::fill(rigid.U.begin(), rigid.U.end(), 3.0f);
    std::fill(rigid.V.begin(), rigid.V.end(), -2.0f);
    const double movedOpen = EyeCoverageThroughSurround(open, irises, moved, rigid, 0, ring);
    std::printf("a lid half over the iris (%zu eye cells, %d under it): coverage through the flow that followed it %.2f, "
                "through the surround %.2f (tolerance 0: %.2f); the eye moved with the head %.2f\n",
      irises.size(), upper, alongFlow, alongSurround, alongSurroundOnly, movedOpen);
    const double n = static_cast<double>(irises.size());
    ARTICULATE_CHECK(failures, irises.size() >= 10 && upper * 3 >= static_cast<int>(irises.size()), irises.size() << " " << upper);
    // Through the flow: open. Through the surround: the cells under the lid,
    // all of them without a tolerance; with a tolerance of one cell those
    // still under it a cell lower, and part of those a cell lower sees on
    // the iris's brighter rim.
    ARTICULATE_CHECK(failures, alongFlow < ring.ClosedEyeShare && alongSurroundOnly == upper / n &&
        alongSurroundOnly > ring.ClosedEyeShare && alongSurround >= stillUnder / n && alongSurround < upper / n && alongSurround > alongFlow &&
        movedOpen == 0.0,
      alongFlow << " " << alongSurround << " " << alongSurroundOnly << " " << movedOpen);
    ARTICULATE_CHECK(failures, EyesLookClosed(open, irises, lidded, followed, 0, strict) &&
        !EyesLookClosed(open, irises, lidded, followed, 0, [&] { RegistrationQualityOptions f = strict; f.EyeFlowTolerance = 3; return f; }()) &&
        !EyesLookClosed(open, irises, moved, rigid, 0, strict),
      "EyesLookClosed judges through the surround, within the tolerance");

    // A sequence reached through G_k: its local reference f_k has the eye 4
    // cells lower than the reference and the flow between the sessions did
    // not see it (zero), so the reference's upper iris cells fall on skin.
    // With all the reference's eye vertices f_k's open eye looks partly
    // covered; with those f_k shows open (EyesSeenOpen) it is open, and a lid
    // half over f_k's iris is closed. vtkRegistrationQuality does the same
    // from its LocalReferenceFrame on.
    const FlowMap local = eyeMap(0, -4, false), localLidded = eyeMap(0, -4, true);
    FlowField missed = rigid;
    std::fill(missed.U.begin(), missed.U.end(), 0.0f);
    std::fill(missed.V.begin(), missed.V.end(), 0.0f);
    const std::vector<EyeVertex> seenOpen = EyesSeenOpen(open, irises, local, missed, 0, ring);
    const double allAtLocal = EyeCoverageThroughSurround(open, irises, local, missed, 0, ring);
    const double ownAtLocal = EyeCoverageThroughSurround(open, seenOpen, local, missed, 0, ring);
    const double ownLidded = EyeCoverageThroughSurround(open, seenOpen, localLidded, missed, 0, ring);
    std::printf("f_k's eye 4 cells off, the flow between sessions zero: %zu of %zu eye vertices seen open; coverage of "
                "f_k itself %.2f with all of them, %.2f with those; a lid over f_k's iris %.2f\n",
      seenOpen.size(), irises.size(), allAtLocal, ownAtLocal, ownLidded);
    // (Those seen open lost less than half their contrast each, some a little.)
    ARTICULATE_CHECK(failures, !seenOpen.empty() && seenOpen.size() < irises.size() && allAtLocal > ring.ClosedEyeShare &&
        ownAtLocal < 0.1 && ownLidded > ring.ClosedEyeShare,
      seenOpen.size() << " " << allAtLocal << " " << ownAtLocal << " " << ownLidded);

    // The same through the filter: frame 0 (its LocalReferenceFrame) is f_k,
    // then the same frame's data become the lidded f_k.
    auto asImage = [&](const FlowMap& m) {
      vtkNew<vtkImageData> image;
      image->SetDimensions(mw, mh, 1);
      WriteFlowMapArrays(image, m, { names::Texture }, { 1 });
      return vtkSmartPointer<vtkImageData>(image.Get());
    };
    vtkSmartPointer<vtkImageData> referenceImage = asImage(open), frameImage = asImage(local);
    vtkNew<vtkImageData> flowImage;
    flowImage->SetDimensions(mw, mh, 1);
    WriteFlowField(flowImage, missed);
    vtkNew<vtkPolyData> registered;
    vtkNew<vtkUnsignedCharArray> registeredValid;
    registeredValid->SetName(names::Valid);
    vtkNew<vtkFloatArray> registeredTexture;
    registeredTexture->SetName(names::Texture);
    for (int c = 0; c < mw * mh; ++c)
    {
      registeredValid->InsertNextValue(1);
      registeredTexture->InsertNextValue(150.0f);
    }
    registered->GetPointData()->AddArray(registeredValid);
    registered->GetPointData()->AddArray(registeredTexture);
    vtkNew<vtkDoubleArray> all;
    all->SetName(names::ValidFraction);
    all->InsertNextValue(1.0);
    registered->GetFieldData()->AddArray(all);
    vtkNew<vtkRegistrationQuality> judge;
    judge->SetInputData(registered);
    judge->SetReferenceMapData(referenceImage);
    judge->SetInputData(2, frameImage);
    judge->SetInputData(3, flowImage);
    judge->SetEyeSurroundRadius(6);
    judge->Update();
    const int atLocal = judge->GetNumberOfFlaggedFrames(), judgedBy = judge->GetNumberOfEyeVertices();
    frameImage->DeepCopy(asImage(localLidded));
    frameImage->Modified();
    judge->Update();
    ARTICULATE_CHECK(failures, atLocal == 0 && judgedBy == static_cast<int>(seenOpen.size()) &&
        judge->GetNumberOfFlaggedFrames() == 1 && judge->GetFlagReason(0).find("eyes look closed") != std::string::npos,
      "the filter judges f_k's lids by the eyes f_k shows open: " << atLocal << " flagged at f_k, " << judgedBy
        << " eye vertices, then " << judge->GetNumberOfFlaggedFrames() << " flagged");

    // Two time steps, f_k open then lidded, each texture half a frame after
    // its geometry (TextureDelay 0.5, the thesis's fifth image): the second
    // frame's coverage is the mean of the two textures', at the frame's time.
    auto twoFrames = [&](bool late) {
      vtkNew<vtkRegistrationQuality> timed;
      timed->SetInputData(registered);
      timed->SetReferenceMapData(referenceImage);
      timed->SetInputData(2, frameImage);
      timed->SetInputData(3, flowImage);
      timed->SetEyeSurroundRadius(6);
      const double times[2] = { 0.0, 0.025 };
      timed->GetInputAlgorithm(0, 0)->GetOutputInformation(0)->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times, 2);
      double coverage[2];
      for (int f = 0; f < 2; ++f)
      {
        frameImage->DeepCopy(asImage(f == 0 ? local : localLidded));
        if (late)
        {
          vtkNew<vtkDoubleArray> delay;
          delay->SetName(names::TextureDelay);
          delay->InsertNextValue(0.5);
          frameImage->GetFieldData()->AddArray(delay);
        }
        frameImage->Modified();
        timed->UpdateTimeStep(times[f]);
        coverage[f] = timed->GetSummary("s", 2).EyeCoverage.at(f);
      }
      return std::make_pair(coverage[0], coverage[1]);
    };
    const auto atTexture = twoFrames(false), atFrame = twoFrames(true);
    ARTICULATE_CHECK(failures,
      atFrame.first == atTexture.first && atTexture.second > ring.ClosedEyeShare &&
        std::abs(atFrame.second - 0.5 * (atTexture.first + atTexture.second)) < 1e-12,
      "a texture half a frame late: coverage " << atFrame.first << ", " << atFrame.second << " at the frames' time, "
                                               << atTexture.first << ", " << atTexture.second << " at the textures'");
  }

  // Aligned maps: frame 0 has markers, frame 1 (t = 0.025 s at 40 Hz) none.
  // The scan's texture was taken half a frame after its geometry (as
  // vtkPhaseShiftReader writes it): the map carries that on.
  vtkSmartPointer<vtkImageData> scan = FlatScan();
  {
    vtkNew<vtkDoubleArray> delay;
    delay->SetName(names::TextureDelay);
    delay->InsertNextValue(0.5);
    scan->GetFieldData()->AddArray(delay);
  }
  vtkSmartPointer<vtkTable> markers = Markers();
  vtkNew<vtkAlignedCylindricalMap> map;
  map->SetInputData(scan);
  map->SetMarkersData(markers);
  map->SetReferenceMarkersData(markers);
  const int size[2] = { 32, 24 };
  map->SetMapSize(const_cast<int*>(size));
  map->UpdateTimeStep(0.0);
  vtkImageData* m0 = map->GetOutput();
  vtkDataArray* v0 = m0->GetPointData()->GetArray(names::Valid);
  long valid0 = 0;
  for (vtkIdType c = 0; v0 && c < v0->GetNumberOfTuples(); ++c)
  {
    valid0 += v0->GetTuple1(c) != 0;
  }
  ARTICULATE_CHECK(failures, m0->GetDimensions()[0] == 32 && m0->GetDimensions()[1] == 24 && valid0 > 50 &&
      !m0->GetFieldData()->GetAbstractArray(names::RegistrationProblem) &&
      m0->GetFieldData()->GetArray(names::AlignmentResidual) &&
      std::abs(m0->GetFieldData()->GetArray(names::AlignmentResidual)->GetTuple1(0)) < 1e-6 &&
      m0->GetFieldData()->GetArray(names::TextureDelay) &&
      m0->GetFieldData()->GetArray(names::TextureDelay)->GetTuple1(0) == 0.5,
    "frame 0: " << valid0 << " valid cells of 32 x 24, the markers aligned to themselves, the scan's texture delay kept");
  vtkNew<vtkImageData> reference;
  reference->DeepCopy(m0);

  map->Modified(); // the scan is given data, without time steps of its own
  map->UpdateTimeStep(0.025);
  vtkImageData* m1 = map->GetOutput();
  auto* problem = vtkStringArray::SafeDownCast(m1->GetFieldData()->GetAbstractArray(names::RegistrationProblem));
  vtkDataArray* v1 = m1->GetPointData()->GetArray(names::Valid);
  ARTICULATE_CHECK(failures, problem && problem->GetValue(0).find("no rigid markers for frame 1") != std::string::npos &&
      v1 && v1->GetRange()[1] == 0 && *map->GetErrorMessage() == '\0' && m1->GetFieldData()->GetArray(names::AxisOrigin) &&
      m1->GetFieldData()->GetArray(names::HeightRange),
    "frame 1 without markers: " << (problem ? problem->GetValue(0) : std::string("no problem recorded")));

  // A mask crops the map; a mask of another size is an error.
  vtkNew<vtkImageData> mask;
  mask->SetExtent(0, 31, 0, 23, 0, 0);
  vtkNew<vtkUnsignedCharArray> keep;
  keep->SetName(names::Valid);
  keep->SetNumberOfTuples(32 * 24);
  for (vtkIdType c = 0; c < 32 * 24; ++c)
  {
    keep->SetValue(c, c % 32 < 16 ? 1 : 0); // the left half
  }
  mask->GetPointData()->AddArray(keep);
  map->SetMaskData(mask);
  map->Modified();
  map->UpdateTimeStep(0.0);
  vtkDataArray* cropped = map->GetOutput()->GetPointData()->GetArray(names::Valid);
  long kept = 0, outside = 0;
  for (vtkIdType c = 0; c < cropped->GetNumberOfTuples(); ++c)
  {
    kept += cropped->GetTuple1(c) != 0;
    outside += cropped->GetTuple1(c) != 0 && c % 32 >= 16;
  }
  ARTICULATE_CHECK(failures, outside == 0 && kept > 0 && kept < valid0, "cropped: " << kept << " of " << valid0 << ", " << outside << " outside");

  // vtkRegistrationQuality: Flagged on a mesh, and the frames summed up.
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkUnsignedCharArray> meshValid;
  meshValid->SetName(names::Valid);
  vtkNew<vtkFloatArray> meshTexture;
  meshTexture->SetName(names::Texture);
  for (std::size_t v = 0; v < 10; ++v)
  {
    meshValid->InsertNextValue(v != 3);
    meshTexture->InsertNextValue(100.0f);
  }
  mesh->GetPointData()->AddArray(meshValid);
  mesh->GetPointData()->AddArray(meshTexture);
  vtkNew<vtkDoubleArray> fraction;
  fraction->SetName(names::ValidFraction);
  fraction->InsertNextValue(0.5);
  mesh->GetFieldData()->AddArray(fraction);
  vtkNew<vtkRegistrationQuality> quality;
  quality->SetInputData(mesh);
  quality->SetReferenceMapData(reference);
  quality->Update();
  vtkDataArray* flagged = quality->GetOutput()->GetFieldData()->GetArray(names::Flagged);
  ARTICULATE_CHECK(failures, flagged && flagged->GetTuple1(0) == 1 && quality->GetNumberOfFlaggedFrames() == 1 &&
      quality->GetFlaggedFrame(0) == 0 && quality->GetFlagReason(0).find("only 50 %") == 0 &&
      std::abs(quality->GetMeanValidFraction() - 0.5) < 1e-12,
    "a frame with half the vertices: " << quality->GetFlagReason(0));
  const std::vector<int> common = quality->GetCommonVertices();
  ARTICULATE_CHECK(failures, common.size() == 10 && common[3] == 0 && common[2] == 1, "the common vertices");
  quality->SetMinimumValidFraction(0.4);
  quality->Update();
  ARTICULATE_CHECK(failures, quality->GetNumberOfFlaggedFrames() == 0 && quality->GetNumberOfFrames() == 1,
    "a threshold of 0.4: " << quality->GetNumberOfFlaggedFrames() << " flagged");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
