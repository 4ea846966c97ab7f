// Every bad input the readers must reject, with a message naming the file and the fault.
// Bad files are made by writing a good one and corrupting one field or byte.
#include "furrow/mesh/atomic_file.h"
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/write_mesh.h"
#include "test_support.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <limits>
#include <random>

using namespace furrow::mesh;
using furrow::mesh::test::TempDir;
using nlohmann::json;

namespace {

/// A finger written as .gltf + .bin, so JSON fields and buffer bytes can be edited separately.
struct EditableGltf {
  std::filesystem::path gltf, bin;
  json doc;
  std::vector<unsigned char> bytes;

  explicit EditableGltf(const TempDir& dir, const std::string& name = "finger") {
    gltf = dir / (name + ".gltf");
    bin = dir / (name + ".bin");
    const ProceduralFinger finger = makeProceduralFinger();
    GltfWriteOptions options;
    options.embed_buffers = false;
    writeGltf(gltf, finger.mesh, &finger.skeleton, {}, options);
    doc = json::parse(test::readText(gltf));
    bytes = test::readBytes(bin);
  }
  json& primitive() { return doc["meshes"][0]["primitives"][0]; }
  /// Byte offset of element `e`, component `c` of the accessor behind attribute `name`.
  size_t offset(const std::string& name, int e, int c, int component_size) {
    const json& acc = doc["accessors"][primitive()["attributes"][name].get<int>()];
    const json& view = doc["bufferViews"][acc["bufferView"].get<int>()];
    const int comps = acc["type"] == "VEC4" ? 4 : acc["type"] == "VEC3" ? 3 : acc["type"] == "VEC2" ? 2 : 1;
    return view.value("byteOffset", 0) + acc.value("byteOffset", 0) + static_cast<size_t>((e * comps + c) * component_size);
  }
  void setFloat(const std::string& name, int e, int c, float value) {
    std::memcpy(bytes.data() + offset(name, e, c, 4), &value, 4);
  }
  void save() {
    test::writeText(gltf, doc.dump());
    test::writeBytes(bin, bytes);
  }
};

}  // namespace

TEST(MeshReadErrors, MissingFile) {
  TempDir dir;
  EXPECT_THROW_WITH(readMesh(dir / "nope.glb"), MeshFileError, "nope.glb", "file not found");
  EXPECT_THROW_WITH(readMesh(dir / "nope.obj"), MeshFileError, "nope.obj", "file not found");
  EXPECT_THROW_WITH(readMesh(dir / "mesh.fbx"), MeshFileError, "unknown mesh format");
}

TEST(MeshReadErrors, CorruptJsonAndTruncatedGlb) {
  TempDir dir;
  test::writeText(dir / "garbage.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [ {");
  EXPECT_THROW_WITH(readGltf(dir / "garbage.gltf"), MeshFileError, "garbage.gltf", "not a readable glTF");
  const ProceduralFinger finger = makeProceduralFinger();
  writeGltf(dir / "whole.glb", finger.mesh, &finger.skeleton);
  std::vector<unsigned char> bytes = test::readBytes(dir / "whole.glb");
  bytes.resize(bytes.size() / 2);
  test::writeBytes(dir / "half.glb", bytes);
  EXPECT_THROW_WITH(readGltf(dir / "half.glb"), MeshFileError, "half.glb", "truncated");
  test::writeBytes(dir / "tiny.glb", {'g', 'l', 'T', 'F', 2, 0});
  EXPECT_THROW_WITH(readGltf(dir / "tiny.glb"), MeshFileError, "tiny.glb", "GLB", "truncated");
}

TEST(MeshReadErrors, BufferShorterThanItsViews) {
  TempDir dir;
  EditableGltf file(dir);
  file.bytes.resize(file.bytes.size() / 3);
  file.doc["buffers"][0]["byteLength"] = file.bytes.size();
  file.save();
  EXPECT_THROW(readGltf(file.gltf), MeshFileError);
}

