/**
 * @class   vtkPhaseShiftReader
 * @brief   Decodes a structured-light image stack into projector coordinates.
 *
 * Reads the camera images (PNG, 8 or 16 bits; colour images are averaged to
 * grey) that a pattern description (vtkStructuredLightDecoding.h) lists, from
 * Directory (default: the description's folder), and decodes Gray code + N-step
 * phase shifting. Output, one pixel per camera pixel, upright as the images
 * show: `Texture`, `ProjectorX`/`ProjectorY` (projector pixels), `ValidX`/
 * `ValidY`, `Valid` (every coded axis valid), `Phase` (the finest fringe's
 * wrapped phase, first coded axis) and `Modulation` (lowest fringe amplitude).
 *
 * With a CalibrationFileName (calibration.json), each valid pixel is
 * triangulated (TriangulatePixel) into `Coordinates` (mm, camera frame); pixels
 * that do not triangulate become invalid. The temporal tracking mode of
 * thesis 3.2 and time series come with the rest of the Acquisition issue.
 */
#ifndef vtkPhaseShiftReader_h
#define vtkPhaseShiftReader_h

#include "ArticulateAcquisitionModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <string> // For std::string

class ARTICULATEACQUISITION_EXPORT vtkPhaseShiftReader : public vtkImageAlgorithm
{
public:
  static vtkPhaseShiftReader* New();
  vtkTypeMacro(vtkPhaseShiftReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The pattern description (JSON, format "articulate-patterns").
  vtkSetStdStringFromCharMacro(DescriptionFileName);
  vtkGetCharFromStdStringMacro(DescriptionFileName);
  ///@}

  ///@{
  /// Folder of the images; empty (default): the description's folder.
  vtkSetStdStringFromCharMacro(Directory);
  vtkGetCharFromStdStringMacro(Directory);
  ///@}

  ///@{
  /// calibration.json of the scanner; empty (default): no triangulation.
  vtkSetStdStringFromCharMacro(CalibrationFileName);
  vtkGetCharFromStdStringMacro(CalibrationFileName);
  ///@}

  ///@{
  /// Thresholds: fringe amplitude (default 3 grey levels) and Gray contrast (default 5).
  vtkSetClampMacro(MinimumModulation, double, 0.0, 65535.0);
  vtkGetMacro(MinimumModulation, double);
  vtkSetClampMacro(MinimumGrayContrast, double, 0.0, 65535.0);
  vtkGetMacro(MinimumGrayContrast, double);
  ///@}

  /// "FILE: reason" of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkPhaseShiftReader();
  ~vtkPhaseShiftReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string DescriptionFileName;
  std::string Directory;
  std::string CalibrationFileName;
  double MinimumModulation = 3.0;
  double MinimumGrayContrast = 5.0;
  std::string ErrorMessage;

private:
  vtkPhaseShiftReader(const vtkPhaseShiftReader&) = delete;
  void operator=(const vtkPhaseShiftReader&) = delete;
};

#endif
