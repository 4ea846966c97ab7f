#pragma once
// Skin ("skin", version 1): the posed mesh — skinning of a rest mesh by the pose, with the
// frame's wrinkle displacement applied in the same pass (before skinning in restSpace mode,
// along the skinned normal after it in skinnedNormal mode; wrinkleDeformer.h).
//
// Reads:    restMesh (a Mesh or MergedMesh with skin weights and normals), skeleton, pose,
//           deformation (optional WrinkleDeformation of the same mesh; unconnected = bare
//           skinning), method (lbs: linear blend, what glTF viewers play; dqs: dual quaternions),
//           wrinkleNormals (perturb the normals by the wrinkle's slope), foldGuard (default on:
//           lower the depth of the depth stations around any triangle the wrinkle would turn over
//           while bare skinning leaves it the right way up; furrow/animation/fold_guard.h),
//           foldRelease (default 0.25, in [0, 1]: a triangle bare skinning squeezes below this
//           share of its rest area holds the depth down less and less as it nears its fold, so the
//           depth does not jump when it folds; 0: held down fully until it folds).
// Computes: mesh (PosedMesh: N x 3 positions and unit normals over the rest mesh's topology, UVs
//           and skin, which it shares; the pose and deformation that made it, and the depths
//           applied after the fold guard, which an animated export plays); foldGuardCapped (depth
//           stations lowered this frame); foldGuardUnresolved (triangles the guard's passes left
//           turned over, 0 in every test; above 0 it also warns). One fused pass per frame, plus one over the wrinkle
//           triangles' vertices for the guard (furrow::animation::FrameEvaluator).
// Affects:  every input affects `mesh`.
// Caching:  the prepared evaluator (rest data, compacted wrinkle arrays) is reused from the
//           previous compute while mesh, skeleton, binding, method, wrinkleNormals, foldGuard and
//           foldRelease are the same, so a pose change costs FK + one pass over the vertices; the
//           previous frame's position / normal arrays are reused when no one but the graph holds
//           that frame.
// Errors:   foldRelease outside [0, 1] (naming the plug; also when connected), a mesh without
//           skin or normals, a joint index outside the skeleton, a deformation bound to another
//           mesh, an invalid pose (NaN, non-unit rotation: naming the joint).
// Threading: compute is const; the cached evaluator is used under a mutex (graph.h: one compute
//           per graph at a time; the lock guards graphs that share published objects).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct SkeletonObject;
struct PoseObject;
struct WrinkleDeformationObject;
struct PosedMeshObject;

class Skin final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::ObjectInput<graph::Object> restMesh{"restMesh"};
    static constexpr graph::ObjectInput<SkeletonObject> skeleton{"skeleton"};
    static constexpr graph::ObjectInput<PoseObject> pose{"pose"};
    static constexpr graph::ObjectInput<WrinkleDeformationObject> deformation{"deformation"};
    static constexpr graph::Input<std::string> method{"method"};
    static constexpr graph::Input<bool> wrinkleNormals{"wrinkleNormals"};
    static constexpr graph::Input<bool> foldGuard{"foldGuard"};
    static constexpr graph::Input<double> foldRelease{"foldRelease"};
    static constexpr graph::ObjectOutput<PosedMeshObject> mesh{"mesh"};
    static constexpr graph::Output<graph::Int> foldGuardCapped{"foldGuardCapped"};
    static constexpr graph::Output<graph::Int> foldGuardUnresolved{"foldGuardUnresolved"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
