// The substitution graph view against a baseline image: the codes of five
// clusters (PIT 000, B and P 100, M 200, AA 010, IY 011) and the
// substitutions the inclusion rule allows between them (thesis 10.3), each
// vertex labelled with its code and phonemes, each edge with its cost, on a
// circle in the order of the codes. A graph without the arrays it labels is
// refused.
#include "ArticulateAlgorithmErrors.h"
#include "ArticulateTestCheck.h"
#include "vtkMutableDirectedGraph.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkSubstitutionGraph.h"
#include "vtkSubstitutionGraphView.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"

int TestSubstitutionGraphView(int argc, char* argv[])
{
  int failures = 0;
  vtkNew<vtkTable> visemes;
  vtkNew<vtkStringArray> phoneme, code;
  phoneme->SetName("Phoneme");
  code->SetName("Code");
  const char* rows[][2] = { { "PIT", "000" }, { "B", "100" }, { "P", "100" }, { "M", "200" }, { "AA", "010" },
    { "IY", "011" } };
  for (const auto& row : rows)
  {
    phoneme->InsertNextValue(row[0]);
    code->InsertNextValue(row[1]);
  }
  visemes->AddColumn(phoneme);
  visemes->AddColumn(code);
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(visemes);
  vtkNew<vtkSubstitutionGraph> graph;
  graph->SetInputConnection(source->GetOutputPort());

  vtkNew<vtkSubstitutionGraphView> view;
  view->SetGraphConnection(graph->GetOutputPort());
  view->SetSize(400, 400);
  ARTICULATE_CHECK(failures, view->Update(), view->GetErrorMessage());
  vtkRenderWindow* window = view->GetRenderWindow();
  window->Render();
  const int result = vtkRegressionTestImage(window);
  ARTICULATE_CHECK(failures, result != vtkTesting::FAILED, "the image differs from the baseline");

  vtkNew<vtkMutableDirectedGraph> bare;
  bare->AddVertex();
  vtkNew<vtkTrivialProducer> bareSource;
  bareSource->SetOutput(bare);
  vtkNew<vtkSubstitutionGraphView> refused;
  articulate::QuietMessages(refused);
  refused->SetGraphConnection(bareSource->GetOutputPort());
  ARTICULATE_CHECK(failures, !refused->Update() && std::string(refused->GetErrorMessage()).find("Code") != std::string::npos,
    "a graph without its arrays: " << refused->GetErrorMessage());
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
