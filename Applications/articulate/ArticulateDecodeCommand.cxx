#include "ArticulateAcquisitionCommands.h"

#include "ArticulateProgress.h"
#include "ProjectorPreviewFile.h"
#include "ScanFrameFile.h"

#include "ArticulateAtomicFile.h"
#include "vtkCorpusDecoding.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPhaseShiftReader.h"
#include "vtkScanAccuracy.h"
#include "vtkScanSequenceWriter.h"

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
  double TemporalBlend = -1.0; // below 0: the reader's default
  int Frame = 0;
  bool AutomaticModulation = false;
  bool Force = false;
};

// What a stack's reader and a corpus's decoding share: the grey value and
// the thresholds (each object's own default where none is given).
template <typename Decoder>
void SetDecoding(Decoder* decoder, const DecodeOptions& o)
{
  const int channel = vtkPhaseShiftReader::GetChannelFromName(o.Channel);
  if (channel < 0)
  {
    throw CommandError("--channel '" + o.Channel + "' is not luminance, red, green or blue");
  }
  decoder->SetChannel(channel);
  decoder->SetAutomaticModulation(o.AutomaticModulation);
  if (o.TemporalBlend >= 0)
  {
    decoder->SetTemporalBlend(o.TemporalBlend);
  }
  if (o.MinimumModulation >= 0)
  {
    decoder->SetMinimumModulation(o.MinimumModulation);
  }
  if (o.MinimumGrayContrast >= 0)
  {
    decoder->SetMinimumGrayContrast(o.MinimumGrayContrast);
  }
  if (o.SaturationLevel >= -1)
  {
    decoder->SetSaturationLevel(o.SaturationLevel);
  }
}

// One description (a stack or a sequence, --spec) to a .vti (one frame) or a .pvd.
void DecodeOne(const DecodeOptions& o)
{
  const std::string& out = o.Out;
  // The camera images, their description and the calibration stay untouched:
  // no output may be one of them or a folder holding them.
  const std::string images = !o.Patterns.empty() ? o.Patterns
    : o.Spec.find('/') == std::string::npos ? "." : o.Spec.substr(0, o.Spec.find_last_of('/'));
  const std::vector<std::string> inputs{ o.Spec, images, o.Calibration };
  const bool sequence = HasExtension(out, ".pvd");
  CheckOutputAgainstInputs(out, inputs);
  if (!o.Preview.empty())
  {
    CheckOutputAgainstInputs(o.Preview, inputs);
    if (o.Preview == out)
    {
      throw CommandError("--preview '" + o.Preview + "' is the output itself");
    }
    CheckProjectorPreviewFile(o.Preview);
  }
  vtkNew<vtkPhaseShiftReader> reader;
  ObserveErrors(reader);
  reader->SetDescriptionFileName(o.Spec.c_str());
  reader->SetDirectory(o.Patterns.c_str());
  reader->SetCalibrationFileName(o.Calibration.c_str());
  SetDecoding(reader.GetPointer(), o);
  if (!o.KnownPoint.empty())
  {
    if (o.KnownPoint[0] < 0 || o.KnownPoint[1] < 0) // 3 or 4 numbers: the option's own check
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
  if (!sequence && !HasExtension(out, ".vti"))
  {
    throw CommandError("--out '" + out + "' must end in .vti (one frame) or .pvd (a sequence)");
  }
  if (o.Frame < 0 || o.Frame >= frames)
  {
    throw CommandError("--frame " + std::to_string(o.Frame) + ": " + o.Spec + " has frames 0 to " + std::to_string(frames - 1));
  }
  ProgressReporter progress("decoding " + o.Patterns);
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
    reader->UpdateTimeStep(o.Frame / reader->GetFrameRate());
    progress.Finish();
    vtkImageData* decoded = reader->GetOutput();
    if (!std::string(reader->GetErrorMessage()).empty() || decoded->GetNumberOfPoints() == 0)
    {
      throw CommandError(reader->GetErrorMessage());
    }
    if (!reader->GetDroppedFrames().empty() && reader->GetDroppedFrames().back().first == o.Frame)
    {
      throw CommandError(reader->GetDroppedFrames().back().second);
    }
    AtomicFile atomic(out);
    WriteScanFrame(decoded, atomic.GetTemporaryPath());
    atomic.Commit();
    const int* d = decoded->GetDimensions();
    summary = std::to_string(d[0]) + "x" + std::to_string(d[1]) + " pixels, " + std::to_string(CountValidPixels(decoded)) + " valid";
  }
  if (!o.Preview.empty())
  {
    WriteProjectorPreview(reader->GetOutput(), o.Preview);
  }
  for (int i = 0; i < reader->GetNumberOfWarnings(); ++i)
  {
    Say("[decode] " + reader->GetWarning(i));
  }
  if (reader->GetRelative(0) || reader->GetRelative(1))
  {
    Say("[decode] --known-point COLUMN,ROW,X[,Y] gives the known point");
  }
  Say("decoded " + summary + (o.Calibration.empty() ? "" : ", triangulated") + ", to " + out);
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
  SetDecoding(decoding.GetPointer(), o);
  ProgressReporter progress("decoding " + corpus);
  progress.Observe(decoding);
  const bool ok = decoding->Run();
  progress.Finish();
  ReportStageMessages(decoding, "decode");
  if (!ok)
  {
    throw CommandError(decoding->GetErrorMessage());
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

void RunDecodeDemo(const std::string& corpus)
{
  DecodeOptions o;
  o.Patterns = corpus;
  DecodeCorpus(o);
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
  d->add_option("--min-modulation", o->MinimumModulation,
     "The least fringe amplitude of a valid pixel, in grey levels of an 8-bit image (scaled to 16-bit "
     "images; default: the description's thresholds.min_modulation, else " +
       Fixed(vtkPhaseShiftReader::GetDefaultMinimumModulation(), 0) + ")")
    ->check(CLI::Range(0.0, 255.0));
  d->add_flag("--auto-modulation", o->AutomaticModulation,
    "Raise the modulation threshold to the noise of the pixels the projector does not light, from each frame's "
    "modulation histogram (for noisy cameras; --min-modulation is the floor)");
  d->add_option("--gray-contrast", o->MinimumGrayContrast,
     "The least contrast of a readable Gray bit, 8-bit grey levels (default: the description's "
     "thresholds.gray_contrast, else " + Fixed(vtkPhaseShiftReader::GetDefaultMinimumGrayContrast(), 0) + ")")
    ->check(CLI::Range(0.0, 255.0));
  d->add_option("--saturation", o->SaturationLevel,
     "The grey level (8-bit) at which a pixel saturates and is invalid; 0: no check (default: the "
     "description's thresholds.saturation, else the images' full scale)")
    ->check(CLI::Range(0.0, 255.0));
  {
    vtkNew<vtkPhaseShiftReader> defaults;
    d->add_option("--temporal-blend", o->TemporalBlend,
       "Tracking: the share of the previous frame's coordinate a pixel takes where the two agree within the fringes' "
       "noise (the still face averages its cycles; 0: every frame alone; default " +
         Fixed(defaults->GetTemporalBlend(), 1) + ")")
      ->check(CLI::Range(0.0, 0.9));
  }
  d->add_option("--known-point", o->KnownPoint,
     "With --spec, for fringes without code: COLUMN,ROW,X[,Y], a camera pixel (row 0 at the top) and the projector "
     "coordinates it shows; makes the spatially unwrapped region of that pixel absolute")
    ->delimiter(',')
    ->expected(3, 4);
  commands.push_back({ d, [o] { RunDecode(*o); } });
}
} // namespace cli
} // namespace articulate
