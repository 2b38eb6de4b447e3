#include "vtkStructuredLightPatternSource.h"

#include "StructuredLightDecoding.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkStructuredLightPatternSource);

vtkStructuredLightPatternSource::vtkStructuredLightPatternSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkStructuredLightPatternSource::~vtkStructuredLightPatternSource() = default;

int vtkStructuredLightPatternSource::GetNumberOfPatterns() const
{
  return this->Description ? static_cast<int>(this->Description->Images.size()) : 0;
}

int vtkStructuredLightPatternSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Description.reset();
  try
  {
    auto d = std::make_unique<articulate::PatternDescription>(this->DescriptionFileName.empty()
        ? articulate::MakeThesisSchedule(
            this->ProjectorSize[0], this->ProjectorSize[1], this->CodedAxis, this->Period, this->NumberOfCycles)
        : articulate::ReadPatternDescription(this->DescriptionFileName));
    if (d->ProjectorSize[0] < 1 || d->ProjectorSize[1] < 1)
    {
      throw std::runtime_error(
        (this->DescriptionFileName.empty() ? std::string("ProjectorSize") : this->DescriptionFileName) +
        ": the projector must be at least 1 x 1 pixels");
    }
    this->Description = std::move(d);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Description->ProjectorSize[0] - 1, 0, this->Description->ProjectorSize[1] - 1,
    0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  std::vector<double> times(this->Description->Images.size());
  for (std::size_t i = 0; i < times.size(); ++i)
  {
    times[i] = static_cast<double>(i) / this->ImageRate;
  }
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkStructuredLightPatternSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!this->Description)
  {
    return 0;
  }
  const auto& d = *this->Description;
  int index = 0;
  if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    // The image shown at that time: the last one that started by then.
    const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    index = static_cast<int>(std::floor(t * this->ImageRate + 1e-6));
    index = std::min(static_cast<int>(d.Images.size()) - 1, std::max(0, index));
  }
  const auto& pattern = d.Images[static_cast<std::size_t>(index)];
  const std::vector<float> rendered = articulate::RenderPattern(d, pattern);
  const int w = d.ProjectorSize[0], h = d.ProjectorSize[1];
  output->Initialize();
  output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName("Pattern");
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int j = 0; j < h; ++j)
  {
    // Upright: VTK row j is projector row h - 1 - j.
    const float* row = rendered.data() + static_cast<std::size_t>(h - 1 - j) * w;
    unsigned char* out = pixels->GetPointer(static_cast<vtkIdType>(j) * w);
    for (int i = 0; i < w; ++i)
    {
      out[i] = static_cast<unsigned char>(std::lround(row[i]));
    }
  }
  output->GetPointData()->SetScalars(pixels);
  auto addInt = [output](const char* name, int value) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  addInt("PatternIndex", index);
  addInt("PatternFrame", pattern.Frame);
  static const char* kinds[] = { "sinusoid", "gray", "white", "black", "texture" };
  vtkNew<vtkStringArray> kind;
  kind->SetName("PatternKind");
  kind->InsertNextValue(kinds[pattern.Kind]);
  output->GetFieldData()->AddArray(kind);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), index / this->ImageRate);
  return 1;
}

void vtkStructuredLightPatternSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DescriptionFileName: " << this->DescriptionFileName << "\n";
  os << indent << "ProjectorSize: " << this->ProjectorSize[0] << " " << this->ProjectorSize[1] << "\n";
  os << indent << "CodedAxis: " << this->CodedAxis << "\n";
  os << indent << "Period: " << this->Period << "\n";
  os << indent << "NumberOfCycles: " << this->NumberOfCycles << "\n";
  os << indent << "ImageRate: " << this->ImageRate << "\n";
}
