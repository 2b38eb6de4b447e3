/**
 * @file GLTFMorphAnimation.h
 * @brief A mesh with morph targets and a morph-weight animation as glTF 2.0 binary (.glb), and back.
 *
 * The plain kernel under vtkGLTFAnimationWriter and vtkGLTFAnimationReader.
 * One node, one mesh of one indexed triangle primitive (POSITION, NORMAL,
 * optional COLOR_0), its morph targets (POSITION and NORMAL displacements,
 * and COLOR_0 changes where a target has them, which glTF 2.0 allows and
 * three.js plays,
 * named in `mesh.extras.targetNames`, which Blender and three.js read) and
 * one animation whose LINEAR sampler drives the node's `weights`. Floats are
 * 32-bit (glTF has no doubles); indices are 16-bit when the mesh has fewer
 * than 65,536 vertices. Written as the specification asks for a file that
 * the Khronos validator passes without warnings: 4-byte aligned chunks and
 * views, min/max on POSITION and the animation's input, unit normals,
 * bufferView targets on vertex and index data only.
 *
 * Decode reads the same layout from any writer (interleaved views,
 * normalized byte and short colours, 8/16/32-bit indices); other structures
 * are refused with the reason. Not wrapped: a plain C++ helper of Export.
 */
#ifndef GLTFMorphAnimation_h
#define GLTFMorphAnimation_h

#include "ArticulateExportModule.h" // For export macro

#include <cstdint> // For std::uint32_t
#include <string>  // For std::string
#include <vector>  // For std::vector

namespace articulate
{
namespace gltf
{
struct ARTICULATEEXPORT_EXPORT MorphTarget
{
  std::string Name;
  std::vector<float> Positions; ///< 3 per vertex: displacement at weight 1
  std::vector<float> Normals;   ///< 3 per vertex (may be empty)
  std::vector<float> Colors;    ///< 3 per vertex: COLOR_0's change at weight 1 (may be empty)
};

struct ARTICULATEEXPORT_EXPORT MorphAnimation
{
  std::string Name = "face";
  std::string Generator;
  std::vector<float> Positions; ///< 3 per vertex
  std::vector<float> Normals;   ///< 3 per vertex, unit length (may be empty)
  std::vector<float> Colors;    ///< 3 per vertex in [0, 1] (may be empty)
  std::vector<std::uint32_t> Triangles; ///< 3 per triangle
  std::vector<MorphTarget> Targets;
  std::vector<float> Times;   ///< seconds, strictly increasing (may be empty: no animation)
  std::vector<float> Weights; ///< Times.size() x Targets.size(), row by row
  std::string ExtrasJSON;     ///< the node's `extras` (a JSON object, may be empty)
  std::vector<double> Matrix; ///< the node's 4 x 4 transform, column by column (empty: identity)

  std::size_t GetNumberOfVertices() const { return this->Positions.size() / 3; }
  /// The positions at keyframe i: base + sum_k w_ik target_k.
  std::vector<float> PositionsAt(std::size_t keyframe) const;
};

/// The .glb bytes; std::invalid_argument when sizes do not agree.
ARTICULATEEXPORT_EXPORT std::string Encode(const MorphAnimation& animation);

/// A .glb's content; std::runtime_error with the reason when it is not one or
/// not of the layout above.
ARTICULATEEXPORT_EXPORT MorphAnimation Decode(const std::string& bytes);
} // namespace gltf
} // namespace articulate

#endif
