#include "vtkScanSequenceWriter.h"

#include "ArticulateArrayNames.h"
#include "ScanFrameFile.h"

#include "ArticulateCollectionFile.h"
#include "ArticulateTimeSteps.h"

#include "ArticulateAtomicFile.h"
#include "PhonemeSegmentFormats.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkScanSequenceWriter);

namespace articulate
{
void WriteScanCollection(
  const std::string& fileName, const std::vector<double>& times, const std::vector<std::string>& files)
{
  std::vector<CollectionEntry> entries(files.size());
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    entries[i].Time = times[i];
    entries[i].File = files[i];
  }
  WriteCollection(fileName, entries);
}
} // namespace articulate

vtkScanSequenceWriter::vtkScanSequenceWriter()
{
  this->SetNumberOfOutputPorts(0);
}

int vtkScanSequenceWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

bool vtkScanSequenceWriter::Write()
{
  using namespace articulate;
  this->ErrorMessage.clear();
  this->DroppedFrames.clear();
  this->WrittenFrames = 0;
  try
  {
    const std::size_t dot = this->FileName.rfind(".pvd");
    if (this->FileName.empty() || dot == std::string::npos || dot + 4 != this->FileName.size())
    {
      throw std::runtime_error("'" + this->FileName + "': the sequence's file name must end in .pvd");
    }
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection)
    {
      throw std::runtime_error(this->FileName + ": no input to write");
    }
    vtkAlgorithm* producer = connection->GetProducer();
    std::vector<double> times = articulate::TimeStepsOf(connection);
    const bool timed = !times.empty();
    if (!timed)
    {
      times.push_back(0.0);
    }
    const std::string stem = this->FileName.substr(0, dot);
    const std::size_t slash = stem.find_last_of('/');
    const std::string folderName = slash == std::string::npos ? stem : stem.substr(slash + 1);
    TemporaryFolder output(stem, "vtkScanSequenceWriter", this->Force);
    const std::string& partial = output.GetPath();
    std::vector<double> writtenTimes;
    std::vector<std::string> files;
    for (std::size_t f = 0; f < times.size(); ++f)
    {
      // A failed update leaves the producer's previous output behind: the
      // frame counts as failed, never as a copy of the one before.
      int updated = 1;
      if (timed)
      {
        updated = producer->UpdateTimeStep(times[f]);
      }
      else
      {
        producer->Update(connection->GetIndex());
      }
      vtkImageData* frame =
        updated ? vtkImageData::SafeDownCast(producer->GetOutputDataObject(connection->GetIndex())) : nullptr;
      vtkStringArray* reason =
        frame ? vtkStringArray::SafeDownCast(frame->GetFieldData()->GetAbstractArray(articulate::names::DropReason)) : nullptr;
      if (!frame || frame->GetNumberOfPoints() == 0 || reason)
      {
        if (!this->AllowDroppedFrames)
        {
          throw std::runtime_error(this->FileName + ": frame " + std::to_string(f) + " could not be made (" +
            (reason && reason->GetNumberOfValues() ? reason->GetValue(0) : std::string("the input failed")) + ")");
        }
        this->DroppedFrames.emplace_back(
          static_cast<int>(f), reason && reason->GetNumberOfValues() ? reason->GetValue(0) : "the input failed");
        continue;
      }
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05zu.vti", f);
      WriteScanFrame(frame, partial + "/" + name);
      writtenTimes.push_back(times[f]);
      files.push_back(folderName + "/" + name);
      ++this->WrittenFrames;
      double progress = (f + 1.0) / times.size();
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
    if (files.empty())
    {
      throw std::runtime_error(this->FileName + ": every frame was dropped (first: " +
        (this->DroppedFrames.empty() ? std::string("none") : this->DroppedFrames.front().second) + ")");
    }
    output.Commit();
    WriteScanCollection(this->FileName, writtenTimes, files);
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
    return false;
  }
  return true;
}

void vtkScanSequenceWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Force: " << this->Force << "\n";
  os << indent << "AllowDroppedFrames: " << this->AllowDroppedFrames << "\n";
}
