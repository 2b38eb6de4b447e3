#include "vtkHomogeneousSubsampler.h"

#include "AnalysisTables.h"
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "HomogeneousSubsampling.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>

vtkStandardNewMacro(vtkHomogeneousSubsampler);

vtkHomogeneousSubsampler::vtkHomogeneousSubsampler()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkHomogeneousSubsampler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0]);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  vtkTable* curveOutput = vtkTable::GetData(outputVector, 1);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    if (!std::isfinite(this->Threshold))
    {
      throw std::runtime_error("the subsampling threshold is not a finite number");
    }
    output->ShallowCopy(input);
    const Eigen::MatrixXd points = tables::NumberedColumns(input, this->InputColumnPrefix);
    const std::vector<std::string> labels = this->LabelColumn.empty()
      ? std::vector<std::string>(static_cast<std::size_t>(points.rows()))
      : tables::TextColumn(input, this->LabelColumn);

    const subsampling::ReductionCurve curve = subsampling::MeasureReductionCurve(points, this->CurveSteps, this->CurveEndShare);
    this->UpdateProgress(0.5);
    this->UsedThreshold = this->Threshold >= 0.0 ? this->Threshold : curve.Knee;
    const subsampling::Result result = subsampling::Subsample(points, this->UsedThreshold);
    this->NumberOfRetainedRows = static_cast<vtkIdType>(result.KeptCount);

    vtkNew<vtkIntArray> retained;
    retained->SetName(names::Retained);
    vtkNew<vtkIdTypeArray> representative;
    representative->SetName(names::Representative);
    vtkNew<vtkStringArray> held;
    held->SetName(names::Labels);
    const vtkIdType m = static_cast<vtkIdType>(points.rows());
    retained->SetNumberOfValues(m);
    representative->SetNumberOfValues(m);
    held->SetNumberOfValues(m);
    for (vtkIdType r = 0; r < m; ++r)
    {
      retained->SetValue(r, result.Kept[static_cast<std::size_t>(r)]);
      const Eigen::Index to = result.Representative[static_cast<std::size_t>(r)];
      representative->SetValue(r, static_cast<vtkIdType>(to));
      if (!labels[static_cast<std::size_t>(r)].empty())
      {
        std::string& text = held->GetValue(static_cast<vtkIdType>(to));
        text += (text.empty() ? "" : " ") + labels[static_cast<std::size_t>(r)];
      }
    }
    for (const char* name : { names::Retained, names::Representative, names::Labels })
    {
      output->RemoveColumnByName(name);
    }
    output->AddColumn(retained);
    output->AddColumn(representative);
    output->AddColumn(held);

    vtkNew<vtkDoubleArray> thresholds;
    thresholds->SetName("Threshold");
    vtkNew<vtkIdTypeArray> remaining;
    remaining->SetName("Remaining");
    for (std::size_t i = 0; i < curve.Thresholds.size(); ++i)
    {
      thresholds->InsertNextValue(curve.Thresholds[i]);
      remaining->InsertNextValue(static_cast<vtkIdType>(curve.Remaining[i]));
    }
    curveOutput->Initialize();
    curveOutput->AddColumn(thresholds);
    curveOutput->AddColumn(remaining);
    this->UpdateProgress(1.0);
  });
}

void vtkHomogeneousSubsampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "CurveSteps: " << this->CurveSteps << "\n";
  os << indent << "CurveEndShare: " << this->CurveEndShare << "\n";
  os << indent << "InputColumnPrefix: " << this->InputColumnPrefix << "\n";
  os << indent << "LabelColumn: " << this->LabelColumn << "\n";
}
