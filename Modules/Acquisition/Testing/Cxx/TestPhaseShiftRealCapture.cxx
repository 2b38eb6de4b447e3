// A real structured-light capture (kamino410/phase-shifting object2: two
// 3-step periods per axis, OpenCV-order Gray code, projector 1920x1080),
// decoded with the project's description of it and compared with the author's
// own decoding, vizualized.png (B = projector x mod 256, G = y mod 256, R =
// 128 where decoded): among pixels both decode, at least 95 % agree within one
// projector pixel.
#include "ArticulateTestCheck.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"

#include <cmath>

int TestPhaseShiftRealCapture(int, char*[])
{
  const std::string folder = articulate_test::SharedData("structured-light/kamino410-object2");
  if (!articulate_test::FileExists(folder + "/pat00.png"))
  {
    std::cout << "Skipping: the shared capture is not at " << folder << "\n";
    return articulate_test::SkipReturnCode;
  }
  int failures = 0;
  vtkNew<vtkPhaseShiftReader> reader;
  reader->SetDescriptionFileName((std::string(ARTICULATE_SOURCE_DIR) + "/Data/patterns/kamino410-object2.json").c_str());
  reader->SetDirectory(folder.c_str());
  reader->Update();
  ARTICULATE_CHECK(failures, std::string(reader->GetErrorMessage()).empty(), reader->GetErrorMessage());
  vtkImageData* decoded = reader->GetOutput();
  vtkNew<vtkPNGReader> author;
  author->SetFileName((folder + "/vizualized.png").c_str());
  author->Update();
  vtkDataArray* truth = author->GetOutput()->GetPointData()->GetScalars();
  const char* names[2] = { "ProjectorX", "ProjectorY" };
  const char* valid[2] = { "ValidX", "ValidY" };
  const int channel[2] = { 2, 1 }; // B, G of the author's BGR file, read as RGB
  for (int axis = 0; axis < 2; ++axis)
  {
    vtkDataArray* ours = decoded->GetPointData()->GetArray(names[axis]);
    vtkDataArray* ok = decoded->GetPointData()->GetArray(valid[axis]);
    ARTICULATE_CHECK(failures, ours && ok && truth && ours->GetNumberOfTuples() == truth->GetNumberOfTuples(), names[axis]);
    if (!ours || !ok || !truth || ours->GetNumberOfTuples() != truth->GetNumberOfTuples())
    {
      continue;
    }
    long both = 0, agree = 0, oursOnly = 0;
    for (vtkIdType k = 0; k < ours->GetNumberOfTuples(); ++k)
    {
      if (!ok->GetTuple1(k))
      {
        continue;
      }
      if (truth->GetComponent(k, 0) != 128)
      {
        ++oursOnly;
        continue;
      }
      ++both;
      const int a = static_cast<int>(std::floor(ours->GetTuple1(k))) % 256;
      const int b = static_cast<int>(truth->GetComponent(k, channel[axis]));
      const int d = std::min(std::abs(a - b), 256 - std::abs(a - b));
      agree += d <= 1;
    }
    const double share = both ? static_cast<double>(agree) / both : 0.0;
    std::printf("%s: %ld pixels decoded by both, %.1f %% within 1 projector pixel; %ld decoded by us only\n",
      names[axis], both, 100 * share, oursOnly);
    ARTICULATE_CHECK(failures, both > 1000000 && share >= 0.95, names[axis] << ": " << 100 * share << " %");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
