#include "vtkMapImageReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ImageFile.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLImageDataReader.h"

#include <stdexcept>
#include <sys/stat.h>

vtkStandardNewMacro(vtkMapImageReader);

vtkMapImageReader::vtkMapImageReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMapImageReader::~vtkMapImageReader() = default;

namespace
{
bool EndsWith(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

vtkSmartPointer<vtkImageData> Read(const std::string& file)
{
  struct stat s;
  if (::stat(file.c_str(), &s) != 0)
  {
    throw std::runtime_error(file + ": no such file");
  }
  vtkSmartPointer<vtkImageData> image;
  if (EndsWith(file, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    articulate::QuietMessages(reader);
    reader->SetFileName(file.c_str());
    reader->Update();
    image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(reader->GetOutput());
    if (image->GetNumberOfPoints() == 0)
    {
      throw std::runtime_error(file + ": could not be read (empty or damaged)");
    }
  }
  else
  {
    image = articulate::ReadImageFile(file); // the toolkit's one image reader (Acquisition)
  }
  if (image->GetDimensions()[2] != 1)
  {
    throw std::runtime_error(file + ": a volume, not a 2D map");
  }
  return image;
}
} // namespace

int vtkMapImageReader::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    if (!this->Image || this->ReadTime != this->GetMTime())
    {
      this->Image = nullptr;
      this->ReadTime = this->GetMTime();
      this->Image = Read(this->FileName);
    }
    vtkInformation* out = outputVector->GetInformationObject(0);
    out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Image->GetExtent(), 6);
    out->Set(vtkDataObject::SPACING(), this->Image->GetSpacing(), 3);
    out->Set(vtkDataObject::ORIGIN(), this->Image->GetOrigin(), 3);
  });
}

int vtkMapImageReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    if (!this->Image)
    {
      throw std::runtime_error(this->FileName + ": could not be read");
    }
    output->ShallowCopy(this->Image);
  });
}

void vtkMapImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
