/**
 * @file FaceMesh.h
 * @brief The virtual actor's face: the built-in head, or a user's mesh file.
 */
#ifndef FaceMesh_h
#define FaceMesh_h

#include "ArticulateSimulationModule.h" // For export macro
#include "ParametricHead.h"          // For ParametricHead

#include <string> // For std::string

namespace articulate
{
/**
 * The built-in head when meshFile is empty; else the mesh (.obj, .ply, .vtp)
 * smoothed by `subdivisions` levels of OpenSubdiv subdivision (Loop for
 * triangle meshes, Catmull-Clark otherwise; a vertex keeps its id, so the
 * landmark map still holds) and rigged by its landmark map
 * (ParametricHead::FromMesh); either made the identity `shape`
 * (FaceShape.h; the default leaves it as it is). Throws std::runtime_error
 * "FILE: reason".
 */
ARTICULATESIMULATION_EXPORT ParametricHead LoadFace(const std::string& meshFile, const std::string& landmarkFile,
  int subdivisions = 2, const FaceShape& shape = FaceShape());

/**
 * The identity of a simulator option: empty for the built-in actor, a
 * number for a seeded draw (DrawFaceShape), else a JSON file of parameters
 * (FaceShape::ToJSON). Throws std::runtime_error naming what is wrong.
 */
ARTICULATESIMULATION_EXPORT FaceShape FaceShapeOf(const std::string& seedOrFile);

/**
 * Uniform subdivision with OpenSubdiv: the refined points and polygons. The
 * first points are the refined positions of the original ones, in order.
 */
ARTICULATESIMULATION_EXPORT void SubdivideMesh(std::vector<ParametricHead::Point>& points,
  std::vector<std::vector<long long>>& polygons, int levels);
} // namespace articulate

#endif
