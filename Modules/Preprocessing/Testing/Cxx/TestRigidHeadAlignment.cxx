// Rigid head alignment against the simulator's truth: a sequence whose actor
// sits elsewhere (thesis 8.3) aligned to the reference frame of another by
// the rigid markers gives the true transform, P_ref P_frame^-1 from the
// poses in truth/<id>/pose.tsv, with unit scale and no residual; the
// transform is what is applied to Coordinates; too few rigid markers and a
// frame without markers are refused with a message.
#include "ArticulateArrayNames.h"
#include "ArticulateTestCheck.h"
#include "ArticulateTSV.h"
#include "PhonemeSegmentFormats.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRigidHeadAlignment.h"
#include "vtkScanSequenceReader.h"
#include "vtkSessionSimulator.h"

#include <cmath>
#include <fstream>

namespace
{
// The 3 x 4 head-to-camera pose of a frame.
std::array<double, 12> Pose(const std::string& file, int frame)
{
  const auto table = articulate::ParseTSV(articulate::ReadFileBytes(file), file);
  const char* names[12] = { "r00", "r01", "r02", "tx", "r10", "r11", "r12", "ty", "r20", "r21", "r22", "tz" };
  std::array<double, 12> p{};
  for (int i = 0; i < 12; ++i)
  {
    p[static_cast<std::size_t>(i)] = std::stod(table.Get(static_cast<std::size_t>(frame), names[i]));
  }
  return p;
}
} // namespace

