// The manifold inspector against a baseline image: three clusters of
// phonemes (AA open, B closed, IY half open) on a curve in three LLE
// dimensions, coloured by phoneme with a legend; row 5 (an AA) picked:
// marked, captioned, and its lip shape (the model's face of that row: the
// lips 16 mm apart) shown. Also: a dimension the table does not have and a
// row out of range are refused.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateTestCheck.h"
#include "ArticulateTestMouth.h"
#include "vtkManifoldInspector.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"

int TestManifoldInspector(int argc, char* argv[])
{
  using namespace articulate_test;
  int failures = 0;
  WeightedPCABasis basis;
  vtkSmartPointer<vtkPolyData> model = LipModel(basis);
  const double perMillimetre = std::sqrt(static_cast<double>(model->GetNumberOfPoints()));

  // 30 frames: 10 of each phoneme; the embedding a curve through them; the
  // coefficient a1 opens the lips (AA 16 mm, IY 6 mm, B closed).
  vtkNew<vtkTable> embedding, coefficients;
  vtkNew<vtkStringArray> sequence, phoneme, coefficientSequence;
  sequence->SetName(names::Sequence);
  phoneme->SetName(names::Phoneme);
  coefficientSequence->SetName(names::Sequence);
  vtkNew<vtkDoubleArray> time, coefficientTime, a1;
  time->SetName(names::Time);
  coefficientTime->SetName(names::Time);
  a1->SetName("a1");
  std::vector<vtkSmartPointer<vtkDoubleArray>> lle(4);
  for (int k = 0; k < 4; ++k)
  {
    lle[k] = vtkSmartPointer<vtkDoubleArray>::New();
    lle[k]->SetName(("LLE0" + std::to_string(k + 1)).c_str());
  }
  const char* phonemes[3] = { "AA", "B", "IY" };
  const double opening[3] = { 16.0, -4.0, 6.0 };
  for (int i = 0; i < 30; ++i)
  {
    const int p = i / 10;
    const double u = p + 0.08 * (i % 10);
    sequence->InsertNextValue("s1");
    phoneme->InsertNextValue(phonemes[p]);
    time->InsertNextValue(i * 0.025);
    lle[0]->InsertNextValue(std::cos(u));
    lle[1]->InsertNextValue(std::sin(u));
    lle[2]->InsertNextValue(0.3 * u);
    lle[3]->InsertNextValue(0.0);
    coefficientSequence->InsertNextValue("s1");
    coefficientTime->InsertNextValue(i * 0.025);
    a1->InsertNextValue(0.5 * opening[p] * perMillimetre);
  }
  embedding->AddColumn(sequence);
  embedding->AddColumn(time);
  embedding->AddColumn(phoneme);
  for (auto& column : lle)
  {
    embedding->AddColumn(column);
  }
  coefficients->AddColumn(coefficientSequence);
  coefficients->AddColumn(coefficientTime);
  coefficients->AddColumn(a1);
  vtkNew<vtkTrivialProducer> modelSource, coefficientSource;
  modelSource->SetOutput(model);
  coefficientSource->SetOutput(coefficients);

  vtkNew<vtkManifoldInspector> inspector;
  inspector->SetEmbedding(embedding);
  inspector->SetModelConnection(modelSource->GetOutputPort());
  inspector->SetCoefficientsConnection(coefficientSource->GetOutputPort());
  inspector->SetSize(480, 320);
  ARTICULATE_CHECK(failures, inspector->Update() && inspector->Pick(5) && inspector->GetPickedRow() == 5,
    inspector->GetErrorMessage());
  vtkRenderWindow* window = inspector->GetRenderWindow();
  window->Render();
  const int result = vtkRegressionTestImage(window);
  ARTICULATE_CHECK(failures, result != vtkTesting::FAILED, "the image differs from the baseline");

  vtkNew<vtkManifoldInspector> bad;
  articulate::QuietMessages(bad);
  bad->SetEmbedding(embedding);
  bad->SetDimensions(1, 2, 5);
  ARTICULATE_CHECK(failures, !bad->Update() && std::string(bad->GetErrorMessage()).find("dimension 5") != std::string::npos,
    "a dimension the table lacks: " << bad->GetErrorMessage());
  bad->SetDimensions(1, 2, 3);
  ARTICULATE_CHECK(failures, bad->Update() && !bad->Pick(30), "row 30 of 30 refused");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
