/**
 * @class   vtkDelimitedTableReader
 * @brief   Reads tab- or comma-separated tables strictly: every fault named with its line.
 *
 * What vtkDelimitedTableWriter writes, and point sets of other tools (one
 * row a point, numeric columns, as `articulate lle` takes them). The
 * delimiter is a comma for a `.csv` file name and a tab otherwise; blank
 * lines and lines starting with `#` are skipped. The first row is a header
 * when any of its cells is not a number (HasHeader AUTOMATIC), or as set;
 * without one the columns are named `x1`, `x2`, ...
 *
 * A column is numeric (vtkDoubleArray) when every cell is a number, text
 * (vtkStringArray) otherwise; columns named with AddTextColumn are always
 * text (a viseme code such as "0002" is not the number 2). With NumericOnly,
 * a cell that is not a finite number is an error. A row with another number
 * of cells than the header is an error. Errors read "FILE:LINE: reason".
 */
#ifndef vtkDelimitedTableReader_h
#define vtkDelimitedTableReader_h

#include "ArticulateAnalysisModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEANALYSIS_EXPORT vtkDelimitedTableReader : public vtkTableAlgorithm
{
public:
  static vtkDelimitedTableReader* New();
  vtkTypeMacro(vtkDelimitedTableReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  enum HeaderModes
  {
    AUTOMATIC = 0,
    PRESENT = 1,
    ABSENT = 2
  };
  ///@{
  /// Whether the first row names the columns (default AUTOMATIC, see above).
  vtkSetClampMacro(HasHeader, int, AUTOMATIC, ABSENT);
  vtkGetMacro(HasHeader, int);
  ///@}

  ///@{
  /// Every cell must be a finite number (default off).
  vtkSetMacro(NumericOnly, bool);
  vtkGetMacro(NumericOnly, bool);
  vtkBooleanMacro(NumericOnly, bool);
  ///@}

  ///@{
  /// Columns read as text whatever they hold.
  void AddTextColumn(const char* name);
  void RemoveAllTextColumns();
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkDelimitedTableReader();
  ~vtkDelimitedTableReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  int HasHeader = AUTOMATIC;
  bool NumericOnly = false;
  std::vector<std::string> TextColumns;
  std::string ErrorMessage;

private:
  vtkDelimitedTableReader(const vtkDelimitedTableReader&) = delete;
  void operator=(const vtkDelimitedTableReader&) = delete;
};

#endif
