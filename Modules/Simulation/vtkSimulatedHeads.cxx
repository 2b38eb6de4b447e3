#include "vtkSimulatedHeads.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkParametricHeadSource.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdio>
#include <stdexcept>

vtkStandardNewMacro(vtkSimulatedHeads);

namespace
{
std::string FieldString(vtkPolyData* mesh, const char* name)
{
  auto* value = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray(name));
  if (!value || value->GetNumberOfValues() < 1)
  {
    throw std::runtime_error(std::string("vtkSimulatedHeads: the head has no ") + name);
  }
  return value->GetValue(0);
}
}

bool vtkSimulatedHeads::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->OutputDirectory.empty())
    {
      throw std::runtime_error("vtkSimulatedHeads: no OutputDirectory");
    }
    TemporaryFolder output(this->OutputDirectory, "vtkSimulatedHeads", this->Force);
    for (int i = 0; i < this->NumberOfHeads; ++i)
    {
      char name[32];
      std::snprintf(name, sizeof(name), "/head-%03d", i + 1);
      vtkNew<vtkParametricHeadSource> head;
      head->SetFaceShape(std::to_string(this->Seed + static_cast<unsigned>(i)).c_str());
      head->Update();
      if (head->GetOutput()->GetNumberOfPoints() == 0)
      {
        throw std::runtime_error("vtkSimulatedHeads: head " + std::to_string(i + 1) + " could not be made");
      }
      vtkNew<vtkXMLPolyDataWriter> writer;
      QuietMessages(writer);
      writer->SetInputData(head->GetOutput());
      writer->SetFileName((output.GetPath() + name + ".vtp").c_str());
      writer->SetDataModeToBinary();
      if (!writer->Write())
      {
        throw std::runtime_error(this->OutputDirectory + name + ".vtp: cannot write (disk full?)");
      }
      WriteFileAtomically(output.GetPath() + name + ".face-shape.json", FieldString(head->GetOutput(), articulate::names::FaceShape));
      if (i == 0)
      {
        WriteFileAtomically(output.GetPath() + "/landmarks.json", FieldString(head->GetOutput(), articulate::names::LandmarkMap));
      }
      double progress = (i + 1.0) / this->NumberOfHeads;
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
    output.Commit();
  }) != 0;
}

void vtkSimulatedHeads::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputDirectory: " << this->OutputDirectory << "\n";
  os << indent << "NumberOfHeads: " << this->NumberOfHeads << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Force: " << this->Force << "\n";
}
