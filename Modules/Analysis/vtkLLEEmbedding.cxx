#include "vtkLLEEmbedding.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "LocallyLinearEmbedding.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkTable.h"

#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkLLEEmbedding);

vtkLLEEmbedding::vtkLLEEmbedding() = default;

int vtkLLEEmbedding::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkLLEEmbedding::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* inputObject = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* outputObject = vtkDataObject::GetData(outputVector);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    // A point set's points (and point arrays) as the rows of a table.
    vtkNew<vtkTable> pointTable;
    auto* pointSet = vtkPointSet::SafeDownCast(inputObject);
    vtkTable* input = vtkTable::SafeDownCast(inputObject);
    if (pointSet)
    {
      vtkNew<vtkDoubleArray> xyz[3];
      const char* axis[3] = { "x", "y", "z" };
      for (int c = 0; c < 3; ++c)
      {
        xyz[c]->SetName(axis[c]);
        xyz[c]->SetNumberOfValues(pointSet->GetNumberOfPoints());
      }
      for (vtkIdType i = 0; i < pointSet->GetNumberOfPoints(); ++i)
      {
        double p[3];
        pointSet->GetPoint(i, p);
        for (int c = 0; c < 3; ++c)
        {
          xyz[c]->SetValue(i, p[c]);
        }
      }
      for (auto& column : xyz)
      {
        pointTable->AddColumn(column);
      }
      input = pointTable;
    }
    if (!input)
    {
      throw std::runtime_error("vtkLLEEmbedding: the input is neither a table nor a point set");
    }
    vtkNew<vtkTable> coordinatesOut;
    vtkTable* output = pointSet ? coordinatesOut.Get() : vtkTable::SafeDownCast(outputObject);
    if (this->AppendInput && !pointSet)
    {
      output->ShallowCopy(input);
    }
    else
    {
      output->Initialize();
    }
    this->Eigenvalues.clear();
    const Eigen::MatrixXd points =
      tables::NumberedColumns(input, pointSet ? std::string() : this->InputColumnPrefix);
    std::vector<Eigen::Index> embeddedRows, placedRows;
    std::vector<long long> embedded(static_cast<std::size_t>(points.rows()), 1);
    if (!this->EmbeddedColumn.empty() && pointSet)
    {
      vtkAbstractArray* mask = pointSet->GetPointData()->GetAbstractArray(this->EmbeddedColumn.c_str());
      if (!mask)
      {
        throw std::runtime_error("the points have no point array " + this->EmbeddedColumn);
      }
      for (vtkIdType r = 0; r < mask->GetNumberOfValues() && r < points.rows(); ++r)
      {
        embedded[static_cast<std::size_t>(r)] = mask->GetVariantValue(r).ToLongLong();
      }
    }
    else if (!this->EmbeddedColumn.empty())
    {
      embedded = tables::IntegerColumn(input, this->EmbeddedColumn);
    }
    for (Eigen::Index r = 0; r < points.rows(); ++r)
    {
      (embedded[static_cast<std::size_t>(r)] ? embeddedRows : placedRows).push_back(r);
    }
    auto rowsOf = [&](const std::vector<Eigen::Index>& rows) {
      Eigen::MatrixXd selected(static_cast<Eigen::Index>(rows.size()), points.cols());
      for (std::size_t i = 0; i < rows.size(); ++i)
      {
        selected.row(static_cast<Eigen::Index>(i)) = points.row(rows[i]);
      }
      return selected;
    };
    lle::Parameters parameters;
    parameters.Neighbors = this->NumberOfNeighbors;
    parameters.Dimensions = this->NumberOfDimensions;
    parameters.Regularization = this->Regularization;
    parameters.DenseLimit = this->DenseLimit;
    parameters.Neighborhood = this->Neighborhood == NEAREST_NEIGHBORHOODS ? lle::NeighborhoodRule::Nearest
      : this->Neighborhood == SYMMETRIC_NEIGHBORHOODS                   ? lle::NeighborhoodRule::Symmetric
                                                                        : lle::NeighborhoodRule::Automatic;
    parameters.Solver = this->EigenSolver == DENSE ? lle::EigenSolver::Dense
      : this->EigenSolver == SHIFT_INVERT          ? lle::EigenSolver::ShiftInvert
                                                   : lle::EigenSolver::Automatic;
    const Eigen::MatrixXd embeddedPoints = rowsOf(embeddedRows);
    const lle::Embedding embedding = lle::Embed(embeddedPoints, parameters, [this](double progress, const char*) {
      this->UpdateProgress(0.9 * progress);
      return !this->GetAbortExecute();
    });
    const Eigen::MatrixXd placed =
      lle::PlaceOutOfSample(embeddedPoints, embedding.Coordinates, rowsOf(placedRows), parameters);
    Eigen::MatrixXd coordinates(points.rows(), parameters.Dimensions);
    for (std::size_t i = 0; i < embeddedRows.size(); ++i)
    {
      coordinates.row(embeddedRows[i]) = embedding.Coordinates.row(static_cast<Eigen::Index>(i));
    }
    for (std::size_t i = 0; i < placedRows.size(); ++i)
    {
      coordinates.row(placedRows[i]) = placed.row(static_cast<Eigen::Index>(i));
    }
    tables::SetNumberedColumns(output, names::EmbeddingPrefix, coordinates, names::EmbeddingDigits);
    if (pointSet)
    {
      // The point set with the coordinates as point arrays.
      outputObject->ShallowCopy(pointSet);
      auto* outputPoints = vtkPointSet::SafeDownCast(outputObject);
      for (vtkIdType c = 0; c < output->GetNumberOfColumns(); ++c)
      {
        outputPoints->GetPointData()->RemoveArray(output->GetColumnName(c));
        outputPoints->GetPointData()->AddArray(output->GetColumn(c));
      }
    }
    this->Eigenvalues.assign(embedding.Eigenvalues.data(), embedding.Eigenvalues.data() + embedding.Eigenvalues.size());
    this->UsedSolver = embedding.Solver;
    this->NeighborGraphComponents = embedding.NeighborGraphComponents;
    this->NumberOfEmbeddedRows = static_cast<vtkIdType>(embeddedRows.size());
    this->NumberOfCoincidentPoints = static_cast<vtkIdType>(embedding.CoincidentPoints);
    this->NumberOfJoiningEdges = embedding.JoiningEdges;
    this->NumberOfClosedNeighborClasses = embedding.ClosedNeighborClasses;
    this->SymmetricNeighborhoods = embedding.SymmetricNeighborhoods;
    this->NeighborGraphNote = lle::DescribeNeighborGraph(embedding);
    if (!this->NeighborGraphNote.empty())
    {
      vtkWarningMacro(<< this->NeighborGraphNote);
    }
    this->UpdateProgress(1.0);
  });
}

void vtkLLEEmbedding::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "NumberOfDimensions: " << this->NumberOfDimensions << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "EigenSolver: " << this->EigenSolver << "\n";
  os << indent << "DenseLimit: " << this->DenseLimit << "\n";
  os << indent << "Neighborhood: " << this->Neighborhood << "\n";
  os << indent << "InputColumnPrefix: " << this->InputColumnPrefix << "\n";
  os << indent << "EmbeddedColumn: " << this->EmbeddedColumn << "\n";
  os << indent << "AppendInput: " << this->AppendInput << "\n";
}
