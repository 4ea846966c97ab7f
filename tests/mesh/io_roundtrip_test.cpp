// Round trips through the glTF and OBJ writers and readers.
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/write_mesh.h"
#include "test_support.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

using namespace furrow::mesh;
using furrow::mesh::test::TempDir;

namespace {

template <typename M>
M toFloatPrecision(const M& m) {
  return m.template cast<float>().template cast<double>();
}

/// Everything a glTF round trip must preserve: vertex data exactly at float precision.
void expectSameMeshAtFloatPrecision(const TriangleMesh& original, const TriangleMesh& read) {
  ASSERT_EQ(read.vertexCount(), original.vertexCount());
  ASSERT_EQ(read.triangleCount(), original.triangleCount());
  EXPECT_EQ(read.positions, toFloatPrecision(original.positions));
  EXPECT_EQ(read.normals, toFloatPrecision(original.normals));
  EXPECT_EQ(read.uvs, toFloatPrecision(original.uvs));
  EXPECT_EQ(read.triangles, original.triangles);
  ASSERT_EQ(read.hasSkin(), original.hasSkin());
  if (!original.hasSkin()) return;
  EXPECT_EQ(read.weights, toFloatPrecision(original.weights));
  for (int v = 0; v < original.vertexCount(); ++v)
    for (int k = 0; k < 4; ++k)
      if (original.weights(v, k) > 0) { EXPECT_EQ(read.joints(v, k), original.joints(v, k)) << "vertex " << v; }
}

void expectSameSkeleton(const Skeleton& a, const Skeleton& b) {
  ASSERT_EQ(a.jointCount(), b.jointCount());
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.mesh_node, b.mesh_node);
  EXPECT_EQ(a.skeleton_root, b.skeleton_root);
  EXPECT_EQ(a.skin_name, b.skin_name);
  EXPECT_EQ(a.topological_order, b.topological_order);
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].name, b.nodes[i].name);
    EXPECT_EQ(a.nodes[i].parent, b.nodes[i].parent);
    EXPECT_EQ(a.nodes[i].children, b.nodes[i].children);
    EXPECT_EQ(a.nodes[i].joint, b.nodes[i].joint);
    // Node transforms are JSON numbers: exact.
    EXPECT_EQ(a.nodes[i].local.translation, b.nodes[i].local.translation) << a.nodes[i].name;
    EXPECT_EQ(a.nodes[i].local.rotation.coeffs(), b.nodes[i].local.rotation.coeffs()) << a.nodes[i].name;
    EXPECT_EQ(a.nodes[i].local.scale, b.nodes[i].local.scale) << a.nodes[i].name;
  }
  for (int j = 0; j < a.jointCount(); ++j) {
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_EQ(a.joints[j].node, b.joints[j].node);
    // Written as float32 and read back refined (refineInverseBindMatrices): the finger is bound at
    // its rest pose, so every joint's matrix is the exact inverse of its rest transform again,
    // within float precision of what was written.
    const Eigen::Matrix4d written = toFloatPrecision(a.joints[j].inverse_bind);
    EXPECT_EQ(b.joints[j].inverse_bind, jointGlobalRestTransforms(b)[static_cast<size_t>(j)].inverse()) << a.joints[j].name;
    EXPECT_LE((b.joints[j].inverse_bind - written).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, written.cwiseAbs().maxCoeff()))
        << a.joints[j].name;
    EXPECT_TRUE(a.joints[j].parent_offset.isApprox(b.joints[j].parent_offset, 1e-15));
  }
}

}  // namespace

TEST(MeshProceduralFinger, SkeletonBindPoseAndWeightsAreConsistent) {
  const ProceduralFinger finger = makeProceduralFinger();
  validateMesh(finger.mesh, &finger.skeleton, "finger");
  validateSkeleton(finger.skeleton);
  const auto global = jointGlobalRestTransforms(finger.skeleton);
  const FingerOptions o;
  for (int j = 0; j < finger.skeleton.jointCount(); ++j) {
    // Joints sit on the axis at j * length / bones; the inverse bind matrix undoes the rest pose.
    EXPECT_LT((global[j].col(3).head<3>() - Eigen::Vector3d(0, j * o.length / o.bones, 0)).norm(), 1e-15);
    EXPECT_TRUE((finger.skeleton.joints[j].inverse_bind * global[j]).isIdentity(1e-12));
  }
  // Weights: at most 2 influences, exact sum 1, rigid away from the blend zones.
  for (int v = 0; v < finger.mesh.vertexCount(); ++v) {
    EXPECT_DOUBLE_EQ(finger.mesh.weights.row(v).sum(), 1.0);
    EXPECT_EQ(finger.mesh.weights(v, 2), 0.0);
    const double y = finger.mesh.positions(v, 1);
    double nearest_joint = 1e9;
    for (int j = 1; j < o.bones; ++j) nearest_joint = std::min(nearest_joint, std::abs(y - j * o.length / o.bones));
    if (nearest_joint > o.blend_width / 2) { EXPECT_EQ(finger.mesh.weights(v, 0), 1.0) << "vertex " << v; }
  }
}

