#pragma once
// Pose ("pose", version 1): the skeleton's pose at the evaluation context's frame.
//
// Reads:    skeleton (Skeleton), file (a pose JSON file, a single pose or a keyed animation, see
//           nodes/animation/README.md; or a .glb / .gltf whose skin has the skeleton's joints: its
//           animation `animation` (default the first) is sampled at the context TIME, glTF LINEAR /
//           STEP semantics; "" = the rest pose), joints (JSON object: a host's
//           overrides, {"<joint>": {"rotation": [x, y, z, w], "translation": [x, y, z]}}, applied
//           over the file's sample), space (local: the overrides replace the joint node's local
//           rotation / translation, glTF channel semantics; model: they are the joint's model-space
//           rotation / origin, converted by furrow::animation::setModelSpaceJoints), and the
//           context frame (the file is sampled there: slerp / lerp between keys, clamped at the
//           ends).
// Computes: pose (a Pose object), keyCount (keys in the file, 0 without one), firstFrame and
//           lastFrame (the file's key range, in frames; glTF key times times the context fps).
// Affects:  every input affects every output; `pose` is time dependent, so a frame change
//           recomputes this node and what reads the pose, nothing else.
// Caching:  the parsed file is reused from the previous compute while the path, the file's
//           modification time and the skeleton are the same.
// Errors:   a missing or malformed file, an unknown joint, a non-unit rotation, NaN (naming the
//           file or plug, key and joint).
// Threading: compute is const; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct SkeletonObject;
struct PoseObject;

class PoseNode final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<SkeletonObject> skeleton{"skeleton"};
    static constexpr graph::Input<std::string> file{"file"};
    static constexpr graph::Input<std::string> animation{"animation"};
    static constexpr graph::Input<graph::Json> joints{"joints"};
    static constexpr graph::Input<std::string> space{"space"};
    static constexpr graph::ObjectOutput<PoseObject> pose{"pose"};
    static constexpr graph::Output<graph::Int> keyCount{"keyCount"};
    static constexpr graph::Output<double> firstFrame{"firstFrame"};
    static constexpr graph::Output<double> lastFrame{"lastFrame"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
