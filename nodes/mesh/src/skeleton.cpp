#include "furrow/mesh/skeleton.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace furrow::mesh {

Eigen::Matrix4d RestTransform::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation.normalized().toRotationMatrix() * scale.asDiagonal();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

RestTransform RestTransform::fromMatrix(const Eigen::Matrix4d& m) {
  if (!m.allFinite() || m.row(3).cwiseAbs().sum() - std::abs(m(3, 3)) > 1e-9 || std::abs(m(3, 3) - 1) > 1e-9) {
    throw std::invalid_argument("RestTransform::fromMatrix: matrix is not affine or not finite");
  }
  RestTransform t;
  t.translation = m.topRightCorner<3, 1>();
  Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  for (int c = 0; c < 3; ++c) t.scale(c) = a.col(c).norm();
  if (t.scale.minCoeff() <= 0) throw std::invalid_argument("RestTransform::fromMatrix: zero scale");
  if (a.determinant() < 0) t.scale(0) = -t.scale(0);
  Eigen::Matrix3d r = a * t.scale.cwiseInverse().asDiagonal();
  t.rotation = Eigen::Quaterniond(r).normalized();
  return t;
}

int Skeleton::findJoint(const std::string& name) const {
  for (int j = 0; j < jointCount(); ++j)
    if (joints[j].name == name) return j;
  return -1;
}

std::vector<Eigen::Matrix4d> nodeGlobalTransforms(const Skeleton& s) {
  const int n = static_cast<int>(s.nodes.size());
  std::vector<Eigen::Matrix4d> global(n);
  std::vector<char> done(n, 0);
  for (int i = 0; i < n; ++i) {
    // Walk up to the first computed ancestor, then back down (iterative, no recursion depth).
    std::vector<int> chain;
    for (int k = i; k >= 0 && !done[k]; k = s.nodes[k].parent) {
      chain.push_back(k);
      if (chain.size() > static_cast<size_t>(n)) throw std::invalid_argument("Skeleton: node hierarchy has a cycle");
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = s.nodes[*it].parent;
      global[*it] = (p >= 0 ? global[p] : Eigen::Matrix4d::Identity()) * s.nodes[*it].local.matrix();
      done[*it] = 1;
    }
  }
  return global;
}

std::vector<Eigen::Matrix4d> jointGlobalRestTransforms(const Skeleton& s) {
  std::vector<Eigen::Matrix4d> g(s.joints.size(), Eigen::Matrix4d::Identity());
  for (int j : s.topological_order) {
    const Joint& joint = s.joints[j];
    const Eigen::Matrix4d base = joint.parent >= 0 ? g[joint.parent] : Eigen::Matrix4d::Identity();
    g[j] = base * joint.parent_offset * joint.rest_local.matrix();
  }
  return g;
}

int refineInverseBindMatrices(Skeleton& s, double relative_tolerance) {
  const std::vector<Eigen::Matrix4d> global = jointGlobalRestTransforms(s);
  int refined = 0;
  for (size_t j = 0; j < s.joints.size(); ++j) {
    Eigen::Matrix4d& stored = s.joints[j].inverse_bind;
    const Eigen::Matrix4d exact = global[j].inverse();
    if (!exact.allFinite()) continue;
    const double scale = std::max(1.0, stored.cwiseAbs().maxCoeff());
    if ((exact - stored).cwiseAbs().maxCoeff() <= relative_tolerance * scale && exact != stored) {
      stored = exact;
      ++refined;
    }
  }
  return refined;
}

void rebuildJointHierarchy(Skeleton& s) {
  const int n = static_cast<int>(s.nodes.size());
  for (auto& node : s.nodes) node.joint = -1;
  for (int j = 0; j < s.jointCount(); ++j) {
    const int node = s.joints[j].node;
    if (node < 0 || node >= n)
      throw std::invalid_argument("Skeleton: joint " + std::to_string(j) + " ('" + s.joints[j].name + "') refers to node " +
                                  std::to_string(node) + " of " + std::to_string(n));
    if (s.nodes[node].joint >= 0)
      throw std::invalid_argument("Skeleton: node " + std::to_string(node) + " is used by two joints");
    s.nodes[node].joint = j;
  }
  for (int j = 0; j < s.jointCount(); ++j) {
    Joint& joint = s.joints[j];
    const SceneNode& node = s.nodes[joint.node];
    joint.rest_local = node.local;
    joint.parent = -1;
    joint.parent_offset = Eigen::Matrix4d::Identity();
    // Non-joint nodes between this joint and its parent joint fold into parent_offset.
    int steps = 0;
    for (int p = node.parent; p >= 0; p = s.nodes[p].parent) {
      if (++steps > n) throw std::invalid_argument("Skeleton: node hierarchy has a cycle");
      if (s.nodes[p].joint >= 0) {
        joint.parent = s.nodes[p].joint;
        break;
      }
      joint.parent_offset = s.nodes[p].local.matrix() * joint.parent_offset;
    }
  }
  // Topological order: depth-first over joints in index order, parents first.
  s.topological_order.clear();
  std::vector<char> state(s.joints.size(), 0);
  for (int j = 0; j < s.jointCount(); ++j) {
    std::vector<int> chain;
    for (int k = j; k >= 0 && !state[k]; k = s.joints[k].parent) chain.push_back(k);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      state[*it] = 1;
      s.topological_order.push_back(*it);
    }
  }
}