TEST(MeshReadErrors, AccessorPastItsBufferView) {
  TempDir dir;
  EditableGltf file(dir);
  const int uv = file.primitive()["attributes"]["TEXCOORD_0"];
  file.doc["accessors"][uv]["byteOffset"] = 64;
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "TEXCOORD_0", "past the end");
}

TEST(MeshReadErrors, NoUvs) {
  TempDir dir;
  EditableGltf file(dir);
  file.primitive()["attributes"].erase("TEXCOORD_0");
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "no UVs (TEXCOORD_0)");
}

TEST(MeshReadErrors, PointsAndLinesCannotBeTriangulated) {
  TempDir dir;
  EditableGltf file(dir);
  file.primitive()["mode"] = 0;
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "primitive 0", "POINTS");
  file.primitive()["mode"] = 3;
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "LINE_STRIP", "cannot be triangulated");
}

TEST(MeshReadErrors, WeightsNotSummingToOneNameTheFirstBadVertex) {
  TempDir dir;
  EditableGltf file(dir);
  file.setFloat("WEIGHTS_0", 17, 0, 0.25f);
  file.setFloat("WEIGHTS_0", 40, 0, 0.25f);
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "vertex 17", "sum to");
  // Within the documented tolerance the file is accepted.
  EditableGltf nearly(dir, "nearly");
  nearly.setFloat("WEIGHTS_0", 17, 0, 1.0f + 5e-4f);
  nearly.save();
  EXPECT_NO_THROW(readGltf(nearly.gltf));
}

TEST(MeshReadErrors, JointIndexOutOfRange) {
  TempDir dir;
  EditableGltf file(dir);
  file.bytes[file.offset("JOINTS_0", 9, 0, 1)] = 200;
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "joint index 200", "vertex 9", "[0, 3)");
}

TEST(MeshReadErrors, NanPosition) {
  TempDir dir;
  EditableGltf file(dir);
  file.setFloat("POSITION", 5, 1, std::numeric_limits<float>::quiet_NaN());
  // The validator-style bounds would now be wrong too; the reader must name the vertex anyway.
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "vertex 5", "not finite");
}

TEST(MeshReadErrors, IndexOutOfRange) {
  TempDir dir;
  EditableGltf file(dir);
  const json& acc = file.doc["accessors"][file.primitive()["indices"].get<int>()];
  const size_t at = file.doc["bufferViews"][acc["bufferView"].get<int>()].value("byteOffset", 0) + 2 * 7;
  const uint16_t huge = 60000;
  std::memcpy(file.bytes.data() + at, &huge, 2);
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "index 7", "60000");
}

TEST(MeshReadErrors, SparseAccessorAndWrongTypes) {
  TempDir dir;
  EditableGltf file(dir);
  const int pos = file.primitive()["attributes"]["POSITION"];
  file.doc["accessors"][pos]["type"] = "VEC2";
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "POSITION", "wrong type");
}

TEST(MeshReadWarnings, MissingNormalsAreComputed) {
  TempDir dir;
  EditableGltf file(dir);
  file.primitive()["attributes"].erase("NORMAL");
  file.save();
  const LoadedMesh read = readGltf(file.gltf);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("no NORMAL"), std::string::npos);
  for (int v = 0; v < read.mesh.vertexCount(); ++v) EXPECT_NEAR(read.mesh.normals.row(v).norm(), 1.0, 1e-12);
  // On the side of the cylinder away from seams and ends, area weighting gives the radial normal.
  const ProceduralFinger finger = makeProceduralFinger();
  const int interior = 5 * (FingerOptions{}.around + 1) + 3;
  EXPECT_LT((read.mesh.normals.row(interior) - finger.mesh.normals.row(interior)).norm(), 1e-6);
}

