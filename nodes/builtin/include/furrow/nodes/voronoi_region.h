#pragma once
// VoronoiRegion ("voronoiRegion", version 1): the deformation region of every line group.
//
// Reads:    lineSet (LineSet), levels (contour levels in units of a: x / a), arcTolerance
//           (chord error of arcs, as a fraction of a).
// Computes: regions (a Regions object: per group the segment Voronoi diagram, the region
//           boundary polygons with holes, the offset contours, the nearest-site index;
//           furrow::region::buildRegion), groupCount, rebuiltGroups (the groups computed anew by
//           this evaluation).
// Incremental: a group whose line ids, options and the line fields a region reads
//           (region::sameRegionInputs: name, points, a0, reach, sigma) are unchanged since the
//           previous evaluation reuses its previous region: moving one line rebuilds its group
//           only, editing h0, taper, a joint, gain or depthLimit rebuilds none, and a group
//           renumbered by an edit elsewhere (a line added that joins two groups, a group gone)
//           keeps its region (Region::group then still names the index it was built for;
//           downstream nodes take a group's index from its position in Regions). The result is
//           identical either way (buildRegion is deterministic; downstream nodes read those
//           other fields from the current line set, Regions::lines).
// Affects:  every input affects every output.
// Errors:   bad levels or tolerance; a region boundary that cannot be closed.
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct LineSetObject;
struct RegionsObject;

class VoronoiRegion final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<LineSetObject> lineSet{"lineSet"};
    static constexpr graph::Input<std::vector<double>> levels{"levels"};
    static constexpr graph::Input<double> arcTolerance{"arcTolerance"};
    static constexpr graph::ObjectOutput<RegionsObject> regions{"regions"};
    static constexpr graph::Output<graph::Int> groupCount{"groupCount"};
    static constexpr graph::Output<std::vector<graph::Int>> rebuiltGroups{"rebuiltGroups"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
