#include "vtkExpressionVectors.h"

#include "ArticulateAlgorithmErrors.h"
#include "ExpressionVector.h"
#include "PipelineShapeSource.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <stdexcept>

vtkStandardNewMacro(vtkExpressionVectors);

vtkExpressionVectors::vtkExpressionVectors()
{
  this->SetNumberOfInputPorts(2);
}

void vtkExpressionVectors::AddExpression(vtkAlgorithmOutput* sequence, const char* name)
{
  this->AddInputConnection(1, sequence);
  this->Names.emplace_back(name ? name : "");
  this->Modified();
}

void vtkExpressionVectors::RemoveAllExpressions()
{
  this->SetInputConnection(1, nullptr);
  this->Names.clear();
  this->Modified();
}

int vtkExpressionVectors::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkExpressionVectors::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int i = 0; i < inputVector[1]->GetNumberOfInformationObjects(); ++i)
  {
    inputVector[1]->GetInformationObject(i)->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

int vtkExpressionVectors::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    vtkPolyData* model = vtkPolyData::GetData(inputVector[0], 0);
    const int count = this->GetNumberOfInputConnections(1);
    if (static_cast<int>(this->Names.size()) != count)
    {
      throw std::runtime_error("each expression sequence needs its name (AddExpression)");
    }
    output->ShallowCopy(model);
    vtkNew<vtkStringArray> names;
    names->SetName("ExpressionNames");
    vtkNew<vtkIntArray> peaks;
    peaks->SetName("ExpressionPeakFrames");
    vtkNew<vtkDoubleArray> rms;
    rms->SetName("ExpressionRMS");
    for (int i = 0; i < count; ++i)
    {
      articulate::PipelineShapeSource source;
      source.AddConnection(this->GetInputConnection(1, i), 1);
      if (source.GetDimension() != 3 * model->GetNumberOfPoints())
      {
        throw std::runtime_error("the expression " + this->Names[static_cast<std::size_t>(i)] + " has " +
          std::to_string(source.GetDimension() / 3) + " vertices, the model " + std::to_string(model->GetNumberOfPoints()) +
          ": registered on another reference grid?");
      }
      const articulate::ExpressionVector e = articulate::FindExpressionVector(source);
      vtkNew<vtkDoubleArray> field;
      field->SetName(articulate::ExpressionArrayName(this->Names[static_cast<std::size_t>(i)]).c_str());
      field->SetNumberOfComponents(3);
      field->SetNumberOfTuples(model->GetNumberOfPoints());
      for (vtkIdType v = 0; v < model->GetNumberOfPoints(); ++v)
      {
        field->SetTypedTuple(v, e.Displacement.data() + 3 * v);
      }
      output->GetPointData()->AddArray(field);
      // Every vector was read by FindExpressionVector: the peak's frame is known.
      names->InsertNextValue(this->Names[static_cast<std::size_t>(i)]);
      peaks->InsertNextValue(source.GetFrames()[static_cast<std::size_t>(e.PeakVector)].Frame);
      rms->InsertNextValue(e.RMS);
      this->UpdateProgress((i + 1.0) / count);
    }
    output->GetFieldData()->AddArray(names);
    output->GetFieldData()->AddArray(peaks);
    output->GetFieldData()->AddArray(rms);
  });
}

void vtkExpressionVectors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const auto& name : this->Names)
  {
    os << indent << "Expression: " << name << "\n";
  }
}
