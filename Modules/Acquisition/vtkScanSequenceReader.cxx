#include "vtkScanSequenceReader.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <stdexcept>

vtkStandardNewMacro(vtkScanSequenceReader);

vtkScanSequenceReader::vtkScanSequenceReader()
{
  this->SetNumberOfInputPorts(0);
}

namespace
{
std::string FolderOf(const std::string& file)
{
  const std::size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
}
} // namespace

int vtkScanSequenceReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Times.clear();
  this->Files.clear();
  try
  {
    if (!std::ifstream(this->FileName))
    {
      throw std::runtime_error(this->FileName + ": cannot open the scan sequence");
    }
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(this->FileName.c_str());
    if (!parser->Parse())
    {
      throw std::runtime_error(this->FileName + ": not an XML collection (.pvd)");
    }
    vtkXMLDataElement* root = parser->GetRootElement();
    vtkXMLDataElement* collection = root ? root->FindNestedElementWithName("Collection") : nullptr;
    if (!root || std::string(root->GetName()) != "VTKFile" || !root->GetAttribute("type") ||
      std::string(root->GetAttribute("type")) != "Collection" || !collection)
    {
      throw std::runtime_error(this->FileName + ": not a VTKFile of type Collection");
    }
    std::vector<std::pair<double, std::string>> entries;
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* e = collection->GetNestedElement(i);
      if (std::string(e->GetName()) != "DataSet")
      {
        continue;
      }
      const char* file = e->GetAttribute("file");
      if (!file || !*file)
      {
        throw std::runtime_error(this->FileName + ": DataSet " + std::to_string(i) + " has no file");
      }
      // A timestep that is not a number, or one listed twice, would reorder
      // or lose frames without a word.
      const char* time = e->GetAttribute("timestep");
      double t = static_cast<double>(entries.size());
      if (time)
      {
        char* end = nullptr;
        t = std::strtod(time, &end);
        if (end == time || *end != '\0' || !std::isfinite(t))
        {
          throw std::runtime_error(this->FileName + ": DataSet " + std::to_string(i) + " has timestep '" +
            std::string(time).substr(0, 40) + "', not a number");
        }
      }
      for (const auto& seen : entries)
      {
        if (seen.first == t)
        {
          throw std::runtime_error(this->FileName + ": timestep " + std::string(time ? time : "") +
            " is listed twice (" + seen.second + " and " + file + ")");
        }
      }
      entries.emplace_back(t, file);
    }
    if (entries.empty())
    {
      throw std::runtime_error(this->FileName + ": the collection lists no frame");
    }
    std::stable_sort(entries.begin(), entries.end(),
      [](const std::pair<double, std::string>& a, const std::pair<double, std::string>& b) { return a.first < b.first; });
    for (const auto& e : entries)
    {
      this->Times.push_back(e.first);
      this->Files.push_back(e.second);
    }
    // The extent: the first frame's.
    vtkNew<vtkXMLImageDataReader> first;
    const std::string firstFile = FolderOf(this->FileName) + "/" + this->Files.front();
    if (!first->CanReadFile(firstFile.c_str()))
    {
      throw std::runtime_error(firstFile + ": cannot read the frame (missing, or not VTK image data)");
    }
    first->SetFileName(firstFile.c_str());
    first->UpdateInformation();
    int extent[6];
    first->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    vtkInformation* info = outputVector->GetInformationObject(0);
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), this->Times.data(), static_cast<int>(this->Times.size()));
    const double range[2] = { this->Times.front(), this->Times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  return 1;
}

int vtkScanSequenceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (this->Files.empty())
  {
    return 0;
  }
  std::size_t index = 0;
  if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    for (std::size_t i = 1; i < this->Times.size(); ++i)
    {
      if (std::abs(this->Times[i] - t) < std::abs(this->Times[index] - t))
      {
        index = i;
      }
    }
  }
  const std::string file = FolderOf(this->FileName) + "/" + this->Files[index];
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(file.c_str()))
  {
    this->ErrorMessage = file + ": cannot read the frame (missing, or not VTK image data)";
    vtkErrorMacro(<< this->ErrorMessage);
    return 0;
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  output->ShallowCopy(reader->GetOutput());
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->Times[index]);
  return 1;
}

std::string vtkScanSequenceReader::GetFramePath(int i) const
{
  return FolderOf(this->FileName) + "/" + this->Files[static_cast<std::size_t>(i)];
}

void vtkScanSequenceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "NumberOfFrames: " << this->Files.size() << "\n";
}
