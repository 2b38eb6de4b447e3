#include "vtkModelProjection.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "MorphableModel.h"
#include "PipelineShapeSource.h"
#include "vtkAbstractArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkModelProjection);

vtkModelProjection::vtkModelProjection()
{
  this->SetNumberOfInputPorts(3);
}

int vtkModelProjection::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), port != 0);
  return 1;
}

int vtkModelProjection::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int i = 0; i < inputVector[1]->GetNumberOfInformationObjects(); ++i)
  {
    inputVector[1]->GetInformationObject(i)->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

int vtkModelProjection::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  this->MeanResidual = 0.0;
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    const WeightedPCABasis basis = PolyDataToBasis(vtkPolyData::GetData(inputVector[0], 0));
    const int sequences = this->GetNumberOfInputConnections(1);
    const int labelled = this->GetNumberOfInputConnections(2);
    if (labelled != 0 && labelled != sequences)
    {
      throw std::runtime_error(std::to_string(labelled) + " label tables for " + std::to_string(sequences) +
        " sequences: give one per sequence, in the same order, or none");
    }
    const Eigen::Index coefficients = this->NumberOfCoefficients > 0
      ? std::min<Eigen::Index>(this->NumberOfCoefficients, basis.GetNumberOfComponents())
      : basis.GetNumberOfComponents();
    vtkNew<vtkStringArray> sequence, phoneme;
    vtkNew<vtkIntArray> frame, isViseme, kept;
    vtkNew<vtkDoubleArray> time, residual;
    sequence->SetName(names::Sequence);
    frame->SetName(names::Frame);
    time->SetName(names::Time);
    phoneme->SetName(names::Phoneme);
    isViseme->SetName(names::IsViseme);
    kept->SetName("Kept");
    residual->SetName("Residual");
    std::vector<vtkSmartPointer<vtkDoubleArray>> a(static_cast<std::size_t>(coefficients));
    for (Eigen::Index k = 0; k < coefficients; ++k)
    {
      a[static_cast<std::size_t>(k)] = vtkSmartPointer<vtkDoubleArray>::New();
      a[static_cast<std::size_t>(k)]->SetName((names::CoefficientPrefix + std::to_string(k + 1)).c_str());
    }
    double squares = 0.0;
    long rows = 0;
    const Eigen::Index regionVertices = basis.RegionCoordinates.size() / 3;
    for (int s = 0; s < sequences; ++s)
    {
      PipelineShapeSource source;
      source.AddConnection(this->GetInputConnection(1, s), 1);
      if (source.GetDimension() != basis.Mean.size())
      {
        throw std::runtime_error("the sequence of input " + std::to_string(s) + " has " +
          std::to_string(source.GetDimension() / 3) + " vertices, the model " + std::to_string(basis.Mean.size() / 3) +
          ": registered on another reference grid?");
      }
      vtkTable* labels = labelled ? vtkTable::GetData(inputVector[2], s) : nullptr;
      vtkStringArray* labelPhoneme =
        labels ? vtkStringArray::SafeDownCast(labels->GetColumnByName(names::Phoneme)) : nullptr;
      vtkDataArray* labelViseme = labels ? vtkArrayDownCast<vtkDataArray>(labels->GetColumnByName(names::IsViseme)) : nullptr;
      vtkDataArray* labelKept = labels ? vtkArrayDownCast<vtkDataArray>(labels->GetColumnByName("Kept")) : nullptr;
      if (labels && (!labelPhoneme || !labelViseme || !labelKept))
      {
        throw std::runtime_error("the labels of input " + std::to_string(s) + " lack Phoneme, IsViseme or Kept");
      }
      Eigen::VectorXd shape(source.GetDimension());
      for (Eigen::Index j = 0; j < source.GetNumberOfVectors(); ++j)
      {
        source.Read(j, shape);
        if (!shape.allFinite())
        {
          throw std::runtime_error("sequence " + source.GetFrames()[static_cast<std::size_t>(j)].Sequence + " frame " +
            std::to_string(source.GetFrames()[static_cast<std::size_t>(j)].Frame) + " has NaN or infinite coordinates");
        }
        const TrainingFrame& where = source.GetFrames()[static_cast<std::size_t>(j)];
        const Eigen::VectorXd coefficient = basis.Project(shape);
        const Eigen::VectorXd difference = basis.Reconstruct(coefficient.head(coefficients)) - shape;
        double error = 0.0;
        for (Eigen::Index i = 0; i < basis.RegionCoordinates.size(); ++i)
        {
          error += difference(basis.RegionCoordinates(i)) * difference(basis.RegionCoordinates(i));
        }
        squares += error / std::max<Eigen::Index>(1, regionVertices);
        ++rows;
        if (labels && where.Frame >= labels->GetNumberOfRows())
        {
          throw std::runtime_error("the labels of sequence " + where.Sequence + " have " +
            std::to_string(labels->GetNumberOfRows()) + " frames, the registered sequence has frame " +
            std::to_string(where.Frame) + ": labels of another recording?");
        }
        sequence->InsertNextValue(where.Sequence);
        frame->InsertNextValue(where.Frame);
        time->InsertNextValue(source.GetTime(j));
        phoneme->InsertNextValue(labels ? labelPhoneme->GetValue(where.Frame) : std::string());
        isViseme->InsertNextValue(labels ? static_cast<int>(labelViseme->GetTuple1(where.Frame)) : 0);
        kept->InsertNextValue(labels ? static_cast<int>(labelKept->GetTuple1(where.Frame)) : 0);
        residual->InsertNextValue(std::sqrt(error / std::max<Eigen::Index>(1, regionVertices)));
        for (Eigen::Index k = 0; k < coefficients; ++k)
        {
          a[static_cast<std::size_t>(k)]->InsertNextValue(coefficient(k));
        }
      }
      this->UpdateProgress((s + 1.0) / sequences);
    }
    output->Initialize();
    for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{ sequence, frame, time, phoneme, isViseme, kept, residual })
    {
      output->AddColumn(column);
    }
    for (auto& column : a)
    {
      output->AddColumn(column);
    }
    this->MeanResidual = rows ? std::sqrt(squares / rows) : 0.0;
  });
}

void vtkModelProjection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfCoefficients: " << this->NumberOfCoefficients << "\n";
}
