#include "vtkLLEEmbedding.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "LocallyLinearEmbedding.h"
#include "vtkArticulateArrayNames.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkLLEEmbedding);

vtkLLEEmbedding::vtkLLEEmbedding() = default;

int vtkLLEEmbedding::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0]);
  vtkTable* output = vtkTable::GetData(outputVector);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    if (this->AppendInput)
    {
      output->ShallowCopy(input);
    }
    else
    {
      output->Initialize();
    }
    this->Eigenvalues.clear();
    const Eigen::MatrixXd points = tables::NumberedColumns(input, this->InputColumnPrefix);
    std::vector<Eigen::Index> embeddedRows, placedRows;
    const std::vector<long long> embedded = this->EmbeddedColumn.empty()
      ? std::vector<long long>(static_cast<std::size_t>(points.rows()), 1)
      : tables::IntegerColumn(input, this->EmbeddedColumn);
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
    tables::SetNumberedColumns(output, names::EmbeddingPrefix, coordinates);
    this->Eigenvalues.assign(embedding.Eigenvalues.data(), embedding.Eigenvalues.data() + embedding.Eigenvalues.size());
    this->UsedSolver = embedding.Solver;
    this->NeighborGraphComponents = embedding.NeighborGraphComponents;
    this->NumberOfEmbeddedRows = static_cast<vtkIdType>(embeddedRows.size());
    this->NumberOfCoincidentPoints = static_cast<vtkIdType>(embedding.CoincidentPoints);
    if (embedding.NeighborGraphComponents > 1)
    {
      vtkWarningMacro(<< "the neighbour graph has " << embedding.NeighborGraphComponents
                      << " separate parts: the embedding separates them instead of unfolding them (more neighbours join them)");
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
  os << indent << "InputColumnPrefix: " << this->InputColumnPrefix << "\n";
  os << indent << "EmbeddedColumn: " << this->EmbeddedColumn << "\n";
  os << indent << "AppendInput: " << this->AppendInput << "\n";
}