int TestRigidHeadAlignment(int, char*[])
{
  int failures = 0;
  const std::string corpus = articulate_test::Output("alignment-corpus");
  vtkNew<vtkSessionSimulator> simulator;
  simulator->SetOutputDirectory(corpus.c_str());
  simulator->SetImageSize(96, 72);
  simulator->AddSentence("a", "Pop up.");
  simulator->AddSentence("b", "We were away.");
  ARTICULATE_CHECK(failures, simulator->Write(), simulator->GetErrorMessage());

  vtkNew<vtkScanSequenceReader> scans;
  scans->SetFileName((corpus + "/sequences/b/scans.pvd").c_str());
  vtkNew<vtkRigidHeadAlignment> align;
  align->SetInputConnection(scans->GetOutputPort());
  align->SetMarkersFileName((corpus + "/truth/b/markers.tsv").c_str());
  align->SetReferenceMarkersFileName((corpus + "/truth/a/markers.tsv").c_str());
  align->SetReferenceFrame(0);
  const auto reference = Pose(corpus + "/truth/a/pose.tsv", 0);
  for (int frame : { 0, 17, 40 })
  {
    align->UpdateTimeStep(frame / 40.0);
    ARTICULATE_CHECK(failures, std::string(align->GetErrorMessage()).empty(), align->GetErrorMessage());
    vtkDataArray* m = align->GetOutput()->GetFieldData()->GetArray("RigidAlignment");
    const double scale = align->GetOutput()->GetFieldData()->GetArray("AlignmentScale")->GetTuple1(0);
    const double residual = align->GetOutput()->GetFieldData()->GetArray("AlignmentResidual")->GetTuple1(0);
    // Expected: P_ref P^-1, with P^-1 = [R^T | -R^T t].
    const auto p = Pose(corpus + "/truth/b/pose.tsv", frame);
    double worst = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        double expected = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          // (P^-1)_{k c}: R^T for c < 3, -R^T t for c == 3.
          double inverse = 0.0;
          if (c < 3)
          {
            inverse = p[static_cast<std::size_t>(4 * c + k)];
          }
          else
          {
            for (int q = 0; q < 3; ++q)
            {
              inverse -= p[static_cast<std::size_t>(4 * q + k)] * p[static_cast<std::size_t>(4 * q + 3)];
            }
          }
          expected += reference[static_cast<std::size_t>(4 * r + k)] * inverse;
        }
        if (c == 3)
        {
          expected += reference[static_cast<std::size_t>(4 * r + 3)];
        }
        worst = std::max(worst, std::abs(m->GetTuple1(4 * r + c) - expected));
      }
    }
    std::printf("frame %d: transform within %.2g of the truth, scale %.9f, residual %.2g mm\n", frame, worst, scale, residual);
    ARTICULATE_CHECK(failures, worst < 1e-6 && std::abs(scale - 1) < 1e-9 && residual < 1e-6,
      "frame " << frame << ": " << worst << ", scale " << scale << ", residual " << residual);
    // Applied to Coordinates, nothing else.
    vtkDataArray* before = scans->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
    vtkDataArray* after = align->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
    double applied = 0.0;
    for (vtkIdType k = 0; k < before->GetNumberOfTuples(); k += 37)
    {
      double a[3], b[3];
      before->GetTuple(k, a);
      after->GetTuple(k, b);
      for (int r = 0; r < 3; ++r)
      {
        const double q = m->GetTuple1(4 * r) * a[0] + m->GetTuple1(4 * r + 1) * a[1] + m->GetTuple1(4 * r + 2) * a[2] +
          m->GetTuple1(4 * r + 3);
        applied = std::max(applied, std::abs(q - b[r]));
      }
    }
    ARTICULATE_CHECK(failures, applied < 1e-9, "applied " << applied);
  }

  // Unreliable markers: the rigid ones moved by up to 2 mm. The markers'
  // transform is off; refined by ICP on the points around them against the
  // reference frame's scan, it comes back near the exact one.
  const std::string fine = articulate_test::Output("alignment-corpus-320");
  vtkNew<vtkSessionSimulator> fineSimulator;
  fineSimulator->SetOutputDirectory(fine.c_str());
  fineSimulator->SetImageSize(320, 240);
  fineSimulator->AddSentence("a", "Pop up.");
  fineSimulator->AddSentence("b", "We were away.");
  ARTICULATE_CHECK(failures, fineSimulator->Write(), fineSimulator->GetErrorMessage());
  const std::string noisy = articulate_test::Output("alignment-noisy-markers.tsv");
  {
    const std::string file = fine + "/truth/b/markers.tsv";
    const auto table = articulate::ParseTSV(articulate::ReadFileBytes(file), file);
    std::ofstream out(noisy);
    out << "frame\ttime\tmarker\tname\trigid\tx\ty\tz\n";
    unsigned state = 12345;
    auto jitter = [&state]() {
      state = state * 1103515245u + 12345u;
      return ((state >> 8) % 4001) / 1000.0 - 2.0; // -2 .. 2 mm
    };
    for (std::size_t r = 0; r < table.Rows.size(); ++r)
    {
      out << table.Get(r, "frame") << '\t' << table.Get(r, "time") << '\t' << table.Get(r, "marker") << '\t'
          << table.Get(r, "name") << '\t' << table.Get(r, "rigid");
      for (const char* c : { "x", "y", "z" })
      {
        out << '\t' << std::stod(table.Get(r, c)) + (table.Get(r, "rigid") == "1" ? jitter() : 0.0);
      }
      out << '\n';
    }
  }
  vtkNew<vtkScanSequenceReader> referenceScans;
  referenceScans->SetFileName((fine + "/sequences/a/scans.pvd").c_str());
  referenceScans->UpdateTimeStep(0.0);
  vtkNew<vtkImageData> referenceScan;
  referenceScan->DeepCopy(referenceScans->GetOutput());
  auto deviation = [&](vtkRigidHeadAlignment* a, vtkRigidHeadAlignment* exact) {
    vtkDataArray* p = a->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
    vtkDataArray* q = exact->GetOutput()->GetPointData()->GetArray(articulate::names::Coordinates);
    vtkDataArray* valid = exact->GetOutput()->GetPointData()->GetArray(articulate::names::Valid);
    double sum = 0;
    long n = 0;
    for (vtkIdType k = 0; k < p->GetNumberOfTuples(); ++k)
    {
      if (valid->GetTuple1(k))
      {
        double x[3], y[3];
        p->GetTuple(k, x);
        q->GetTuple(k, y);
        sum += (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
        ++n;
      }
    }
    return std::sqrt(sum / std::max(1L, n));
  };
  vtkNew<vtkScanSequenceReader> fineScans;
  fineScans->SetFileName((fine + "/sequences/b/scans.pvd").c_str());
  vtkNew<vtkRigidHeadAlignment> exact, markersOnly, refined;
  for (vtkRigidHeadAlignment* a : { exact.Get(), markersOnly.Get(), refined.Get() })
  {
    a->SetInputConnection(fineScans->GetOutputPort());
    a->SetMarkersFileName(a == exact.Get() ? (fine + "/truth/b/markers.tsv").c_str() : noisy.c_str());
    a->SetReferenceMarkersFileName((fine + "/truth/a/markers.tsv").c_str());
  }
  exact->UpdateTimeStep(1.0);
  refined->RefineWithICPOn();
  refined->SetInputData(1, referenceScan);
  markersOnly->UpdateTimeStep(1.0);
  refined->UpdateTimeStep(1.0);
  ARTICULATE_CHECK(failures, std::string(refined->GetErrorMessage()).empty(), refined->GetErrorMessage());
  const double off = deviation(markersOnly, exact), icp = deviation(refined, exact);
  std::printf("rigid markers moved by up to 2 mm: the face %.2f mm (RMS) from the exact alignment by the markers, %.2f mm "
              "after the ICP refinement\n", off, icp);
  ARTICULATE_CHECK(failures, icp < 0.5 * off, "ICP: " << icp << " against the markers' " << off);
  refined->SetInputConnection(1, nullptr);
  vtkObject::GlobalWarningDisplayOff();
  refined->Modified();
  refined->UpdateTimeStep(1.0);
  ARTICULATE_CHECK(failures, std::string(refined->GetErrorMessage()).find("needs the reference frame's scan on port 1") != std::string::npos,
    refined->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();

  // Too few rigid markers; a frame without markers.
  const std::string few = articulate_test::Output("alignment-two-markers.tsv");
  {
    std::ofstream out(few);
    out << "frame\ttime\tmarker\tname\trigid\tx\ty\tz\n0\t0\t0\ta\t1\t0\t0\t400\n0\t0\t1\tb\t1\t10\t0\t400\n";
  }
  vtkObject::GlobalWarningDisplayOff();
  align->SetMarkersFileName(few.c_str());
  align->UpdateTimeStep(0.0);
  ARTICULATE_CHECK(failures, std::string(align->GetErrorMessage()).find("2 rigid markers in common with the reference, absolute orientation needs 3") != std::string::npos,
    align->GetErrorMessage());
  align->UpdateTimeStep(0.5);
  ARTICULATE_CHECK(failures, std::string(align->GetErrorMessage()).find("no rigid markers for frame 20") != std::string::npos,
    align->GetErrorMessage());
  vtkObject::GlobalWarningDisplayOn();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
