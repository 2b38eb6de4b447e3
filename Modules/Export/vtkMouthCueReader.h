/**
 * @class   vtkMouthCueReader
 * @brief   Reads mouth cues (Rhubarb Lip Sync's TSV or JSON, ours or Rhubarb's) into a table.
 *
 * The output table has `Start`, `End` (seconds) and `Shape` (A-H, X), one
 * row per cue. ErrorMessage names the file and line of what is not read.
 */
#ifndef vtkMouthCueReader_h
#define vtkMouthCueReader_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkMouthCueReader : public vtkTableAlgorithm
{
public:
  static vtkMouthCueReader* New();
  vtkTypeMacro(vtkMouthCueReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkMouthCueReader();
  ~vtkMouthCueReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkMouthCueReader(const vtkMouthCueReader&) = delete;
  void operator=(const vtkMouthCueReader&) = delete;
};

#endif
