#pragma once
// WrinkleDeformer ("wrinkleDeformer", version 1): the wrinkle displacement of one frame
// (docs/method.md#displacement-at-a-pose). A wrinkle vertex v of line l, at rest distance x0 from
// its site, moves by
//     h_l(t) * phi(x0 / a(v); A_l / a(v)) * taper(v) * n0(v)
// with h_l from wrinkleSolver, a(v) the REST half-width (the line's a0; near a point where lines
// meet, the mean of their a0 there, fading back to each line's own over widthBlend a0 along it),
// A_l the line's reach, n0 the rest normal and taper the smoothstep fade over the line's taper
// length at free line ends (ends not joined to another line) times the merge's clip fade at
// chart clips.
//
// Reads:    merged (MergedMesh: per-vertex line, x0, rest normal, arc length, clip fade; its line
//           set gives a0, reach, taper, the junctions and the depth stations), depth (h per depth
//           station, or per line: the same h at all its stations), mode (restSpace:
//           added in rest space before skinning — what the glTF export's morph targets play;
//           skinnedNormal: added after skinning along the skinned, renormalised normal, exactly
//           h phi deep whatever the skin blend, but no glTF viewer can play it; posedDistance: as
//           skinnedNormal with phi evaluated each frame at the posed distance from the line and
//           the posed skin's own compression across it, animation/posed_distance.h), widthBlend
//           (default 3: lines that meet share their crease width at the meeting point, fading
//           back over 3 a0; 0: off).
// Computes: binding (WrinkleBinding: w = phi taper and u = w n0 per vertex, normal deltas, and,
//           once `mode` has been posedDistance, that mode's line samples and anchors located on
//           the region: half the bind's cost, left out until a graph asks for the mode),
//           deformation (WrinkleDeformation: binding + depths + mode, which the skin node
//           applies in the same pass as skinning, in the order `mode` says), maxDepth.
// Affects:  merged, widthBlend -> everything; mode -> binding, deformation, maxDepth; depth ->
//           deformation, maxDepth.
// Warnings: a line whose shared width would reach 0.4 of its reach keeps that much there.
// Caching:  the binding is reused from the previous compute while `merged` is the same object,
//           `widthBlend` the same value and it holds what `mode` reads (a binding with the
//           posedDistance samples serves every mode), so a pose change costs O(lines) here.
// Errors:   widthBlend negative, NaN or above 1000; a depth array whose size is neither the
//           station count nor the line count, negative or NaN depths (naming the line); binding
//           errors (naming the vertex).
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
    static constexpr graph::Input<double> widthBlend{"widthBlend"};
    static constexpr graph::ObjectOutput<WrinkleBindingObject> binding{"binding"};
    static constexpr graph::ObjectOutput<WrinkleDeformationObject> deformation{"deformation"};
    static constexpr graph::Output<double> maxDepth{"maxDepth"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