TEST(MeshReadGltf, TriangleStripAndFanAreTriangulated) {
  TempDir dir;
  EditableGltf file(dir);
  const int index_count = file.doc["accessors"][file.primitive()["indices"].get<int>()]["count"];
  // The finger's index list read as a strip or fan gives triangles lying across each other in UV,
  // which the reader would move into UV tiles (renumbering corners of split vertices); the
  // file's indices are what is tested here.
  ReadOptions keep_uvs;
  keep_uvs.uv_tiles.enabled = false;
  const LoadedMesh as_list = readGltf(file.gltf, keep_uvs);
  for (int mode : {5, 6}) {
    file.primitive()["mode"] = mode;
    file.save();
    const LoadedMesh read = readGltf(file.gltf, keep_uvs);
    const Eigen::Map<const Eigen::VectorXi> idx(as_list.mesh.triangles.data(), index_count);
    int expected = index_count - 2;  // fan: every triangle kept
    if (mode == 5) {                 // strip: triangles with a repeated index are dropped
      expected = 0;
      for (int i = 0; i + 2 < index_count; ++i)
        expected += idx(i) != idx(i + 1) && idx(i + 1) != idx(i + 2) && idx(i) != idx(i + 2) ? 1 : 0;
    }
    EXPECT_EQ(read.mesh.triangleCount(), expected) << "mode " << mode;
    // Strip triangle i uses indices i, i+1, i+2 with alternating winding; fan triangle i uses 0, i+1, i+2.
    const auto t0 = read.mesh.triangles.row(0), t1 = read.mesh.triangles.row(1);
    if (mode == 5) {
      EXPECT_EQ(t0, Eigen::RowVector3i(idx(0), idx(1), idx(2)));
      EXPECT_EQ(t1, Eigen::RowVector3i(idx(2), idx(1), idx(3)));
    } else {
      EXPECT_EQ(t1, Eigen::RowVector3i(idx(2), idx(3), idx(0)));
    }
  }
}

TEST(MeshObjErrors, FaceWithoutUvOutOfRangeAndEmpty) {
  TempDir dir;
  test::writeText(dir / "nouv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_THROW_WITH(readObj(dir / "nouv.obj"), MeshFileError, "nouv.obj", "face 0", "without UV");
  test::writeText(dir / "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1/1 2/1 9/1\n");
  EXPECT_THROW(readObj(dir / "range.obj"), MeshFileError);
  test::writeText(dir / "empty.obj", "# nothing\nv 0 0 0\n");
  EXPECT_THROW_WITH(readObj(dir / "empty.obj"), MeshFileError, "empty.obj", "no faces");
}

TEST(MeshReadGltf, PrimitivesOfTheSkinnedMeshAreConcatenated) {
  TempDir dir;
  EditableGltf file(dir);
  const LoadedMesh single = readGltf(file.gltf);
  file.doc["meshes"][0]["primitives"].push_back(file.primitive());
  file.save();
  const LoadedMesh twice = readGltf(file.gltf);
  const int n = single.mesh.vertexCount(), f = single.mesh.triangleCount();
  ASSERT_EQ(twice.mesh.vertexCount(), 2 * n);
  ASSERT_EQ(twice.mesh.triangleCount(), 2 * f);
  EXPECT_EQ(twice.mesh.positions.bottomRows(n), single.mesh.positions);
  EXPECT_EQ(twice.mesh.weights.bottomRows(n), single.mesh.weights);
  EXPECT_EQ(twice.mesh.triangles.bottomRows(f), (single.mesh.triangles.array() + n).matrix());
  // A second primitive without skin attributes cannot be merged with a skinned one.
  file.doc["meshes"][0]["primitives"][1]["attributes"].erase("JOINTS_0");
  file.doc["meshes"][0]["primitives"][1]["attributes"].erase("WEIGHTS_0");
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "primitive 1", "JOINTS_0");
}

