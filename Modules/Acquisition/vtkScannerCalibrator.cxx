#include "vtkScannerCalibrator.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateImageFiles.h"
#include "ScannerCalibrationFit.h"
#include "StructuredLightDecoding.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPhaseShiftReader.h"
#include "vtkPointData.h"
#include "vtkScannerCalibration.h"

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkScannerCalibrator);

vtkScannerCalibrator::vtkScannerCalibrator()
{
  const articulate::CalibrationFitOptions defaults;
  this->BoardSize[0] = defaults.BoardColumns;
  this->BoardSize[1] = defaults.BoardRows;
  this->SquareSize = defaults.Square;
  this->MarkerSize = defaults.MarkerSize;
  this->Dictionary = defaults.Dictionary;
}
vtkScannerCalibrator::~vtkScannerCalibrator() = default;

articulate::CalibrationFitOptions vtkScannerCalibrator::FitOptions() const
{
  articulate::CalibrationFitOptions options;
  options.BoardColumns = this->BoardSize[0];
  options.BoardRows = this->BoardSize[1];
  options.Square = this->SquareSize;
  options.Board = this->BoardType == CHARUCO ? articulate::CalibrationBoard::Charuco : articulate::CalibrationBoard::Chessboard;
  options.MarkerSize = this->MarkerSize;
  options.Dictionary = this->Dictionary;
  return options;
}

bool vtkScannerCalibrator::WriteBoardImage(const char* fileName, double pixelsPerMillimetre)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    if (!fileName || !*fileName || !(pixelsPerMillimetre > 0))
    {
      throw std::runtime_error("vtkScannerCalibrator: a board image needs a file name and pixels per millimetre above 0");
    }
    int width = 0, height = 0;
    const std::vector<unsigned char> board = articulate::DrawCalibrationBoard(this->FitOptions(), pixelsPerMillimetre, width, height);
    vtkNew<vtkImageData> image;
    image->SetDimensions(width, height, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
    for (int row = 0; row < height; ++row)
    {
      // VTK's row 0 is the bottom.
      std::copy_n(board.data() + static_cast<std::size_t>(height - 1 - row) * width, width,
        pixels + static_cast<std::size_t>(row) * width);
    }
    articulate::WritePNGImage(image, fileName);
  }) != 0;
}

void vtkScannerCalibrator::AddCapture(const char* folder)
{
  this->Captures.emplace_back(folder ? folder : "");
}

vtkScannerCalibration* vtkScannerCalibrator::GetCalibration()
{
  return this->Calibration;
}

namespace
{
// A decoded capture's arrays as the kernel's DecodedStack (both axes) and its texture.
articulate::DecodedStack StackOf(vtkImageData* frame, std::vector<float>& texture)
{
  articulate::DecodedStack stack;
  const int* dimensions = frame->GetDimensions();
  stack.Width = dimensions[0];
  stack.Height = dimensions[1];
  const char* coordinates[2] = { articulate::names::ProjectorX, articulate::names::ProjectorY };
  const char* valid[2] = { "ValidX", "ValidY" };
  for (int axis = 0; axis < 2; ++axis)
  {
    vtkDataArray* c = frame->GetPointData()->GetArray(coordinates[axis]);
    vtkDataArray* v = frame->GetPointData()->GetArray(valid[axis]);
    stack.HasAxis[axis] = c && v;
    for (vtkIdType k = 0; stack.HasAxis[axis] && k < c->GetNumberOfTuples(); ++k)
    {
      stack.Coordinate[axis].push_back(static_cast<float>(c->GetTuple1(k)));
      stack.Valid[axis].push_back(v->GetTuple1(k) != 0 ? 1 : 0);
    }
  }
  vtkDataArray* t = frame->GetPointData()->GetArray(articulate::names::Texture);
  for (vtkIdType k = 0; t && k < t->GetNumberOfTuples(); ++k)
  {
    texture.push_back(static_cast<float>(t->GetTuple1(k)));
  }
  return stack;
}
} // namespace

