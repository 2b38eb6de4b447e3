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
 * cannot be read, has no polygons or NaN coordinates is an error naming it.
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

protected:
  vtkFaceMeshReader();
  ~vtkFaceMeshReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  std::string ErrorMessage;

private:
  vtkFaceMeshReader(const vtkFaceMeshReader&) = delete;
  void operator=(const vtkFaceMeshReader&) = delete;
};

#endif
