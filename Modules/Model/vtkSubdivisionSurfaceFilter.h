/**
 * @class   vtkSubdivisionSurfaceFilter
 * @brief   Smooths a mesh by uniform subdivision (OpenSubdiv: Loop for triangles, Catmull-Clark for quads), point arrays included.
 *
 * Every point array (a model's `PC01`... components, `MeanTexture`,
 * `Region`, expression vectors; a face's `Texture`) is refined with the same
 * weights as the points (ArticulateSubdivision.h), since subdivision is
 * linear: the refined model reconstructs exactly the refined faces,
 * s'(a) = W s(a). Field data are passed on. For display and export (smooth
 * faces in glTF, video, mesh files); project recordings with the original
 * model, whose reduced components are orthonormal (Eq. 8.14). Boundaries (the
 * face's outline, mouth, eyes) stay smooth curves. Levels 0 passes the mesh
 * through; each level has four times the faces.
 */
#ifndef vtkSubdivisionSurfaceFilter_h
#define vtkSubdivisionSurfaceFilter_h

#include "ArticulateModelModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class ARTICULATEMODEL_EXPORT vtkSubdivisionSurfaceFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSubdivisionSurfaceFilter* New();
  vtkTypeMacro(vtkSubdivisionSurfaceFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Levels of subdivision (default 1, at most 4: 256 times the faces).
  vtkSetClampMacro(Levels, int, 0, 4);
  vtkGetMacro(Levels, int);
  ///@}

  vtkGetCharFromStdStringMacro(ErrorMessage);

protected:
  vtkSubdivisionSurfaceFilter() = default;
  ~vtkSubdivisionSurfaceFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Levels = 1;
  std::string ErrorMessage;

private:
  vtkSubdivisionSurfaceFilter(const vtkSubdivisionSurfaceFilter&) = delete;
  void operator=(const vtkSubdivisionSurfaceFilter&) = delete;
};

#endif
