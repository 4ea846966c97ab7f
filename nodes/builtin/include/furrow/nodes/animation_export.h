#pragma once
// Export of evaluated frames as one animated glTF (what `furrow eval --frames A:B --out x.glb` writes).
//
// The file holds the REST merged mesh with its skin and skeleton, one morph target per wrinkle
// channel (furrow::animation::wrinkleChannels: a whole line when its depth is the same along it at
// every frame, else one per depth station of the line; each target the displacement per unit
// depth in rest space times the station's interpolation weight, wrinkleMorphTargets) and one
// animation: every joint component that any frame's pose sets, keyed at every frame (LINEAR), and
// the morph weights = each channel's depth h(t) at every frame. A viewer plays
// skin(p0 + sum_c h_c u_c) = skin(p0 + h(v) u(v)): exactly the restSpace wrinkle mode with linear
// blend skinning, depth along the lines included.
#include "furrow/nodes/objects.h"

#include <filesystem>
#include <vector>

namespace furrow::nodes {

struct AnimationExportOptions {
  double fps = 24.0;                     ///< key time = frame / fps (seconds), as the graph's context
  std::string animationName = "furrow";  ///< the glTF animation's name
};

/// Inputs: frames, in increasing frame order (PosedMeshObject::pose->frame strictly increasing),
/// all of one rest mesh and one wrinkle binding (or all without a deformation), with a skinned
/// rest mesh. Output: the file at `path` (.glb or .gltf), deterministic (byte-identical for the
/// same frames). Errors: std::invalid_argument naming the frame that differs (rest mesh, binding,
/// skeleton) or is out of order; MeshFileError if the file cannot be written.
/// Returns the number of morph targets written (the wrinkle channels).
/// Complexity O(N * channels + frames * (joints + depth stations)).
size_t writeAnimatedGltf(const std::filesystem::path& path, const std::vector<std::shared_ptr<const PosedMeshObject>>& frames,
                         const AnimationExportOptions& options = {});

/// One evaluated frame as a static mesh: the posed positions and normals over the rest mesh's
/// triangles and UVs, without skin (glTF or OBJ by the extension). Errors as writeGltf / writeObj.
void writePosedMesh(const std::filesystem::path& path, const PosedMeshObject& frame);

}  // namespace furrow::nodes
