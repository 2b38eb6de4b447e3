// ExpressionField (ExpressionVector.h), the one lookup of a model's expression
// vector that vtkModelReconstruction, vtkGLTFAnimationWriter and
// vtkUtteranceSynthesis share: the 3-component array of that name, and for a
// name the model lacks one message naming the expressions it has; and
// FindExpressionVector's held expression despite a misregistered frame.
#include "ArticulateTestCheck.h"
#include "ExpressionVector.h"
#include "WeightedPCA.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

int TestExpressionField(int, char*[])
{
  using namespace articulate;
  int failures = 0;
  vtkNew<vtkPolyData> model;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(4);
  model->SetPoints(points);
  for (const char* name : { "happiness", "fear" })
  {
    vtkNew<vtkDoubleArray> field;
    field->SetName(ExpressionArrayName(name).c_str());
    field->SetNumberOfComponents(3);
    field->SetNumberOfTuples(4);
    field->Fill(1.0);
    model->GetPointData()->AddArray(field);
  }
  vtkNew<vtkDoubleArray> other;
  other->SetName("Mean");
  other->SetNumberOfTuples(4);
  model->GetPointData()->AddArray(other);

  vtkDataArray* happiness = ExpressionField(model, "happiness");
  ARTICULATE_CHECK(failures, happiness && ExpressionArrayName("happiness") == happiness->GetName(),
    (happiness ? happiness->GetName() : "none"));
  auto says = [&](vtkPolyData* m, const std::string& name) {
    try
    {
      ExpressionField(m, name);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string missing = says(model, "disgust");
  ARTICULATE_CHECK(failures,
    missing == "the model has no expression 'disgust' (it has happiness, fear; articulate simulate --expressions records them)" ||
      missing == "the model has no expression 'disgust' (it has fear, happiness; articulate simulate --expressions records them)",
    missing);
  ARTICULATE_CHECK(failures, says(nullptr, "fear").find("(it has none;") != std::string::npos, says(nullptr, "fear"));
  // A 1-component array of the name is no expression vector.
  vtkNew<vtkDoubleArray> flat;
  flat->SetName(ExpressionArrayName("sadness").c_str());
  flat->SetNumberOfTuples(4);
  model->GetPointData()->AddArray(flat);
  const std::string flatSays = says(model, "sadness");
  ARTICULATE_CHECK(failures, flatSays.find("no expression 'sadness'") != std::string::npos &&
      flatSays.find("sadness;") == std::string::npos, flatSays);

  // FindExpressionVector: a neutral frame, a ramp to a held expression with
  // registration noise, and one misregistered frame farther from the neutral
  // face than any held one (another direction: a vertex at the edge thrown
  // 40 mm). The peak is a held frame, the vector the held expression.
  {
    const Eigen::Index vertices = 50, frames = 60;
    Eigen::VectorXd neutral = Eigen::VectorXd::LinSpaced(3 * vertices, 0.0, 100.0);
    Eigen::VectorXd expression = Eigen::VectorXd::Zero(3 * vertices);
    for (Eigen::Index v = 10; v < 30; ++v)
    {
      expression(3 * v + 1) = 4.0; // 20 vertices raised 4 mm
    }
    Eigen::MatrixXd sequence(3 * vertices, frames);
    std::srand(3);
    for (Eigen::Index j = 0; j < frames; ++j)
    {
      const double weight = std::min(1.0, std::max(0.0, (j - 10) / 20.0)); // held from frame 30
      Eigen::VectorXd noise = 0.3 * Eigen::VectorXd::Random(3 * vertices);
      sequence.col(j) = neutral + weight * expression + (j > 0 ? noise : Eigen::VectorXd::Zero(3 * vertices));
    }
    sequence(3 * 49 + 2, 20) += 40.0; // frame 20: a glitch
    MatrixShapeSource source(sequence);
    const ExpressionVector e = FindExpressionVector(source);
    const double error = (e.Displacement - expression).norm() / expression.norm();
    ARTICULATE_CHECK(failures, e.PeakVector >= 30 && error < 0.1,
      "the expression's peak at frame " << e.PeakVector << " (held from 30), " << 100 * error << " % off the expression");
  }
  return failures ? 1 : 0;
}
