/**
 * @class   vtkSubstitutionGraphWriter
 * @brief   Writes the substitution graph as GraphViz `.dot` or as JSON.
 *
 * The input is vtkSubstitutionGraph's output. `.dot`: a digraph whose nodes
 * are labelled with their code and phonemes and whose edges carry their
 * cost (`dot -Tpng substitution.dot` draws Fig. 10.10; first-degree edges
 * solid, the others dashed). `.json`: {"nodes": [{"code", "phonemes"}],
 * "edges": [{"from", "to", "cost"}]} with from/to indices into "nodes".
 * The file appears whole or not at all.
 */
#ifndef vtkSubstitutionGraphWriter_h
#define vtkSubstitutionGraphWriter_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkDirectedGraphAlgorithm.h"

#include <string> // For std::string

class ARTICULATEANALYSIS_EXPORT vtkSubstitutionGraphWriter : public vtkDirectedGraphAlgorithm
{
public:
  static vtkSubstitutionGraphWriter* New();
  vtkTypeMacro(vtkSubstitutionGraphWriter, vtkDirectedGraphAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The file; its extension (`.dot` or `.json`) chooses the format.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// Writes the input graph; false with ErrorMessage.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkSubstitutionGraphWriter();
  ~vtkSubstitutionGraphWriter() override = default;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkSubstitutionGraphWriter(const vtkSubstitutionGraphWriter&) = delete;
  void operator=(const vtkSubstitutionGraphWriter&) = delete;
};

#endif
