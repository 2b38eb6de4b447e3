#include "vtkAravisCameraSource.h"

#include "AravisCamera.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeUInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <cstring>

vtkStandardNewMacro(vtkAravisCameraSource);

vtkAravisCameraSource::vtkAravisCameraSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkAravisCameraSource::~vtkAravisCameraSource() = default;

bool vtkAravisCameraSource::Start()
{
  this->ErrorMessage.clear();
  try
  {
    if (this->Lost || !this->Camera)
    {
      this->Camera.reset();
      articulate::CameraSettings s;
      s.Id = this->CameraId;
      s.PixelFormat = this->PixelFormat;
      std::copy_n(this->Region, 4, s.Region);
      s.ExposureTime = this->ExposureTime;
      s.FrameRate = this->FrameRate;
      s.Trigger = this->TriggerSource;
      s.Timeout = this->Timeout;
      s.RingSize = this->RingSize;
      this->Camera = std::make_unique<articulate::AravisCamera>(s);
      this->Description = this->Camera->Describe();
      this->Lost = false;
    }
    this->Camera->Start();
    this->Modified();
  }
  catch (const std::exception& e)
  {
    this->Camera.reset();
    this->ErrorMessage = e.what();
    return false;
  }
  return true;
}

void vtkAravisCameraSource::Stop()
{
  if (this->Camera)
  {
    this->Camera->Stop();
  }
}

std::unique_ptr<articulate::CameraFrame> vtkAravisCameraSource::TakeLastFrame()
{
  return std::move(this->LastFrame);
}

int vtkAravisCameraSource::GetFrameWidth() const
{
  return this->Camera ? this->Camera->GetWidth() : 0;
}

int vtkAravisCameraSource::GetFrameHeight() const
{
  return this->Camera ? this->Camera->GetHeight() : 0;
}

bool vtkAravisCameraSource::IsStreaming() const
{
  return this->Camera && !this->Lost;
}

bool vtkAravisCameraSource::SoftwareTrigger()
{
  try
  {
    if (!this->Camera)
    {
      throw std::runtime_error(this->CameraId + ": not open");
    }
    this->Camera->SoftwareTrigger();
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  return true;
}

bool vtkAravisCameraSource::Grab()
{
  this->Modified();
  this->Update();
  return this->ErrorMessage.empty() && this->GetOutput()->GetNumberOfPoints() > 0;
}

#define ARTICULATE_CAMERA_COUNT(name, field)                                                                         \
  vtkTypeUInt64 vtkAravisCameraSource::name() const                                                                  \
  {                                                                                                                  \
    return this->Camera ? this->Camera->GetStatistics().field : 0;                                                  \
  }
ARTICULATE_CAMERA_COUNT(GetNumberOfCompletedBuffers, Completed)
ARTICULATE_CAMERA_COUNT(GetNumberOfFailedBuffers, Failed)
ARTICULATE_CAMERA_COUNT(GetNumberOfMissingPacketBuffers, MissingPackets)
ARTICULATE_CAMERA_COUNT(GetNumberOfDroppedBuffers, Dropped)
#undef ARTICULATE_CAMERA_COUNT

int vtkAravisCameraSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->Camera)
  {
    this->ErrorMessage = this->CameraId + ": not started (call Start() first)";
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  const int extent[6] = { 0, this->Camera->GetWidth() - 1, 0, this->Camera->GetHeight() - 1, 0, 0 };
  outputVector->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkAravisCameraSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  this->ErrorMessage.clear();
  articulate::CameraFrame frame;
  try
  {
    if (!this->Camera)
    {
      throw std::runtime_error(this->CameraId + ": not started (call Start() first)");
    }
    if (!this->Camera->Next(frame, this->Timeout))
    {
      throw std::runtime_error(this->CameraId + ": no frame within " + std::to_string(this->Timeout).substr(0, 4) +
        " s (not triggered, or not answering)");
    }
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    this->Lost = this->Lost || std::string(e.what()).find("camera lost") != std::string::npos;
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  const int w = frame.Width, h = frame.Height, bytes = frame.Bits > 8 ? 2 : 1;
  output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  vtkSmartPointer<vtkDataArray> pixels;
  if (bytes == 1)
  {
    pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  else
  {
    pixels = vtkSmartPointer<vtkUnsignedShortArray>::New();
  }
  pixels->SetName("Pixels");
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  auto* out = static_cast<std::uint8_t*>(pixels->GetVoidPointer(0));
  const std::size_t row = static_cast<std::size_t>(w) * bytes;
  for (int j = 0; j < h && frame.Pixels.size() >= row * h; ++j)
  {
    // Upright: VTK row j is camera row h - 1 - j.
    std::memcpy(out + static_cast<std::size_t>(j) * row, frame.Pixels.data() + static_cast<std::size_t>(h - 1 - j) * row, row);
  }
  output->GetPointData()->SetScalars(pixels);
  auto add = [output](const char* name, std::uint64_t value) {
    vtkNew<vtkTypeUInt64Array> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  add("FrameId", frame.FrameId);
  add("Timestamp", frame.Timestamp);
  add("SystemTimestamp", frame.SystemTimestamp);
  this->LastFrame = std::make_unique<articulate::CameraFrame>(std::move(frame));
  return 1;
}

void vtkAravisCameraSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraId: " << this->CameraId << "\n";
  os << indent << "PixelFormat: " << this->PixelFormat << "\n";
  os << indent << "Region: " << this->Region[0] << " " << this->Region[1] << " " << this->Region[2] << " "
     << this->Region[3] << "\n";
  os << indent << "ExposureTime: " << this->ExposureTime << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "TriggerSource: " << this->TriggerSource << "\n";
  os << indent << "Timeout: " << this->Timeout << "\n";
  os << indent << "RingSize: " << this->RingSize << "\n";
}
