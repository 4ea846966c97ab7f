// Bad input to the merge, and the small lifting kernels.
#include "merge_checks.h"

#include "furrow/merge/surface_lift.h"

namespace furrow::merge::test {
namespace {

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const MergeError& e) { return e.what(); }
  return "";
}

TEST(MergeErrors, LineOutsideEveryChartNamesTheLine) {
  const mesh::TriangleMesh base = finger();
  // (0.5, 0.53) lies between the side chart (v <= 0.5) and the cap discs (radius 0.2 around
  // (0.25, 0.75) and (0.75, 0.75)). sigma is set by hand: the line is partly off the mesh.
  region::WrinkleLine l = makeLine("stray", {{0.4, 0.45}, {0.5, 0.53}}, 0.0015);
  l.sigma = 0.09;
  const region::LineSet lines = region::validateLines({l});
  const region::Region r = region::buildRegion(lines, 0);
  const region::RegionMesh rm = region::remeshRegion(r);
  const std::string msg = messageOf([&] { mergeRegions(base, {{&r, &rm}}); });
  EXPECT_NE(msg.find("'stray'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("point 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside every UV chart"), std::string::npos) << msg;
}

TEST(MergeErrors, GroupSpanningTwoChartsNamesTheLine) {
  const mesh::TriangleMesh base = finger();
  region::WrinkleLine l = makeLine("across", {{0.25, 0.45}, {0.25, 0.62}}, 0.0015);  // side chart into the base cap
  l.sigma = 0.09;
  const region::LineSet lines = region::validateLines({l});
  const region::Region r = region::buildRegion(lines, 0);
  const region::RegionMesh rm = region::remeshRegion(r);
  const std::string msg = messageOf([&] { mergeRegions(base, {{&r, &rm}}); });
  EXPECT_NE(msg.find("'across'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("one chart"), std::string::npos) << msg;
}

TEST(MergeErrors, MeshWithoutUvsOrNormals) {
  mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerCrease());
  mesh::TriangleMesh no_uv = base;
  no_uv.uvs.resize(0, 2);
  EXPECT_NE(messageOf([&] { mergeRegions(no_uv, p->groups()); }).find("no UVs"), std::string::npos);
  mesh::TriangleMesh no_normals = base;
  no_normals.normals.resize(0, 3);
  EXPECT_NE(messageOf([&] { mergeRegions(no_normals, p->groups()); }).find("normals"), std::string::npos);
}

TEST(MergeErrors, BadGroupsAndOptions) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerCrease());
  EXPECT_NE(messageOf([&] { mergeRegions(base, {{&p->regions[0], nullptr}}); }).find("group 0"), std::string::npos);
  MergeOptions o;
  o.cut_margin = 0;
  EXPECT_NE(messageOf([&] { mergeRegions(base, p->groups(), o); }).find("cut_margin"), std::string::npos);
  o = {};
  o.clip_margin = std::nan("");
  EXPECT_NE(messageOf([&] { mergeRegions(base, p->groups(), o); }).find("clip_margin"), std::string::npos);
  // No groups: the base mesh comes back unchanged.
  const MergedMesh m = mergeRegions(base, {});
  EXPECT_EQ(m.mesh.triangles, base.triangles);
  EXPECT_TRUE(sameBits(m.mesh.positions.data(), base.positions.data(), static_cast<size_t>(base.positions.size())));
}

TEST(MergeFinger, MeshWithoutSkinStaysUnskinned) {
  mesh::TriangleMesh base = finger();
  base.joints.resize(0, 4);
  base.weights.resize(0, 4);
  const auto p = buildPipeline(base, fingerCrease());
  const MergedMesh m = mergeRegions(base, p->groups());
  EXPECT_FALSE(m.mesh.hasSkin());
  expectMergeInvariants(base, m, p->lines);
}

TEST(SurfaceLift, PnTriangleInterpolatesCornersAndIsFlatForFaceNormals) {
  const std::array<Eigen::Vector3d, 3> p{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0.2), Eigen::Vector3d(0.1, 1, 0.3)};
  const Eigen::Vector3d face = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  const std::array<Eigen::Vector3d, 3> flat{face, face, face};
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    b(k) = 1;
    EXPECT_EQ(pnTrianglePoint(p, flat, b), p[static_cast<size_t>(k)]);
  }
  const Eigen::Vector3d b(0.2, 0.3, 0.5);
  EXPECT_LT((pnTrianglePoint(p, flat, b) - (0.2 * p[0] + 0.3 * p[1] + 0.5 * p[2])).norm(), 1e-15);
  // Octant of the unit sphere (normals = positions): edge control points are the permutations
  // of (1, 1/3, 0), the centre one (1/2, 1/2, 1/2), so the centroid maps to (4/9, 4/9, 4/9),
  // bulged out from the flat (1/3, 1/3, 1/3) towards the sphere.
  const std::array<Eigen::Vector3d, 3> s{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)};
  const Eigen::Vector3d c = pnTrianglePoint(s, s, Eigen::Vector3d::Constant(1.0 / 3));
  EXPECT_LT((c - Eigen::Vector3d::Constant(4.0 / 9)).norm(), 1e-15);
}

TEST(SurfaceLift, SkinBlendKeepsFourLargestAndSumsToOne) {
  mesh::TriangleMesh m;
  m.positions = mesh::Positions::Zero(3, 3);
  m.triangles.resize(1, 3);
  m.triangles << 0, 1, 2;
  m.joints.resize(3, 4);
  m.weights.resize(3, 4);
  m.joints << 0, 1, 2, 3,  //
      1, 4, 5, 0,          //
      6, 1, 0, 0;
  m.weights << 0.4, 0.3, 0.2, 0.1,  //
      0.5, 0.3, 0.2, 0.0,           //
      0.6, 0.4, 0.0, 0.0;
  const Eigen::Vector3d b(0.5, 0.25, 0.25);
  // Per joint: 0: 0.2; 1: 0.15 + 0.125 + 0.1 = 0.375; 2: 0.1; 3: 0.05; 4: 0.075; 5: 0.05; 6: 0.15.
  const SkinInfluences s = blendSkin(m, 0, b);
  EXPECT_EQ(s.joints, (std::array<int, 4>{1, 0, 6, 2}));
  const double kept = 0.375 + 0.2 + 0.15 + 0.1;
  EXPECT_NEAR(s.weights[0], 0.375 / kept, 1e-15);
  EXPECT_NEAR(s.weights[1], 0.2 / kept, 1e-15);
  EXPECT_NEAR(s.weights[2], 0.15 / kept, 1e-15);
  EXPECT_NEAR(s.weights[3], 0.1 / kept, 1e-15);
  EXPECT_NEAR(s.weights[0] + s.weights[1] + s.weights[2] + s.weights[3], 1.0, 1e-15);
}

}  // namespace
}  // namespace furrow::merge::test
