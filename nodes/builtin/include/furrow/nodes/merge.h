#pragma once
// Merge ("merge", version 1): the region meshes put into the base mesh (paper Fig. 5).
//
// Reads:    mesh (the base Mesh, with UVs, normals and optional skin), regionMeshes
//           (RegionMeshes, in the base mesh's UV space), lift (pn: positions on the PN-triangle
//           surface of the base normals; flat: on the base triangles), cutMargin and clipMargin
//           (times the region boundary's median edge length), clipFadeLength (model units; 0 =
//           the line's reach).
// Computes: merged (a MergedMesh object: the watertight merged mesh with per-vertex wrinkle
//           attributes and origins; furrow::merge::mergeRegions), vertexCount, addedVertices,
//           removedVertices, clippedGroups (groups clipped at their chart boundary).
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
