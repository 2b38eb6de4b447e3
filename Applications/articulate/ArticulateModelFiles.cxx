#include "ArticulateModelFiles.h"

#include "ModelFolder.h"
#include "vtkAlgorithm.h"
#include "vtkMorphableModelWriter.h"
#include "vtkNew.h"
#include "vtkXMLPolyDataWriter.h"

namespace articulate
{
namespace cli
{
vtkSmartPointer<vtkMorphableModelReader> ReadModel(const std::string& model, const std::string& what)
{
  auto reader = vtkSmartPointer<vtkMorphableModelReader>::New();
  ObserveErrors(reader);
  reader->SetFileName(ModelMeshOf(model).c_str());
  reader->Update();
  if (*reader->GetErrorMessage())
  {
    throw CommandError(what + ": " + reader->GetErrorMessage());
  }
  return reader;
}

vtkSmartPointer<vtkFaceMeshReader> ReadFace(const std::string& file)
{
  auto reader = vtkSmartPointer<vtkFaceMeshReader>::New();
  ObserveErrors(reader);
  reader->SetFileName(file.c_str());
  reader->Update();
  if (*reader->GetErrorMessage())
  {
    throw CommandError(reader->GetErrorMessage());
  }
  if (*reader->GetWarning())
  {
    Say(std::string("[identity] ") + reader->GetWarning());
  }
  return reader;
}

void WritePolyData(vtkPolyData* mesh, const std::string& file)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  ObserveErrors(writer);
  writer->SetInputData(mesh);
  writer->SetFileName(file.c_str());
  writer->SetDataModeToBinary();
  if (!writer->Write())
  {
    throw CommandError(file + ": cannot write the mesh");
  }
}

void WriteModel(vtkAlgorithm* source, const std::string& file, const std::string& region, const std::string& commandLine)
{
  vtkNew<vtkMorphableModelWriter> writer;
  ObserveErrors(writer);
  writer->SetInputConnection(source->GetOutputPort(0));
  writer->SetFileName(file.c_str());
  writer->SetRegionDescription(region.c_str());
  writer->SetCommandLine(commandLine.c_str());
  if (!writer->Write())
  {
    throw CommandError(writer->GetErrorMessage());
  }
}

// The neutral face of a model folder: its coefficient table's silent frames.
std::vector<double> NeutralOf(const std::string& model, int components)
{
  std::string note;
  try
  {
    const std::vector<double> neutral = NeutralCoefficientsOf(model, components, note);
    if (!note.empty())
    {
      Say("[identity] " + note);
    }
    return neutral;
  }
  catch (const std::exception& e)
  {
    throw CommandError(e.what());
  }
}

} // namespace cli
} // namespace articulate
