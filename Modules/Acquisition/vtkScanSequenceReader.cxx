#include "vtkScanSequenceReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateCollectionFile.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkPointData.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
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


int vtkScanSequenceReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Times.clear();
  this->Files.clear();
  try
  {
    for (const auto& e : articulate::ReadCollection(this->FileName))
    {
      this->Times.push_back(e.Time);
      this->Files.push_back(e.File);
    }
    // The extent: the first frame's.
    vtkNew<vtkXMLImageDataReader> first;
    const std::string firstFile = articulate::FolderOfFile(this->FileName) + "/" + this->Files.front();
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
  const std::string file = articulate::FolderOfFile(this->FileName) + "/" + this->Files[index];
  // A frame that cannot be read is an error, never the previous frame again:
  // the output is emptied and the request fails.
  const int ok = articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    vtkNew<vtkXMLImageDataReader> reader;
    if (!reader->CanReadFile(file.c_str()))
    {
      throw std::runtime_error(file + ": cannot read the frame (missing, or not VTK image data)");
    }
    reader->SetFileName(file.c_str());
    vtkNew<vtkCallbackCommand> quiet; // the reader's own errors become ours, one line
    articulate::ObserveMessages(reader, quiet);
    reader->Update();
    vtkImageData* frame = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || !frame || frame->GetNumberOfPoints() == 0)
    {
      throw std::runtime_error(file + ": the frame is damaged or empty (truncated?)");
    }
    // Every frame of a sequence has the first one's size.
    int whole[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    const int* extent = frame->GetExtent();
    if (extent[1] - extent[0] != whole[1] - whole[0] || extent[3] - extent[2] != whole[3] - whole[2])
    {
      throw std::runtime_error(file + ": the frame is " + std::to_string(extent[1] - extent[0] + 1) + "x" +
        std::to_string(extent[3] - extent[2] + 1) + ", the sequence's first " + std::to_string(whole[1] - whole[0] + 1) + "x" +
        std::to_string(whole[3] - whole[2] + 1));
    }
    // NaN or infinite coordinates marked valid would spread through every stage.
    vtkDataArray* valid = frame->GetPointData()->GetArray(articulate::names::Valid);
    vtkDataArray* coordinates = frame->GetPointData()->GetArray(articulate::names::Coordinates);
    if (valid && coordinates)
    {
      vtkIdType broken = 0;
      for (vtkIdType k = 0; k < coordinates->GetNumberOfTuples(); ++k)
      {
        if (valid->GetTuple1(k) != 0)
        {
          const double* p = coordinates->GetTuple3(k);
          broken += !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
        }
      }
      if (broken > 0)
      {
        throw std::runtime_error(file + ": " + std::to_string(broken) +
          " pixels marked valid have NaN or infinite coordinates");
      }
    }
    output->ShallowCopy(frame);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->Times[index]);
  });
  if (!ok)
  {
    output->Initialize();
  }
  return ok;
}

std::string vtkScanSequenceReader::GetFramePath(int i) const
{
  return articulate::FolderOfFile(this->FileName) + "/" + this->Files[static_cast<std::size_t>(i)];
}

void vtkScanSequenceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "NumberOfFrames: " << this->Files.size() << "\n";
}
