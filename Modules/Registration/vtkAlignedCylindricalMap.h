/**
 * @class   vtkAlignedCylindricalMap
 * @brief   Each scan frame aligned to the reference by its rigid markers and mapped around the reference's axis (thesis 8.1, Eq. 8.1).
 *
 * Markers, alignment and cylindrical map in one filter, for each requested
 * time step of a scan sequence (port 0): vtkRigidHeadAlignment with the
 * sequence's markers (port 1, a vtkMarkerTracker table or RenameMarkers')
 * and the reference's (port 2) at ReferenceFrame, refined by ICP against the
 * reference frame's scan (port 3) when RefineWithICP is on; then
 * vtkCylindricalProjection over MapSize cells of PhiRange x HeightRange
 * around AxisOrigin. With AutomaticAxis on, the axis is fitted to the frame
 * and the height range centred on it: that is how the reference frame's own
 * map is made, whose `AxisOrigin` and `HeightRange` every other frame then
 * uses. A frame that cannot be aligned or mapped does not stop a sequence:
 * its map has no valid cell, the axis arrays as given, and its reason as
 * the field string `RegistrationProblem`. A map on port 4 (the corpus's common mask of thesis
 * 8.2, its `Valid`) crops every map to it before the flows. Field data: the
 * projection's axis arrays and the alignment's `AlignmentResidual`.
 */
#ifndef vtkAlignedCylindricalMap_h
#define vtkAlignedCylindricalMap_h

#include "ArticulateRegistrationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr

class ARTICULATEREGISTRATION_EXPORT vtkAlignedCylindricalMap : public vtkImageAlgorithm
{
public:
  static vtkAlignedCylindricalMap* New();
  vtkTypeMacro(vtkAlignedCylindricalMap, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The inputs besides the scans (port 0).
  void SetMarkersConnection(vtkAlgorithmOutput* markers) { this->SetInputConnection(1, markers); }
  void SetMarkersData(vtkDataObject* markers) { this->SetInputData(1, markers); }
  void SetReferenceMarkersConnection(vtkAlgorithmOutput* markers) { this->SetInputConnection(2, markers); }
  void SetReferenceMarkersData(vtkDataObject* markers) { this->SetInputData(2, markers); }
  void SetReferenceScanData(vtkDataObject* scan) { this->SetInputData(3, scan); }
  void SetMaskData(vtkDataObject* mask) { this->SetInputData(4, mask); }
  ///@}

  ///@{
  /// The reference's frame in its markers (default 0).
  vtkSetClampMacro(ReferenceFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(ReferenceFrame, int);
  ///@}

  ///@{
  /// Refine each alignment by ICP against the reference's scan (default off; thesis 8.1.1 uses markers alone).
  vtkSetMacro(RefineWithICP, bool);
  vtkGetMacro(RefineWithICP, bool);
  vtkBooleanMacro(RefineWithICP, bool);
  ///@}

  ///@{
  /// Map cells (default 256 x 256).
  vtkSetVector2Macro(MapSize, int);
  vtkGetVector2Macro(MapSize, int);
  ///@}

  /// The angle range the toolkit maps a face over, radians (+-1.2: the cheeks
  /// to in front of the ears, which the scanner sees from the front).
  static constexpr double DefaultPhiExtent = 1.2;
  ///@{
  /// Angle range (default +-DefaultPhiExtent).
  vtkSetVector2Macro(PhiRange, double);
  vtkGetVector2Macro(PhiRange, double);
  ///@}

  ///@{
  /// The axis: fitted to each frame (AutomaticAxis, the default), or AxisOrigin and HeightRange as given.
  vtkSetMacro(AutomaticAxis, bool);
  vtkGetMacro(AutomaticAxis, bool);
  vtkBooleanMacro(AutomaticAxis, bool);
  vtkSetVector3Macro(AxisOrigin, double);
  vtkGetVector3Macro(AxisOrigin, double);
  vtkSetVector2Macro(HeightRange, double);
  vtkGetVector2Macro(HeightRange, double);
  ///@}

  /// The reason of the last failure of a whole request (not of a frame, which is flagged), empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkAlignedCylindricalMap();
  ~vtkAlignedCylindricalMap() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ReferenceFrame = 0;
  bool RefineWithICP = false;
  int MapSize[2] = { 256, 256 };
  double PhiRange[2] = { -DefaultPhiExtent, DefaultPhiExtent };
  bool AutomaticAxis = true;
  double AxisOrigin[3] = { 0.0, 0.0, 480.0 };
  double HeightRange[2] = { 0.0, 0.0 };
  std::string ErrorMessage;

private:
  vtkAlignedCylindricalMap(const vtkAlignedCylindricalMap&) = delete;
  void operator=(const vtkAlignedCylindricalMap&) = delete;
  struct Inner;
  std::unique_ptr<Inner> Internal;
};

#endif
