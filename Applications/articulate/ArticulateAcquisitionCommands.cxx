#include "ArticulateAcquisitionCommands.h"

#include "ArticulateProgress.h"

#include "ArticulateAtomicFile.h"
#include "vtkNew.h"
#include "vtkRawScanReader.h"
#include "vtkScanPointCloudWriter.h"
#include "vtkScanSequenceReader.h"
#include "vtkScanSequenceWriter.h"
#include "vtkXMLImageDataReader.h"

#include <CLI/CLI.hpp>

#include <cstring>
#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
struct ImportRawOptions
{
  std::string Pattern;
  std::string Size;
  std::string Layout = "planar";
  std::string Order = "texture,mask,x,y,z";
  int Header = 0;
  int First = 0;
  bool BigEndian = false;
  std::string Out;
  bool Force = false;
};

void RunImportRaw(const ImportRawOptions& o)
{
  int width = 0, height = 0;
  ParseSize(o.Size, width, height);
  if (o.Layout != "planar" && o.Layout != "interleaved")
  {
    throw CommandError("--layout '" + o.Layout + "' is not planar or interleaved");
  }
  vtkNew<vtkRawScanReader> reader;
  ObserveErrors(reader);
  reader->SetFilePattern(o.Pattern.c_str());
  reader->SetFrameSize(width, height);
  reader->SetLayout(o.Layout == "planar" ? vtkRawScanReader::PLANAR : vtkRawScanReader::INTERLEAVED);
  reader->SetOrder(o.Order.c_str());
  reader->SetHeaderSize(o.Header);
  reader->SetFirstFrame(o.First);
  reader->SetBigEndian(o.BigEndian);
  reader->UpdateInformation();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  std::vector<std::string> inputs;
  for (int f = 0; f < reader->GetNumberOfFrames(); ++f)
  {
    inputs.push_back(reader->GetFrameFileName(f));
  }
  CheckOutputAgainstInputs(o.Out, inputs);
  vtkNew<vtkScanSequenceWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort());
  writer->SetFileName(o.Out.c_str());
  writer->SetForce(o.Force);
  // A raw frame that does not read is bad input, not a frame to drop: nothing
  // is written, and an older sequence under the name stays as it was.
  writer->AllowDroppedFramesOff();
  ProgressReporter progress("importing " + std::to_string(reader->GetNumberOfFrames()) + " raw frames");
  progress.Observe(writer);
  const bool ok = writer->Write();
  progress.Finish();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  if (!ok)
  {
    throw CommandError(writer->GetErrorMessage());
  }
  Say("imported " + std::to_string(writer->GetNumberOfWrittenFrames()) + " raw frames (" + o.Size + ") to " + o.Out);
}

struct PointCloudOptions
{
  std::string Input;
  std::string Out;
  bool Ascii = false;
  bool Unorganized = false;
  bool Force = false;
};

void RunPointCloud(const PointCloudOptions& o)
{
  auto endsWith = [](const std::string& a, const char* b) {
    const std::size_t n = std::strlen(b);
    return a.size() >= n && a.compare(a.size() - n, n, b) == 0;
  };
  vtkNew<vtkScanPointCloudWriter> pcd;
  ObserveErrors(pcd);
  pcd->SetOrganized(!o.Unorganized);
  pcd->SetBinary(!o.Ascii);
  if (endsWith(o.Input, ".vti"))
  {
    if (!endsWith(o.Out, ".pcd"))
    {
      throw CommandError("--out '" + o.Out + "' must end in .pcd for one frame");
    }
    vtkNew<vtkXMLImageDataReader> reader;
    if (!Exists(o.Input) || !reader->CanReadFile(o.Input.c_str()))
    {
      throw CommandError(o.Input + ": cannot read the scan frame");
    }
    reader->SetFileName(o.Input.c_str());
    CheckOutputAgainstInputs(o.Out, { o.Input });
    pcd->SetInputConnection(reader->GetOutputPort());
    pcd->SetFileName(o.Out.c_str());
    pcd->Write();
    if (*pcd->GetErrorMessage())
    {
      throw CommandError(pcd->GetErrorMessage());
    }
    Say("wrote " + o.Out);
    return;
  }
  if (!endsWith(o.Input, ".pvd"))
  {
    throw CommandError(o.Input + ": a scan frame (.vti) or a scan sequence (.pvd)");
  }
  vtkNew<vtkScanSequenceReader> reader;
  ObserveErrors(reader);
  reader->SetFileName(o.Input.c_str());
  reader->UpdateInformation();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  std::vector<std::string> inputs{ o.Input };
  for (int f = 0; f < reader->GetNumberOfFrames(); ++f)
  {
    inputs.push_back(reader->GetFramePath(f));
  }
  CheckOutputAgainstInputs(o.Out, inputs);
  pcd->SetInputConnection(reader->GetOutputPort());
  pcd->SetForce(o.Force);
  ProgressReporter progress("writing " + std::to_string(reader->GetNumberOfFrames()) + " point clouds");
  progress.Observe(pcd);
  const bool ok = pcd->WriteSequence(o.Out);
  progress.Finish();
  if (!ok)
  {
    throw CommandError(*reader->GetErrorMessage() ? reader->GetErrorMessage() : pcd->GetErrorMessage());
  }
  Say("wrote " + std::to_string(reader->GetNumberOfFrames()) + " point clouds to " + o.Out);
}
} // namespace

void AddAcquisitionCommands(CLI::App& app, std::vector<Command>& commands)
{
  {
    auto r = std::make_shared<ImportRawOptions>();
    auto* i = app.add_subcommand("import-raw",
      "Import the thesis scanner's raw frames (five arrays: texture, mask, X, Y, Z) into a scan sequence (.pvd)");
    i->add_option("pattern", r->Pattern, "printf pattern of the frame files, e.g. raw/scan_%05d.raw")->required();
    i->add_option("--size", r->Size, "Frame size WIDTHxHEIGHT")->required();
    i->add_option("--layout", r->Layout, "planar (arrays one after another) or interleaved (per pixel)")
      ->capture_default_str();
    i->add_option("--order", r->Order, "Order of the arrays")->capture_default_str();
    i->add_option("--header", r->Header, "Bytes to skip at the start of each file")->check(CLI::Range(0, 1000000000));
    i->add_option("--first", r->First, "Number of the first frame file")->check(CLI::Range(0, 1000000000));
    i->add_flag("--big-endian", r->BigEndian, "Floats are big-endian");
    i->add_option("-o,--out", r->Out, "Scan sequence to write (.pvd)")->required();
    i->add_flag("--force", r->Force, "Replace an existing frame folder that articulate did not write");
    commands.push_back({ i, [r] { RunImportRaw(*r); } });
  }
  {
    auto p = std::make_shared<PointCloudOptions>();
    auto* c = app.add_subcommand("pcd", "Export scan frames as PCL point clouds (.pcd: x y z intensity, mm)");
    c->add_option("input", p->Input, "A scan frame (.vti) or a scan sequence (.pvd)")->required();
    c->add_option("-o,--out", p->Out, "The .pcd file (one frame) or a folder (a sequence, one .pcd a frame)")->required();
    c->add_flag("--ascii", p->Ascii, "DATA ascii instead of binary");
    c->add_flag("--unorganized", p->Unorganized, "Only the valid pixels (HEIGHT 1) instead of one point per pixel");
    c->add_flag("--force", p->Force, "Replace an existing output folder that articulate did not write");
    commands.push_back({ c, [p] { RunPointCloud(*p); } });
  }
  AddDecodeCommand(app, commands);
  AddCalibrateCommand(app, commands);
}
} // namespace cli
} // namespace articulate
