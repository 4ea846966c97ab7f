// The sample body as the reader gives it: three skinned meshes sharing one 54-joint skin in a
// real hierarchy, the repairs it makes (named in warnings), the rest pose, and a written copy that
// the Khronos validator accepts.
#include "body_support.h"

#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/write_mesh.h"

#include <algorithm>

using namespace furrow;
using furrow::body_test::kBodyParts;

namespace {

bool contains(const std::string& text, const std::string& fragment) { return text.find(fragment) != std::string::npos; }

/// The warnings that contain every fragment.
int countWarnings(const mesh::Warnings& warnings, std::initializer_list<const char*> fragments) {
  return static_cast<int>(std::count_if(warnings.begin(), warnings.end(), [&](const std::string& w) {
    return std::all_of(fragments.begin(), fragments.end(), [&](const char* f) { return contains(w, f); });
  }));
}

double diagonal(const mesh::Positions& p) { return (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm(); }

}  // namespace

TEST(BodySample, ThreeMeshesShareOneSkinWithTheDocumentedWarnings) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  const mesh::LoadedMesh body = mesh::readMesh(path);
  for (const auto& w : body.warnings) std::cout << "  warning: " << w << "\n";
  int total = 0;
  for (const auto& part : kBodyParts) total += part.vertices;
  EXPECT_EQ(body.mesh.vertexCount(), total);
  EXPECT_EQ(body.mesh_name, "Torso+Head+Legs");
  // One note on the concatenation with each mesh's vertex range, in file order.
  EXPECT_EQ(countWarnings(body.warnings, {"3 meshes sharing skin 0 concatenated", "mesh 0 ('Torso') of node 1: vertices 0..1169",
                                          "mesh 1 ('Head') of node 56: vertices 1170..2365",
                                          "mesh 2 ('Legs') of node 57: vertices 2366..3013"}),
            1);
  // The exporter's weight sums (off by ~1e-6, the validator's 12 errors) are renormalised, named
  // per mesh with how far off they were; the legs' are within float precision.
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 0 ('Torso')", "summed to 1 only within 1.0", "renormalised"}), 1);
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 1 ('Head')", "summed to 1 only within 1.0", "renormalised"}), 1);
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 2 ('Legs')", "summed to 1"}), 0);
  // The animation's channels on the three mesh nodes (not joints) are skipped in one warning.
  EXPECT_EQ(countWarnings(body.warnings, {"9 channel(s) target nodes that are not joints", "1 ('Torso')", "56 ('Head')", "57 ('Legs')"}), 1);
  // The legs share one mirrored UV layout (left on right), the arms too, and the three meshes
  // are laid out in the same unit square: UV-drawn lines would be ambiguous, and the reader says
  // so per mesh and for the whole.
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 2 ('Legs'): 100% of its UV layout is covered more than once"}), 1);
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 0 ('Torso'): 36% of its UV layout is covered more than once"}), 1);
  EXPECT_EQ(countWarnings(body.warnings, {"the 3 meshes' UV layouts together: 89% covered more than once"}), 1);
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 1 ('Head'): 9% of its UV layout is covered more than once"}), 1);
  EXPECT_EQ(body.warnings.size(), 8u);
}

TEST(BodySample, RealHierarchyOfFiftyFourJoints) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  const mesh::LoadedMesh body = mesh::readMesh(path);
  ASSERT_TRUE(body.skeleton);
  const mesh::Skeleton& s = *body.skeleton;
  EXPECT_EQ(s.jointCount(), 54);
  EXPECT_EQ(s.nodes[static_cast<size_t>(s.mesh_node)].name, "Torso");
  const auto parent = [&](const char* joint) {
    const int j = s.findJoint(joint);
    EXPECT_GE(j, 0) << joint;
    return j < 0 || s.joints[static_cast<size_t>(j)].parent < 0 ? std::string("-") : s.joints[static_cast<size_t>(s.joints[static_cast<size_t>(j)].parent)].name;
  };
  EXPECT_EQ(parent("B_ForeArm_Left"), "B_UpperArm_Left");
  EXPECT_EQ(parent("B_ForeArm_Right"), "B_UpperArm_Right");
  EXPECT_EQ(parent("B_Knee_Left"), "B_Hip_Left");
  EXPECT_EQ(parent("B_Knee_Right"), "B_Hip_Right");
  EXPECT_EQ(parent("B_EyeBrow_Left"), "B_Neck");
  EXPECT_EQ(parent("B_LowerLip"), "B_Jaw");
  EXPECT_EQ(parent("B_Finger3_Left"), "B_Finger2_Left");
  EXPECT_EQ(parent("B_Root_Pelvis_L"), "-");  // under the non-joint $dummy_root
  // The longest chains, pelvis to fingertip, are 13 joints deep.
  int deepest = 0;
  for (int j = 0; j < s.jointCount(); ++j) {
    int depth = 0;
    for (int k = j; k >= 0; k = s.joints[static_cast<size_t>(k)].parent) ++depth;
    deepest = std::max(deepest, depth);
  }
  EXPECT_EQ(deepest, 13);
}

