/**
 * @class   vtkRigidHeadAlignment
 * @brief   Aligns scan frames to the reference frame by the rigid markers (thesis 8.1.1).
 *
 * The markers on regions where the skin does not slide over the bone
 * (forehead, nose bridge, temples: `rigid` 1) give the head's orientation:
 * 3D-3D absolute orientation with scale (Umeyama's closed form, the
 * least-squares similarity of Horn and Haralick & Shapiro) from this frame's
 * rigid markers to the reference frame's is applied to `Coordinates`, without
 * resampling (the array form stays). Markers come from a table file in the
 * simulator's `markers.tsv` form (`frame`, `marker`, `rigid`, `x`, `y`, `z`,
 * camera coordinates in mm) - the truth of a simulated corpus, or a marker
 * tracker's output (vtkMarkerTracker, or MarkerTable.h's RenameMarkers):
 * the input sequence's markers on port 2 (SetMarkersConnection; its rows for
 * the frame of the requested time, at FrameRate) and the reference's on
 * port 3 (SetReferenceMarkersConnection) with ReferenceFrame, or the same
 * as files, MarkersFileName and ReferenceMarkersFileName; a port's table
 * is used before a file name. Field data of the output:
 * `RigidAlignment` (12 numbers: the 3 x 4 matrix s R | t, row major),
 * `AlignmentScale`, `AlignmentResidual` (RMS of the rigid markers after the
 * alignment, mm). Fewer than 3 rigid markers in common fail with a message.
 *
 * RefineWithICP (default off; thesis 8.1.1 aligns by markers alone) refines
 * the markers' transform with PCL's iterative closest points where markers
 * are few or unreliable: the frame's points within RigidRegionRadius of its
 * rigid markers are matched to the reference frame's scan (port 1,
 * SetReferenceScanConnection) near its rigid markers, point to plane (the
 * normals from the scan grid), by PCL's IterativeClosestPointWithNormals.
 * Field data then also has `AlignmentICPFitness` (mean squared distance,
 * mm^2); `AlignmentResidual` stays the markers' residual before it.
 */
#ifndef vtkRigidHeadAlignment_h
#define vtkRigidHeadAlignment_h

#include "ArticulatePreprocessingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <map>    // For std::map
#include <string> // For std::string
#include <vector> // For std::vector

class ARTICULATEPREPROCESSING_EXPORT vtkRigidHeadAlignment : public vtkImageAlgorithm
{
public:
  static vtkRigidHeadAlignment* New();
  vtkTypeMacro(vtkRigidHeadAlignment, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The markers as tables (port 2: the input sequence's, port 3: the reference's).
  void SetMarkersConnection(vtkAlgorithmOutput* markers) { this->SetInputConnection(2, markers); }
  void SetMarkersData(vtkDataObject* markers) { this->SetInputData(2, markers); }
  void SetReferenceMarkersConnection(vtkAlgorithmOutput* markers) { this->SetInputConnection(3, markers); }
  void SetReferenceMarkersData(vtkDataObject* markers) { this->SetInputData(3, markers); }
  ///@}

  ///@{
  /// The markers of the input's sequence (markers.tsv form), when port 2 has none.
  vtkSetStdStringFromCharMacro(MarkersFileName);
  vtkGetCharFromStdStringMacro(MarkersFileName);
  ///@}

  ///@{
  /// The markers of the reference's sequence, and its frame (default 0).
  vtkSetStdStringFromCharMacro(ReferenceMarkersFileName);
  vtkGetCharFromStdStringMacro(ReferenceMarkersFileName);
  vtkSetClampMacro(ReferenceFrame, int, 0, VTK_INT_MAX);
  vtkGetMacro(ReferenceFrame, int);
  ///@}

  ///@{
  /// Estimate the scale too (default on: the thesis aligns orientation and scale).
  vtkSetMacro(EstimateScale, bool);
  vtkGetMacro(EstimateScale, bool);
  vtkBooleanMacro(EstimateScale, bool);
  ///@}

  ///@{
  /// Frames per second of the sequence (default 40): which markers row a time is.
  vtkSetClampMacro(FrameRate, double, 1e-3, 1e6);
  vtkGetMacro(FrameRate, double);
  ///@}

  ///@{
  /// The ICP refinement (PCL): on/off (default off), the reference frame's
  /// scan (port 1), the radius around the rigid markers whose points it
  /// matches (mm, default 25), the iterations (default 30) and the largest
  /// correspondence distance (mm, default 4).
  vtkSetMacro(RefineWithICP, bool);
  vtkGetMacro(RefineWithICP, bool);
  vtkBooleanMacro(RefineWithICP, bool);
  void SetReferenceScanConnection(vtkAlgorithmOutput* scan) { this->SetInputConnection(1, scan); }
  vtkSetClampMacro(RigidRegionRadius, double, 1.0, 1000.0);
  vtkGetMacro(RigidRegionRadius, double);
  vtkSetClampMacro(ICPIterations, int, 1, 1000);
  vtkGetMacro(ICPIterations, int);
  vtkSetClampMacro(ICPMaximumDistance, double, 0.01, 1000.0);
  vtkGetMacro(ICPMaximumDistance, double);
  ///@}

  /// The reason of the last failure, empty after a success.
  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkRigidHeadAlignment();
  ~vtkRigidHeadAlignment() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool RefineWithICP = false;
  double RigidRegionRadius = 25.0;
  int ICPIterations = 30;
  double ICPMaximumDistance = 4.0;
  std::string MarkersFileName;
  std::string ReferenceMarkersFileName;
  int ReferenceFrame = 0;
  bool EstimateScale = true;
  double FrameRate = 40.0;
  std::string ErrorMessage;

  // The marker tables read (file -> frame -> marker -> x y z), rigid markers only.
  std::map<std::string, std::map<int, std::map<int, std::vector<double>>>> Tables;
  vtkMTimeType TablesTime = 0; ///< the filter's MTime when Tables were read

private:
  vtkRigidHeadAlignment(const vtkRigidHeadAlignment&) = delete;
  void operator=(const vtkRigidHeadAlignment&) = delete;
};

#endif
