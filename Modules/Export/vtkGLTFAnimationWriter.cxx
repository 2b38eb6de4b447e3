#include "vtkGLTFAnimationWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateArrayNames.h"
#include "ArticulateAtomicFile.h"
#include "CoefficientTrajectory.h"
#include "ArticulateEyeSchedule.h"
#include "ExpressionVector.h"
#include "EyelidMotion.h"
#include "GLTFMorphAnimation.h"
#include "MeshNormals.h"
#include "MorphableModel.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

vtkStandardNewMacro(vtkGLTFAnimationWriter);

namespace
{
// A blink's lid as this many morph targets, in-betweens at even closures.
constexpr int EyelidInBetweens = 4;

/// The model's polygons as triangles (fans), wound so that the mean face's
/// normals point towards the camera (at the origin of the camera frame).
std::vector<std::uint32_t> FaceTriangles(vtkPolyData* model, const std::vector<float>& positions)
{
  std::vector<std::uint32_t> triangles;
  vtkCellArray* polys = model->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    for (vtkIdType i = 1; i + 1 < count; ++i)
    {
      triangles.push_back(static_cast<std::uint32_t>(ids[0]));
      triangles.push_back(static_cast<std::uint32_t>(ids[i]));
      triangles.push_back(static_cast<std::uint32_t>(ids[i + 1]));
    }
  }
  if (triangles.empty())
  {
    throw std::runtime_error("the model has no polygons (not a morphable model?)");
  }
  if (articulate::FacingAwayFromOrigin(positions, triangles))
  {
    for (std::size_t t = 0; t < triangles.size(); t += 3)
    {
      std::swap(triangles[t + 1], triangles[t + 2]);
    }
  }
  return triangles;
}

/// A texture's grey levels (0-255, or 0-1 where it never exceeds 1) as a vector, and their scale to 0-1.
Eigen::VectorXd GreyLevels(vtkDataArray* texture, double& scale)
{
  Eigen::VectorXd grey(texture ? texture->GetNumberOfTuples() : 0);
  for (Eigen::Index v = 0; v < grey.size(); ++v)
  {
    grey(v) = texture->GetComponent(v, 0);
  }
  scale = texture && texture->GetRange(0)[1] > 1.0 ? 1.0 / 255.0 : 1.0;
  return grey;
}

/// sRGB grey levels (times `scale`: 0-1) to glTF's linear colours.
std::vector<float> LinearColors(const Eigen::VectorXd& grey, double scale)
{
  std::vector<float> colors;
  for (Eigen::Index v = 0; v < grey.size(); ++v)
  {
    const double c = std::clamp(grey(v) * scale, 0.0, 1.0);
    // The sRGB transfer function (IEC 61966-2-1).
    const double linear = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    colors.insert(colors.end(), 3, static_cast<float>(linear));
  }
  return colors;
}

/// A morph target's normals: the change it makes to the mean face's.
std::vector<float> NormalChange(const std::vector<float>& moved, const articulate::gltf::MorphAnimation& animation)
{
  std::vector<float> normals = articulate::VertexNormals(moved, animation.Triangles);
  for (std::size_t i = 0; i < normals.size(); ++i)
  {
    normals[i] -= animation.Normals[i];
  }
  return normals;
}

/// Appends `columns` weights to every keyframe's row of `columnsBefore`.
void AppendWeights(articulate::gltf::MorphAnimation& animation, std::size_t columnsBefore, std::size_t columns,
  const std::function<float(std::size_t keyframe, std::size_t column)>& weight)
{
  std::vector<float> weights;
  for (std::size_t i = 0; i < animation.Times.size(); ++i)
  {
    weights.insert(weights.end(), animation.Weights.begin() + i * columnsBefore,
      animation.Weights.begin() + (i + 1) * columnsBefore);
    for (std::size_t j = 0; j < columns; ++j)
    {
      weights.push_back(weight(i, j));
    }
  }
  animation.Weights = std::move(weights);
}

/// The node's transform: camera frame (x right, y down, z away) in `unit`
/// to glTF's (y up, z towards the viewer) in metres, `centre` at the origin.
std::vector<double> CameraToGLTF(const std::vector<float>& positions, double unit)
{
  double centre[3] = { 0.0, 0.0, 0.0 };
  const std::size_t n = positions.size() / 3;
  for (std::size_t v = 0; v < n; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      centre[c] += positions[3 * v + c] / static_cast<double>(n);
    }
  }
  // A half turn about x: (x, y, z) -> (x, -y, -z), a proper rotation.
  return { unit, 0, 0, 0, 0, -unit, 0, 0, 0, 0, -unit, 0, -unit * centre[0], unit * centre[1], unit * centre[2], 1 };
}
} // namespace

vtkGLTFAnimationWriter::vtkGLTFAnimationWriter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(0);
}

int vtkGLTFAnimationWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkTable");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

