#include "vtkFlowFieldWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "FlowMapArrays.h"
#include "OpticalFlowEstimation.h"
#include "vtkAlgorithmOutput.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkXMLImageDataWriter.h"

#include <cstdio>
#include <stdexcept>

vtkStandardNewMacro(vtkFlowFieldWriter);

vtkFlowFieldWriter::vtkFlowFieldWriter()
{
  this->SetNumberOfOutputPorts(0);
}

namespace
{
bool EndsWith(const std::string& s, const std::string& end)
{
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}
} // namespace

bool vtkFlowFieldWriter::IsFlowFileName(const std::string& fileName)
{
  return EndsWith(fileName, ".flo") || EndsWith(fileName, ".vti");
}

bool vtkFlowFieldWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    if (!IsFlowFileName(this->FileName))
    {
      throw std::runtime_error("'" + this->FileName + "': give a .flo (Middlebury) or .vti (flow field) file");
    }
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    vtkAlgorithm* producer = connection ? connection->GetProducer() : nullptr;
    if (!producer)
    {
      throw std::runtime_error(this->FileName + ": no flow to write (no input)");
    }
    producer->Update(connection->GetIndex());
    vtkImageData* field = vtkImageData::SafeDownCast(producer->GetOutputDataObject(connection->GetIndex()));
    if (!field || field->GetNumberOfPoints() == 0)
    {
      throw std::runtime_error(this->FileName + ": the flow could not be computed");
    }
    const articulate::FlowField flow = articulate::ReadFlowField(field, "the flow");
    if (EndsWith(this->FileName, ".flo"))
    {
      articulate::WriteFlo(this->FileName, flow);
      return;
    }
    const std::string partial = this->FileName + ".partial";
    vtkNew<vtkXMLImageDataWriter> writer;
    articulate::QuietMessages(writer);
    writer->SetInputData(field);
    writer->SetFileName(partial.c_str());
    if (!writer->Write() || std::rename(partial.c_str(), this->FileName.c_str()) != 0)
    {
      std::remove(partial.c_str());
      throw std::runtime_error(this->FileName + ": could not be written (disk full?)");
    }
  }) != 0;
}

void vtkFlowFieldWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
