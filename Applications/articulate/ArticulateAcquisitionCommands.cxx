#include "ArticulateAcquisitionCommands.h"

#include "ArticulateProgress.h"

#include "vtkArticulateAtomicFile.h"
#include "vtkArticulateArrayNames.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLImageDataWriter.h"

#include <CLI/CLI.hpp>

#include <cmath>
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

void RunDecode(const DecodeOptions& o)
{
  vtkNew<vtkPhaseShiftReader> reader;
  reader->GlobalWarningDisplayOff();
  reader->SetDescriptionFileName(o.Spec.c_str());
  reader->SetDirectory(o.Patterns.c_str());
  reader->SetCalibrationFileName(o.Calibration.c_str());
  ProgressReporter progress("decoding " + o.Patterns);
  if (IsVerbose())
  {
    progress.Observe(reader);
  }
  reader->Update();
  progress.Finish();
  if (!std::string(reader->GetErrorMessage()).empty())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  vtkImageData* decoded = reader->GetOutput();
  vtkDataArray* valid = decoded->GetPointData()->GetArray(names::Valid);
  double count = 0;
  for (vtkIdType k = 0; valid && k < valid->GetNumberOfTuples(); ++k)
  {
    count += valid->GetTuple1(k);
  }
  AtomicFile atomic(o.Out);
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(decoded);
  writer->SetCompressorTypeToLZ4();
  writer->EncodeAppendedDataOff();
  writer->SetFileName(atomic.GetTemporaryPath().c_str());
  if (!writer->Write())
  {
    throw CommandError(o.Out + ": cannot write");
  }
  atomic.Commit();
  if (!o.Preview.empty())
  {
    WritePreview(decoded, o.Preview);
  }
  const int* d = decoded->GetDimensions();
  Say("decoded " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + " pixels, " +
    std::to_string(static_cast<long>(count)) + " valid" + (o.Calibration.empty() ? "" : ", triangulated") + ", to " + o.Out);
}
} // namespace

void AddAcquisitionCommands(CLI::App& app, std::vector<Command>& commands)
{
  auto o = std::make_shared<DecodeOptions>();
  auto* d = app.add_subcommand("decode",
    "Decode a structured-light image stack (Gray code + phase shifting) into projector coordinates and, with a calibration, 3D points");
  d->add_option("patterns", o->Patterns, "Folder of the camera images")->required();
  d->add_option("--spec", o->Spec, "Pattern description (JSON, format articulate-patterns)")->required();
  d->add_option("--calibration", o->Calibration, "calibration.json: triangulate to Coordinates (mm)");
  d->add_option("-o,--out", o->Out, "Scan frame to write (.vti)")->required();
  d->add_option("--preview", o->Preview, "PNG of the projector coordinates (red x, green y, mod 256) for inspection");
  commands.push_back({ d, [o] { RunDecode(*o); } });
}
} // namespace cli
} // namespace articulate
