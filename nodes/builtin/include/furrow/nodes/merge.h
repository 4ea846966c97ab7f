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

struct MeshObject;
struct RegionMeshesObject;
struct MergedMeshObject;

class Merge final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<MeshObject> mesh{"mesh"};
    static constexpr graph::ObjectInput<RegionMeshesObject> regionMeshes{"regionMeshes"};
    static constexpr graph::Input<std::string> lift{"lift"};
    static constexpr graph::Input<std::string> distance{"distance"};
    static constexpr graph::Input<double> cutMargin{"cutMargin"};
    static constexpr graph::Input<double> clipMargin{"clipMargin"};
    static constexpr graph::Input<double> clipFadeLength{"clipFadeLength"};
    static constexpr graph::ObjectOutput<MergedMeshObject> merged{"merged"};
    static constexpr graph::Output<graph::Int> vertexCount{"vertexCount"};
    static constexpr graph::Output<graph::Int> addedVertices{"addedVertices"};
    static constexpr graph::Output<graph::Int> removedVertices{"removedVertices"};
    static constexpr graph::Output<std::vector<graph::Int>> clippedGroups{"clippedGroups"};
    static constexpr graph::Output<std::vector<graph::Int>> rebuiltGroups{"rebuiltGroups"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
