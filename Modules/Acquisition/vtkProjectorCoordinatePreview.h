/**
 * @class   vtkProjectorCoordinatePreview
 * @brief   A decoded frame's projector coordinates as a colour picture for inspection.
 *
 * Input: a frame of vtkPhaseShiftReader (`ProjectorX`, `ProjectorY`,
 * `Valid`). Output: an RGB image of the same size, red = projector column
 * mod 256, green = projector row mod 256, blue = 128 where the pixel was
 * decoded and black where not: the picture that decoders of other scanners
 * show (the kamino410 capture's `vizualized.png`), so a stripe that is off
 * by one fringe or a region decoded with the wrong Gray code stands out as a
 * jump of colour. What `articulate decode --preview` writes, through
 * vtkPNGWriter.
 */
#ifndef vtkProjectorCoordinatePreview_h
#define vtkProjectorCoordinatePreview_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEACQUISITION_EXPORT vtkProjectorCoordinatePreview : public vtkImageAlgorithm
{
public:
  static vtkProjectorCoordinatePreview* New();
  vtkTypeMacro(vtkProjectorCoordinatePreview, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Why the last update failed (no projector coordinates), empty otherwise.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkProjectorCoordinatePreview() = default;
  ~vtkProjectorCoordinatePreview() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ErrorMessage;

private:
  vtkProjectorCoordinatePreview(const vtkProjectorCoordinatePreview&) = delete;
  void operator=(const vtkProjectorCoordinatePreview&) = delete;
};

#endif
