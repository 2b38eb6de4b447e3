/**
 * @file SurfaceDefects.h
 * @brief What a user's face or head mesh can have wrong as a surface: polygons without area, non-manifold edges.
 *
 * The identity fit (IdentityFit.h) and the transfer work on the mesh's
 * vertices and their normals, so a surface whose polygons have no area (all
 * its vertices on one point or one line: a broken export) gives nothing to
 * fit, and is refused by vtkFaceMeshReader; a few such polygons, or edges
 * shared by more than two polygons (a scan's fins, two shells glued along a
 * seam), still fit, and are said.
 */
#ifndef SurfaceDefects_h
#define SurfaceDefects_h

#include "ArticulateModelModule.h" // For export macro

#include "vtkType.h" // For vtkIdType

class vtkPolyData;

namespace articulate
{
struct ARTICULATEMODEL_EXPORT SurfaceDefects
{
  vtkIdType Polygons = 0;
  /// Polygons whose area is below 1e-12 of the squared bounding-box diagonal.
  vtkIdType Degenerate = 0;
  /// Edges shared by more than two polygons.
  vtkIdType NonManifoldEdges = 0;
};

/// The polygons of `mesh` (fan-triangulated for their area) and their edges.
ARTICULATEMODEL_EXPORT SurfaceDefects FindSurfaceDefects(vtkPolyData* mesh);
} // namespace articulate

#endif
