/**
 * @class   vtkDelimitedTableWriter
 * @brief   Writes any vtkTable as tab- or comma-separated text, numbers exact.
 *
 * The analysis folder's tables (`embedding.tsv`, `reduction.tsv`,
 * `branches.tsv`, `visemes.tsv`, `comparison.tsv`) and the output of
 * `articulate lle`: a header of the column names, then one line per row;
 * integer columns as integers, real ones in the shortest form that reads back
 * to the same double, text as it is (a cell holding the delimiter, a tab or a
 * line break is refused). The delimiter is a comma for a `.csv` file name
 * and a tab otherwise. The file appears whole or not at all.
 * vtkDelimitedTableReader reads it back.
 */
#ifndef vtkDelimitedTableWriter_h
#define vtkDelimitedTableWriter_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEANALYSIS_EXPORT vtkDelimitedTableWriter : public vtkTableAlgorithm
{
public:
  static vtkDelimitedTableWriter* New();
  vtkTypeMacro(vtkDelimitedTableWriter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// Writes the input table; false with ErrorMessage.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkDelimitedTableWriter();
  ~vtkDelimitedTableWriter() override = default;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkDelimitedTableWriter(const vtkDelimitedTableWriter&) = delete;
  void operator=(const vtkDelimitedTableWriter&) = delete;
};

#endif
