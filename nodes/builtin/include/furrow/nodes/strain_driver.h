#pragma once
// StrainDriver ("strainDriver", version 1): each line's skin shrink ratio S measured on a
// deformed copy of the base mesh (docs/method.md#strain-driver; kernel furrow/mesh/strain_shrink.h)
// instead of from a joint's bend. Same shrink / angle / side outputs as wrinkleDriver, so a rig
// swaps one for the other by reconnecting `solver.shrink`.
//
// Reads:    lineSet (LineSet built with a base mesh: wrinkleLines.mesh connected), restMesh (that
//           base mesh, a Mesh), deformedMesh (the same mesh deformed: a PosedMesh of it - a skin
//           node whose restMesh is the base mesh -, or a Mesh with its topology from a corrective
//           shape or a simulation), neighbourhood / sampleSpacing / smoothing (multiples of each
//           line's reach A = region::reachModel; StrainShrinkOptions).
// Computes: per line: shrink (S, the arc-length mean over the line's samples of the stretch of
//           the skin across the line), angle (pi |1 - S| radians: the bend the joint driver's
//           ratio mode would need for that S, so the two drivers' angle plugs compare), side (1
//           where S < 1 - 1e-5: compressed, the inner side of a bend; -1 where S > 1 + 1e-5:
//           stretched; 0 otherwise: a glTF skin's float32 inverse bind matrices alone move S by
//           up to ~1e-6 at the identity pose); stationShrink (S at every depth station of the
//           lineSet, the smoothed samples interpolated in arc length: S along the lines, what
//           wrinkleSolver.shrink takes for a depth that varies along a line); binding (the
//           samples and neighbourhoods, reused by the next compute while lineSet, restMesh and the
//           three options are the same objects / values, so a pose change costs one pass over the
//           neighbourhoods).
// Affects:  every input affects every output.
// Errors:   no restMesh / deformedMesh connected, a deformedMesh that is not a mesh or whose vertex
//           count or triangles differ from restMesh's, a line set built without a base mesh (no
//           UV chart per line), the kernel's errors (naming the line).
// Threading: compute is const; the binding is immutable once published (one compute per graph at
//           a time, graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct LineSetObject;
struct MeshObject;
struct StrainBindingObject;  // strain_driver.cpp: what output binding holds

class StrainDriver final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<LineSetObject> lineSet{"lineSet"};
    static constexpr graph::ObjectInput<MeshObject> restMesh{"restMesh"};
    static constexpr graph::ObjectInput<graph::Object> deformedMesh{"deformedMesh"};
    static constexpr graph::Input<double> neighbourhood{"neighbourhood"};
    static constexpr graph::Input<double> sampleSpacing{"sampleSpacing"};
    static constexpr graph::Input<double> smoothing{"smoothing"};
    static constexpr graph::Output<std::vector<double>> shrink{"shrink"};
    static constexpr graph::Output<std::vector<double>> stationShrink{"stationShrink"};
    static constexpr graph::Output<std::vector<double>> angle{"angle"};
    static constexpr graph::Output<std::vector<graph::Int>> side{"side"};
    static constexpr graph::ObjectOutput<StrainBindingObject> binding{"binding"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
