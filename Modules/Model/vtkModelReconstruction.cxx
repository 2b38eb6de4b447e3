#include "vtkModelReconstruction.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "CoefficientTrajectory.h"
#include "ExpressionVector.h"
#include "EyelidMotion.h"
#include "MorphableModel.h"
#include "vtkAbstractArray.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkModelReconstruction);

vtkModelReconstruction::vtkModelReconstruction()
{
  this->SetNumberOfInputPorts(2);
}

int vtkModelReconstruction::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkModelReconstruction::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The table's times are data, not information: the table is brought up to
  // date here (it is small) so that the output can publish them.
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    if (this->GetNumberOfInputConnections(1) == 0)
    {
      throw std::runtime_error("no coefficient table (input 1) to reconstruct");
    }
    vtkAlgorithm* producer = this->GetInputConnection(1, 0)->GetProducer();
    producer->Update(this->GetInputConnection(1, 0)->GetIndex());
    vtkTable* table = vtkTable::SafeDownCast(inputVector[1]->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT()));
    const articulate::CoefficientTrajectory trajectory = articulate::TrajectoryOf(table, this->SequenceId, 1);
    this->Rows = trajectory.Rows;
    this->Times = trajectory.Times;
    vtkInformation* info = outputVector->GetInformationObject(0);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), this->Times.data(), static_cast<int>(this->Times.size()));
    const double range[2] = { this->Times.front(), this->Times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  });
}

int vtkModelReconstruction::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int port = 0; port < 2; ++port)
  {
    inputVector[port]->GetInformationObject(0)->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

int vtkModelReconstruction::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(info);
  return articulate::RunReportingErrors(this, this->ErrorMessage, [&] {
    using namespace articulate;
    vtkPolyData* model = vtkPolyData::GetData(inputVector[0], 0);
    vtkTable* table = vtkTable::GetData(inputVector[1], 0);
    const WeightedPCABasis basis = PolyDataToBasis(model);
    if (this->Rows.empty())
    {
      throw std::runtime_error("no coefficient row to reconstruct");
    }
    std::size_t index = 0;
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      const auto after = std::upper_bound(this->Times.begin(), this->Times.end(), t + 1e-9);
      index = after == this->Times.begin() ? 0 : static_cast<std::size_t>(after - this->Times.begin() - 1);
    }
    Eigen::VectorXd a(basis.GetNumberOfComponents());
    Eigen::Index k = 0;
    for (; k < a.size(); ++k)
    {
      vtkAbstractArray* column = table->GetColumnByName((names::CoefficientPrefix + std::to_string(k + 1)).c_str());
      if (!column)
      {
        break;
      }
      a(k) = column->GetVariantValue(this->Rows[index]).ToDouble();
    }
    if (k == 0)
    {
      throw std::runtime_error("the coefficient table has no coefficient columns (a1, a2, ...)");
    }
    Eigen::VectorXd shape = basis.Reconstruct(a.head(k));
    for (const auto& expression : this->Expressions)
    {
      vtkDataArray* field = ExpressionField(model, expression.first);
      const double w = KeyframeWeight(expression.second, this->Times[index]);
      for (vtkIdType v = 0; v < model->GetNumberOfPoints(); ++v)
      {
        for (int c = 0; c < 3; ++c)
        {
          shape(3 * v + c) += w * field->GetComponent(v, c);
        }
      }
    }
    const bool eyes = !this->Blinks.empty() || !this->Gaze.empty();
    if (eyes && (!this->Eyes || this->EyesTime < model->GetMTime()))
    {
      const EyelidMotion motion = EyelidMotionOf(model);
      if (motion.IsEmpty())
      {
        throw std::runtime_error("the model has no eyelid motion to blink or move the eyes with (its corpus "
                                 "recorded no blink: no frame flagged for closed eyes)");
      }
      this->Eyes = std::make_shared<const EyeAnimator>(motion, ShapeVectorOf(model));
      this->EyesTime = model->GetMTime();
    }
    Eigen::VectorXd texture;
    vtkDataArray* meanTexture = model->GetPointData()->GetArray(names::MeanTexture);
    if (eyes && meanTexture)
    {
      texture.resize(model->GetNumberOfPoints());
      for (vtkIdType v = 0; v < model->GetNumberOfPoints(); ++v)
      {
        texture(v) = meanTexture->GetTuple1(v);
      }
      const GazeKeyframe gaze = GazeAt(this->Gaze, this->Times[index]);
      this->Eyes->Apply({ EyelidClosureAt(this->Times[index], this->Blinks), gaze.X, gaze.Y }, shape, texture);
    }
    ShapeToPolyData(model, shape, output);
    if (texture.size() > 0)
    {
      vtkDataArray* faceTexture = output->GetPointData()->GetArray(names::Texture);
      for (vtkIdType v = 0; v < texture.size(); ++v)
      {
        faceTexture->SetTuple1(v, texture(v));
      }
    }
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->Times[index]);
  });
}

void vtkModelReconstruction::AddExpressionKeyframe(const char* expression, double time, double weight)
{
  this->Expressions[expression ? expression : ""].emplace_back(time, weight);
  this->Modified();
}

void vtkModelReconstruction::RemoveAllExpressionKeyframes()
{
  this->Expressions.clear();
  this->Modified();
}

void vtkModelReconstruction::AddBlink(double start)
{
  this->Blinks.push_back(start);
  this->Modified();
}

void vtkModelReconstruction::RemoveAllBlinks()
{
  this->Blinks.clear();
  this->Modified();
}

void vtkModelReconstruction::AddGazeKeyframe(double time, double x, double y)
{
  articulate::GazeKeyframe key;
  key.Time = time;
  key.X = x;
  key.Y = y;
  // Kept in time order (GazeAt's precondition); equal times keep their order.
  this->Gaze.insert(std::upper_bound(this->Gaze.begin(), this->Gaze.end(), time,
                      [](double t, const articulate::GazeKeyframe& k) { return t < k.Time; }),
    key);
  this->Modified();
}

void vtkModelReconstruction::RemoveAllGazeKeyframes()
{
  this->Gaze.clear();
  this->Modified();
}

void vtkModelReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SequenceId: " << this->SequenceId << "\n";
  os << indent << "Blinks: " << this->Blinks.size() << ", gaze keyframes: " << this->Gaze.size() << "\n";
}
