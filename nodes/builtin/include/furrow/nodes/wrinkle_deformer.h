#pragma once
// WrinkleDeformer ("wrinkleDeformer", version 1): the wrinkle displacement of one frame
// (docs/method.md#displacement-at-a-pose). A wrinkle vertex v of line l, at rest distance x0 from
// its site, moves by
//     h_l(t) * phi(x0 / a0_l) * taper(v) * n0(v)
// with h_l from wrinkleSolver, a0 the line's REST half-width, n0 the rest normal and taper the
// smoothstep fade over the line's taper length at free line ends (ends not joined to another
// line) times the merge's clip fade at chart clips.
//
// Reads:    merged (MergedMesh: per-vertex line, x0, rest normal, arc length, clip fade; its line
//           set gives a0, reach, taper, the junctions and the depth stations), depth (h per depth
//           station, or per line: the same h at all its stations), mode (restSpace:
//           added in rest space before skinning — what the glTF export's morph targets play;
//           skinnedNormal: added after skinning along the skinned, renormalised normal, exactly
//           h phi deep whatever the skin blend, but no glTF viewer can play it).
// Computes: binding (WrinkleBinding: w = phi taper and u = w n0 per vertex, normal deltas; depends
//           on `merged` only), deformation (WrinkleDeformation: binding + depths + mode, which the
//           skin node applies in the same pass as skinning, in the order `mode` says), maxDepth.
// Affects:  merged -> everything; depth and mode -> deformation, maxDepth.
// Caching:  the binding is reused from the previous compute while `merged` is the same object, so
//           a pose change costs O(lines) here.
// Errors:   a depth array whose size is neither the station count nor the line count, negative
//           or NaN depths (naming the line); binding errors (naming the vertex).
// Threading: compute is const; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct MergedMeshObject;
struct WrinkleBindingObject;
struct WrinkleDeformationObject;

class WrinkleDeformer final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<MergedMeshObject> merged{"merged"};
    static constexpr graph::Input<std::vector<double>> depth{"depth"};
    static constexpr graph::Input<std::string> mode{"mode"};
    static constexpr graph::ObjectOutput<WrinkleBindingObject> binding{"binding"};
    static constexpr graph::ObjectOutput<WrinkleDeformationObject> deformation{"deformation"};
    static constexpr graph::Output<double> maxDepth{"maxDepth"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
