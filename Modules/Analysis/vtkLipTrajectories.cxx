#include "vtkLipTrajectories.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "LipTrajectories.h"
#include "MorphableModel.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkLipTrajectories);

vtkLipTrajectories::vtkLipTrajectories()
{
  this->SetNumberOfInputPorts(2);
}

void vtkLipTrajectories::AddLipVertex(vtkIdType vertex)
{
  this->LipVertices.push_back(vertex);
  this->Modified();
}

void vtkLipTrajectories::RemoveAllLipVertices()
{
  this->LipVertices.clear();
  this->Modified();
}

int vtkLipTrajectories::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkLipTrajectories::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* coefficients = vtkTable::GetData(inputVector[0]);
  vtkPolyData* model = vtkPolyData::GetData(inputVector[1]);
  vtkTable* output = vtkTable::GetData(outputVector);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    if (!model)
    {
      throw std::runtime_error("vtkLipTrajectories: no model on input 1");
    }
    const WeightedPCABasis basis = PolyDataToBasis(model);
    std::vector<Eigen::Index> vertices;
    if (this->LipVertices.empty())
    {
      vertices = lips::SelectLipVertices(basis, this->NumberOfVertices);
    }
    else
    {
      vertices.assign(this->LipVertices.begin(), this->LipVertices.end());
    }
    // The rows analysed: every frame, or those of the speech span.
    std::vector<vtkIdType> rows;
    const bool haveKept = coefficients->GetColumnByName(names::Kept) != nullptr;
    const std::vector<long long> kept = haveKept ? tables::IntegerColumn(coefficients, names::Kept) : std::vector<long long>();
    for (vtkIdType r = 0; r < coefficients->GetNumberOfRows(); ++r)
    {
      if (!this->SpeechOnly || !haveKept || kept[static_cast<std::size_t>(r)])
      {
        rows.push_back(r);
      }
    }
    if (rows.size() < 2)
    {
      std::ostringstream message;
      message << "the coefficient table has " << rows.size()
              << (this->SpeechOnly && haveKept ? " frames in the speech span" : " frames")
              << ": at least 2 are needed (are the frames labelled? articulate label)";
      throw std::runtime_error(message.str());
    }
    const Eigen::MatrixXd all = tables::NumberedColumns(coefficients, names::CoefficientPrefix);
    Eigen::MatrixXd selected(static_cast<Eigen::Index>(rows.size()), all.cols());
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      selected.row(static_cast<Eigen::Index>(i)) = all.row(rows[i]);
    }
    if (!selected.allFinite())
    {
      throw std::runtime_error("the coefficient table holds a value that is not a finite number");
    }
    const lips::DenoisedLips denoised =
      lips::Denoise(lips::LipVectors(basis, vertices, selected), this->NumberOfDimensions);

    output->Initialize();
    for (const char* name : { names::Sequence, names::Frame, names::Time, names::Phoneme, names::IsViseme })
    {
      vtkAbstractArray* column = coefficients->GetColumnByName(name);
      if (!column)
      {
        throw std::runtime_error(std::string("the coefficient table has no column ") + name);
      }
      vtkSmartPointer<vtkAbstractArray> copy = vtk::TakeSmartPointer(column->NewInstance());
      copy->SetName(name);
      copy->SetNumberOfComponents(column->GetNumberOfComponents());
      copy->SetNumberOfTuples(static_cast<vtkIdType>(rows.size()));
      for (std::size_t i = 0; i < rows.size(); ++i)
      {
        copy->SetTuple(static_cast<vtkIdType>(i), rows[i], column);
      }
      output->AddColumn(copy);
    }
    tables::SetNumberedColumns(output, names::LipPrefix, denoised.Scores);
    this->UsedVertices.assign(vertices.begin(), vertices.end());
    this->KeptVarianceShare = denoised.KeptShare;
  });
}

void vtkLipTrajectories::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfVertices: " << this->NumberOfVertices << "\n";
  os << indent << "LipVertices: " << this->LipVertices.size() << " given\n";
  os << indent << "NumberOfDimensions: " << this->NumberOfDimensions << "\n";
  os << indent << "SpeechOnly: " << this->SpeechOnly << "\n";
}
