#pragma once
// Remesh ("remesh", version 2): a triangle mesh of every group's region (paper Fig. 4).
// Version 2 made `anisotropic` default on; a version-1 rig that does not set it loads with it off
// (the isotropic mesh it was made with).
//
// Reads:    regions (Regions), spacing (edge length along the lines, model units; 0 = a0 / 2 of
//           each line), growth (how fast triangles grow away from the line, per unit of x / a),
//           maxSize (upper bound of edge length in UV; 0 = none), angleBound (CGAL's bound B on
//           sin^2 of the smallest angle; 0.125 ~ 20.7 degrees, isotropic meshes only),
//           anisotropic (default on: edges along the lines `spacing` long, default 0.75 a0, across
//           them the level gaps, 40 % of the isotropic mesh's vertices on the sample hand; off:
//           isotropic Delaunay refinement to angleBound: docs/method.md#region-mesh).
// Computes: regionMeshes (a RegionMeshes object: per group UV vertices, triangles, per-vertex
//           nearest site and distance in UV and model units; furrow::region::remeshRegion), and
//           vertexCount, triangleCount, minAngle over all groups, rebuiltGroups.
// Incremental: a group whose region object is the one meshed last time (VoronoiRegion reuses
//           unchanged groups' regions) and whose options are unchanged keeps its mesh.
// Affects:  every input affects every output.
// Errors:   bad options (spacing < 0, growth < 0, angleBound outside (0, 0.125]); a rig whose
//           meshes would need more than kVertexBudget vertices in all (estimated before any
//           group is meshed; the message gives the estimate and the worst group).
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct RegionsObject;
struct RegionMeshesObject;

class Remesh final : public graph::Node {
 public:
  // Vertices of all region meshes of one rig together.
  static constexpr long kVertexBudget = 2'000'000;
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<RegionsObject> regions{"regions"};
    static constexpr graph::Input<double> spacing{"spacing"};
    static constexpr graph::Input<double> growth{"growth"};
    static constexpr graph::Input<double> maxSize{"maxSize"};
    static constexpr graph::Input<double> angleBound{"angleBound"};
    static constexpr graph::Input<bool> anisotropic{"anisotropic"};
    static constexpr graph::ObjectOutput<RegionMeshesObject> regionMeshes{"regionMeshes"};
    static constexpr graph::Output<graph::Int> vertexCount{"vertexCount"};
    static constexpr graph::Output<graph::Int> triangleCount{"triangleCount"};
    static constexpr graph::Output<double> minAngle{"minAngle"};
    static constexpr graph::Output<std::vector<graph::Int>> rebuiltGroups{"rebuiltGroups"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