bool vtkScannerCalibrator::Run()
{
  this->Used.clear();
  this->CameraRMS.clear();
  this->ProjectorRMS.clear();
  this->Skipped.clear();
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->Captures.empty() || this->DescriptionFileName.empty() || this->OutputFileName.empty())
    {
      throw std::runtime_error("vtkScannerCalibrator: captures, a DescriptionFileName and an OutputFileName are needed");
    }
    std::vector<std::string> inputs = this->Captures;
    inputs.push_back(this->DescriptionFileName);
    CheckOutputAgainstInputs(this->OutputFileName, inputs);
    const CalibrationFitOptions options = this->FitOptions();
    CheckCalibrationBoard(options);
    std::vector<BoardView> views;
    const PatternDescription d = ReadPatternDescription(this->DescriptionFileName);
    const int projectorSize[2] = { d.ProjectorSize[0], d.ProjectorSize[1] };
    int cameraSize[2] = { 0, 0 };
    for (std::size_t i = 0; i < this->Captures.size(); ++i)
    {
      const std::string& capture = this->Captures[i];
      vtkNew<vtkPhaseShiftReader> reader;
      QuietMessages(reader);
      reader->SetDescriptionFileName(this->DescriptionFileName.c_str());
      reader->SetDirectory(capture.c_str());
      ForwardProgress(this, reader, 0.9 * i / this->Captures.size(), 0.9 * (i + 1.0) / this->Captures.size());
      reader->Update();
      if (*reader->GetErrorMessage())
      {
        this->Skipped.emplace_back(capture, reader->GetErrorMessage());
        continue;
      }
      vtkImageData* frame = reader->GetOutput();
      std::vector<float> texture;
      const DecodedStack stack = StackOf(frame, texture);
      try
      {
        BoardView view = FindBoard(texture, stack.Width, stack.Height, stack, options);
        view.Name = capture;
        views.push_back(std::move(view));
        this->Used.push_back(capture);
        cameraSize[0] = stack.Width;
        cameraSize[1] = stack.Height;
      }
      catch (const std::runtime_error& e)
      {
        this->Skipped.emplace_back(capture, e.what());
      }
    }
    if (views.size() < 3)
    {
      throw std::runtime_error("the board was found in " + std::to_string(views.size()) + " of " +
        std::to_string(this->Captures.size()) + " captures; calibration needs 3 or more" +
        (this->Skipped.empty() ? std::string() : " (" + this->Skipped.front().first + ": " + this->Skipped.front().second + ")"));
    }
    const CalibrationFitResult r =
      FitScannerCalibration(views, cameraSize[0], cameraSize[1], projectorSize[0], projectorSize[1], options);
    this->CameraRMS = r.ViewCameraRMS;
    this->ProjectorRMS = r.ViewProjectorRMS;
    this->OverallCameraRMS = r.CameraRMS;
    this->OverallProjectorRMS = r.ProjectorRMS;
    this->StereoRMS = r.StereoRMS;
    vtkScannerCalibration* c = this->Calibration;
    c->SetCameraSize(cameraSize[0], cameraSize[1]);
    c->SetCameraFocalLength(r.CameraF[0], r.CameraF[1]);
    c->SetCameraPrincipalPoint(r.CameraC[0], r.CameraC[1]);
    c->SetCameraDistortion(const_cast<double*>(r.CameraDistortion));
    c->SetProjectorSize(projectorSize[0], projectorSize[1]);
    c->SetProjectorFocalLength(r.ProjectorF[0], r.ProjectorF[1]);
    c->SetProjectorPrincipalPoint(r.ProjectorC[0], r.ProjectorC[1]);
    c->SetProjectorRotation(const_cast<double*>(r.R));
    c->SetProjectorTranslation(r.T[0], r.T[1], r.T[2]);
    c->SetCodedAxis(this->CodedAxis);
    c->SetUnits("mm");
    if (!c->Validate() || !c->Write(this->OutputFileName))
    {
      throw std::runtime_error(this->OutputFileName + ": " + c->GetErrorMessage());
    }
    double done = 1.0;
    this->InvokeEvent(vtkCommand::ProgressEvent, &done);
  }) != 0;
}

void vtkScannerCalibrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Captures: " << this->Captures.size() << "\n";
  os << indent << "DescriptionFileName: " << this->DescriptionFileName << "\n";
  os << indent << "BoardSize: " << this->BoardSize[0] << " x " << this->BoardSize[1] << "\n";
  os << indent << "SquareSize: " << this->SquareSize << "\n";
  os << indent << "BoardType: " << (this->BoardType == CHARUCO ? "charuco" : "chessboard") << " (markers "
     << this->MarkerSize << " mm, dictionary " << this->Dictionary << ")\n";
  os << indent << "CodedAxis: " << this->CodedAxis << "\n";
  os << indent << "OutputFileName: " << this->OutputFileName << "\n";
}
