#pragma once
// Per-frame evaluation: rest mesh + wrinkle binding + pose + depths -> deformed positions and
// normals. Forward kinematics, the wrinkle displacement and skinning fused in one pass over the
// vertices, with every buffer allocated once (the outputs are only resized on the first call).

#include "furrow/animation/fold_guard.h"
#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/pose.h"
#include "furrow/animation/skinning.h"
#include "furrow/animation/wrinkle_displacement.h"
#include "furrow/mesh/skeleton.h"
#include "furrow/mesh/types.h"

#include <optional>

namespace furrow::animation {

struct FrameEvaluatorOptions {
  SkinningMethod skinning = SkinningMethod::LinearBlend;
  WrinkleMode wrinkle_mode = WrinkleMode::RestSpace;  ///< RestSpace is what the glTF export plays
  /// Perturb normals by the wrinkle (binding.normal_delta, if computed) before skinning.
  bool wrinkle_normals = true;
  double rigidity_tolerance = 1e-4;  ///< DQS only
  /// Cap the frame's depths so that the wrinkle turns over no triangle that bare skinning leaves
  /// the right way up (fold_guard.h). The capped depths are appliedDepths().
  bool fold_guard = true;
  FoldGuardOptions fold_guard_options;
};

/// Holds copies of the rest mesh, skeleton and binding plus scratch buffers. evaluate() is not
/// reentrant on one instance (use one evaluator per thread); results are deterministic.
class FrameEvaluator {
 public:
  /// binding: from bindWrinkles (+ computeWrinkleNormalDeltas for shading), or WrinkleBinding{}
  /// for none; rows of vertices with line -1 are ignored.
  /// Errors: InvalidPoseInput if the mesh has no skin or no normals, if a joint index is outside
  /// the skeleton, if the binding's vertex count differs from the mesh's or a line id is outside
  /// [-1, line_count), or in PosedDistance mode if the binding's posed_distance does not cover its
  /// wrinkle vertices (validatePosedDistanceBinding). A WrinkleBinding{} (no vertices) gets one
  /// depth entry per line.
  FrameEvaluator(mesh::TriangleMesh rest, mesh::Skeleton skeleton, WrinkleBinding binding,
                 const FrameEvaluatorOptions& options = {});

  /// Per frame. Positions (model units) and unit normals, N x 3 each:
  ///   RestSpace:     p = S(p0 + h u),          n = S_n(normalize(n0 + h delta))
  ///   SkinnedNormal: p = S(p0) + h w S_n(n0),  n = S_n(normalize(n0 + h delta))
  ///   PosedDistance: as SkinnedNormal with w measured on the bare posed mesh (posed_distance.h)
  /// S = the chosen skinning with the pose's skinning matrices, S_n its (renormalised) normal map.
  /// depths: one per depth entry of the binding (validateWrinkleDepths: one per line, or per depth
  /// station); an empty vector means all zero. With the fold guard on, the depths applied are
  /// first capped where the wrinkle would turn a triangle over (appliedDepths()).
  /// Errors: InvalidPoseInput for an invalid pose (validatePose: size, NaN, non-unit rotations)
  /// or invalid depths. O(joints + N).
  void evaluate(const Pose& pose, const Eigen::VectorXd& depths, mesh::Positions& positions, mesh::Normals& normals);

  const mesh::TriangleMesh& restMesh() const { return rest_; }
  const mesh::Skeleton& skeleton() const { return skeleton_; }
  const WrinkleBinding& binding() const { return binding_; }
  /// The skinning matrices of the last evaluate().
  const JointTransforms& skinningMatrices() const { return skinning_; }
  /// The depths the last evaluate() applied (its input, capped by the fold guard if on).
  const Eigen::VectorXd& appliedDepths() const { return applied_depths_; }
  /// What the fold guard did in the last evaluate() (zeros when it is off).
  const FoldGuardResult& lastFoldGuard() const { return last_guard_; }

 private:
  mesh::TriangleMesh rest_;
  mesh::Skeleton skeleton_;
  WrinkleBinding binding_;
  FrameEvaluatorOptions options_;
  JointTransforms global_, skinning_;
  std::vector<double> dual_quaternions_;                            // 8 per joint, DQS only
  std::vector<double> depth_table_;                                 // the frame's depths, one per depth entry
  std::vector<double> compact_u_, compact_delta_, compact_weight_;  // per wrinkle vertex, in order
  std::vector<int> compact_depth_first_, compact_depth_second_;     // per wrinkle vertex, in order
  std::vector<double> compact_depth_fraction_;
  std::optional<FoldGuard> guard_;
  std::vector<double> guard_bare_, guard_unit_, guard_normals_;  // 3 per guard vertex
  FoldGuardWorkspace guard_work_;
  Eigen::VectorXd applied_depths_;
  FoldGuardResult last_guard_;

  // posedDistance mode only: the frame's weights and raw skinned normals per wrinkle vertex, and
  // per guard vertex its index among the wrinkle vertices (-1: none).
  std::vector<double> posed_weights_, raw_normals_;
  PosedDistanceWorkspace posed_work_;
  std::vector<int> guard_compact_;

  void preparePosedDistance();
  void copyGuardVertices(const mesh::Positions& bare_positions, const mesh::Normals& bare_normals);
  void skinGuardVertices();
};

}  // namespace furrow::animation
