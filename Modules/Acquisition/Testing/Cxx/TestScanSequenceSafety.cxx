// What the scan sequence reader and writer refuse (issue: Reliability): a
// frame of another size, NaN coordinates marked valid, a damaged frame (each
// an error naming the file, the reader's output emptied, never the frame
// before); a writer that may not drop frames writes nothing when one fails,
// and keeps the old sequence; a frame folder that is a user's is refused
// unless forced; a raw-frame pattern with any conversion but one integer.
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateTestCheck.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRawScanReader.h"
#include "vtkScanSequenceReader.h"
#include "vtkScanSequenceWriter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"

#include <cmath>
#include <fstream>
#include <string>

namespace
{
void WriteFrame(const std::string& file, int width, int height, bool nan)
{
  vtkNew<vtkImageData> frame;
  frame->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(articulate::names::Valid);
  valid->SetNumberOfTuples(width * height);
  valid->Fill(1);
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetName(articulate::names::Coordinates);
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(width * height);
  for (vtkIdType k = 0; k < width * height; ++k)
  {
    coordinates->SetTuple3(k, k % width, k / width, 300.0);
  }
  if (nan)
  {
    coordinates->SetTuple3(3, std::nan(""), 0.0, 0.0);
  }
  frame->GetPointData()->AddArray(valid);
  frame->GetPointData()->AddArray(coordinates);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(frame);
  writer->SetFileName(file.c_str());
  writer->Write();
}

// A sequence of 4 frames with frame 2 broken by `kind`.
std::string WriteSequence(const std::string& name, const std::string& kind)
{
  const std::string folder = articulate_test::Output(name);
  articulate::RemoveDirectory(folder);
  articulate::MakeDirectories(folder + "/frames");
  std::vector<articulate::CollectionEntry> entries;
  for (int f = 0; f < 4; ++f)
  {
    const std::string file = "frames/frame_" + std::to_string(f) + ".vti";
    WriteFrame(folder + "/" + file, f == 2 && kind == "size" ? 7 : 8, 6, f == 2 && kind == "nan");
    if (f == 2 && kind == "damaged")
    {
      std::ofstream(folder + "/" + file, std::ios::trunc) << "<VTKFile type=\"ImageData\"";
    }
    entries.push_back({ f / 40.0, file });
  }
  articulate::WriteCollection(folder + "/scans.pvd", entries);
  return folder + "/scans.pvd";
}
} // namespace

int TestScanSequenceSafety(int, char*[])
{
  int failures = 0;
  vtkNew<vtkCallbackCommand> quiet; // the expected errors stay off the log
  for (const std::string kind : { "size", "nan", "damaged" })
  {
    vtkNew<vtkScanSequenceReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, quiet);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    reader->SetFileName(WriteSequence("safety-" + kind, kind).c_str());
    reader->UpdateTimeStep(1 / 40.0);
    ARTICULATE_CHECK(failures, reader->GetOutput()->GetNumberOfPoints() == 48 && !*reader->GetErrorMessage(), kind << ": frame 1");
    const int ok = reader->UpdateTimeStep(2 / 40.0);
    const std::string message = reader->GetErrorMessage();
    const std::string expected = kind == "size" ? "frame_2.vti: the frame is 7x6, the sequence's first 8x6"
      : kind == "nan"                           ? "frame_2.vti: 1 pixels marked valid have NaN or infinite coordinates"
                                                : "frame_2.vti: ";
    ARTICULATE_CHECK(failures, !ok && message.find(expected) != std::string::npos && reader->GetOutput()->GetNumberOfPoints() == 0,
      kind << ": frame 2 gives '" << message << "' and " << reader->GetOutput()->GetNumberOfPoints() << " points");

    // A writer that may not drop frames writes nothing, and an older
    // sequence under the name stays whole.
    const std::string out = articulate_test::Output("safety-out-" + kind + ".pvd");
    articulate::RemoveDirectory(articulate_test::Output("safety-out-" + kind));
    vtkNew<vtkScanSequenceReader> good;
    good->SetFileName(WriteSequence("safety-good-" + kind, "none").c_str());
    vtkNew<vtkScanSequenceWriter> first;
    first->SetInputConnection(good->GetOutputPort());
    first->SetFileName(out.c_str());
    ARTICULATE_CHECK(failures, first->Write() && first->GetNumberOfWrittenFrames() == 4, first->GetErrorMessage());
    vtkNew<vtkScanSequenceWriter> strict;
    strict->SetInputConnection(reader->GetOutputPort());
    strict->SetFileName(out.c_str());
    strict->AllowDroppedFramesOff();
    ARTICULATE_CHECK(failures, !strict->Write() && std::string(strict->GetErrorMessage()).find("frame 2 could not be made") != std::string::npos &&
        articulate::ReadCollection(out).size() == 4,
      kind << ": strict writer: " << strict->GetErrorMessage());
  }

  // A frame folder that is not the toolkit's is refused, unless forced.
  const std::string userFolder = articulate_test::Output("safety-user");
  articulate::RemoveDirectory(userFolder);
  articulate::MakeDirectories(userFolder);
  std::ofstream(userFolder + "/notes.txt") << "mine";
  vtkNew<vtkScanSequenceReader> good;
  good->SetFileName(WriteSequence("safety-good", "none").c_str());
  vtkNew<vtkScanSequenceWriter> writer;
  writer->SetInputConnection(good->GetOutputPort());
  writer->SetFileName((userFolder + ".pvd").c_str());
  ARTICULATE_CHECK(failures, !writer->Write() && std::string(writer->GetErrorMessage()).find("not written by articulate") != std::string::npos &&
      std::ifstream(userFolder + "/notes.txt").good(), "a user's folder: " << writer->GetErrorMessage());
  writer->ForceOn();
  ARTICULATE_CHECK(failures, writer->Write() && !std::ifstream(userFolder + "/notes.txt").good() &&
      articulate::IsOutputFolder(userFolder), "forced: " << writer->GetErrorMessage());

  // Raw frames: one integer conversion in the pattern, nothing else.
  for (const char* pattern : { "scan_%s.raw", "scan_%05d_%d.raw", "scan.raw", "scan_%n.raw", "scan_%99999d.raw" })
  {
    vtkNew<vtkRawScanReader> raw;
    raw->AddObserver(vtkCommand::ErrorEvent, quiet);
    raw->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
    raw->SetFilePattern(articulate_test::Output(pattern).c_str());
    raw->SetFrameSize(4, 4);
    raw->UpdateInformation();
    ARTICULATE_CHECK(failures, std::string(raw->GetErrorMessage()).find("needs one printf number") != std::string::npos,
      pattern << ": " << raw->GetErrorMessage());
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
