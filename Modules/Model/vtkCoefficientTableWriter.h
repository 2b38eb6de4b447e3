/**
 * @class   vtkCoefficientTableWriter
 * @brief   Writes the coefficient table (vtkModelProjection's output) as tab-separated text.
 *
 * `coefficients.tsv`: a header, then one line per frame:
 * `sequence frame time phoneme is_viseme kept residual_mm a1 ... aN`, numbers
 * in the shortest form that reads back to the same double (so a table
 * written and read again is identical). The file appears whole or not at
 * all. vtkCoefficientTableReader reads it.
 */
#ifndef vtkCoefficientTableWriter_h
#define vtkCoefficientTableWriter_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkCoefficientTableWriter : public vtkTableAlgorithm
{
public:
  static vtkCoefficientTableWriter* New();
  vtkTypeMacro(vtkCoefficientTableWriter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// Writes the input table; false with ErrorMessage.
  bool Write();

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCoefficientTableWriter();
  ~vtkCoefficientTableWriter() override = default;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkCoefficientTableWriter(const vtkCoefficientTableWriter&) = delete;
  void operator=(const vtkCoefficientTableWriter&) = delete;
};

#endif