TEST(MeshGltfRoundTrip, GlbPreservesMeshSkinAndSkeleton) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  writeGltf(dir / "finger.glb", finger.mesh, &finger.skeleton);
  const LoadedMesh read = readMesh(dir / "finger.glb");
  EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
  expectSameMeshAtFloatPrecision(finger.mesh, read.mesh);
  ASSERT_TRUE(read.skeleton.has_value());
  expectSameSkeleton(finger.skeleton, *read.skeleton);
}

TEST(MeshGltfRoundTrip, EmbeddedAndExternalBufferGltf) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger({.bones = 2, .caps = false});
  writeGltf(dir / "embedded.gltf", finger.mesh, &finger.skeleton);
  GltfWriteOptions external;
  external.embed_buffers = false;
  writeGltf(dir / "external.gltf", finger.mesh, &finger.skeleton, {}, external);
  EXPECT_TRUE(std::filesystem::exists(dir / "external.bin"));
  EXPECT_NE(test::readText(dir / "embedded.gltf").find("data:application/octet-stream;base64"), std::string::npos);
  for (const char* name : {"embedded.gltf", "external.gltf"}) {
    const LoadedMesh read = readGltf(dir / name);
    expectSameMeshAtFloatPrecision(finger.mesh, read.mesh);
    expectSameSkeleton(finger.skeleton, *read.skeleton);
  }
}

TEST(MeshGltfRoundTrip, OutputIsDeterministic) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  writeGltf(dir / "a.glb", finger.mesh, &finger.skeleton);
  writeGltf(dir / "b.glb", finger.mesh, &finger.skeleton);
  EXPECT_EQ(test::readBytes(dir / "a.glb"), test::readBytes(dir / "b.glb"));
}

TEST(MeshGltfRoundTrip, StaticMeshWithoutSkeleton) {
  TempDir dir;
  TriangleMesh mesh = makeProceduralFinger().mesh;
  mesh.joints.resize(0, 4);
  mesh.weights.resize(0, 4);
  writeGltf(dir / "static.glb", mesh, nullptr);
  const LoadedMesh read = readGltf(dir / "static.glb");
  EXPECT_FALSE(read.skeleton.has_value());
  expectSameMeshAtFloatPrecision(mesh, read.mesh);
}

