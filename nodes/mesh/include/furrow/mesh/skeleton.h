#pragma once
// The skeleton of a skinned mesh, and the scene-node hierarchy around it (kept so a glTF writer
// can re-emit the input's nodes unchanged).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace furrow::mesh {

/// A node's local transform, glTF order: M = T * R * S.
struct RestTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit quaternion
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();

  Eigen::Matrix4d matrix() const;
  /// Decomposes an affine T*R*S matrix (no shear; a negative determinant flips scale.x).
  /// Throws std::invalid_argument if the matrix is not affine or has a zero scale.
  static RestTransform fromMatrix(const Eigen::Matrix4d& m);
};

/// One node of the glTF scene graph (joint or not).
struct SceneNode {
  std::string name;
  int parent = -1;            ///< index into Skeleton::nodes, -1 = scene root
  std::vector<int> children;  ///< in file order
  RestTransform local;
  int joint = -1;  ///< index into Skeleton::joints, -1 if the node is not a joint
};

/// One joint of the skin.
struct Joint {
  std::string name;
  /// Nearest ancestor node that is a joint (index into Skeleton::joints), -1 if none.
  int parent = -1;
  /// The joint node's local transform (relative to its scene-graph parent node); a copy of
  /// nodes[node].local, kept in sync by rebuildJointHierarchy(). Writers emit the nodes.
  RestTransform rest_local;
  /// Transform from the parent joint's frame (or the world, if parent == -1) to the frame of the
  /// joint node's direct scene-graph parent; identity when that parent is the parent joint.
  /// Global rest transform: G(j) = G(parent) * parent_offset * rest_local.matrix().
  Eigen::Matrix4d parent_offset = Eigen::Matrix4d::Identity();
  /// glTF inverse bind matrix (maps model space to the joint's bind frame).
  Eigen::Matrix4d inverse_bind = Eigen::Matrix4d::Identity();
  int node = -1;  ///< index into Skeleton::nodes
};

/// Joints in the glTF skin's order (TriangleMesh::joints index this array), the full node
/// hierarchy, and which node carries the mesh.
struct Skeleton {
  std::string skin_name;
  std::vector<Joint> joints;
  std::vector<int> topological_order;  ///< joint indices, every parent before its children
  std::vector<SceneNode> nodes;        ///< the scene graph, in glTF node order
  int mesh_node = -1;                  ///< node that instantiates the skinned mesh, -1 if none
  int skeleton_root = -1;              ///< glTF skin.skeleton node, -1 if unspecified

  int jointCount() const { return static_cast<int>(joints.size()); }
  /// Index of the joint with this name, -1 if none.
  int findJoint(const std::string& name) const;
};

/// Global (model-space) rest transform of every node, from the node hierarchy. O(nodes).
std::vector<Eigen::Matrix4d> nodeGlobalTransforms(const Skeleton& skeleton);

/// Global rest transform G(j) of every joint (see Joint::parent_offset). O(joints).
std::vector<Eigen::Matrix4d> jointGlobalRestTransforms(const Skeleton& skeleton);

/// Inverse bind matrices stored as float32 (glTF) are the inverses of the joints' rest transforms
/// only to float precision: over a chain 13 joints deep ~1e-6 of the model's size, which the rest
/// pose would move every vertex by. Each joint whose inverse bind matrix agrees with the exact
/// (double) inverse of its rest transform G(j) within `relative_tolerance` (every entry, relative
/// to the larger of 1 and the matrix's largest entry) gets that exact inverse, so the rest pose
/// reproduces the bind positions to double precision; a joint bound in another pose (a larger
/// difference) keeps the file's matrix. Returns how many joints were refined.
int refineInverseBindMatrices(Skeleton& skeleton, double relative_tolerance = 1e-5);

/// Checks the skeleton's internal consistency: indices in range, parents acyclic, the node tree a
/// forest, topological_order a permutation with parents first, unit rotations, finite values.
/// Throws std::invalid_argument naming the joint or node at fault.
void validateSkeleton(const Skeleton& skeleton);

/// Recomputes every Joint::parent, parent_offset, rest_local and SceneNode::joint from the nodes
/// and joint->node mapping, plus topological_order. Use after editing nodes by hand.
void rebuildJointHierarchy(Skeleton& skeleton);

/// A joint for makeSkeleton(): parent is an index into the same list (must come earlier).
struct JointSpec {
  std::string name;
  int parent = -1;
  RestTransform local;
};

/// Builds a skeleton from a joint chain/tree made in code: one scene node per joint under a
/// non-joint root node named root_name (identity transform), plus a second root node named
/// mesh_name for the skinned mesh. Inverse bind matrices are the inverses of the global rest transforms.
/// Throws std::invalid_argument if a parent index is not earlier in the list.
Skeleton makeSkeleton(const std::vector<JointSpec>& joints, const std::string& root_name = "Armature",
                      const std::string& mesh_name = "Mesh");

}  // namespace furrow::mesh
