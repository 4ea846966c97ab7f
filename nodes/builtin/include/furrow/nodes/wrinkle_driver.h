#pragma once
// WrinkleDriver ("wrinkleDriver", version 1): each line's skin shrink ratio S from the bend of
// the joint that drives it (paper Eq. 7-8 as read in docs/method.md#joint-driver) — the
// jointAngleDriver of every line of a line set at once, fed by the skeleton and the pose.
//
// Reads:    lineSet (LineSet: per line its driving `joint`, the `parentJoint` it bends against
//           (default: the skeleton parent) and its points lifted onto the base mesh), skeleton,
//           pose, mode / measure / width (as jointAngleDriver; width 0 = each line's 2 A).
// Computes: per line: shrink (S, the mean of S over the line's points: a line has one depth, so
//           its morph target has one weight), angle (the bend theta, radians), side (1 inner /
//           -1 outer / 0 straight, from the sign of the summed point sides). A line without a
//           joint gets S = 1. One compute sets all three (furrow::profile::jointShrinkRatios).
// Affects:  every input affects every output; a pose change recomputes this node and its readers.
// Errors:   naming the line: an unknown joint or parent joint, a joint without a parent in a flat
//           rig (give "parentJoint"), a line set built without a base mesh (no rest points);
//           the kernel's errors (non-rigid joint transforms, S <= 0) with the line's name.
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct LineSetObject;
struct SkeletonObject;
struct PoseObject;

class WrinkleDriver final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<LineSetObject> lineSet{"lineSet"};
    static constexpr graph::ObjectInput<SkeletonObject> skeleton{"skeleton"};
    static constexpr graph::ObjectInput<PoseObject> pose{"pose"};
    static constexpr graph::Input<std::string> mode{"mode"};
    static constexpr graph::Input<std::string> measure{"measure"};
    static constexpr graph::Input<double> width{"width"};
    static constexpr graph::Output<std::vector<double>> shrink{"shrink"};
    static constexpr graph::Output<std::vector<double>> angle{"angle"};
    static constexpr graph::Output<std::vector<graph::Int>> side{"side"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
