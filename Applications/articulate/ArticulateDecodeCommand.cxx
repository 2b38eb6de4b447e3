#include "ArticulateAcquisitionCommands.h"

#include "ArticulateProgress.h"
#include "ScanFrameFile.h"

#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "vtkCorpusDecoding.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkProjectorCoordinatePreview.h"
#include "vtkScanAccuracy.h"
#include "vtkScanSequenceWriter.h"
#include <vtksys/SystemTools.hxx>

#include <CLI/CLI.hpp>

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
  std::string Channel = "luminance";
  std::vector<double> KnownPoint;
  // Thresholds in 8-bit grey levels (vtkPhaseShiftReader's; below 0: the reader's default).
  double MinimumModulation = -1.0;
  double MinimumGrayContrast = -1.0;
  double SaturationLevel = -2.0;
  int Frame = 0;
  bool Force = false;
};

// --channel as vtkPhaseShiftReader's Channel.
int ChannelCode(const std::string& name)
{
  const char* names[] = { "luminance", "red", "green", "blue" };
  for (int c = 0; c < 4; ++c)
  {
    if (name == names[c])
    {
      return c;
    }
  }
  throw CommandError("--channel '" + name + "' is not luminance, red, green or blue");
}

/// The decoded pixels, for the summary line.
long CountValid(vtkImageData* frame)
{
  vtkDataArray* valid = frame->GetPointData()->GetArray(names::Valid);
  long count = 0;
  for (vtkIdType k = 0; valid && k < valid->GetNumberOfTuples(); ++k)
  {
    count += valid->GetTuple1(k) != 0;
  }
  return count;
}

// One description (a stack or a sequence, --spec) to a .vti (one frame) or a .pvd.
void DecodeOne(const DecodeOptions& o)
{
  const std::string& spec = o.Spec;
  const std::string& directory = o.Patterns;
  const std::string& calibration = o.Calibration;
  const std::string& out = o.Out;
  const std::string& preview = o.Preview;
  const int frame = o.Frame;
  // The camera images, their description and the calibration stay untouched:
  // no output may be one of them or a folder holding them.
  const std::string images = !directory.empty() ? directory
    : spec.find('/') == std::string::npos ? "." : spec.substr(0, spec.find_last_of('/'));
  const std::vector<std::string> inputs{ spec, images, calibration };
  const bool sequence = out.size() > 4 && out.compare(out.size() - 4, 4, ".pvd") == 0;
  CheckOutputAgainstInputs(out, inputs);
  if (sequence)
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
  reader->SetChannel(ChannelCode(o.Channel));
  if (o.MinimumModulation >= 0)
  {
    reader->SetMinimumModulation(o.MinimumModulation);
  }
  if (o.MinimumGrayContrast >= 0)
  {
    reader->SetMinimumGrayContrast(o.MinimumGrayContrast);
  }
  if (o.SaturationLevel >= -1)
  {
    reader->SetSaturationLevel(o.SaturationLevel);
  }
  if (!o.KnownPoint.empty())
  {
    if (o.KnownPoint.size() < 3 || o.KnownPoint.size() > 4 || o.KnownPoint[0] < 0 || o.KnownPoint[1] < 0)
    {
      throw CommandError("--known-point takes COLUMN,ROW,X[,Y]: a camera pixel (row 0 at the top) and the projector "
                         "coordinates it shows");
    }
    reader->SetKnownPointPixel(o.KnownPoint[0], o.KnownPoint[1]);
    reader->SetKnownPointProjector(o.KnownPoint[2], o.KnownPoint.size() > 3 ? o.KnownPoint[3] : 0.0);
  }
  reader->UpdateInformation();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  if (*reader->GetUnlistedImages())
  {
    Say(std::string("[decode] ") + reader->GetUnlistedImages());
  }
  const int frames = reader->GetNumberOfFrames();
  if (!sequence && (out.size() < 4 || out.compare(out.size() - 4, 4, ".vti") != 0))
  {
    throw CommandError("--out '" + out + "' must end in .vti (one frame) or .pvd (a sequence)");
  }
  if (frame < 0 || frame >= frames)
  {
    throw CommandError("--frame " + std::to_string(frame) + ": " + spec + " has frames 0 to " + std::to_string(frames - 1));
  }
  ProgressReporter progress("decoding " + directory);
  std::string summary;
  if (sequence)
  {
    vtkNew<vtkScanSequenceWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(out.c_str());
    writer->SetForce(o.Force);
    progress.Observe(writer);
    if (!writer->Write())
    {
      // Where the decoder failed, its reason, not the writer's "the input failed".
      throw CommandError(*reader->GetErrorMessage() ? std::string(out) + ": " + reader->GetErrorMessage()
                                                    : std::string(writer->GetErrorMessage()));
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
    WriteScanFrame(decoded, atomic.GetTemporaryPath());
    atomic.Commit();
    const int* d = decoded->GetDimensions();
    summary = std::to_string(d[0]) + "x" + std::to_string(d[1]) + " pixels, " + std::to_string(CountValid(decoded)) + " valid";
  }
  if (!preview.empty())
  {
    vtkNew<vtkProjectorCoordinatePreview> picture;
    ObserveErrors(picture);
    picture->SetInputData(reader->GetOutput());
    picture->Update();
    if (*picture->GetErrorMessage())
    {
      throw CommandError(picture->GetErrorMessage());
    }
    AtomicFile atomic(preview);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(picture->GetOutputPort());
    writer->SetFileName(atomic.GetTemporaryPath().c_str());
    writer->Write();
    atomic.Commit();
  }
  for (int axis = 0; axis < 2; ++axis)
  {
    if (reader->GetDisagreeingShare(axis) > vtkPhaseShiftReader::GetDisagreementWarningShare())
    {
      Say(std::string("[decode] the ") + (axis == 0 ? "x" : "y") + " fringe sets disagree at " +
        Fixed(100.0 * reader->GetDisagreeingShare(axis), 1) +
        " % of the pixels (is a set's sign or shift wrong in the description?); those pixels are invalid");
    }
    if (reader->GetRelative(axis))
    {
      Say(std::string("[decode] fringes without code, unwrapped spatially: the ") + (axis == 0 ? "x" : "y") +
        " coordinates are relative (each region up to a whole number of periods, the largest holding " +
        Fixed(100.0 * reader->GetLargestRegionShare(axis), 1) +
        " % of the valid pixels; RegionX/RegionY label them)" + (calibration.empty() ? "" : " and not triangulated") +
        "; --known-point COLUMN,ROW,X[,Y] makes the region of that pixel absolute");
    }
  }
  Say("decoded " + summary + (calibration.empty() ? "" : ", triangulated") + ", to " + out);
}

// Every sequence of a corpus (vtkCorpusDecoding), with the options given.
void DecodeCorpus(const DecodeOptions& o)
{
  const std::string& corpus = o.Patterns;
  if (!Exists(corpus + "/corpus.json"))
  {
    throw CommandError(corpus + ": neither a corpus (no corpus.json) nor given with --spec");
  }
  vtkNew<vtkCorpusDecoding> decoding;
  ObserveErrors(decoding);
  decoding->SetCorpus(corpus.c_str());
  decoding->SetCalibrationFileName(o.Calibration.c_str());
  decoding->SetChannel(ChannelCode(o.Channel));
  if (o.MinimumModulation >= 0)
  {
    decoding->SetMinimumModulation(o.MinimumModulation);
  }
  if (o.MinimumGrayContrast >= 0)
  {
    decoding->SetMinimumGrayContrast(o.MinimumGrayContrast);
  }
  if (o.SaturationLevel >= -1)
  {
    decoding->SetSaturationLevel(o.SaturationLevel);
  }
  ProgressReporter progress("decoding " + corpus);
  progress.Observe(decoding);
  const bool ok = decoding->Run();
  progress.Finish();
  for (int i = 0; i < decoding->GetNumberOfNotes(); ++i)
  {
    Verbose("[decode] " + decoding->GetNote(i));
  }
  if (!ok)
  {
    throw CommandError(decoding->GetErrorMessage());
  }
  for (int i = 0; i < decoding->GetNumberOfWarnings(); ++i)
  {
    Say("[decode] " + decoding->GetWarning(i));
  }
  for (int i = 0; i < decoding->GetNumberOfSequences(); ++i)
  {
    Say("decoded " + std::to_string(decoding->GetNumberOfWrittenFrames(i)) + " of " +
      std::to_string(decoding->GetNumberOfFrames(i)) + " frames" + (decoding->GetTriangulated() ? ", triangulated" : "") +
      ", to " + corpus + "/sequences/" + decoding->GetSequence(i) + "/scans.pvd");
  }
  Say("[decode] " + std::to_string(decoding->GetNumberOfSequences()) + " sequences to sequences/<id>/scans.pvd");
}

void RunDecode(const DecodeOptions& o)
{
  if (!o.Spec.empty())
  {
    if (o.Out.empty())
    {
      throw CommandError("--out is required with --spec (a .vti for one frame, a .pvd for a sequence)");
    }
    DecodeOne(o);
    return;
  }
  if (!o.KnownPoint.empty())
  {
    throw CommandError("--known-point is for one stack without code (--spec); a corpus's sequences start with code");
  }
  DecodeCorpus(o);
}
} // namespace