TEST(BodySample, EveryMeshIsSkinnedAndTheRestPoseGivesTheBindPositions) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  const mesh::LoadedMesh body = mesh::readMesh(path);
  ASSERT_TRUE(body.mesh.hasSkin());
  const mesh::Skeleton& s = *body.skeleton;
  int first = 0;
  for (const auto& part : kBodyParts) {
    std::set<int> used;
    for (int v = first; v < first + part.vertices; ++v) {
      EXPECT_GT(body.mesh.weights.row(v).maxCoeff(), 0) << part.name << " vertex " << v;
      for (int k = 0; k < 4; ++k)
        if (body.mesh.weights(v, k) > 0) used.insert(body.mesh.joints(v, k));
    }
    EXPECT_GE(used.size(), 10u) << part.name;  // each part moves with many joints, not one
    first += part.vertices;
  }
  for (int v = 0; v < body.mesh.vertexCount(); ++v) {
    const Eigen::RowVector4d w = body.mesh.weights.row(v);
    EXPECT_TRUE(mesh::floatWeightSumIsOne(w.data(), 4)) << "vertex " << v;
  }
  // Skinned at the rest pose, every vertex lands on its bind position: the reader ignored the
  // mesh nodes' own transforms (the Head node's is a 0.5 m offset) as glTF says.
  const auto skinning = animation::skinningMatrices(s, animation::restPose(s));
  mesh::Positions posed;
  mesh::Normals normals;
  animation::linearBlendSkinning(body.mesh.positions, body.mesh.normals, body.mesh.joints, body.mesh.weights, skinning,
                                 posed, normals);
  const double size = diagonal(body.mesh.positions);
  const double off = (posed - body.mesh.positions).rowwise().norm().maxCoeff();
  std::cout << "  rest pose: max offset " << off << " of size " << size << " (" << off / size << ")\n";
  // The file stores joint TRS and inverse bind matrices as float32 over chains 13 deep, so
  // G * IBM is the identity only to ~2e-6 (measured: 1.6e-6 of the size, 3.1 um): the bound is
  // that precision, far below any mistake in the hierarchy (the Head node's offset alone is 0.5 m).
  EXPECT_LT(off, 2e-6 * size);
}

TEST(BodySample, WrittenBodyPassesTheValidatorAndReadsBackUnchanged) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  test_support::TempDir dir;
  const mesh::LoadedMesh body = mesh::readMesh(path);
  mesh::writeGltf(dir / "body.glb", body.mesh, &*body.skeleton);
  const mesh::LoadedMesh again = mesh::readMesh(dir / "body.glb");
  EXPECT_EQ(again.mesh.positions, body.mesh.positions);
  EXPECT_EQ(again.mesh.weights, body.mesh.weights.cast<float>().cast<double>());
  EXPECT_EQ(countWarnings(again.warnings, {"renormalised"}), 0);  // the repaired weights stay repaired
  const auto [code, log] = body_test::validateGltf({dir / "body.glb"}, dir / "validator.log");
  if (code == 77) GTEST_SKIP() << "gltf-validator unavailable: " << log;
  EXPECT_EQ(code, 0) << log;
  EXPECT_TRUE(contains(log, " 0 errors")) << log;
}