TEST(MeshReadGltf, UnskinnedMeshGetsItsNodeTransform) {
  TempDir dir;
  EditableGltf file(dir);
  const LoadedMesh skinned = readGltf(file.gltf);
  const int mesh_node = skinned.skeleton->mesh_node;
  file.doc["nodes"][mesh_node].erase("skin");
  file.doc["nodes"][mesh_node]["translation"] = {1.0, 2.0, 3.0};
  file.save();
  const LoadedMesh moved = readGltf(file.gltf);
  EXPECT_FALSE(moved.skeleton.has_value());
  EXPECT_FALSE(moved.mesh.hasSkin());
  // The skin attributes without a skin are named, then the transform that was applied.
  ASSERT_EQ(moved.warnings.size(), 2u);
  EXPECT_NE(moved.warnings[0].find("has JOINTS_0/WEIGHTS_0 but node"), std::string::npos) << moved.warnings[0];
  EXPECT_NE(moved.warnings[1].find("transform"), std::string::npos);
  EXPECT_LT((moved.mesh.positions.rowwise() - Eigen::RowVector3d(1, 2, 3) - skinned.mesh.positions).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MeshReadErrors, CorruptedAndTruncatedGlbNeverCrash) {
  // Random byte flips anywhere (JSON chunk included) and truncation at many lengths: the reader
  // either succeeds or throws; under ASan this also checks that no read goes out of bounds.
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger({.around = 6, .along = 4});
  writeGltf(dir / "small.glb", finger.mesh, &finger.skeleton);
  const std::vector<unsigned char> good = test::readBytes(dir / "small.glb");
  std::mt19937 rng(99);
  int failures = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<unsigned char> bytes = good;
    if (trial % 3 == 0) {
      bytes.resize(std::uniform_int_distribution<size_t>(0, good.size() - 1)(rng));
    } else {
      for (int k = 0; k < 4; ++k)
        bytes[std::uniform_int_distribution<size_t>(20, good.size() - 1)(rng)] = static_cast<unsigned char>(rng());
    }
    test::writeBytes(dir / "bad.glb", bytes);
    try {
      readGltf(dir / "bad.glb");
    } catch (const MeshFileError& e) {
      ++failures;
      EXPECT_NE(std::string(e.what()).find("bad.glb"), std::string::npos);
    }
  }
  EXPECT_GT(failures, 100);  // every truncation fails; most flips hit JSON or data checks
}

// --- The GLB container, accessor sizes and node hierarchies (checked before anything is allocated).

namespace {

uint32_t readU32(const std::vector<unsigned char>& b, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
void writeU32(std::vector<unsigned char>& b, size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }

std::vector<unsigned char> fingerGlb(const TempDir& dir) {
  const ProceduralFinger finger = makeProceduralFinger();
  writeGltf(dir / "whole.glb", finger.mesh, &finger.skeleton);
  return test::readBytes(dir / "whole.glb");
}

size_t binChunkStart(const std::vector<unsigned char>& glb) { return 20 + readU32(glb, 12); }

// Every entry of a folder (what a failed write must not leave behind).
std::vector<std::string> entries(const std::filesystem::path& folder) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(folder)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(MeshReadErrors, GlbWhoseBinChunkIsGarbage) {
  TempDir dir;
  std::vector<unsigned char> glb = fingerGlb(dir);
  const size_t bin = binChunkStart(glb);
  std::memcpy(glb.data() + bin + 4, "JUNK", 4);  // the chunk type
  test::writeBytes(dir / "junk.glb", glb);
  EXPECT_THROW_WITH(readGltf(dir / "junk.glb"), MeshFileError, "junk.glb", "not a BIN chunk");
}

TEST(MeshReadErrors, GlbWhoseBinChunkIsTruncated) {
  TempDir dir;
  std::vector<unsigned char> glb = fingerGlb(dir);
  glb.resize(glb.size() - 100);
  writeU32(glb, 8, static_cast<uint32_t>(glb.size()));  // the header agrees with the file; the chunk does not
  test::writeBytes(dir / "cut.glb", glb);
  EXPECT_THROW_WITH(readGltf(dir / "cut.glb"), MeshFileError, "cut.glb", "BIN chunk declares", "truncated");
}

TEST(MeshReadErrors, GlbHeaderLengthDisagreesWithTheFile) {
  TempDir dir;
  std::vector<unsigned char> glb = fingerGlb(dir);
  writeU32(glb, 8, static_cast<uint32_t>(glb.size() + 4096));
  test::writeBytes(dir / "long.glb", glb);
  EXPECT_THROW_WITH(readGltf(dir / "long.glb"), MeshFileError, "long.glb", "declares", "truncated");
  writeU32(glb, 8, static_cast<uint32_t>(glb.size()));
  writeU32(glb, 4, 1);
  test::writeBytes(dir / "v1.glb", glb);
  EXPECT_THROW_WITH(readGltf(dir / "v1.glb"), MeshFileError, "v1.glb", "container version 1");
}

TEST(MeshReadErrors, HugeAccessorCountIsRefusedBeforeAllocating) {
  TempDir dir;
  EditableGltf file(dir);
  const int pos = file.primitive()["attributes"]["POSITION"];
  file.doc["accessors"][pos]["count"] = 1000000000;  // 12 GB of floats in a file of a few kB
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "POSITION", "past the end");
  // Without a bufferView it reads as zeros, bounded by the documented limit instead of the bytes.
  file.doc["accessors"][pos].erase("bufferView");
  file.doc["accessors"][pos].erase("byteOffset");
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "POSITION", "no bufferView", "16777216");
}