void RunDecodeCorpus(const std::string& corpus)
{
  DecodeOptions o;
  o.Patterns = corpus;
  DecodeCorpus(o);
}

void RunDecodeDemo(const std::string& corpus)
{
  RunDecodeCorpus(corpus);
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

void AddDecodeCommand(CLI::App& app, std::vector<Command>& commands)
{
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
  d->add_option("--channel", o->Channel,
     "Grey value of colour images: luminance (BT.601), or red, green or blue for colour-multiplexed patterns; alpha is "
     "never counted")
    ->capture_default_str();
  d->add_option("--preview", o->Preview, "PNG of the projector coordinates (red x, green y, mod 256) for inspection");
  vtkNew<vtkPhaseShiftReader> defaults;
  d->add_option("--min-modulation", o->MinimumModulation,
     "The least fringe amplitude of a valid pixel, in grey levels of an 8-bit image (scaled to 16-bit "
     "images; default " + Fixed(defaults->GetMinimumModulation(), 0) + ")")
    ->check(CLI::Range(0.0, 255.0));
  d->add_option("--gray-contrast", o->MinimumGrayContrast,
     "The least contrast of a readable Gray bit, 8-bit grey levels (default " +
       Fixed(defaults->GetMinimumGrayContrast(), 0) + ")")
    ->check(CLI::Range(0.0, 255.0));
  d->add_option("--saturation", o->SaturationLevel,
     "The grey level (8-bit) at which a pixel saturates and is invalid; 0: no check (default: the "
     "images' full scale)")
    ->check(CLI::Range(0.0, 255.0));
  d->add_option("--known-point", o->KnownPoint,
     "With --spec, for fringes without code: COLUMN,ROW,X[,Y], a camera pixel (row 0 at the top) and the projector "
     "coordinates it shows; makes the spatially unwrapped region of that pixel absolute")
    ->delimiter(',')
    ->expected(3, 4);
  commands.push_back({ d, [o] { RunDecode(*o); } });
}
} // namespace cli
} // namespace articulate
