/**
 * @class   vtkFlowFieldWriter
 * @brief   Writes a flow field (vtkOpticalFlow's `Flow`) as a Middlebury .flo or as a .vti image.
 *
 * The format follows the file name: `.flo` (Middlebury: float32 u, v per
 * pixel, rows from the top, v downwards, OpticalFlowEstimation.h's
 * WriteFlo) or `.vti` (the image with `Flow` and `Reliable`). Written
 * beside the target and renamed, so that nothing half-written ever stands
 * under the name. Write() returns false with ErrorMessage. What
 * `articulate flow` writes.
 */
#ifndef vtkFlowFieldWriter_h
#define vtkFlowFieldWriter_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEREGISTRATION_EXPORT vtkFlowFieldWriter : public vtkImageAlgorithm
{
public:
  static vtkFlowFieldWriter* New();
  vtkTypeMacro(vtkFlowFieldWriter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// True when the name ends in .flo or .vti.
  static bool IsFlowFileName(const std::string& fileName);

  bool Write();
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkFlowFieldWriter();
  ~vtkFlowFieldWriter() override = default;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkFlowFieldWriter(const vtkFlowFieldWriter&) = delete;
  void operator=(const vtkFlowFieldWriter&) = delete;
};

#endif
