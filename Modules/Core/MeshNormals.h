/**
 * @file MeshNormals.h
 * @brief Vertex normals of a triangle mesh (area-weighted), and which way it faces.
 *
 * In 32-bit floats, as the exporters write them: glTF wants unit normals,
 * and a winding that makes the front of the face its outside; Model projects
 * the eyelid's motion onto them (EyelidMotion.h). Not wrapped: a plain C++
 * helper of Core.
 */
#ifndef MeshNormals_h
#define MeshNormals_h

#include "ArticulateCoreModule.h" // For export macro

#include <cstdint> // For std::uint32_t
#include <vector>  // For std::vector

namespace articulate
{
/**
 * Unit normals (3 per vertex): the sum of the adjacent triangles' normals
 * weighted by their area, by the right-hand rule. A vertex of no triangle
 * (or only degenerate ones) gets +z.
 */
ARTICULATECORE_EXPORT std::vector<float> VertexNormals(
  const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles);

/// Whether the surface, by its winding, faces away from the origin (where
/// the corpus's camera is) rather than towards it, area-weighted.
ARTICULATECORE_EXPORT bool FacingAwayFromOrigin(
  const std::vector<float>& positions, const std::vector<std::uint32_t>& triangles);
} // namespace articulate

#endif