TEST(MeshGltfWrite, MorphTargetsAndAnimationsAreEmitted) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  const int n = finger.mesh.vertexCount();
  GltfExtras extras;
  for (int t = 0; t < 2; ++t) {
    MorphTarget target;
    target.name = "crease_" + std::to_string(t);
    target.positions = -0.001 * (t + 1) * finger.mesh.normals;
    extras.morph_targets.push_back(target);
  }
  Animation anim;
  anim.name = "bend";
  JointTrack rotation;
  rotation.joint = 1;
  rotation.times = {0.0, 0.5, 1.0};
  rotation.values.resize(3, 4);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Quaterniond q =
        finger.skeleton.joints[1].rest_local.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(0.7 * k, Eigen::Vector3d::UnitX()));
    rotation.values.row(k) << q.x(), q.y(), q.z(), q.w();
  }
  anim.joint_tracks.push_back(rotation);
  MorphWeightTrack weights;
  weights.times = {0.0, 1.0};
  weights.weights.resize(2, 2);
  weights.weights << 0, 0, 1, 0.5;
  anim.morph_weights = weights;
  extras.animations.push_back(anim);
  writeGltf(dir / "rig.gltf", finger.mesh, &finger.skeleton, extras);

  const nlohmann::json j = nlohmann::json::parse(test::readText(dir / "rig.gltf"));
  const auto& prim = j["meshes"][0]["primitives"][0];
  ASSERT_EQ(prim["targets"].size(), 2u);
  EXPECT_EQ(j["meshes"][0]["extras"]["targetNames"][1], "crease_1");
  EXPECT_EQ(j["meshes"][0]["weights"].size(), 2u);
  EXPECT_EQ(j["accessors"][prim["targets"][0]["POSITION"].get<int>()]["count"], n);
  ASSERT_EQ(j["animations"].size(), 1u);
  const auto& channels = j["animations"][0]["channels"];
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channels[0]["target"]["path"], "rotation");
  EXPECT_EQ(channels[0]["target"]["node"], finger.skeleton.joints[1].node);
  EXPECT_EQ(channels[1]["target"]["path"], "weights");
  EXPECT_EQ(channels[1]["target"]["node"], finger.skeleton.mesh_node);
  const int out = j["animations"][0]["samplers"][1]["output"];
  EXPECT_EQ(j["accessors"][out]["count"], 4);  // 2 times x 2 targets

  // The mesh itself reads back unchanged (targets are noted, not applied); the animation reads
  // back as written, to float precision.
  const LoadedMesh read = readGltf(dir / "rig.gltf");
  expectSameMeshAtFloatPrecision(finger.mesh, read.mesh);
  EXPECT_EQ(read.warnings.size(), 1u);  // "morph targets ignored"
  ASSERT_EQ(read.animations.size(), 1u);
  ASSERT_EQ(read.animations[0].joint_tracks.size(), 1u);
  const JointTrack& track = read.animations[0].joint_tracks[0];
  EXPECT_EQ(track.joint, 1);
  EXPECT_EQ(track.path, JointTrack::Path::Rotation);
  ASSERT_EQ(track.values.rows(), extras.animations[0].joint_tracks[0].values.rows());
  EXPECT_LT((track.values - extras.animations[0].joint_tracks[0].values).cwiseAbs().maxCoeff(), 1e-7);
  ASSERT_TRUE(read.animations[0].morph_weights);
  EXPECT_LT((read.animations[0].morph_weights->weights - extras.animations[0].morph_weights->weights).cwiseAbs().maxCoeff(),
            1e-7);
}

// A target that moves a few vertices is written sparse: its rows only, zeros implicit, and the
// bounds count the zeros (the validator recomputes them over every row).
TEST(MeshGltfWrite, FewRowTargetsAreSparse) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  const int n = finger.mesh.vertexCount();
  MorphTarget target;
  target.name = "line";
  target.positions = Displacements::Zero(n, 3);
  target.normals = Displacements::Zero(n, 3);
  const std::vector<int> moved{3, 17, n - 1};
  for (int v : moved) {
    target.positions.row(v) = -0.002 * finger.mesh.normals.row(v);
    target.normals.row(v) << 0.1, 0.0, -0.1;
  }
  GltfExtras extras;
  extras.morph_targets.push_back(target);
  writeGltf(dir / "sparse.gltf", finger.mesh, &finger.skeleton, extras);
  const nlohmann::json j = nlohmann::json::parse(test::readText(dir / "sparse.gltf"));
  const auto& attrs = j["meshes"][0]["primitives"][0]["targets"][0];
  for (const char* name : {"POSITION", "NORMAL"}) {
    const auto& a = j["accessors"][attrs[name].get<int>()];
    EXPECT_FALSE(a.contains("bufferView")) << name;
    EXPECT_EQ(a["count"], n) << name;
    ASSERT_TRUE(a.contains("sparse")) << name;
    EXPECT_EQ(a["sparse"]["count"], moved.size()) << name;
  }
  const auto& position = j["accessors"][attrs["POSITION"].get<int>()];
  for (int c = 0; c < 3; ++c) {
    double lo = 0, hi = 0;  // the implicit zeros
    for (int v : moved) {
      lo = std::min(lo, static_cast<double>(static_cast<float>(target.positions(v, c))));
      hi = std::max(hi, static_cast<double>(static_cast<float>(target.positions(v, c))));
    }
    EXPECT_EQ(position["min"][c].get<double>(), lo);
    EXPECT_EQ(position["max"][c].get<double>(), hi);
  }
  // Dense when asked, and the mesh still reads back.
  GltfWriteOptions dense;
  dense.sparse_targets = false;
  writeGltf(dir / "dense.gltf", finger.mesh, &finger.skeleton, extras, dense);
  const nlohmann::json d = nlohmann::json::parse(test::readText(dir / "dense.gltf"));
  EXPECT_FALSE(d["accessors"][d["meshes"][0]["primitives"][0]["targets"][0]["POSITION"].get<int>()].contains("sparse"));
  expectSameMeshAtFloatPrecision(finger.mesh, readGltf(dir / "sparse.gltf").mesh);
}

