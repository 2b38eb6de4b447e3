/**
 * @class   vtkBlendshapeCurves
 * @brief   ARKit-style blendshape curves (jawOpen, mouthPucker, ...) of an animated face, as a table.
 *
 * The input is a mesh time series (vtkModelReconstruction of a trajectory or
 * of a recorded sequence's rows, any polydata source publishing
 * TIME_STEPS). The output table has `Time` and one column per ARKit curve
 * (camelCase, `jawOpen` ...; BlendshapeCurves.h says which measure drives
 * which), one row per sample: the input's time steps, or with
 * FramesPerSecond > 0 the instants t0 + i / fps up to the last step. The
 * landmarks are found from the motion unless given (SetLandmarks, vertex
 * ids); the rest is the first sample; the scale of each curve its range over
 * these samples. Axes says which way is up: CAMERA (default; the corpus's
 * camera frame, y down) or Y_UP (glTF's, the simulator's head).
 */
#ifndef vtkBlendshapeCurves_h
#define vtkBlendshapeCurves_h

#include "ArticulateExportModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <string> // For std::string

class ARTICULATEEXPORT_EXPORT vtkBlendshapeCurves : public vtkTableAlgorithm
{
public:
  static vtkBlendshapeCurves* New();
  vtkTypeMacro(vtkBlendshapeCurves, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum AxesType
  {
    CAMERA = 0,
    Y_UP = 1
  };
  vtkSetClampMacro(Axes, int, CAMERA, Y_UP);
  vtkGetMacro(Axes, int);

  ///@{
  /// Samples per second (default 0: the input's time steps).
  vtkSetClampMacro(FramesPerSecond, double, 0.0, 1000.0);
  vtkGetMacro(FramesPerSecond, double);
  ///@}

  ///@{
  /// The landmark vertices (upper lip, lower lip, chin, left and right corner); any -1 (default): found.
  void SetLandmarks(vtkIdType upperLip, vtkIdType lowerLip, vtkIdType chin, vtkIdType leftCorner, vtkIdType rightCorner);
  /// After an update: the ones used, in that order.
  void GetLandmarks(vtkIdType landmarks[5]) const;
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkBlendshapeCurves();
  ~vtkBlendshapeCurves() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Axes = CAMERA;
  double FramesPerSecond = 0.0;
  vtkIdType Given[5] = { -1, -1, -1, -1, -1 };
  vtkIdType Used[5] = { -1, -1, -1, -1, -1 };
  std::string ErrorMessage;

private:
  vtkBlendshapeCurves(const vtkBlendshapeCurves&) = delete;
  void operator=(const vtkBlendshapeCurves&) = delete;
};

#endif
