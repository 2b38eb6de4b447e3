// ExpressionField (ExpressionVector.h), the one lookup of a model's expression
// vector that vtkModelReconstruction, vtkGLTFAnimationWriter and
// vtkUtteranceSynthesis share: the 3-component array of that name, and for a
// name the model lacks one message naming the expressions it has.
#include "ArticulateTestCheck.h"
#include "ExpressionVector.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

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
  return failures ? 1 : 0;
}
