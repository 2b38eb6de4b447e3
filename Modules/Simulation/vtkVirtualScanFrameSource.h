/**
 * @class   vtkVirtualScanFrameSource
 * @brief   A scan frame of a face mesh, as the thesis's scanner would decode it.
 *
 * Input: a face mesh (vtkPolyData, mm, x to the actor's left, y up, z out of
 * the face, as vtkParametricHeadSource makes it), with point data `Region`
 * (articulate::FaceRegion; skin where absent) and optionally `Albedo`. The
 * HeadPose places it in front of the scanner (head to camera coordinates,
 * default: the face 400 mm in front of the camera, upright, facing it).
 *
 * Output: a scan frame (DESIGN.md section 3), one pixel per camera pixel,
 * upright: `Texture`, `Valid`, `Coordinates` (mm, camera frame), and the
 * truth: `TrueCoordinates`, `TrueCorrespondence` (triangle id and barycentric
 * weights of the face point seen: the mesh's triangles are its polygons split
 * into fans), `TrueRegion` and `Shadow`. See VirtualScanner.h.
 */
#ifndef vtkVirtualScanFrameSource_h
#define vtkVirtualScanFrameSource_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class vtkMatrix4x4;

class ARTICULATESIMULATION_EXPORT vtkVirtualScanFrameSource : public vtkImageAlgorithm
{
public:
  static vtkVirtualScanFrameSource* New();
  vtkTypeMacro(vtkVirtualScanFrameSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Camera image size (default 640 x 480; even sizes from 32 x 24).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// Head to camera transform (default: 400 mm in front, facing the camera).
  void SetHeadPose(vtkMatrix4x4* pose);
  vtkMatrix4x4* GetHeadPose();
  ///@}

  ///@{
  /// Depth noise (mm, default 0.1), camera noise (grey levels, default 1.5), seed.
  vtkSetClampMacro(DepthNoise, double, 0.0, 100.0);
  vtkGetMacro(DepthNoise, double);
  vtkSetClampMacro(TextureNoise, double, 0.0, 100.0);
  vtkGetMacro(TextureNoise, double);
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  /// The default head pose: x stays, y and z flip (camera y is down, z away),
  /// the face 400 mm from the camera.
  static void GetDefaultHeadPose(vtkMatrix4x4* pose);

protected:
  vtkVirtualScanFrameSource();
  ~vtkVirtualScanFrameSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  vtkMTimeType GetMTime() override;

  int ImageSize[2] = { 640, 480 };
  vtkMatrix4x4* HeadPose;
  double DepthNoise = 0.1;
  double TextureNoise = 1.5;
  unsigned int Seed = 0;

private:
  vtkVirtualScanFrameSource(const vtkVirtualScanFrameSource&) = delete;
  void operator=(const vtkVirtualScanFrameSource&) = delete;
};

#endif
