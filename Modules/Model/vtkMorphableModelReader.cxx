#include "vtkMorphableModelReader.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateCorpusLayout.h"
#include "ArticulateJSON.h"
#include "MorphableModel.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <fstream>
#include <stdexcept>

vtkStandardNewMacro(vtkMorphableModelReader);

vtkMorphableModelReader::vtkMorphableModelReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkMorphableModelReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Components = 0;
  const int ok = articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!std::ifstream(this->FileName) || !reader->CanReadFile(this->FileName.c_str()))
    {
      throw std::runtime_error(this->FileName + ": cannot read the model (missing, or not VTK polygonal data)");
    }
    reader->SetFileName(this->FileName.c_str());
    reader->Update();
    vtkPolyData* model = reader->GetOutput();
    WeightedPCABasis basis;
    try
    {
      basis = PolyDataToBasis(model);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(this->FileName + ": " + e.what());
    }
    const std::string sideFile = layout::ModelSideFile(this->FileName);
    const json::Value side = json::ReadFile(sideFile);
    const json::Object root(side, sideFile, "");
    if (root.String("format") != "articulate-model")
    {
      throw std::runtime_error(sideFile + ": format is not articulate-model");
    }
    if (root.Integer("components", 1) != basis.GetNumberOfComponents() ||
      root.Integer("vertices", 1) != basis.Mean.size() / 3)
    {
      throw std::runtime_error(sideFile + ": says " + std::to_string(root.Integer("components", 1)) + " components of " +
        std::to_string(root.Integer("vertices", 1)) + " vertices, " + this->FileName + " holds " +
        std::to_string(basis.GetNumberOfComponents()) + " of " + std::to_string(basis.Mean.size() / 3));
    }
    this->RegionDescription = root.String("region", "");
    this->Corpus = root.Has("provenance") ? root.Child("provenance").String("corpus", "") : "";
    this->Components = static_cast<int>(basis.GetNumberOfComponents());
    output->ShallowCopy(model);
  });
  if (!ok)
  {
    output->Initialize();
  }
  return ok;
}

void vtkMorphableModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
