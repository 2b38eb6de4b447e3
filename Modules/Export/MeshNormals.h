/**
 * @file MeshNormals.h
 * @brief Vertex normals of a triangle mesh (area-weighted), and which way it faces.
 *
 * For the exporters, which write 32-bit floats: glTF wants unit normals, and
 * a winding that makes the front of the face its outside. Not wrapped: a
 * plain C++ helper of Export.
 */
#ifndef MeshNormals_h
#define MeshNormals_h

#include "ArticulateExportModule.h" // For export macro

#include <cstdint> // For std::uint32_t
#include <vector>  // For std::vector

namespace articulate
{
/**
 * Unit normals (3 per vertex): the sum of the adjacent triangles' normals
 * weighted by their area, by the right-hand rule. A vertex of no triangle
 * (or only degenerate ones) gets +z.
 */
ARTICULATEEXPORT_EXPORT std::vector<float> VertexNormals(
  const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles);

/// Whether the surface, by its winding, faces away from the origin (where
/// the corpus's camera is) rather than towards it, area-weighted.
ARTICULATEEXPORT_EXPORT bool FacingAwayFromOrigin(
  const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles);
} // namespace articulate

#endif
