#pragma once
// Merge ("merge", version 1): the region meshes put into the base mesh (paper Fig. 5).
//
// Reads:    mesh (the base Mesh, with UVs, normals and optional skin), regionMeshes
//           (RegionMeshes, in the base mesh's UV space), lift (pn: positions on the PN-triangle
//           surface of the base normals; flat: on the base triangles), distance (skin: the
//           profile's x0 measured on the rest surface; uv: UV distance * sigma), cutMargin and clipMargin
//           (times the region boundary's median edge length), clipFadeLength (model units; 0 =
//           the line's reach).
// Computes: merged (a MergedMesh object: the watertight merged mesh with per-vertex wrinkle
//           attributes and origins; furrow::merge::mergeRegions), vertexCount, addedVertices,
//           removedVertices, clippedGroups (groups clipped at their chart boundary),
//           rebuiltGroups (the groups merged anew by this evaluation).
// Incremental: a group whose region and region mesh are the objects merged last time (remesh
//           keeps an unchanged group's mesh), on the same base mesh with the same options, keeps
//           its clip, cut and lifted vertices (merge::mergeRegionsReusing); only the numbering,
//           joining and band triangulation run again over every group. The result is
//           bit-identical to a merge from scratch (tests/nodes/merge_node_test.cpp).
// Affects:  every input affects every output. A pose never reaches this node: the merged
//           topology is fixed at bind time.
// Errors:   a line outside every UV chart, a group across two charts, a mesh without UVs or
//           normals (furrow/merge/merge_regions.h).
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

class Merge final : public graph::Node {
 public:
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
