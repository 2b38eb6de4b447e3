#include "ArticulateAcquisitionCommands.h"

#include "ArticulateProgress.h"

#include "vtkArticulateAtomicFile.h"
#include "vtkArticulateArrayNames.h"
#include "vtkCorpusManifest.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "ArticulateCorpusLayout.h"
#include "vtkNew.h"
#include "vtkScanAccuracy.h"
#include "vtkPNGWriter.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkRawScanReader.h"
#include "vtkScanPointCloudWriter.h"
#include "vtkScanSequenceReader.h"
#include "vtkXMLImageDataReader.h"
#include "vtkScanSequenceWriter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"
#include <vtksys/SystemTools.hxx>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <memory>

namespace articulate
{
namespace cli
{
namespace
{
struct DecodeOptions
{
  std::string Patterns;
  std::string Spec;
  std::string Calibration;
  std::string Out;
  std::string Preview;
  int Frame = 0;
  bool Force = false;
};

// The projector coordinates as a picture for inspection: red x mod 256,
// green y mod 256 (as vizualized.png of the kamino410 capture), blue 128
// where decoded.
void WritePreview(vtkImageData* decoded, const std::string& file)
{
  vtkDataArray* x = decoded->GetPointData()->GetArray("ProjectorX");
  vtkDataArray* y = decoded->GetPointData()->GetArray("ProjectorY");
  vtkDataArray* valid = decoded->GetPointData()->GetArray(names::Valid);
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(decoded->GetDimensions());
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(decoded->GetNumberOfPoints());
  for (vtkIdType k = 0; k < decoded->GetNumberOfPoints(); ++k)
  {
    const bool ok = valid && valid->GetTuple1(k);
    rgb->SetTypedComponent(k, 0, ok && x ? static_cast<unsigned char>(static_cast<long>(std::floor(x->GetTuple1(k))) % 256) : 0);
    rgb->SetTypedComponent(k, 1, ok && y ? static_cast<unsigned char>(static_cast<long>(std::floor(y->GetTuple1(k))) % 256) : 0);
    rgb->SetTypedComponent(k, 2, ok ? 128 : 0);
  }
  picture->GetPointData()->SetScalars(rgb);
  AtomicFile atomic(file);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(picture);
  writer->SetFileName(atomic.GetTemporaryPath().c_str());
  writer->Write();
  atomic.Commit();
}

void RunDecodeCorpus(const std::string& corpus, const std::string& calibration);

double CountValid(vtkImageData* frame)
{
  vtkDataArray* valid = frame->GetPointData()->GetArray(names::Valid);
  double count = 0;
  for (vtkIdType k = 0; valid && k < valid->GetNumberOfTuples(); ++k)
  {
    count += valid->GetTuple1(k);
  }
  return count;
}

// One description (a stack or a sequence) to a .vti (one frame) or a .pvd.
void DecodeOne(const std::string& spec, const std::string& directory, const std::string& calibration,
  const std::string& out, const std::string& preview, int frame, const std::string& label, bool force)
{
  // The camera images, their description and the calibration stay untouched:
  // no output may be one of them or a folder holding them.
  const std::string images = !directory.empty() ? directory
    : spec.find('/') == std::string::npos ? "." : spec.substr(0, spec.find_last_of('/'));
  const std::vector<std::string> inputs{ spec, images, calibration };
  const bool isSequence = out.size() > 4 && out.compare(out.size() - 4, 4, ".pvd") == 0;
  CheckOutputAgainstInputs(out, inputs);
  if (isSequence)
  {
    CheckOutputAgainstInputs(out.substr(0, out.size() - 4), inputs);
  }
  if (!preview.empty())
  {
    CheckOutputAgainstInputs(preview, inputs);
    if (preview == out)
    {
      throw CommandError("--preview '" + preview + "' is the output itself");
    }
    // Checked before decoding: a preview that cannot be written must not
    // fail the command after the output is there.
    if (preview.size() < 4 || preview.compare(preview.size() - 4, 4, ".png") != 0)
    {
      throw CommandError("--preview '" + preview + "' must end in .png");
    }
    if (!vtksys::SystemTools::FileIsDirectory(ParentFolder(preview)))
    {
      throw CommandError("--preview '" + preview + "': the folder " + ParentFolder(preview) + " does not exist");
    }
  }
  vtkNew<vtkPhaseShiftReader> reader;
  ObserveErrors(reader);
  reader->SetDescriptionFileName(spec.c_str());
  reader->SetDirectory(directory.c_str());
  reader->SetCalibrationFileName(calibration.c_str());
  reader->UpdateInformation();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  const int frames = reader->GetNumberOfFrames();
  const bool sequence = out.size() > 4 && out.compare(out.size() - 4, 4, ".pvd") == 0;
  if (!sequence && (out.size() < 4 || out.compare(out.size() - 4, 4, ".vti") != 0))
  {
    throw CommandError("--out '" + out + "' must end in .vti (one frame) or .pvd (a sequence)");
  }
  if (frame < 0 || frame >= frames)
  {
    throw CommandError("--frame " + std::to_string(frame) + ": " + spec + " has frames 0 to " + std::to_string(frames - 1));
  }
  ProgressReporter progress("decoding " + label);
  std::string summary;
  if (sequence)
  {
    vtkNew<vtkScanSequenceWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(out.c_str());
    writer->SetForce(force);
    progress.Observe(writer);
    if (!writer->Write())
    {
      throw CommandError(writer->GetErrorMessage());
    }
    progress.Finish();
    for (const auto& d : writer->GetDroppedFrames())
    {
      Say("dropped frame " + std::to_string(d.first) + ": " + d.second);
    }
    summary = std::to_string(writer->GetNumberOfWrittenFrames()) + " of " + std::to_string(frames) + " frames";
    reader->UpdateTimeStep(0.0);
  }
  else
  {
    if (IsVerbose())
    {
      progress.Observe(reader);
    }
    reader->UpdateTimeStep(frame / reader->GetFrameRate());
    progress.Finish();
    vtkImageData* decoded = reader->GetOutput();
    if (!std::string(reader->GetErrorMessage()).empty() || decoded->GetNumberOfPoints() == 0)
    {
      throw CommandError(reader->GetErrorMessage());
    }
    if (!reader->GetDroppedFrames().empty() && reader->GetDroppedFrames().back().first == frame)
    {
      throw CommandError(reader->GetDroppedFrames().back().second);
    }
    AtomicFile atomic(out);
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(decoded);
    writer->SetCompressorTypeToLZ4();
    writer->EncodeAppendedDataOff();
    writer->SetFileName(atomic.GetTemporaryPath().c_str());
    if (!writer->Write())
    {
      throw CommandError(out + ": cannot write");
    }
    atomic.Commit();
    const int* d = decoded->GetDimensions();
    summary = std::to_string(d[0]) + "x" + std::to_string(d[1]) + " pixels, " +
      std::to_string(static_cast<long>(CountValid(decoded))) + " valid";
  }
  if (!preview.empty())
  {
    WritePreview(reader->GetOutput(), preview);
  }
  Say("decoded " + summary + (calibration.empty() ? "" : ", triangulated") + ", to " + out);
}

void RunDecode(const DecodeOptions& o)
{
  if (!o.Spec.empty())
  {
    if (o.Out.empty())
    {
      throw CommandError("--out is required with --spec (a .vti for one frame, a .pvd for a sequence)");
    }
    DecodeOne(o.Spec, o.Patterns, o.Calibration, o.Out, o.Preview, o.Frame, o.Patterns, o.Force);
    return;
  }
  RunDecodeCorpus(o.Patterns, o.Calibration);
}
} // namespace

void RunDecodeCorpus(const std::string& corpus)
{
  RunDecodeCorpus(corpus, "");
}

void RunDecodeDemo(const std::string& corpus)
{
  RunDecodeCorpus(corpus, "");
  vtkNew<vtkScanAccuracy> accuracy;
  accuracy->SetCorpus(corpus.c_str());
  ObserveErrors(accuracy);
  if (!accuracy->Run())
  {
    throw CommandError(accuracy->GetErrorMessage());
  }
  Say("[decode] against the truth: " + Fixed(accuracy->GetRMS(), 3) + " mm RMS, " +
    Fixed(100 * accuracy->GetGrossShare(), 2) + " % gross errors (> 5 mm), " + Fixed(100 * accuracy->GetCoverage(), 1) +
    " % of the lit skin decoded");
}

namespace
{
void RunDecodeCorpus(const std::string& corpus, const std::string& calibrationFile)
{
  DecodeOptions o;
  o.Patterns = corpus;
  o.Calibration = calibrationFile;
  // A corpus: every sequence that has camera images.
  const std::string manifestFile = o.Patterns + "/corpus.json";
  if (!Exists(manifestFile))
  {
    throw CommandError(o.Patterns + ": neither a corpus (no corpus.json) nor given with --spec");
  }
  vtkNew<vtkCorpusManifest> manifest;
  if (!manifest->Read(manifestFile))
  {
    throw CommandError(manifest->GetErrorMessage());
  }
  std::string calibration = o.Calibration.empty() ? o.Patterns + "/calibration.json" : o.Calibration;
  if (o.Calibration.empty() && !Exists(calibration))
  {
    // A capture without a calibration yet: projector coordinates only.
    Say("[decode] " + o.Patterns + " has no calibration.json: projector coordinates only, no Coordinates");
    calibration.clear();
  }
  int decoded = 0;
  for (int i = 0; i < manifest->GetNumberOfSequences(); ++i)
  {
    const std::string id = manifest->GetSequenceId(i);
    const std::string folder = o.Patterns + "/sequences/" + id;
    const std::string spec = folder + "/patterns/patterns.json";
    if (!Exists(spec))
    {
      Verbose("[decode] " + id + ": no camera images (patterns/patterns.json), left as it is");
      continue;
    }
    DecodeOne(spec, "", calibration, folder + "/scans.pvd", "", 0, id, false);
    ++decoded;
  }
  if (decoded == 0)
  {
    throw CommandError(o.Patterns + ": no sequence has camera images to decode (sequences/<id>/patterns/patterns.json)");
  }
  Say("[decode] " + std::to_string(decoded) + " sequences to sequences/<id>/scans.pvd");
}
} // namespace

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
  if (o.Out.size() > 4 && o.Out.compare(o.Out.size() - 4, 4, ".pvd") == 0)
  {
    CheckOutputAgainstInputs(o.Out.substr(0, o.Out.size() - 4), inputs);
  }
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
  auto writeOne = [&pcd](vtkImageData* frame, const std::string& file) {
    vtkNew<vtkImageData> copy;
    copy->ShallowCopy(frame);
    pcd->SetInputData(copy);
    pcd->SetFileName(file.c_str());
    pcd->Write();
    if (!std::string(pcd->GetErrorMessage()).empty())
    {
      throw CommandError(pcd->GetErrorMessage());
    }
  };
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
    reader->Update();
    CheckOutputAgainstInputs(o.Out, { o.Input });
    writeOne(reader->GetOutput(), o.Out);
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
  // Into a temporary folder, moved into place when every frame is written.
  TemporaryFolder output(o.Out, "articulate pcd", o.Force);
  ProgressReporter progress("writing " + std::to_string(reader->GetNumberOfFrames()) + " point clouds");
  for (int f = 0; f < reader->GetNumberOfFrames(); ++f)
  {
    reader->UpdateTimeStep(reader->GetFrameTime(f));
    if (!std::string(reader->GetErrorMessage()).empty())
    {
      throw CommandError(reader->GetErrorMessage());
    }
    std::string name = reader->GetFrameFileName(f);
    name = name.substr(name.find_last_of('/') + 1);
    name = name.substr(0, name.rfind('.')) + ".pcd";
    writeOne(reader->GetOutput(), output.GetPath() + "/" + name);
    progress.Report((f + 1.0) / reader->GetNumberOfFrames());
  }
  progress.Finish();
  output.Commit();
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
  auto o = std::make_shared<DecodeOptions>();
  auto* d = app.add_subcommand("decode",
    "Decode structured-light camera images (Gray code, phase shifting, tracking) into scan frames: every sequence of a "
    "corpus, or one folder of images with --spec");
  d->add_option("input", o->Patterns, "A corpus folder (corpus.json), or with --spec the folder of the camera images")
    ->required();
  d->add_option("--spec", o->Spec, "Pattern description (JSON, format articulate-patterns)");
  d->add_option("--calibration", o->Calibration,
    "calibration.json: triangulate to Coordinates (mm); a corpus's own by default");
  d->add_option("-o,--out", o->Out, "With --spec: a scan frame (.vti) or a sequence (.pvd + frames) to write");
  d->add_option("--frame", o->Frame, "With --out .vti: the frame of a sequence to decode (default 0)");
  d->add_flag("--force", o->Force, "With --out .pvd: replace an existing frame folder that articulate did not write");
  d->add_option("--preview", o->Preview, "PNG of the projector coordinates (red x, green y, mod 256) for inspection");
  commands.push_back({ d, [o] { RunDecode(*o); } });
}
} // namespace cli
} // namespace articulate
