// The sample body as the reader gives it: three skinned meshes sharing one 54-joint skin in a
// real hierarchy, the repairs it makes (named in warnings), the rest pose, and a written copy that
// the Khronos validator accepts.
#include "body_support.h"

#include "furrow/animation/forward_kinematics.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/mesh/edge_topology.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_locator.h"
#include "furrow/mesh/uv_overlap.h"
#include "furrow/mesh/uv_tiles.h"
#include "furrow/mesh/weld.h"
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

/// UV area covered twice, before and after the tiles, to three grid resolutions (printed: the
/// README's numbers), and the round trip a wrinkle line makes: every triangle's UV centre, located
/// in the tiled layout, lands at that triangle's 3-D centre (on it, or on a coincident triangle).
void expectOneUvPointOnePlace(const mesh::TriangleMesh& file, const mesh::TriangleMesh& tiled) {
  for (int resolution : {256, 512, 1024}) {
    const mesh::UvOverlap before = mesh::measureUvOverlap(file.uvs, file.triangles, {resolution});
    const mesh::UvOverlap after = mesh::measureUvOverlap(tiled.uvs, tiled.triangles, {resolution});
    std::cout << "  UV covered twice at " << resolution << "^2: " << before.overlapped_cells << " of " << before.covered_cells
              << " cells before (" << 100 * before.fraction() << "%), " << after.overlapped_cells << " of " << after.covered_cells
              << " after (" << 100 * after.fraction() << "%)\n";
    // Measured: 0 cells at 256 and 512, 9 of 596233 (1.5e-5) at 1024, all inside the head's
    // large chart, whose outline folds over itself by a sliver (no triangle flips, so it is one
    // piece): moving whole charts cannot separate that, and no triangle centre falls there.
    EXPECT_LT(after.fraction(), 1e-4) << resolution;
    if (resolution <= 512) { EXPECT_EQ(after.overlapped_cells, 0) << resolution; }
  }
  const mesh::UvLocator locator(tiled.uvs, tiled.triangles);
  int same = 0, coincident = 0, elsewhere = 0;
  for (int f = 0; f < tiled.triangleCount(); ++f) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      c += tiled.uvs.row(tiled.triangles(f, k)).transpose() / 3;
      p += tiled.positions.row(tiled.triangles(f, k)).transpose() / 3;
    }
    const auto loc = locator.locate(c);
    Eigen::Vector3d q = Eigen::Vector3d::Constant(INFINITY);
    if (loc) {
      q.setZero();
      for (int k = 0; k < 3; ++k) q += loc->barycentric(k) * tiled.positions.row(tiled.triangles(loc->triangle, k)).transpose();
    }
    if (loc && loc->triangle == f) ++same;
    else if ((q - p).norm() <= 1e-9) ++coincident;
    else ++elsewhere;
  }
  std::cout << "  UV centres of " << tiled.triangleCount() << " triangles located: " << same << " on their own triangle, "
            << coincident << " at the same 3-D place, " << elsewhere << " elsewhere\n";
  EXPECT_EQ(elsewhere, 0);
}

/// Welded by position, the tiled body is the file's surface: same classes, same edges, the same
/// boundary and non-manifold edges (the duplicated vertices weld back to their originals).
void expectSameWeldedSurface(const mesh::TriangleMesh& file, const mesh::TriangleMesh& tiled) {
  const mesh::WeldResult a = mesh::weldByPosition(file.positions, mesh::defaultWeldTolerance(file.positions));
  const mesh::WeldResult b = mesh::weldByPosition(tiled.positions, mesh::defaultWeldTolerance(tiled.positions));
  EXPECT_EQ(a.class_count, b.class_count);
  const mesh::EdgeTopology ea = mesh::countEdges(file.triangles, a.class_id), eb = mesh::countEdges(tiled.triangles, b.class_id);
  std::cout << "  welded: " << b.class_count << " positions, " << eb.edge_count << " edges, " << eb.boundary_edges
            << " boundary, " << eb.non_manifold_edges << " non-manifold (file: " << ea.boundary_edges << ", "
            << ea.non_manifold_edges << ")\n";
  EXPECT_EQ(ea.edge_count, eb.edge_count);
  EXPECT_EQ(ea.boundary_edges, eb.boundary_edges);
  EXPECT_EQ(ea.non_manifold_edges, eb.non_manifold_edges);
  EXPECT_EQ(ea.inconsistently_oriented_edges, eb.inconsistently_oriented_edges);
  // Every copy is in its original's class.
  for (int v = file.vertexCount(); v < tiled.vertexCount(); ++v)
    EXPECT_LT(b.canonical[static_cast<size_t>(v)], file.vertexCount()) << "vertex " << v;
}

}  // namespace

