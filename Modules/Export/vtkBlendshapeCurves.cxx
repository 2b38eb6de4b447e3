#include "vtkBlendshapeCurves.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateTimeSteps.h"
#include "BlendshapeCurves.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <cmath>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkBlendshapeCurves);

vtkBlendshapeCurves::vtkBlendshapeCurves()
{
  this->SetNumberOfInputPorts(1);
}

int vtkBlendshapeCurves::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkBlendshapeCurves::SetLandmarks(
  vtkIdType upperLip, vtkIdType lowerLip, vtkIdType chin, vtkIdType leftCorner, vtkIdType rightCorner)
{
  const vtkIdType given[5] = { upperLip, lowerLip, chin, leftCorner, rightCorner };
  std::copy(given, given + 5, this->Given);
  this->Modified();
}

void vtkBlendshapeCurves::GetLandmarks(vtkIdType landmarks[5]) const
{
  std::copy(this->Used, this->Used + 5, landmarks);
}

int vtkBlendshapeCurves::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every time step is asked for in RequestData.
  inputVector[0]->GetInformationObject(0)->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  return 1;
}

int vtkBlendshapeCurves::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    vtkAlgorithmOutput* connection = this->GetInputConnection(0, 0);
    vtkAlgorithm* producer = connection->GetProducer();
    const std::vector<double> steps = TimeStepsOf(connection);
    if (steps.size() < 3)
    {
      throw std::runtime_error("the input has " + std::to_string(steps.size()) +
        " time steps: the curves need an animation (at least 3)");
    }
    std::vector<double> times = steps;
    if (this->FramesPerSecond > 0.0)
    {
      times.clear();
      for (int i = 0; steps.front() + i / this->FramesPerSecond <= steps.back() + 1e-9; ++i)
      {
        times.push_back(steps.front() + i / this->FramesPerSecond);
      }
    }
    std::vector<Eigen::VectorXd> frames;
    for (std::size_t i = 0; i < times.size(); ++i)
    {
      producer->UpdateTimeStep(times[i]);
      auto* mesh = vtkPolyData::SafeDownCast(producer->GetOutputDataObject(connection->GetIndex()));
      if (!mesh || mesh->GetNumberOfPoints() == 0 ||
        (!frames.empty() && mesh->GetNumberOfPoints() * 3 != frames.front().size()))
      {
        throw std::runtime_error("time step " + std::to_string(i) + " is not a mesh of the same vertices as the first");
      }
      Eigen::VectorXd shape(3 * mesh->GetNumberOfPoints());
      for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
      {
        mesh->GetPoint(v, shape.data() + 3 * v);
      }
      frames.push_back(std::move(shape));
      double progress = 0.9 * static_cast<double>(i + 1) / static_cast<double>(times.size());
      this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
    }
    const blendshapes::Axes axes = this->Axes == Y_UP ? blendshapes::Axes::YUp : blendshapes::Axes::Camera;
    blendshapes::Landmarks landmarks;
    const bool given = std::all_of(this->Given, this->Given + 5, [](vtkIdType v) { return v >= 0; });
    if (given)
    {
      const vtkIdType n = static_cast<vtkIdType>(frames.front().size() / 3);
      for (vtkIdType v : this->Given)
      {
        if (v >= n)
        {
          throw std::runtime_error("landmark vertex " + std::to_string(v) + " is not one of the mesh's " + std::to_string(n));
        }
      }
      landmarks = { this->Given[0], this->Given[1], this->Given[2], this->Given[3], this->Given[4] };
    }
    else
    {
      landmarks = blendshapes::FindLandmarks(frames, axes);
    }
    const vtkIdType used[5] = { landmarks.UpperLip, landmarks.LowerLip, landmarks.Chin, landmarks.LeftCorner,
      landmarks.RightCorner };
    std::copy(used, used + 5, this->Used);
    const Eigen::MatrixXd curves = blendshapes::Curves(frames, landmarks, axes);

    vtkTable* output = vtkTable::GetData(outputVector, 0);
    vtkNew<vtkDoubleArray> time;
    time->SetName(names::Time);
    for (double t : times)
    {
      time->InsertNextValue(t - times.front());
    }
    output->AddColumn(time);
    const auto& curveNames = blendshapes::CurveNames();
    for (std::size_t c = 0; c < curveNames.size(); ++c)
    {
      vtkNew<vtkDoubleArray> column;
      column->SetName(blendshapes::ARKitName(curveNames[c]).c_str());
      column->SetNumberOfValues(curves.rows());
      for (Eigen::Index i = 0; i < curves.rows(); ++i)
      {
        column->SetValue(i, curves(i, static_cast<Eigen::Index>(c)));
      }
      output->AddColumn(column);
    }
  });
}

void vtkBlendshapeCurves::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Axes: " << (this->Axes == Y_UP ? "Y_UP" : "CAMERA") << "\n";
  os << indent << "FramesPerSecond: " << this->FramesPerSecond << "\n";
}
