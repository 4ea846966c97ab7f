#pragma once
// Internal to furrow_mesh: a glTF file's animations as furrow::mesh::Animation values.
#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/write_mesh.h"
#include "gltf_context.h"

#include <vector>

namespace furrow::mesh::detail {

/// Channels that target the skin's joint nodes (rotation / translation / scale) become JointTracks,
/// "weights" channels on the mesh node a MorphWeightTrack. LINEAR and STEP samplers are read;
/// CUBICSPLINE channels, channels on other nodes and animations left empty are skipped with a
/// warning. Errors (MeshFileError): samplers or accessors out of range, wrong accessor types,
/// times and values of different lengths.
std::vector<Animation> readGltfAnimations(const GltfContext& ctx, const Skeleton& skeleton, int mesh_node, int target_count,
                                          Warnings& warnings);

}  // namespace furrow::mesh::detail