bool vtkGLTFAnimationWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    vtkAlgorithmOutput* modelConnection = this->GetInputConnection(0, 0);
    if (!modelConnection || this->FileName.empty())
    {
      throw std::runtime_error("vtkGLTFAnimationWriter: no model (input 0) or no FileName");
    }
    if (!articulate::HasExtension(this->FileName, ".glb"))
    {
      throw std::runtime_error(this->FileName + ": a binary glTF file ends in .glb");
    }
    modelConnection->GetProducer()->Update(modelConnection->GetIndex());
    auto* model = vtkPolyData::SafeDownCast(
      modelConnection->GetProducer()->GetOutputDataObject(modelConnection->GetIndex()));
    if (!model)
    {
      throw std::runtime_error(this->FileName + ": input 0 is not a model polydata");
    }
    const WeightedPCABasis basis = PolyDataToBasis(model);
    Eigen::Index count = basis.GetNumberOfComponents();
    if (this->NumberOfComponents > 0)
    {
      count = std::min<Eigen::Index>(count, this->NumberOfComponents);
    }

    gltf::MorphAnimation animation;
    animation.Generator = std::string("Articulate ") + ARTICULATE_VERSION;
    animation.Positions.assign(basis.Mean.data(), basis.Mean.data() + basis.Mean.size());
    animation.Triangles = FaceTriangles(model, animation.Positions);
    animation.Normals = VertexNormals(animation.Positions, animation.Triangles);
    double greyScale = 1.0;
    const Eigen::VectorXd meanTexture = GreyLevels(model->GetPointData()->GetArray(names::MeanTexture), greyScale);
    animation.Colors = LinearColors(meanTexture, greyScale);
    animation.Matrix = CameraToGLTF(animation.Positions, this->UnitScale);

    // Target k is one standard deviation of component k: weights a_k / sigma_k.
    std::vector<double> sigma(static_cast<std::size_t>(count));
    for (Eigen::Index k = 0; k < count; ++k)
    {
      sigma[k] = std::sqrt(std::max(basis.Variances(k), 0.0));
      if (!(sigma[k] > 0.0))
      {
        throw std::runtime_error("component " + std::to_string(k + 1) + " of the model has no variance");
      }
      gltf::MorphTarget target;
      target.Name = ComponentArrayName(static_cast<int>(k));
      const Eigen::VectorXd displacement = sigma[k] * basis.Components.col(k);
      target.Positions.assign(displacement.data(), displacement.data() + displacement.size());
      const Eigen::VectorXd shape = basis.Mean + displacement;
      target.Normals = NormalChange(std::vector<float>(shape.data(), shape.data() + shape.size()), animation);
      animation.Targets.push_back(std::move(target));
    }

    double duration = this->Duration;
    double timeOrigin = 0.0;
    if (this->GetNumberOfInputConnections(1) > 0)
    {
      vtkAlgorithmOutput* tableConnection = this->GetInputConnection(1, 0);
      tableConnection->GetProducer()->Update(tableConnection->GetIndex());
      auto* table =
        vtkTable::SafeDownCast(tableConnection->GetProducer()->GetOutputDataObject(tableConnection->GetIndex()));
      const CoefficientTrajectory trajectory = TrajectoryOf(table, this->SequenceId, count);
      // Players start at 0: so does the animation (a recorded sequence's first row may be later).
      timeOrigin = trajectory.Times.front();
      for (std::size_t i = 0; i < trajectory.Times.size(); ++i)
      {
        animation.Times.push_back(static_cast<float>(trajectory.Times[i] - timeOrigin));
        for (Eigen::Index k = 0; k < count; ++k)
        {
          const double a =
            k < trajectory.Coefficients.cols() ? trajectory.Coefficients(static_cast<Eigen::Index>(i), k) : 0.0;
          animation.Weights.push_back(static_cast<float>(a / sigma[k]));
        }
      }
      const double last = trajectory.Times.back() - timeOrigin;
      if (duration > last && static_cast<float>(duration) > animation.Times.back())
      {
        // Hold the last face to the end (of the audio).
        animation.Times.push_back(static_cast<float>(duration));
        animation.Weights.insert(animation.Weights.end(), animation.Weights.end() - count, animation.Weights.end());
      }
      duration = std::max(duration, last);
    }

    // The keyed expressions: one target each after the components, its
    // weight at every keyframe of the trajectory (its clock: timeOrigin on).
    nlohmann::json expressionNames = nlohmann::json::array();
    const std::size_t components = animation.Targets.size();
    for (const auto& expression : this->Expressions)
    {
      vtkDataArray* field = ExpressionField(model, expression.first);
      gltf::MorphTarget target;
      target.Name = ExpressionArrayName(expression.first);
      std::vector<float> moved = animation.Positions;
      for (vtkIdType v = 0; v < field->GetNumberOfTuples(); ++v)
      {
        for (int c = 0; c < 3; ++c)
        {
          target.Positions.push_back(static_cast<float>(field->GetComponent(v, c)));
          moved[3 * v + c] += target.Positions.back();
        }
      }
      target.Normals = NormalChange(moved, animation);
      animation.Targets.push_back(std::move(target));
      expressionNames.push_back(expression.first);
    }
    if (!this->Expressions.empty())
    {
      if (animation.Times.empty())
      {
        throw std::runtime_error(this->FileName + ": expression keyframes need a trajectory (input 1) to play on");
      }
      std::vector<const std::vector<std::pair<double, double>>*> curves;
      for (const auto& expression : this->Expressions)
      {
        curves.push_back(&expression.second);
      }
      AppendWeights(animation, components, curves.size(), [&](std::size_t i, std::size_t j) {
        return static_cast<float>(KeyframeWeight(*curves[j], animation.Times[i] + timeOrigin));
      });
    }

    // The blinks (thesis 12.2): the model's eyelid motion at EyelidInBetweens
    // closures, each target the change from the closure before (positions
    // and colours), weighted by where the blink's closure lies between them:
    // exact at those closures, linear between.
    if (!this->Blinks.empty())
    {
      const EyelidMotion motion = EyelidMotionOf(model);
      if (motion.IsEmpty())
      {
        throw std::runtime_error("the model has no eyelid motion to blink with (its corpus recorded no blink)");
      }
      if (animation.Times.empty())
      {
        throw std::runtime_error(this->FileName + ": blinks need a trajectory (input 1) to play on");
      }
      const EyeAnimator eyes(motion, basis.Mean);
      Eigen::VectorXd before = Eigen::VectorXd::Zero(basis.Mean.size());
      std::vector<float> beforeColors = animation.Colors;
      std::vector<float> beforeNormals(animation.Normals.size(), 0.0f); // the change at the closure before
      for (int j = 1; j <= EyelidInBetweens; ++j)
      {
        Eigen::VectorXd lid = Eigen::VectorXd::Zero(basis.Mean.size()), texture = meanTexture;
        eyes.Apply({ static_cast<double>(j) / EyelidInBetweens, 0.0, 0.0 }, lid, texture);
        gltf::MorphTarget target;
        target.Name = "Eyelid_" + std::to_string(j);
        const Eigen::VectorXd change = lid - before;
        target.Positions.assign(change.data(), change.data() + change.size());
        const Eigen::VectorXd shape = basis.Mean + lid;
        const std::vector<float> normals = NormalChange(std::vector<float>(shape.data(), shape.data() + shape.size()), animation);
        const std::vector<float> colors = LinearColors(texture, greyScale);
        target.Normals.resize(normals.size());
        for (std::size_t i = 0; i < normals.size(); ++i)
        {
          target.Normals[i] = normals[i] - beforeNormals[i];
        }
        if (!colors.empty())
        {
          target.Colors.resize(colors.size());
          for (std::size_t i = 0; i < colors.size(); ++i)
          {
            target.Colors[i] = colors[i] - beforeColors[i];
          }
        }
        animation.Targets.push_back(std::move(target));
        before = lid;
        beforeColors = colors;
        beforeNormals = normals;
      }
      const std::size_t columns = animation.Targets.size() - EyelidInBetweens;
      AppendWeights(animation, columns, EyelidInBetweens, [&](std::size_t i, std::size_t j) {
        const double closure = EyelidClosureAt(animation.Times[i] + timeOrigin, this->Blinks);
        return static_cast<float>(std::clamp(closure * EyelidInBetweens - static_cast<double>(j), 0.0, 1.0));
      });
    }

    nlohmann::json extras;
    extras["articulate"] = { { "units", "mm" }, { "frame", "camera" }, { "coefficientScale", sigma },
      { "duration", duration }, { "timeOrigin", timeOrigin } };
    if (!this->SequenceId.empty())
    {
      extras["articulate"]["sequence"] = this->SequenceId;
    }
    if (!expressionNames.empty())
    {
      extras["articulate"]["expressions"] = expressionNames;
    }
    if (!this->Blinks.empty())
    {
      extras["articulate"]["eyelids"] = EyelidInBetweens;
      extras["articulate"]["blinks"] = this->Blinks;
    }
    animation.ExtrasJSON = extras.dump();
    WriteFileAtomically(this->FileName, gltf::Encode(animation));
    this->NumberOfTargets = static_cast<int>(animation.Targets.size());
    this->NumberOfKeyframes = static_cast<int>(animation.Times.size());
  }) != 0;
}

void vtkGLTFAnimationWriter::AddExpressionKeyframe(const char* expression, double time, double weight)
{
  this->Expressions[expression ? expression : ""].emplace_back(time, weight);
  this->Modified();
}

void vtkGLTFAnimationWriter::RemoveAllExpressionKeyframes()
{
  this->Expressions.clear();
  this->Modified();
}

void vtkGLTFAnimationWriter::AddBlink(double start)
{
  this->Blinks.push_back(start);
  this->Modified();
}

void vtkGLTFAnimationWriter::RemoveAllBlinks()
{
  this->Blinks.clear();
  this->Modified();
}

void vtkGLTFAnimationWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "SequenceId: " << this->SequenceId << "\n";
  os << indent << "Duration: " << this->Duration << "\n";
  os << indent << "UnitScale: " << this->UnitScale << "\n";
}
