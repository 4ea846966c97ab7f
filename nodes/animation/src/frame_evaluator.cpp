#include "furrow/animation/frame_evaluator.h"

#include "furrow/animation/errors.h"
#include "skin_kernels.h"

namespace furrow::animation {

namespace detail {
namespace {

struct FrameInputs {
  const mesh::TriangleMesh& rest;
  const WrinkleBinding& binding;
  const JointTransforms& skinning;
  const double* dual_quaternions;
  const double* depths;  // one per depth entry (binding.depth_line)
  // Per wrinkle vertex, in vertex order (a cursor walks them): u, delta (or null) and w. Compact,
  // so a frame reads 7 doubles per wrinkle vertex and nothing for the others.
  const double* u;
  const double* delta;
  const double* weight;
  // Per wrinkle vertex, in vertex order: its two depth entries and the fraction between them.
  const int* depth_first;
  const int* depth_second;
  const double* depth_fraction;
  // PosedDistance only: 6 doubles per wrinkle vertex, written by the first pass.
  double* raw_normals;
};

// kMode PosedDistance is this pass's first half: bare positions and normals, and per wrinkle
// vertex the unnormalised skinned normal and normal delta (raw_normals, 6 doubles), which
// displacePosedDistance completes once the frame's weights are known.
template <bool kDqs, WrinkleMode kMode>
void evaluateVertices(const FrameInputs& in, mesh::Positions& positions, mesh::Normals& normals) {
  constexpr bool kRestSpace = kMode == WrinkleMode::RestSpace;
  constexpr bool kPosed = kMode == WrinkleMode::PosedDistance;
  const int n = in.rest.vertexCount();
  // Raw pointers in locals: the stores to the outputs cannot then force reloads of the inputs.
  const int* const lines = in.binding.line.data();
  const int* const joints = in.rest.joints.data();
  const double* const weights = in.rest.weights.data();
  const double* const rest_p = in.rest.positions.data();
  const double* const rest_n = in.rest.normals.data();
  const double* u = in.u;
  const double* delta = in.delta;
  const double* weight = in.weight;
  const int* depth_first = in.depth_first;
  const int* depth_second = in.depth_second;
  const double* depth_fraction = in.depth_fraction;
  const double* const depths = in.depths;
  double* raw_normals = in.raw_normals;
  double* const out_positions = positions.data();
  double* const out_normals = normals.data();
  Eigen::Matrix4d m;
  for (int v = 0; v < n; ++v) {
    Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(rest_p + 3 * v);
    const Eigen::Vector3d n0 = Eigen::Map<const Eigen::Vector3d>(rest_n + 3 * v);
    Eigen::Vector3d nrm = n0;
    const int line = lines[v];
    double h = 0.0, hw = 0.0;
    const double* vertex_delta = nullptr;
    if (line >= 0) {
      if constexpr (!kPosed) {
        h = interpolateDepth(depths[*depth_first++], depths[*depth_second++], *depth_fraction++);
        hw = h * *weight++;
      }
      // The same operations as displaceRestSpace, so the fused pass matches it bit for bit.
      if (kRestSpace) p += h * Eigen::Map<const Eigen::Vector3d>(u);
      u += 3;
      // Not normalised here: both normal maps below are linear and renormalise at the end.
      if (delta) {
        vertex_delta = delta;
        if constexpr (!kPosed) nrm += h * Eigen::Map<const Eigen::Vector3d>(delta);
        delta += 3;
      }
    }
    Eigen::Map<Eigen::Vector3d> out_p(out_positions + 3 * v), out_n(out_normals + 3 * v);
    if constexpr (kDqs) {
      const RigidBlend b = blendDualQuaternions(in.dual_quaternions, joints + 4 * v, weights + 4 * v);
      out_p = b.rotation * p + b.translation;
      out_n = (b.rotation * nrm).normalized();
      if (!kRestSpace && !kPosed && line >= 0) out_p += hw * (b.rotation * n0).normalized();
      if (kPosed && line >= 0) {
        Eigen::Map<Eigen::Vector3d> raw_normal(raw_normals), raw_delta(raw_normals + 3);
        raw_normal = b.rotation * n0;
        raw_delta = vertex_delta ? Eigen::Vector3d(b.rotation * Eigen::Map<const Eigen::Vector3d>(vertex_delta))
                                 : Eigen::Vector3d::Zero();
        raw_normals += 6;
      }
    } else {
      blendMatrices(in.skinning, joints + 4 * v, weights + 4 * v, m);
      out_p = transformPoint(m, p);
      out_n = transformNormal(m, nrm, n0);
      if (!kRestSpace && !kPosed && line >= 0) out_p += hw * transformNormal(m, n0, n0).normalized();
      if (kPosed && line >= 0) {
        Eigen::Map<Eigen::Vector3d> raw_normal(raw_normals), raw_delta(raw_normals + 3);
        raw_normal = transformNormalUnnormalized(m, n0);
        raw_delta = vertex_delta ? transformNormalUnnormalized(m, Eigen::Map<const Eigen::Vector3d>(vertex_delta))
                                 : Eigen::Vector3d::Zero();
        raw_normals += 6;
      }
    }
  }
}

// The posedDistance pass's second half, on the wrinkle vertices: p += h w n_s with the frame's
// weights, n = normalize(n_s + h delta_s) (the raw normals of the first half).
void displacePosedDistance(const FrameInputs& in, const std::vector<int>& vertices, const double* frame_weights, bool perturb,
                           mesh::Positions& positions, mesh::Normals& normals) {
  for (size_t i = 0; i < vertices.size(); ++i) {
    const int v = vertices[i];
    const double h = interpolateDepth(in.depths[in.depth_first[i]], in.depths[in.depth_second[i]], in.depth_fraction[i]);
    const Eigen::Vector3d n0 = in.rest.normals.row(v).transpose();
    const Eigen::Map<const Eigen::Vector3d> raw_normal(in.raw_normals + 6 * i), raw_delta(in.raw_normals + 6 * i + 3);
    positions.row(v) += (h * frame_weights[i]) * normalizedOr(raw_normal, n0).transpose();
    if (perturb) normals.row(v) = normalizedOr(raw_normal + h * raw_delta, n0).transpose();
  }
}

}  // namespace
}  // namespace detail

FrameEvaluator::FrameEvaluator(mesh::TriangleMesh rest, mesh::Skeleton skeleton, WrinkleBinding binding,
                               const FrameEvaluatorOptions& options)
    : rest_(std::move(rest)), skeleton_(std::move(skeleton)), binding_(std::move(binding)), options_(options) {
  const int n = rest_.vertexCount();
  if (!rest_.hasSkin() || rest_.joints.rows() != n || rest_.weights.rows() != n)
    throw InvalidPoseInput("FrameEvaluator: the rest mesh has no skin (joints / weights for every vertex)");
  if (rest_.normals.rows() != n) throw InvalidPoseInput("FrameEvaluator: the rest mesh has no normals");
  for (int v = 0; v < n; ++v) detail::requireJointIndices(rest_.joints.data() + 4 * v, v, skeleton_.joints.size());
  if (binding_.line.size() == 0 && binding_.line_count == 0) {  // no wrinkles at all
    binding_.line = Eigen::VectorXi::Constant(n, -1);
    binding_.weight = Eigen::VectorXd::Zero(n);
    binding_.unit_displacement = mesh::Displacements::Zero(n, 3);
    binding_.rest_normal = mesh::Normals::Zero(n, 3);
  }
  if (binding_.line.size() != n || binding_.weight.size() != n || binding_.unit_displacement.rows() != n)
    throw InvalidPoseInput("FrameEvaluator: the wrinkle binding has " + std::to_string(binding_.line.size()) +
                           " vertices, the mesh " + std::to_string(n));
  if (binding_.normal_delta.rows() != 0 && binding_.normal_delta.rows() != n)
    throw InvalidPoseInput("FrameEvaluator: the binding's normal deltas have the wrong size");
  global_.reserve(skeleton_.joints.size());
  skinning_.reserve(skeleton_.joints.size());
  dual_quaternions_.resize(8 * skeleton_.joints.size());
  if (binding_.depth_line.empty())  // WrinkleBinding{}: no wrinkle vertices, one entry per line
    for (int l = 0; l < binding_.line_count; ++l) binding_.depth_line.push_back(l);
  depth_table_.resize(static_cast<size_t>(binding_.depthCount()));
  const bool with_deltas = binding_.normal_delta.rows() == n;
  for (int v = 0; v < n; ++v) {
    const int line = binding_.line[v];
    if (line < -1 || line >= binding_.line_count)
      throw InvalidPoseInput("FrameEvaluator: vertex " + std::to_string(v) + " has line id " + std::to_string(line) +
                             " outside [-1, " + std::to_string(binding_.line_count) + ")");
    if (line == -1) continue;
    compact_weight_.push_back(binding_.weight[v]);
    compact_depth_first_.push_back(binding_.depth_first[v]);
    compact_depth_second_.push_back(binding_.depth_second[v]);
    compact_depth_fraction_.push_back(binding_.depth_fraction[v]);
    for (int c = 0; c < 3; ++c) {
      compact_u_.push_back(binding_.unit_displacement(v, c));
      if (with_deltas) compact_delta_.push_back(binding_.normal_delta(v, c));
    }
  }
  if (options_.wrinkle_mode == WrinkleMode::PosedDistance) preparePosedDistance();
  if (options_.fold_guard && !binding_.vertices.empty()) {
    guard_.emplace(binding_, rest_.positions, rest_.triangles, options_.fold_guard_options);
    const size_t count = 3 * guard_->vertices().size();
    guard_bare_.resize(count);
    guard_unit_.resize(count);
    guard_normals_.resize(count);
    if (options_.wrinkle_mode == WrinkleMode::PosedDistance) {
      std::vector<int> compact(static_cast<size_t>(n), -1);
      for (size_t i = 0; i < binding_.vertices.size(); ++i)
        compact[static_cast<size_t>(binding_.vertices[i])] = static_cast<int>(i);
      for (const int v : guard_->vertices()) guard_compact_.push_back(compact[static_cast<size_t>(v)]);
    }
  }
}

// The posedDistance mode's binding must be there and cover the binding's wrinkle vertices in order.
void FrameEvaluator::preparePosedDistance() {
  const PosedDistanceBinding& pd = binding_.posed_distance;
  if (pd.vertex != binding_.vertices)
    throw InvalidPoseInput("FrameEvaluator: the posedDistance wrinkle mode needs the binding's posed-distance data for its " +
                           std::to_string(binding_.vertices.size()) + " wrinkle vertices (it has " +
                           std::to_string(pd.vertex.size()) + "; wrinkleDeformer's binding has it)");
  validatePosedDistanceBinding(pd, rest_.vertexCount());
  posed_weights_.resize(binding_.vertices.size());
  raw_normals_.resize(6 * binding_.vertices.size());
}

// posedDistance: what skinGuardVertices computes, from the first pass, which has skinned every
// vertex bare with the same operations; the unit displacement takes the frame's weight (0 for a
// vertex that is not a wrinkle vertex).
void FrameEvaluator::copyGuardVertices(const mesh::Positions& bare_positions, const mesh::Normals& bare_normals) {
  const std::vector<int>& vertices = guard_->vertices();
  for (size_t k = 0; k < vertices.size(); ++k) {
    const int v = vertices[k], i = guard_compact_[k];
    const double weight = i >= 0 ? posed_weights_[static_cast<size_t>(i)] : 0.0;
    for (int c = 0; c < 3; ++c) {
      guard_bare_[3 * k + c] = bare_positions(v, c);
      guard_normals_[3 * k + c] = bare_normals(v, c);
      guard_unit_[3 * k + c] = weight * bare_normals(v, c);
    }
  }
}

// Bare skinned position, displacement per unit depth and skinned normal of every vertex the fold
// guard reads, with the matrices (or dual quaternions) of this frame.
void FrameEvaluator::skinGuardVertices() {
  const bool dqs = options_.skinning == SkinningMethod::DualQuaternion;
  const bool rest_space = options_.wrinkle_mode == WrinkleMode::RestSpace;
  const std::vector<int>& vertices = guard_->vertices();
  Eigen::Matrix4d m;
  for (size_t k = 0; k < vertices.size(); ++k) {
    const int v = vertices[k];
    const Eigen::Vector3d p0 = rest_.positions.row(v).transpose(), n0 = rest_.normals.row(v).transpose();
    const Eigen::Vector3d u = binding_.unit_displacement.row(v).transpose();
    Eigen::Map<Eigen::Vector3d> bare(guard_bare_.data() + 3 * k), unit(guard_unit_.data() + 3 * k),
        normal(guard_normals_.data() + 3 * k);
    if (dqs) {
      const detail::RigidBlend b =
          detail::blendDualQuaternions(dual_quaternions_.data(), rest_.joints.data() + 4 * v, rest_.weights.data() + 4 * v);
      bare = b.rotation * p0 + b.translation;
      normal = (b.rotation * n0).normalized();
      unit = rest_space ? Eigen::Vector3d(b.rotation * u) : Eigen::Vector3d(binding_.weight[v] * normal);
    } else {
      detail::blendMatrices(skinning_, rest_.joints.data() + 4 * v, rest_.weights.data() + 4 * v, m);
      bare = detail::transformPoint(m, p0);
      normal = detail::transformNormal(m, n0, n0);
      unit = rest_space ? Eigen::Vector3d(m.topLeftCorner<3, 3>() * u) : Eigen::Vector3d(binding_.weight[v] * normal);
    }
  }
}

void FrameEvaluator::evaluate(const Pose& pose, const Eigen::VectorXd& depths, mesh::Positions& positions,
                              mesh::Normals& normals) {
  validatePose(pose, skeleton_);  // 25 norms: cheap next to the vertex loop, and NaN never reaches it
  const bool no_depths = depths.size() == 0;
  if (!no_depths) validateWrinkleDepths(binding_, depths);
  globalJointTransforms(skeleton_, pose, global_);
  animation::skinningMatrices(skeleton_, global_, skinning_);
  const bool dqs = options_.skinning == SkinningMethod::DualQuaternion;
  if (dqs)
    for (size_t k = 0; k < skinning_.size(); ++k)
      detail::toDualQuaternion(skinning_[k], static_cast<int>(k), options_.rigidity_tolerance, dual_quaternions_.data() + 8 * k);
  const int n = rest_.vertexCount();
  positions.resize(n, 3);
  normals.resize(n, 3);
  const bool perturb = options_.wrinkle_normals && binding_.normal_delta.rows() == n;
  const WrinkleMode mode = options_.wrinkle_mode;
  const bool posed = mode == WrinkleMode::PosedDistance;
  const detail::FrameInputs in{rest_,
                               binding_,
                               skinning_,
                               dual_quaternions_.data(),
                               depth_table_.data(),
                               compact_u_.data(),
                               perturb ? compact_delta_.data() : nullptr,
                               compact_weight_.data(),
                               compact_depth_first_.data(),
                               compact_depth_second_.data(),
                               compact_depth_fraction_.data(),
                               raw_normals_.data()};
  // posedDistance skins first (its weights are measured on the bare posed mesh), then guards and
  // displaces; the other modes guard first and skin and displace in one pass.
  if (posed) {
    dqs ? detail::evaluateVertices<true, WrinkleMode::PosedDistance>(in, positions, normals)
        : detail::evaluateVertices<false, WrinkleMode::PosedDistance>(in, positions, normals);
    posedDistanceWeights(binding_.posed_distance, positions.data(), posed_work_, posed_weights_.data());
  }
  applied_depths_ = no_depths ? Eigen::VectorXd::Zero(binding_.depthCount()) : depths;
  last_guard_ = {};
  if (guard_ && !no_depths) {
    posed ? copyGuardVertices(positions, normals) : skinGuardVertices();
    last_guard_ = guard_->cap(guard_bare_.data(), guard_unit_.data(), guard_normals_.data(), applied_depths_, guard_work_);
  }
  for (size_t e = 0; e < depth_table_.size(); ++e) depth_table_[e] = applied_depths_[static_cast<Eigen::Index>(e)];
  if (posed) {
    detail::displacePosedDistance(in, binding_.vertices, posed_weights_.data(), perturb, positions, normals);
    return;
  }
  // The loop is instantiated per (method, mode), so the per-vertex work has no invariant branches.
  const bool rest_space = mode == WrinkleMode::RestSpace;
  if (dqs)
    rest_space ? detail::evaluateVertices<true, WrinkleMode::RestSpace>(in, positions, normals)
               : detail::evaluateVertices<true, WrinkleMode::SkinnedNormal>(in, positions, normals);
  else
    rest_space ? detail::evaluateVertices<false, WrinkleMode::RestSpace>(in, positions, normals)
               : detail::evaluateVertices<false, WrinkleMode::SkinnedNormal>(in, positions, normals);
}

}  // namespace furrow::animation