TEST(MeshReadErrors, NodeHierarchyCycleNamesTheNode) {
  TempDir dir;
  EditableGltf file(dir);
  json& nodes = file.doc["nodes"];
  int root = -1, child = -1;
  std::vector<bool> has_parent(nodes.size(), false);
  for (const auto& n : nodes)
    for (int c : n.value("children", std::vector<int>{})) has_parent[static_cast<size_t>(c)] = true;
  for (size_t i = 0; i < nodes.size() && root < 0; ++i)
    if (!has_parent[i] && nodes[i].contains("children")) root = static_cast<int>(i), child = nodes[i]["children"][0];
  ASSERT_GE(root, 0);
  nodes[static_cast<size_t>(child)]["children"].push_back(root);  // root -> child -> root
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "cycle", "node ");
  nodes[static_cast<size_t>(child)]["children"] = json::array({child});
  file.save();
  EXPECT_THROW_WITH(readGltf(file.gltf), MeshFileError, "finger.gltf", "its own child");
}

TEST(MeshReadErrors, DirectoryIsNamedAsOne) {
  TempDir dir;
  std::filesystem::create_directories(dir / "mesh.glb");
  std::filesystem::create_directories(dir / "mesh.obj");
  EXPECT_THROW_WITH(readMesh(dir / "mesh.glb"), MeshFileError, "mesh.glb", "is a directory");
  EXPECT_THROW_WITH(readMesh(dir / "mesh.obj"), MeshFileError, "mesh.obj", "is a directory");
}

// --- Atomic, all-or-nothing output.

TEST(AtomicOutput, WritersRefuseTargetsTheyCannotReplaceAndLeaveNothing) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  std::filesystem::create_directories(dir / "folder.obj");
  EXPECT_THROW_WITH(writeObj(dir / "folder.obj", finger.mesh), MeshFileError, "folder.obj", "is a directory");
  EXPECT_THROW_WITH(writeGltf(dir / "missing" / "x.glb", finger.mesh, &finger.skeleton), MeshFileError, "x.glb",
                    "does not exist");
  EXPECT_THROW_WITH(writeGltf("/dev/full", finger.mesh, &finger.skeleton, {}, {.binary = true}), MeshFileError, "/dev/full",
                    "not a regular file");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"folder.obj"});
}