TEST(BodySample, ThreeMeshesShareOneSkinWithTheDocumentedWarnings) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  const mesh::LoadedMesh body = mesh::readMesh(path);
  for (const auto& w : body.warnings) std::cout << "  warning: " << w << "\n";
  int total = 0;
  for (const auto& part : kBodyParts) total += part.vertices;
  // The file's vertices in file order, then 36 copies of vertices shared by charts that moved to
  // different UV tiles (22 in the head, 14 where the legs' mirrored chart is split at its mirror
  // line; OverlappingUvChartsMoveIntoTilesSoEveryUvPointNamesOnePlace).
  EXPECT_EQ(body.mesh.vertexCount(), total + 36);
  EXPECT_EQ(body.mesh_name, "Torso+Head+Legs");
  // One note on the concatenation with each mesh's vertex range, in file order.
  EXPECT_EQ(countWarnings(body.warnings,
                          {"3 meshes sharing skin 0 concatenated", "mesh 0 ('Torso') of node 1: vertices 0..1169",
                           "mesh 1 ('Head') of node 56: vertices 1170..2365", "mesh 2 ('Legs') of node 57: vertices 2366..3013"}),
            1);
  // The exporter's weight sums (off by ~1e-6, the validator's 12 errors) are renormalised, named
  // per mesh with how far off they were; the legs' are within float precision.
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 0 ('Torso')", "summed to 1 only within 1.0", "renormalised"}), 1);
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 1 ('Head')", "summed to 1 only within 1.0", "renormalised"}), 1);
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 2 ('Legs')", "summed to 1"}), 0);
  // The animation's channels on the three mesh nodes (not joints) are skipped in one warning.
  EXPECT_EQ(countWarnings(body.warnings,
                          {"9 channel(s) target nodes that are not joints", "1 ('Torso')", "56 ('Head')", "57 ('Legs')"}),
            1);
  // The legs share one mirrored UV layout (left on right), the arms too, and the three meshes
  // are laid out in the same unit square: the reader moves the overlapping charts into UV tiles
  // (uv_tiles.h) and says so per mesh; nothing is covered twice afterwards.
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 0 ('Torso'): 1 of its 4 UV charts overlapped other charts", "(u + 1)"}), 1);
  EXPECT_EQ(countWarnings(body.warnings,
                          {"mesh 1 ('Head'): 9 of its 11 UV charts overlapped other charts", "(u + 1 .. u + 3)",
                           "; 22 vertices shared by charts in different tiles were duplicated (appended after vertex 3013)"}),
            1);
  EXPECT_EQ(countWarnings(body.warnings, {"mesh 2 ('Legs'): 4 of its 4 UV charts overlapped other charts", "(u + 3 .. u + 5)",
                                          "; 14 vertices shared by charts in different tiles were duplicated"}),
            1);
  EXPECT_EQ(countWarnings(body.warnings, {"covered more than once"}), 0);
  EXPECT_EQ(countWarnings(body.warnings, {"duplicated"}), 2);  // the torso's moved chart shared no vertex
  EXPECT_EQ(body.warnings.size(), 7u);
}

