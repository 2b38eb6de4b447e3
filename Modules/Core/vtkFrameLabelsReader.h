/**
 * @class   vtkFrameLabelsReader
 * @brief   Reads a sequence's frame labels (`labels.tsv` of `articulate label`) into a vtkTable.
 *
 * Columns Frame, Time, Phoneme, IsViseme and Kept: see ArticulateFrameLabels.h,
 * whose ReadFrameLabels does the work (errors name the file and line).
 */
#ifndef vtkFrameLabelsReader_h
#define vtkFrameLabelsReader_h

#include "ArticulateCoreModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATECORE_EXPORT vtkFrameLabelsReader : public vtkTableAlgorithm
{
public:
  static vtkFrameLabelsReader* New();
  vtkTypeMacro(vtkFrameLabelsReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkFrameLabelsReader();
  ~vtkFrameLabelsReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkFrameLabelsReader(const vtkFrameLabelsReader&) = delete;
  void operator=(const vtkFrameLabelsReader&) = delete;
};

#endif
