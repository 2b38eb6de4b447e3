#include "vtkMeshSequenceWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateCollectionFile.h"
#include "vtkAlgorithmOutput.h"
#include "vtkArticulateAtomicFile.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMeshSequenceWriter);

vtkMeshSequenceWriter::vtkMeshSequenceWriter()
{
  this->SetNumberOfOutputPorts(0);
}

bool vtkMeshSequenceWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    if (!connection || this->Directory.empty())
    {
      throw std::runtime_error("vtkMeshSequenceWriter: no input or no Directory");
    }
    vtkAlgorithm* producer = connection->GetProducer();
    producer->UpdateInformation();
    vtkInformation* info = producer->GetOutputInformation(connection->GetIndex());
    std::vector<double> times;
    if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
    {
      const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      times.assign(steps, steps + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
    }
    if (times.empty())
    {
      throw std::runtime_error(this->Directory + ": the input has no time steps to write");
    }
    TemporaryFolder frames(this->Directory + "/frames", "vtkMeshSequenceWriter", this->Force);
    std::vector<CollectionEntry> entries;
    for (std::size_t f = 0; f < times.size(); ++f)
    {
      producer->UpdateTimeStep(times[f]);
      auto* mesh = vtkPolyData::SafeDownCast(producer->GetOutputDataObject(connection->GetIndex()));
      if (!mesh)
      {
        throw std::runtime_error(this->Directory + ": time step " + std::to_string(f) + " gave no mesh");
      }
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05zu.vtp", f);
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(mesh);
      writer->SetFileName((frames.GetPath() + "/" + name).c_str());
      writer->SetDataModeToAppended();
      if (!writer->Write())
      {
        throw std::runtime_error(this->Directory + "/frames/" + name + ": cannot write (disk full?)");
      }
      entries.push_back({ times[f], std::string("frames/") + name });
      double progress = static_cast<double>(f + 1) / static_cast<double>(times.size());
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
    frames.Commit();
    WriteCollection(this->Directory + "/frames.pvd", entries);
    this->NumberOfFrames = static_cast<int>(entries.size());
  }) != 0;
}

void vtkMeshSequenceWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Directory: " << this->Directory << "\n";
  os << indent << "Force: " << this->Force << "\n";
}
