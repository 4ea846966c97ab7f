#pragma once
// JointAngleDriver ("jointAngleDriver", version 1): skin shrink ratio S per wrinkle point from
// the bend of one joint (paper Eq. 7-8 as read in docs/method.md#joint-driver).
//
// Reads:    the world transforms of the joint and of its parent at rest and now (parentRest,
//           jointRest, parentCurrent, jointCurrent: rigid 4x4 matrices), the wrinkle points in rest
//           space (points), mode (ratio: S = beta'/beta on the point's side; arcLength:
//           S = 1 -/+ d theta / width), width (model units, arcLength mode), measure (swing: the
//           swing of a swing-twist split about the bone, ignoring twist; axisAngle: the whole
//           relative rotation), childBoneAxis (the bone direction in the joint's frame; zero =
//           from parent to joint at rest).
// Computes: shrink (S per point), side (1 inner / -1 outer / 0 none per point), angle (the bend
//           theta in radians), axis (the bend axis, rest space). One compute sets all four
//           (furrow::profile::jointShrinkRatios).
// Affects:  every input affects every output; a pose change (the current transforms) thus
//           recomputes this node and what reads it, nothing upstream.
// Errors:   non-rigid or non-finite transforms, a 180-degree fold, S <= 0 at a point (named by
//           index); S is never clamped.
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

class JointAngleDriver final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::Input<graph::Mat4> parentRest{"parentRest"};
    static constexpr graph::Input<graph::Mat4> jointRest{"jointRest"};
    static constexpr graph::Input<graph::Mat4> parentCurrent{"parentCurrent"};
    static constexpr graph::Input<graph::Mat4> jointCurrent{"jointCurrent"};
    static constexpr graph::Input<std::vector<graph::Vec3>> points{"points"};
    static constexpr graph::Input<std::string> mode{"mode"};
    static constexpr graph::Input<double> width{"width"};
    static constexpr graph::Input<std::string> measure{"measure"};
    static constexpr graph::Input<graph::Vec3> childBoneAxis{"childBoneAxis"};
    static constexpr graph::Output<std::vector<double>> shrink{"shrink"};
    static constexpr graph::Output<std::vector<graph::Int>> side{"side"};
    static constexpr graph::Output<double> angle{"angle"};
    static constexpr graph::Output<graph::Vec3> axis{"axis"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
