/**
 * @file vtkFaceMesh.h
 * @brief The virtual actor's face: the built-in head, or a user's mesh file.
 */
#ifndef vtkFaceMesh_h
#define vtkFaceMesh_h

#include "ArticulateSimulationModule.h" // For export macro
#include "vtkParametricHead.h"          // For ParametricHead

#include <string> // For std::string

namespace articulate
{
/**
 * The built-in head when meshFile is empty; else the mesh (.obj, .ply, .vtp)
 * rigged by its landmark map (ParametricHead::FromMesh). Throws
 * std::runtime_error "FILE: reason".
 */
ARTICULATESIMULATION_EXPORT ParametricHead LoadFace(const std::string& meshFile, const std::string& landmarkFile);
} // namespace articulate

#endif