void validateSkeleton(const Skeleton& s) {
  const int n = static_cast<int>(s.nodes.size());
  auto bad = [](const std::string& what) { throw std::invalid_argument("Skeleton: " + what); };
  for (int i = 0; i < n; ++i) {
    const SceneNode& node = s.nodes[i];
    const std::string who = "node " + std::to_string(i) + " ('" + node.name + "')";
    if (node.parent < -1 || node.parent >= n) bad(who + " has parent " + std::to_string(node.parent));
    for (int c : node.children)
      if (c < 0 || c >= n || s.nodes[c].parent != i) bad(who + " lists child " + std::to_string(c) + " whose parent differs");
    if (!node.local.translation.allFinite() || !node.local.scale.allFinite() || !node.local.rotation.coeffs().allFinite())
      bad(who + " has a non-finite transform");
    if (std::abs(node.local.rotation.norm() - 1.0) > 1e-6) bad(who + " has a non-unit rotation");
    if (node.joint < -1 || node.joint >= s.jointCount()) bad(who + " refers to joint " + std::to_string(node.joint));
  }
  nodeGlobalTransforms(s);  // throws on cycles
  if (s.mesh_node < -1 || s.mesh_node >= n) bad("mesh_node " + std::to_string(s.mesh_node) + " out of range");
  if (s.skeleton_root < -1 || s.skeleton_root >= n) bad("skeleton_root out of range");
  std::vector<char> seen(s.joints.size(), 0);
  if (s.topological_order.size() != s.joints.size()) bad("topological_order has the wrong size");
  for (int j : s.topological_order) {
    if (j < 0 || j >= s.jointCount() || seen[j]) bad("topological_order is not a permutation of the joints");
    const int p = s.joints[j].parent;
    if (p >= 0 && !seen[p]) bad("joint " + std::to_string(j) + " comes before its parent in topological_order");
    seen[j] = 1;
  }
  for (int j = 0; j < s.jointCount(); ++j) {
    const Joint& joint = s.joints[j];
    const std::string who = "joint " + std::to_string(j) + " ('" + joint.name + "')";
    if (joint.parent < -1 || joint.parent >= s.jointCount()) bad(who + " has parent " + std::to_string(joint.parent));
    if (n > 0 && (joint.node < 0 || joint.node >= n || s.nodes[joint.node].joint != j)) bad(who + " has an inconsistent node");
    if (!joint.inverse_bind.allFinite()) bad(who + " has a non-finite inverse bind matrix");
  }
}

Skeleton makeSkeleton(const std::vector<JointSpec>& specs, const std::string& root_name, const std::string& mesh_name) {
  Skeleton s;
  s.skin_name = root_name;
  s.nodes.push_back(SceneNode{root_name, -1, {}, {}, -1});
  // The skinned mesh node is a scene root: glTF ignores its parents' transforms anyway, and the
  // validator warns when it has any.
  s.nodes.push_back(SceneNode{mesh_name, -1, {}, {}, -1});
  s.mesh_node = 1;
  for (size_t j = 0; j < specs.size(); ++j) {
    const JointSpec& spec = specs[j];
    if (spec.parent >= static_cast<int>(j) || spec.parent < -1)
      throw std::invalid_argument("makeSkeleton: joint " + std::to_string(j) + " ('" + spec.name + "') has parent " +
                                  std::to_string(spec.parent) + ", which is not an earlier joint");
    const int node = static_cast<int>(s.nodes.size());
    const int parent_node = spec.parent >= 0 ? s.joints[spec.parent].node : 0;
    s.nodes.push_back(SceneNode{spec.name, parent_node, {}, spec.local, -1});
    s.nodes[parent_node].children.push_back(node);
    Joint joint;
    joint.name = spec.name;
    joint.node = node;
    s.joints.push_back(joint);
  }
  rebuildJointHierarchy(s);
  const auto global = jointGlobalRestTransforms(s);
  for (int j = 0; j < s.jointCount(); ++j) s.joints[j].inverse_bind = global[j].inverse();
  s.skeleton_root = 0;  // the root node is an ancestor of every joint
  return s;
}

}  // namespace furrow::mesh
