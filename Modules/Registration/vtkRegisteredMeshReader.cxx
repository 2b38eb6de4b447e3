#include "vtkRegisteredMeshReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateCollectionFile.h"
#include "RegistrationSummary.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

vtkStandardNewMacro(vtkRegisteredMeshReader);

vtkRegisteredMeshReader::vtkRegisteredMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkRegisteredMeshReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->ErrorMessage.clear();
  this->Frames.clear();
  this->Times.clear();
  this->Files.clear();
  this->FlaggedFrames = 0;
  this->SequenceFrames = 0;
  const int ok = articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    const std::vector<articulate::CollectionEntry> entries = articulate::ReadCollection(this->FileName);
    // registered/<id>/frames.pvd: the id is the folder's name, the summary
    // lies one folder up.
    const std::string folder = articulate::FolderOfFile(this->FileName);
    const std::size_t slash = folder.find_last_of('/');
    this->SequenceId = slash == std::string::npos ? folder : folder.substr(slash + 1);
    const std::string summaryFile = articulate::FolderOfFile(folder) + "/registration.json";
    const articulate::RegisteredSequenceSummary* summary = nullptr;
    articulate::RegistrationSummary registration;
    if (this->SkipFlaggedFrames && std::ifstream(summaryFile))
    {
      registration = articulate::ReadRegistrationSummary(summaryFile);
      summary = registration.Find(this->SequenceId);
    }
    this->SequenceFrames = static_cast<int>(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i)
    {
      if (summary && summary->Flagged.count(static_cast<int>(i)))
      {
        ++this->FlaggedFrames;
        continue;
      }
      this->Frames.push_back(static_cast<int>(i));
      this->Times.push_back(entries[i].Time);
      this->Files.push_back(folder + "/" + entries[i].File);
    }
  });
  if (!ok)
  {
    return 0;
  }
  // A sequence whose every frame is flagged publishes no time step (and
  // fails if asked for data): GetNumberOfFrames() says 0.
  if (!this->Times.empty())
  {
    vtkInformation* info = outputVector->GetInformationObject(0);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), this->Times.data(), static_cast<int>(this->Times.size()));
    const double range[2] = { this->Times.front(), this->Times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkRegisteredMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(info);
  const int ok = articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    if (this->Frames.empty())
    {
      throw std::runtime_error(this->FileName + ": no frame to read (every frame is flagged by the registration)");
    }
    // The frame at the requested time, or the last one before it.
    std::size_t index = 0;
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      const auto after = std::upper_bound(this->Times.begin(), this->Times.end(), t + 1e-9);
      index = after == this->Times.begin() ? 0 : static_cast<std::size_t>(after - this->Times.begin() - 1);
    }
    vtkNew<vtkXMLPolyDataReader> reader;
    const std::string& file = this->Files[index];
    if (!std::ifstream(file) || !reader->CanReadFile(file.c_str()))
    {
      throw std::runtime_error(file + ": cannot read the registered mesh (missing, or not VTK polygonal data)");
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* mesh = reader->GetOutput();
    if (!mesh || mesh->GetNumberOfPoints() == 0)
    {
      throw std::runtime_error(file + ": the registered mesh has no vertex");
    }
    output->ShallowCopy(mesh);
    vtkNew<vtkIntArray> frame;
    frame->SetName(articulate::names::Frame);
    frame->InsertNextValue(this->Frames[index]);
    output->GetFieldData()->AddArray(frame);
    vtkNew<vtkDoubleArray> time;
    time->SetName(articulate::names::Time);
    time->InsertNextValue(this->Times[index]);
    output->GetFieldData()->AddArray(time);
    vtkNew<vtkStringArray> sequence;
    sequence->SetName(articulate::names::Sequence);
    sequence->InsertNextValue(this->SequenceId);
    output->GetFieldData()->AddArray(sequence);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->Times[index]);
  });
  if (!ok)
  {
    output->Initialize();
  }
  return ok;
}

void vtkRegisteredMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "SkipFlaggedFrames: " << this->SkipFlaggedFrames << "\n";
  os << indent << "Frames: " << this->Frames.size() << " (" << this->FlaggedFrames << " flagged left out)\n";
}