TEST(AtomicOutput, AFileSetDiscardedBeforeCommitLeavesNoFileAndKeepsTheOldOnes) {
  TempDir dir;
  test::writeText(dir / "a.json", "old");
  {
    AtomicFileSet files;
    writeBytes(files.stage(dir / "a.json"), "new a", dir / "a.json");
    writeBytes(files.stage(dir / "b.svg"), "new b", dir / "b.svg");
    EXPECT_THROW_WITH(files.stage(dir / "missing" / "c.svg"), MeshFileError, "c.svg", "does not exist");
  }  // the command failed: nothing is renamed, every temporary removed
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"a.json"});
  EXPECT_EQ(test::readText(dir / "a.json"), "old");
  AtomicFileSet files;
  writeBytes(files.stage(dir / "a.json"), "new a", dir / "a.json");
  writeBytes(files.stage(dir / "b.svg"), "new b", dir / "b.svg");
  EXPECT_THROW_WITH(files.stage(dir / "b.svg"), MeshFileError, "b.svg", "written twice");
  files.commit();
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"a.json", "b.svg"}));
  EXPECT_EQ(test::readText(dir / "a.json"), "new a");
}

TEST(AtomicOutput, ExternalBuffersAreWrittenBesideTheFileUnderItsName) {
  TempDir dir;
  const ProceduralFinger finger = makeProceduralFinger();
  GltfWriteOptions options;
  options.embed_buffers = false;
  writeGltf(dir / "f.gltf", finger.mesh, &finger.skeleton, {}, options);
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"f.bin", "f.gltf"}));
  EXPECT_EQ(json::parse(test::readText(dir / "f.gltf"))["buffers"][0]["uri"], "f.bin");
  const LoadedMesh back = readGltf(dir / "f.gltf");
  EXPECT_EQ(back.mesh.vertexCount(), finger.mesh.vertexCount());
}

TEST(MeshReadGltf, MeshesSharingTheSkinAreConcatenatedOthersIgnored) {
  TempDir dir;
  EditableGltf file(dir);
  const LoadedMesh single = readGltf(file.gltf);
  const int n = single.mesh.vertexCount(), f = single.mesh.triangleCount();
  const int mesh_node = single.skeleton->mesh_node;
  // A second mesh (a copy under another name) on a new root node with the same skin and a
  // transform that glTF ignores for skinned meshes; a third node reuses the first mesh with the
  // skin (read once); a fourth has the mesh but no skin (ignored).
  json second = file.doc["meshes"][0];
  second["name"] = "Second";
  file.doc["meshes"].push_back(second);
  const int nodes = static_cast<int>(file.doc["nodes"].size());
  file.doc["nodes"].push_back({{"name", "second"}, {"mesh", 1}, {"skin", 0}, {"translation", {5.0, 0.0, 0.0}}});
  file.doc["nodes"].push_back({{"name", "again"}, {"mesh", 0}, {"skin", 0}});
  file.doc["nodes"].push_back({{"name", "static"}, {"mesh", 0}});
  for (int k = 0; k < 3; ++k) file.doc["scenes"][0]["nodes"].push_back(nodes + k);
  file.save();
  const LoadedMesh both = readGltf(file.gltf);
  ASSERT_EQ(both.mesh.vertexCount(), 2 * n);
  ASSERT_EQ(both.mesh.triangleCount(), 2 * f);
  EXPECT_EQ(both.mesh.positions.bottomRows(n), single.mesh.positions);  // not moved by its node
  EXPECT_EQ(both.mesh.weights.bottomRows(n), single.mesh.weights);
  EXPECT_EQ(both.mesh.triangles.bottomRows(f), (single.mesh.triangles.array() + n).matrix());
  EXPECT_EQ(both.mesh_name, "Mesh+Second");
  EXPECT_EQ(both.skeleton->mesh_node, mesh_node);
  const auto has = [&](const std::string& a, const std::string& b) {
    return std::any_of(both.warnings.begin(), both.warnings.end(),
                       [&](const std::string& w) { return w.find(a) != std::string::npos && w.find(b) != std::string::npos; });
  };
  EXPECT_TRUE(has("2 meshes sharing skin 0 concatenated", "mesh 1 ('Second') of node " + std::to_string(nodes) + ": vertices " +
                                                              std::to_string(n) + ".." + std::to_string(2 * n - 1)));
  EXPECT_TRUE(has("node " + std::to_string(nodes + 1) + " ('again') instantiates mesh 0", "read once"));
  EXPECT_TRUE(has("ignored (not bound to skin 0)", "of node " + std::to_string(nodes + 2) + " ('static')"));
  // The copy lies on the same UV layout, which the reader says. It also lies at the same 3-D place
  // (glTF ignores a skinned mesh's node transform), so welded it is the same surface: one chart
  // with the original, which UV tiles (uv_tiles.h) do not split; a UV point names one place.
  EXPECT_TRUE(has("the 2 meshes' UV layouts together: 100% covered more than once", "ambiguous"));
  EXPECT_FALSE(has("UV charts overlapped other charts", "UV tiles"));
  EXPECT_EQ(both.warnings.size(), 4u);
  EXPECT_EQ(both.mesh.uvs.bottomRows(n), single.mesh.uvs);
}

