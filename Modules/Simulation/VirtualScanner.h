/**
 * @file VirtualScanner.h
 * @brief What the thesis's structured-light scanner would decode from a face.
 *
 * Plain C++ kernel (thesis sections 3.1-3.2, 7.1). The scanner is a camera and
 * a projector on a horizontal bar: the projector 200 mm to the camera's right,
 * turned to look at the point 400 mm in front of the camera, where the face
 * is. A camera pixel gets a depth where the projector lights the surface it
 * sees (projector shadows and camera occlusions leave holes, as beside the
 * nose), and where the light does not graze it. Depth noise is Gaussian along
 * the camera ray. Teeth, tongue and the inside of the mouth give garbage, as
 * the real scanner's phase tracking does there (section 7.1): a wrong depth
 * (5 to 25 mm off along the ray), still marked valid, so that preprocessing has
 * something real to remove. The unpatterned texture is Lambertian under the
 * projector's light plus ambient light, with camera noise, 8 bits.
 *
 * Frames are stored upright (as ParaView shows them): VTK row j is camera
 * image row Height - 1 - j.
 */
#ifndef VirtualScanner_h
#define VirtualScanner_h

#include "ArticulateSimulationModule.h" // For export macro
#include "MeshRasterizer.h"           // For PinholeView

#include <cstdint> // For uint8_t
#include <vector>  // For std::vector

class vtkImageData;
class vtkScannerCalibration;

namespace articulate
{
struct ARTICULATESIMULATION_EXPORT ScannerGeometry
{
  PinholeView Camera;
  PinholeView Projector;
};

/**
 * The thesis-like scanner at a camera resolution: the focal length scales with
 * the width (800 px at 640), the projector is 1024 x 768 with f = 1400 px.
 */
ARTICULATESIMULATION_EXPORT ScannerGeometry MakeScannerGeometry(int width, int height);

/// The same geometry as calibration.json holds it.
ARTICULATESIMULATION_EXPORT void WriteCalibration(const ScannerGeometry& geometry, vtkScannerCalibration* calibration);

struct ARTICULATESIMULATION_EXPORT ScanOptions
{
  double DepthNoise = 0.1;      ///< mm, standard deviation along the ray
  double TextureNoise = 1.5;    ///< grey levels, standard deviation
  double Ambient = 0.15;        ///< share of light that is not the projector's
  double MinimumIncidence = 0.15; ///< cosine below which the fringes are unreadable
  unsigned Seed = 0;
};

struct ARTICULATESIMULATION_EXPORT ScanFrame
{
  int Width = 0, Height = 0;
  // Per pixel, in VTK order (row 0 at the bottom).
  std::vector<std::uint8_t> Texture, Valid;
  std::vector<float> Coordinates;     ///< 3 per pixel, mm, camera frame; 0 where invalid
  std::vector<float> TrueCoordinates; ///< 3 per pixel; 0 where nothing is seen
  /// 3 per pixel: triangle id (-1 for none) and the barycentric weights of its
  /// 2nd and 3rd vertex: the face point the pixel sees.
  std::vector<float> TrueCorrespondence;
  std::vector<std::uint8_t> TrueRegion; ///< FaceRegion of the surface seen, 255 for none
  std::vector<std::uint8_t> Shadow;     ///< 1 where the projector does not light what the camera sees
};

/**
 * What the camera sees of a mesh given in camera coordinates (mm), per pixel
 * in VTK order (row 0 at the bottom): the triangle (-1 for none) and the
 * barycentric weights of its 2nd and 3rd vertex, the point, whether the
 * projector lights it, the cosine of the light's incidence (0 where unlit),
 * the albedo, the region, and where the point lies in the projector image
 * (pixels, row 0 at the top).
 */
struct ARTICULATESIMULATION_EXPORT SurfaceView
{
  int Width = 0, Height = 0;
  std::vector<int> Triangle;
  std::vector<float> B1, B2;
  std::vector<Vector3> Point;
  std::vector<std::uint8_t> Lit;
  std::vector<float> Incidence, Albedo, ProjectorU, ProjectorV;
  std::vector<std::uint8_t> Region;
};

ARTICULATESIMULATION_EXPORT SurfaceView ViewSurface(const std::vector<Vector3>& points,
  const std::vector<Triangle>& triangles, const std::vector<int>& regions, const std::vector<double>& albedo,
  const ScannerGeometry& geometry);
/// The same into `view`, reusing its memory (the pattern level views the face
/// six times a frame: no allocation churn between threads).
ARTICULATESIMULATION_EXPORT void ViewSurface(const std::vector<Vector3>& points,
  const std::vector<Triangle>& triangles, const std::vector<int>& regions, const std::vector<double>& albedo,
  const ScannerGeometry& geometry, SurfaceView& view);

/**
 * One scan frame of a mesh given in camera coordinates (mm). Regions and
 * albedo are per vertex (FaceRegion codes; albedo in [0, 1]).
 */
ARTICULATESIMULATION_EXPORT ScanFrame SimulateScanFrame(const std::vector<Vector3>& points,
  const std::vector<Triangle>& triangles, const std::vector<int>& regions, const std::vector<double>& albedo,
  const ScannerGeometry& geometry, const ScanOptions& options = {});
/// The scan frame of a surface already viewed (ViewSurface).
ARTICULATESIMULATION_EXPORT ScanFrame SimulateScanFrame(const SurfaceView& view, const ScanOptions& options = {});

struct ARTICULATESIMULATION_EXPORT CameraOptions
{
  double Noise = 1.5;   ///< grey levels, standard deviation, after the blur
  double Ambient = 0.15; ///< share of light that is not the projector's
  double Defocus = 0.6; ///< Gaussian blur of the image, pixels (standard deviation); 0: none
  unsigned Seed = 0;
};

/**
 * The camera image (8 bits, VTK order, upright) of a surface lit by the
 * projector showing `pattern` (projector pixels, row 0 at the top, grey
 * values 0-255, as RenderPattern makes them): Lambertian, I = 255 albedo
 * (ambient + (1 - ambient) incidence pattern / 255), the pattern sampled
 * bilinearly where each point lies in the projector, projector shadows dark
 * but for the ambient light, slight defocus, camera noise, 8-bit rounding.
 */
ARTICULATESIMULATION_EXPORT std::vector<std::uint8_t> RenderCameraImage(const SurfaceView& view,
  const std::vector<float>& pattern, int projectorWidth, int projectorHeight, const CameraOptions& options = {});

/// Albedo of a face region when the mesh has none: skin, lips a little
/// darker, white teeth, a dark mouth cavity.
ARTICULATESIMULATION_EXPORT double DefaultAlbedo(int region);

/**
 * A scan frame as vtkImageData (DESIGN.md section 3): Texture, Valid,
 * Coordinates and the truth arrays TrueCoordinates, TrueCorrespondence,
 * TrueRegion, Shadow.
 */
ARTICULATESIMULATION_EXPORT void ScanFrameToImage(const ScanFrame& frame, vtkImageData* image);
} // namespace articulate

#endif
