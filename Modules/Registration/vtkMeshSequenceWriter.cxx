#include "vtkMeshSequenceWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "ArticulateCollectionFile.h"
#include "ArticulateTimeSteps.h"
#include "PhonemeSegmentFormats.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMeshSequenceWriter);

namespace
{
const char* const Extensions[] = { "vtp", "ply", "obj" };

bool WriteMesh(vtkPolyData* mesh, const std::string& file, int format)
{
  if (format == vtkMeshSequenceWriter::PLY)
  {
    vtkNew<vtkPolyData> coloured;
    coloured->ShallowCopy(mesh);
    vtkNew<vtkPLYWriter> writer;
    if (vtkDataArray* texture = mesh->GetPointData()->GetArray(articulate::names::Texture))
    {
      // The grey texture (0-255, or 0-1) as the vertices' RGB colours.
      const double scale = texture->GetRange(0)[1] > 1.0 ? 1.0 : 255.0;
      vtkNew<vtkUnsignedCharArray> rgb;
      rgb->SetName("RGB");
      rgb->SetNumberOfComponents(3);
      rgb->SetNumberOfTuples(texture->GetNumberOfTuples());
      for (vtkIdType v = 0; v < texture->GetNumberOfTuples(); ++v)
      {
        const double grey = std::clamp(texture->GetComponent(v, 0) * scale, 0.0, 255.0);
        for (int c = 0; c < 3; ++c)
        {
          rgb->SetComponent(v, c, std::round(grey));
        }
      }
      coloured->GetPointData()->AddArray(rgb);
      writer->SetArrayName("RGB");
      writer->SetColorModeToDefault();
    }
    writer->SetInputData(coloured);
    writer->SetFileName(file.c_str());
    writer->SetFileTypeToBinary();
    return writer->Write() != 0;
  }
  if (format == vtkMeshSequenceWriter::OBJ)
  {
    vtkNew<vtkOBJWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName(file.c_str());
    return writer->Write() != 0;
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(file.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToLZ4();
  return writer->Write() != 0;
}
} // namespace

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
    const std::vector<double> times = articulate::TimeStepsOf(connection);
    if (times.empty())
    {
      throw std::runtime_error(this->Directory + ": the input has no time steps to write");
    }
    TemporaryFolder frames(this->Directory + "/frames", "vtkMeshSequenceWriter", this->Force);
    std::vector<CollectionEntry> entries(times.size());
    const std::size_t start = std::min(static_cast<std::size_t>(this->StartTimeStep), times.size() - 1);
    std::vector<std::size_t> order;
    for (std::size_t f = start; f < times.size(); ++f)
    {
      order.push_back(f);
    }
    for (std::size_t f = start; f-- > 0;)
    {
      order.push_back(f);
    }
    std::size_t done = 0;
    for (const std::size_t f : order)
    {
      if (!producer->UpdateTimeStep(times[f]))
      {
        throw std::runtime_error(this->Directory + ": time step " + std::to_string(f) + " failed");
      }
      auto* produced = vtkPolyData::SafeDownCast(producer->GetOutputDataObject(connection->GetIndex()));
      if (!produced)
      {
        throw std::runtime_error(this->Directory + ": time step " + std::to_string(f) + " gave no mesh");
      }
      vtkNew<vtkPolyData> mesh;
      mesh->ShallowCopy(produced);
      vtkNew<vtkDoubleArray> time;
      time->SetName(names::Time);
      time->InsertNextValue(times[f]);
      mesh->GetFieldData()->AddArray(time);
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05zu.%s", f, Extensions[this->Format]);
      const std::string file = frames.GetPath() + "/" + name;
      if (!WriteMesh(mesh, file, this->Format))
      {
        throw std::runtime_error(this->Directory + "/frames/" + name + ": cannot write (disk full?)");
      }
      entries[f] = { times[f], std::string("frames/") + name };
      double progress = static_cast<double>(++done) / static_cast<double>(times.size());
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
    frames.Commit();
    if (this->Format == VTP)
    {
      WriteCollection(this->Directory + "/frames.pvd", entries);
    }
    else
    {
      std::string list = "time\tfile\n";
      for (const CollectionEntry& e : entries)
      {
        list += FormatDouble(e.Time) + "\t" + e.File + "\n";
      }
      WriteFileAtomically(this->Directory + "/frames.tsv", list);
    }
    this->NumberOfFrames = static_cast<int>(entries.size());
  }) != 0;
}

void vtkMeshSequenceWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Directory: " << this->Directory << "\n";
  os << indent << "Force: " << this->Force << "\n";
  os << indent << "StartTimeStep: " << this->StartTimeStep << "\n";
  os << indent << "Format: " << Extensions[this->Format] << "\n";
}