TEST(MeshReadGltf, WeightSumsOffBeyondFloatAreRenormalisedAndNamed) {
  TempDir dir;
  EditableGltf file(dir);
  const LoadedMesh clean = readGltf(file.gltf);
  EXPECT_TRUE(clean.warnings.empty());
  // Vertex 3: sum 1 + 4e-4 (an exporter's rounding); vertex 5: one joint in two slots.
  const int v3 = 3, v5 = 5;
  file.setFloat("WEIGHTS_0", v3, 0, static_cast<float>(clean.mesh.weights(v3, 0) + 4e-4));
  file.save();
  const LoadedMesh read = readGltf(file.gltf);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("mesh 0 ('Mesh'): the skin weights of 1 of " + std::to_string(clean.mesh.vertexCount()) +
                                  " vertices summed to 1 only within 0.0004"),
            std::string::npos)
      << read.warnings[0];
  EXPECT_NEAR(read.mesh.weights.row(v3).sum(), 1.0, 1e-15);
  for (int v = 0; v < clean.mesh.vertexCount(); ++v)
    if (v != v3) {
      EXPECT_EQ(read.mesh.weights.row(v), clean.mesh.weights.row(v)) << "vertex " << v;  // untouched
    }
  // A duplicate joint: both slots' weight go to the first.
  EditableGltf dup(dir, "dup");
  const json& acc = dup.doc["accessors"][dup.primitive()["attributes"]["JOINTS_0"].get<int>()];
  ASSERT_EQ(acc["componentType"], 5121);  // unsigned byte
  const size_t joints_at = dup.offset("JOINTS_0", v5, 0, 1);
  dup.setFloat("WEIGHTS_0", v5, 0, 0.5f);
  dup.setFloat("WEIGHTS_0", v5, 1, 0.5f);
  dup.setFloat("WEIGHTS_0", v5, 2, 0.0f);
  dup.setFloat("WEIGHTS_0", v5, 3, 0.0f);
  dup.bytes[joints_at + 1] = dup.bytes[joints_at];
  dup.save();
  const LoadedMesh merged = readGltf(dup.gltf);
  ASSERT_EQ(merged.warnings.size(), 1u);
  EXPECT_NE(merged.warnings[0].find("1 of " + std::to_string(clean.mesh.vertexCount()) +
                                    " vertices named one joint in two influence slots"),
            std::string::npos)
      << merged.warnings[0];
  EXPECT_EQ(merged.mesh.weights(v5, 0), 1.0);
  EXPECT_EQ(merged.mesh.weights(v5, 1), 0.0);
  // Beyond the tolerance the file is refused naming mesh, primitive and vertex.
  EditableGltf bad(dir, "bad");
  bad.setFloat("WEIGHTS_0", 7, 0, 0.1f);
  bad.save();
  EXPECT_THROW_WITH(readGltf(bad.gltf), MeshFileError, "mesh 0 ('Mesh') primitive 0", "vertex 7", "sum to");
  bad.setFloat("WEIGHTS_0", 7, 0, -0.5f);
  bad.save();
  EXPECT_THROW_WITH(readGltf(bad.gltf), MeshFileError, "vertex 7", "negative");
}
