/**
 * @class   vtkSubstitutionGraph
 * @brief   The graph of valid viseme substitutions (thesis 10.3, Eqs 10.3-10.4, Fig. 10.10).
 *
 * The input is a viseme table (vtkVisemeStarAnalysis, vtkDelimitedTableReader
 * of `visemes.tsv`): columns `Phoneme` and `Code`. The output is a
 * vtkDirectedGraph with one vertex per distinct code (vertex data `Code`
 * and `Phonemes`, the phonemes of that code space-separated; `PIT`, all
 * zeros, always present) and an edge A -> B for every code B included in A
 * (each digit of B at most A's: B's instances may stand in for A's), of
 * every degree, since not all follow from the first-degree ones (Eq. 10.4);
 * edge data `Cost`, the sum of the digit differences. The rules are
 * articulate::substitution (VisemeSubstitution.h), which vtkTriphoneSynthesizer
 * uses too.
 */
#ifndef vtkSubstitutionGraph_h
#define vtkSubstitutionGraph_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkDirectedGraphAlgorithm.h"

#include <string> // For std::string

class ARTICULATEANALYSIS_EXPORT vtkSubstitutionGraph : public vtkDirectedGraphAlgorithm
{
public:
  static vtkSubstitutionGraph* New();
  vtkTypeMacro(vtkSubstitutionGraph, vtkDirectedGraphAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkSubstitutionGraph();
  ~vtkSubstitutionGraph() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ErrorMessage;

private:
  vtkSubstitutionGraph(const vtkSubstitutionGraph&) = delete;
  void operator=(const vtkSubstitutionGraph&) = delete;
};

#endif