TEST(BodySample, OverlappingUvChartsMoveIntoTilesSoEveryUvPointNamesOnePlace) {
  FURROW_REQUIRE_SAMPLE_BODY(path);
  mesh::ReadOptions keep;
  keep.uv_tiles.enabled = false;
  const mesh::LoadedMesh file = mesh::readGltf(path, keep);
  // The file's own layout, as the reader reports it with the tiles off.
  EXPECT_EQ(countWarnings(file.warnings, {"mesh 2 ('Legs'): 100% of its UV layout is covered more than once"}), 1);
  EXPECT_EQ(countWarnings(file.warnings, {"mesh 0 ('Torso'): 36% of its UV layout is covered more than once"}), 1);
  EXPECT_EQ(countWarnings(file.warnings, {"the 3 meshes' UV layouts together: 89% covered more than once"}), 1);
  EXPECT_EQ(countWarnings(file.warnings, {"mesh 1 ('Head'): 9% of its UV layout is covered more than once"}), 1);
  EXPECT_EQ(countWarnings(file.warnings, {"UV tiles"}), 0);
  EXPECT_EQ(file.mesh.vertexCount(), 3014);

  const mesh::LoadedMesh body = mesh::readGltf(path);
  mesh::TriangleMesh again = file.mesh;
  const mesh::UvTileResult tiles = mesh::separateUvTiles(again);
  std::cout << "  " << tiles.uv_charts << " UV charts, " << tiles.charts << " split by orientation, " << tiles.moved_charts
            << " moved into " << tiles.tiles - 1 << " more tiles, " << tiles.duplicated_vertices << " vertices duplicated\n";
  EXPECT_EQ(again.uvs, body.mesh.uvs);  // what the reader does, and deterministic
  EXPECT_EQ(again.triangles, body.mesh.triangles);
  EXPECT_EQ(tiles.uv_charts, 15);
  EXPECT_EQ(tiles.charts, 19);
  EXPECT_EQ(tiles.moved_charts, 14);
  EXPECT_EQ(tiles.tiles, 6);
  EXPECT_EQ(tiles.duplicated_vertices, 36);
  // The file's vertices keep their positions, normals, skin and v; the copies are appended.
  const int n = file.mesh.vertexCount();
  ASSERT_EQ(body.mesh.vertexCount(), n + tiles.duplicated_vertices);
  EXPECT_EQ(body.mesh.positions.topRows(n), file.mesh.positions);
  EXPECT_EQ(body.mesh.normals.topRows(n), file.mesh.normals);
  EXPECT_EQ(body.mesh.weights.topRows(n), file.mesh.weights);
  EXPECT_EQ(body.mesh.joints.topRows(n), file.mesh.joints);
  EXPECT_EQ(body.mesh.uvs.col(1).topRows(n), file.mesh.uvs.col(1));
  expectOneUvPointOnePlace(file.mesh, body.mesh);
  expectSameWeldedSurface(file.mesh, body.mesh);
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
    return j < 0 || s.joints[static_cast<size_t>(j)].parent < 0
               ? std::string("-")
               : s.joints[static_cast<size_t>(s.joints[static_cast<size_t>(j)].parent)].name;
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
  animation::linearBlendSkinning(body.mesh.positions, body.mesh.normals, body.mesh.joints, body.mesh.weights, skinning, posed,
                                 normals);
  const double size = diagonal(body.mesh.positions);
  const double off = (posed - body.mesh.positions).rowwise().norm().maxCoeff();
  std::cout << "  rest pose: max offset " << off << " of size " << size << " (" << off / size << ")\n";
  // The file stores inverse bind matrices as float32 over chains 13 deep (G * IBM is the identity
  // only to 1.6e-6 of the size, 3.1 um, as read); the reader refines each to the exact inverse
  // of its joint's rest transform (mesh::refineInverseBindMatrices). What is left (measured: 1.6e-8
  // of the size, 31 nm) is the float32 weights: their sum is 1 only to float precision.
  EXPECT_LT(off, 1e-7 * size);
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
