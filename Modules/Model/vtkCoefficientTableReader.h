/**
 * @class   vtkCoefficientTableReader
 * @brief   Reads a coefficient table (`coefficients.tsv`) into a vtkTable.
 *
 * The columns of vtkModelProjection's output: `Sequence`, `Frame`, `Time`,
 * `Phoneme`, `IsViseme`, `Kept`, `Residual`, `a1`...`aN`. Errors name the
 * file and line (a missing column, a value that is not a number, a row of
 * the wrong length).
 */
#ifndef vtkCoefficientTableReader_h
#define vtkCoefficientTableReader_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkCoefficientTableReader : public vtkTableAlgorithm
{
public:
  static vtkCoefficientTableReader* New();
  vtkTypeMacro(vtkCoefficientTableReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// After an update: how many coefficient columns a1...aN the table has.
  int GetNumberOfCoefficients() const { return this->Coefficients; }

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkCoefficientTableReader();
  ~vtkCoefficientTableReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  int Coefficients = 0;
  std::string ErrorMessage;

private:
  vtkCoefficientTableReader(const vtkCoefficientTableReader&) = delete;
  void operator=(const vtkCoefficientTableReader&) = delete;
};

#endif
