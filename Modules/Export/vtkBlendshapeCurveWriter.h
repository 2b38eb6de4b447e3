/**
 * @class   vtkBlendshapeCurveWriter
 * @brief   Writes blendshape curves (vtkBlendshapeCurves) as Live Link Face's CSV or as JSON, by the file's extension.
 *
 * `.csv`: Live Link Face's layout (`Timecode,BlendShapeCount,EyeBlinkLeft,...`,
 * its 61 columns, timecodes HH:MM:SS:FF.mmm at FramesPerSecond), which
 * Unreal's Live Link and MetaHuman tools import; `.json` anything else:
 * `{"fps", "names" (ARKit's camelCase), "frames": [{"time", "weights"}]}`.
 * The file appears whole or not at all; vtkBlendshapeCurveReader reads both.
 */
#ifndef vtkBlendshapeCurveWriter_h
#define vtkBlendshapeCurveWriter_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkBlendshapeCurveWriter : public vtkTableAlgorithm
{
public:
  static vtkBlendshapeCurveWriter* New();
  vtkTypeMacro(vtkBlendshapeCurveWriter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  /// The timecodes' frame rate (default 25).
  vtkSetClampMacro(FramesPerSecond, double, 1.0, 1000.0);
  vtkGetMacro(FramesPerSecond, double);

  bool Write();
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkBlendshapeCurveWriter();
  ~vtkBlendshapeCurveWriter() override = default;

  std::string FileName;
  double FramesPerSecond = 25.0;
  std::string ErrorMessage;

private:
  vtkBlendshapeCurveWriter(const vtkBlendshapeCurveWriter&) = delete;
  void operator=(const vtkBlendshapeCurveWriter&) = delete;
};

#endif
