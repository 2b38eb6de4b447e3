// vtkRegisteredMeshReader: the frames registration.json flags are not among
// the time steps (unless asked), each frame says its index, time and
// sequence, a wholly flagged sequence has no time step, and a missing frame
// is an error naming its file with an empty output.
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateTestCheck.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRegisteredMeshReader.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdio>
#include <fstream>

int TestRegisteredMeshReader(int, char*[])
{
  int failures = 0;
  const std::string root = articulate_test::Output("registered-reader");
  articulate::RemoveDirectory(root);
  for (const char* id : { "s1", "s2" })
  {
    articulate::MakeDirectories(root + "/registered/" + id + "/frames");
    std::vector<articulate::CollectionEntry> entries;
    for (int f = 0; f < 3; ++f)
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(10.0 + f);
      char name[64];
      std::snprintf(name, sizeof(name), "frames/frame_%05d.vtp", f);
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputConnection(sphere->GetOutputPort());
      writer->SetFileName((root + "/registered/" + id + "/" + name).c_str());
      writer->Write();
      entries.push_back({ f / 40.0, name });
    }
    articulate::WriteCollection(root + "/registered/" + id + "/frames.pvd", entries);
  }
  std::ofstream(root + "/registered/registration.json")
    << R"({"reference": {"sequence": "s1", "frame": 0}, "map": [8, 8], "sequences": [)"
    << R"({"id": "s1", "frames": 3, "flagged": [{"frame": 1, "reason": "the eyes look closed"}]},)"
    << R"({"id": "s2", "frames": 3, "flagged": [{"frame": 0, "reason": "a"}, {"frame": 1, "reason": "b"}, {"frame": 2, "reason": "c"}]}]})";

  vtkNew<vtkRegisteredMeshReader> reader;
  reader->SetFileName((root + "/registered/s1/frames.pvd").c_str());
  reader->UpdateInformation();
  ARTICULATE_CHECK(failures, reader->GetNumberOfFrames() == 2 && reader->GetFrameIndex(1) == 2 &&
      reader->GetNumberOfFlaggedFrames() == 1 && reader->GetNumberOfSequenceFrames() == 3 &&
      std::string(reader->GetSequenceId()) == "s1", "the flagged frame is left out: " << reader->GetNumberOfFrames());
  reader->UpdateTimeStep(2 / 40.0);
  vtkPolyData* mesh = reader->GetOutput();
  auto* sequence = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray(articulate::names::Sequence));
  double bounds[6];
  mesh->GetBounds(bounds);
  ARTICULATE_CHECK(failures, mesh->GetFieldData()->GetArray(articulate::names::Frame)->GetTuple1(0) == 2 && sequence &&
      sequence->GetValue(0) == "s1" && std::abs(bounds[1] - 12.0) < 0.5, "frame 2's field data and mesh");
  reader->SkipFlaggedFramesOff();
  reader->UpdateInformation();
  ARTICULATE_CHECK(failures, reader->GetNumberOfFrames() == 3, "with the flagged frames: " << reader->GetNumberOfFrames());

  vtkNew<vtkCallbackCommand> quiet; // the expected errors stay off the log
  vtkNew<vtkRegisteredMeshReader> flagged;
  flagged->AddObserver(vtkCommand::ErrorEvent, quiet);
  flagged->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  flagged->SetFileName((root + "/registered/s2/frames.pvd").c_str());
  flagged->UpdateInformation();
  ARTICULATE_CHECK(failures, flagged->GetNumberOfFrames() == 0 && !*flagged->GetErrorMessage(), "a wholly flagged sequence");
  flagged->Update();
  ARTICULATE_CHECK(failures, std::string(flagged->GetErrorMessage()).find("every frame is flagged") != std::string::npos,
    "asked for data anyway: " << flagged->GetErrorMessage());

  std::remove((root + "/registered/s1/frames/frame_00002.vtp").c_str());
  vtkNew<vtkRegisteredMeshReader> missing;
  missing->AddObserver(vtkCommand::ErrorEvent, quiet);
  missing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  missing->SetFileName((root + "/registered/s1/frames.pvd").c_str());
  missing->UpdateTimeStep(2 / 40.0);
  ARTICULATE_CHECK(failures, std::string(missing->GetErrorMessage()).find("frame_00002.vtp: cannot read the registered mesh") !=
        std::string::npos && missing->GetOutput()->GetNumberOfPoints() == 0,
    "a missing frame: " << missing->GetErrorMessage());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
