/**
 * @class   vtkFaceMeshReader
 * @brief   Reads a face or head mesh (.vtp, .ply, .obj) keeping the file's vertex ids.
 *
 * A landmark map names a mesh's vertices by their ids in the file, so the
 * ids must stay the file's: OBJ files are read here rather than by
 * vtkOBJReader, which splits a vertex for every texture coordinate it has
 * (only `v` and `f` lines matter; "v", "v/vt", "v//vn", "v/vt/vn", 1-based or
 * negative from the end). VTP (with its arrays and field data, such as the
 * simulator's `LandmarkMap`) and PLY go through VTK's readers. A file that
 * cannot be read, has no polygons or NaN coordinates is an error naming it,
 * and so is a degenerate surface (more than half its polygons without area,
 * SurfaceDefects.h); non-manifold edges are a warning (GetWarning), fewer
 * polygons without area are not (slivers, a grid's poles).
 */
#ifndef vtkFaceMeshReader_h
#define vtkFaceMeshReader_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkFaceMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFaceMeshReader* New();
  vtkTypeMacro(vtkFaceMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// The last error as one line "FILE: reason".
  vtkGetCharFromStdStringMacro(ErrorMessage);

  /// After a read: "FILE: N edges are shared by more than two polygons
  /// (non-manifold)[; M of P polygons have no area]; used as given", or empty.
  vtkGetCharFromStdStringMacro(Warning);

  /// The share of a mesh's polygons without area above which it is refused (0.5).
  static double GetMaximumDegenerateShare();

protected:
  vtkFaceMeshReader();
  ~vtkFaceMeshReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ErrorMessage;
  std::string Warning;

private:
  vtkFaceMeshReader(const vtkFaceMeshReader&) = delete;
  void operator=(const vtkFaceMeshReader&) = delete;
};

#endif
