#include "ExpressionVector.h"

#include <Eigen/Eigenvalues>

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace articulate
{
namespace
{
constexpr double HeldShare = 0.9; // of the farthest projection: the frames that hold the expression
}

ExpressionVector FindExpressionVector(ShapeVectorSource& source)
{
  const Eigen::Index m = source.GetNumberOfVectors();
  if (m < 2)
  {
    throw std::runtime_error("an expression sequence needs a neutral frame and at least one more");
  }
  Eigen::VectorXd neutral(source.GetDimension()), shape(source.GetDimension());
  source.Read(0, neutral);
  // Every frame's displacement from the neutral one, a column each.
  Eigen::MatrixXd displacement(source.GetDimension(), m - 1);
  for (Eigen::Index j = 1; j < m; ++j)
  {
    source.Read(j, shape);
    if (!shape.allFinite() || !neutral.allFinite())
    {
      throw std::runtime_error("the expression sequence's frame " + std::to_string(j) + " has NaN or infinite coordinates");
    }
    displacement.col(j - 1) = shape - neutral;
  }
  // The peak is where the sequence goes farthest along its main direction of
  // change (the first singular vector of the displacements, from the m x m
  // Gram matrix), not the single farthest frame: a frame the registration
  // got wrong somewhere (a glitch at the nose or the face's edge) can be
  // farther from the neutral face than the held expression, but not along
  // the direction every held frame shares.
  const Eigen::MatrixXd gram = displacement.transpose() * displacement;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  Eigen::VectorXd along = eigen.eigenvectors().col(gram.cols() - 1); // largest eigenvalue last
  if (along.sum() < 0)
  {
    along = -along;
  }
  // The held expression: the frames at least HeldShare of the way to the
  // farthest, averaged (less of each frame's registration noise); the peak
  // frame is their middle one.
  const double farthest = along.maxCoeff();
  std::vector<Eigen::Index> held;
  ExpressionVector e;
  e.Displacement = Eigen::VectorXd::Zero(displacement.rows());
  for (Eigen::Index j = 0; j < along.size(); ++j)
  {
    if (along(j) >= HeldShare * farthest)
    {
      held.push_back(j);
      e.Displacement += displacement.col(j);
    }
  }
  e.Displacement /= static_cast<double>(held.size());
  e.PeakVector = held[held.size() / 2] + 1;
  e.RMS = std::sqrt(e.Displacement.squaredNorm() / std::max<Eigen::Index>(1, neutral.size() / 3));
  return e;
}

double KeyframeWeight(const std::vector<std::pair<double, double>>& keyframes, double time)
{
  if (keyframes.empty())
  {
    return 0.0;
  }
  std::vector<std::pair<double, double>> sorted = keyframes;
  std::sort(sorted.begin(), sorted.end());
  if (time <= sorted.front().first)
  {
    return sorted.front().second;
  }
  for (std::size_t i = 1; i < sorted.size(); ++i)
  {
    if (time <= sorted[i].first)
    {
      const double span = sorted[i].first - sorted[i - 1].first;
      const double t = span > 0 ? (time - sorted[i - 1].first) / span : 1.0;
      return (1.0 - t) * sorted[i - 1].second + t * sorted[i].second;
    }
  }
  return sorted.back().second;
}

std::string ExpressionArrayName(const std::string& name)
{
  return "Expression_" + name;
}

vtkDataArray* ExpressionField(vtkPolyData* model, const std::string& name)
{
  vtkDataArray* field = model ? model->GetPointData()->GetArray(ExpressionArrayName(name).c_str()) : nullptr;
  if (field && field->GetNumberOfComponents() == 3)
  {
    return field;
  }
  const std::string prefix = ExpressionArrayName("");
  std::string names;
  for (int i = 0; model && i < model->GetPointData()->GetNumberOfArrays(); ++i)
  {
    const char* array = model->GetPointData()->GetArrayName(i);
    vtkDataArray* candidate = model->GetPointData()->GetArray(i);
    // Only what this function would return counts as an expression.
    if (array && candidate && candidate->GetNumberOfComponents() == 3 && std::string(array).rfind(prefix, 0) == 0)
    {
      names += (names.empty() ? "" : ", ") + std::string(array).substr(prefix.size());
    }
  }
  throw std::runtime_error("the model has no expression '" + name + "' (it has " + (names.empty() ? "none" : names) +
    "; articulate simulate --expressions records them)");
}
} // namespace articulate