TEST(MeshGltfWrite, RejectsInconsistentExtras) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  GltfExtras bad_target;
  bad_target.morph_targets.push_back({"short", Displacements::Zero(3, 3), {}});
  EXPECT_THROW_WITH(writeGltf(dir / "x.glb", finger.mesh, &finger.skeleton, bad_target), std::invalid_argument,
                    "morph target 0 ('short')", "3 rows");
  GltfExtras bad_times;
  Animation anim;
  JointTrack t;
  t.joint = 0;
  t.path = JointTrack::Path::Translation;
  t.times = {0.0, 0.0};
  t.values = Eigen::MatrixXd::Zero(2, 3);
  anim.joint_tracks.push_back(t);
  bad_times.animations.push_back(anim);
  EXPECT_THROW_WITH(writeGltf(dir / "x.glb", finger.mesh, &finger.skeleton, bad_times), std::invalid_argument,
                    "strictly increasing");
  EXPECT_THROW_WITH(writeGltf(dir / "x.glb", finger.mesh, nullptr), std::invalid_argument, "no skeleton");
}

TEST(MeshObjRoundTrip, PositionsUvsNormalsAndTopology) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  writeObj(dir / "finger.obj", finger.mesh);
  const LoadedMesh read = readMesh(dir / "finger.obj");
  EXPECT_FALSE(read.skeleton.has_value());
  EXPECT_TRUE(read.warnings.empty());
  // The reader numbers vertices in first-use order, so compare corner by corner.
  ASSERT_EQ(read.mesh.triangleCount(), finger.mesh.triangleCount());
  ASSERT_EQ(read.mesh.vertexCount(), finger.mesh.vertexCount());
  for (int f = 0; f < finger.mesh.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = finger.mesh.triangles(f, k), b = read.mesh.triangles(f, k);
      // 17 digits; tinyobjloader's own number parser is off by a few ulps, not correctly rounded.
      EXPECT_LE((read.mesh.positions.row(b) - finger.mesh.positions.row(a)).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LE((read.mesh.uvs.row(b) - finger.mesh.uvs.row(a)).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LE((read.mesh.normals.row(b) - finger.mesh.normals.row(a)).cwiseAbs().maxCoeff(), 1e-15);
    }
}

TEST(MeshObjRead, PolygonsAreTriangulatedAndVerticesSplitPerTriple) {
  TempDir dir;
  // A quad and a triangle sharing the edge 2-3; vertex 3 is used with two different UVs.
  test::writeText(dir / "quad.obj",
                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\n"
                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.2 0.5\nvt 0.9 0.9\n"
                  "f 1/1 2/2 3/3 4/4\nf 1/1 4/6 5/5\n");
  // The triangle lies on the quad in UV; the reader would move it to the next UV tile and split
  // vertex 1 (uv_tiles_test.cpp). Here only the triangulation and the triples are tested.
  ReadOptions keep_uvs;
  keep_uvs.uv_tiles.enabled = false;
  const LoadedMesh read = readObj(dir / "quad.obj", keep_uvs);
  EXPECT_EQ(read.mesh.triangleCount(), 3);
  EXPECT_EQ(read.mesh.vertexCount(), 6);  // (4,4) and (4,6) are distinct triples
  ASSERT_EQ(read.warnings.size(), 1u);    // normals computed
  for (int v = 0; v < read.mesh.vertexCount(); ++v) EXPECT_NEAR(read.mesh.normals(v, 2), 1.0, 1e-12);
  // UV convention: v flipped to glTF's (vt 1 1 at position (1,1,0) becomes (1, 0)).
  for (int v = 0; v < read.mesh.vertexCount(); ++v)
    if (read.mesh.positions.row(v) == Eigen::RowVector3d(1, 1, 0)) {
      EXPECT_EQ(read.mesh.uvs.row(v), Eigen::RowVector2d(1, 0));
    } else if (read.mesh.positions.row(v) == Eigen::RowVector3d(1, 0, 0)) {
      EXPECT_EQ(read.mesh.uvs.row(v), Eigen::RowVector2d(1, 1));
    }
}
