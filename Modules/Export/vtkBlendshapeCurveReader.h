/**
 * @class   vtkBlendshapeCurveReader
 * @brief   Reads blendshape curves: Live Link Face's CSV (ours or its own recordings) or our JSON.
 *
 * The output table is vtkBlendshapeCurves's: `Time` (from 0 at the first
 * row) and the 61 curves by ARKit's camelCase names (missing columns 0).
 * A CSV's timecodes are read at FramesPerSecond (default 25; Live Link Face
 * records at 60: say so).
 */
#ifndef vtkBlendshapeCurveReader_h
#define vtkBlendshapeCurveReader_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkBlendshapeCurveReader : public vtkTableAlgorithm
{
public:
  static vtkBlendshapeCurveReader* New();
  vtkTypeMacro(vtkBlendshapeCurveReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  vtkSetClampMacro(FramesPerSecond, double, 1.0, 1000.0);
  vtkGetMacro(FramesPerSecond, double);
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkBlendshapeCurveReader();
  ~vtkBlendshapeCurveReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  double FramesPerSecond = 25.0;
  std::string ErrorMessage;

private:
  vtkBlendshapeCurveReader(const vtkBlendshapeCurveReader&) = delete;
  void operator=(const vtkBlendshapeCurveReader&) = delete;
};

#endif
