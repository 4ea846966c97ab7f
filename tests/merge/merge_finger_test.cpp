// The merge on the procedural skinned finger (no download needed).
#include "merge_checks.h"

#include <cstdio>

namespace furrow::merge::test {
namespace {

TEST(MergeFinger, CreaseAtJointIsWatertightAndTilesTheCut) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerCrease());
  ASSERT_EQ(p->regions.size(), 1u);
  const MergedMesh m = mergeRegions(base, p->groups());
  expectMergeInvariants(base, m, p->lines);
  EXPECT_EQ(m.group_chart, std::vector<int>{0});
  EXPECT_EQ(m.stats.group_clipped, std::vector<char>{0});
  EXPECT_GT(m.stats.band_triangles, 0);
  // Not clipped: every region vertex is kept, fade is 1 everywhere, and the region mesh tiles
  // the region polygon (the reach offset, arcs within the stated tolerance).
  EXPECT_EQ(m.stats.added_vertices, p->meshes[0].uv.rows());
  double polygon = 0, mesh_area = 0;
  for (const region::BoundaryPolygon& b : p->regions[0].boundary) {
    const auto ring = [](const std::vector<Vector2d>& r) {
      double a = 0;
      for (size_t i = 0; i < r.size(); ++i)
        a += 0.5 * (r[i].x() * r[(i + 1) % r.size()].y() - r[(i + 1) % r.size()].x() * r[i].y());
      return a;
    };
    polygon += ring(b.outer);
    for (const auto& h : b.holes) polygon += ring(h);
  }
  for (int f = 0; f < m.mesh.triangleCount(); ++f)
    if (m.triangle_origin[static_cast<size_t>(f)].kind == TriangleOrigin::Kind::Region)
      mesh_area += std::abs(uvArea(m.mesh.uvs, m.mesh.triangles(f, 0), m.mesh.triangles(f, 1), m.mesh.triangles(f, 2)));
  EXPECT_NEAR(mesh_area, polygon, 1e-9 * polygon);
  for (int v : m.line_vertices[0]) EXPECT_EQ(m.wrinkle.clip_fade(v), 1.0);
  // Every remesh vertex's attributes are the region mesh's (no search needed later).
  for (int v = 0; v < m.mesh.vertexCount(); ++v) {
    const VertexOrigin& o = m.origin[static_cast<size_t>(v)];
    if (o.kind != VertexOrigin::Kind::Region) continue;
    const region::NearestSite& s = p->meshes[0].site[static_cast<size_t>(o.region_vertex)];
    EXPECT_EQ(m.wrinkle.segment[static_cast<size_t>(v)], s.segment);
    EXPECT_EQ(m.wrinkle.t[static_cast<size_t>(v)], s.t);
    EXPECT_EQ(m.wrinkle.endpoint[static_cast<size_t>(v)], s.vertex);
    if (p->meshes[0].distance_model(o.region_vertex) >= region::reachModel(p->lines.lines[0]))
      EXPECT_EQ(m.wrinkle.distance(v), p->meshes[0].distance_model(o.region_vertex));  // the region boundary
    // Placed on the skin (skin_placement.h): on the ray from its foot through its region-mesh UV.
    const Vector2d foot = s.foot, from = p->meshes[0].uv.row(o.region_vertex).transpose(), to = m.mesh.uvs.row(v).transpose();
    const Vector2d a = from - foot, b = to - foot;
    EXPECT_LE(std::abs(a.x() * b.y() - a.y() * b.x()), 1e-12 * (1 + a.squaredNorm())) << "vertex " << v;
    EXPECT_GE(a.dot(b), 0.0) << "vertex " << v;
  }
  // Arc length along the line (model units) of vertices on the line, against a walk along it.
  const region::WrinkleLine& line = p->lines.lines[0];
  int on_line = 0;
  for (int v : m.line_vertices[0]) {
    if (m.wrinkle.distance(v) != 0.0) continue;
    ++on_line;
    const Vector2d uv = m.mesh.uvs.row(v);
    double walked = 0, best = 1e9, arc = 0;
    for (size_t i = 0; i + 1 < line.points.size(); ++i) {
      const Vector2d a = line.points[i], b = line.points[i + 1];
      const double t = std::clamp((uv - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      const double d = (a + t * (b - a) - uv).norm();
      if (d < best) best = d, arc = walked + t * (b - a).norm();
      walked += (b - a).norm();
    }
    EXPECT_NEAR(m.wrinkle.arc_length(v), arc * line.sigma, 1e-12) << "vertex " << v;
  }
  EXPECT_GE(on_line, 10);
  // New vertices first take the indices of removed base vertices: the mesh stays compact.
  EXPECT_EQ(m.mesh.vertexCount(), base.vertexCount() - m.stats.removed_base_vertices + m.stats.added_vertices);
  int filled = 0;
  for (int v = 0; v < base.vertexCount(); ++v) filled += m.origin[static_cast<size_t>(v)].kind == VertexOrigin::Kind::Region;
  EXPECT_EQ(filled, m.stats.removed_base_vertices);
  EXPECT_GT(filled, 0);
}

TEST(MergeFinger, RegionAtTheSeamIsClippedAndTheSeamStaysClosed) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerSeamCrease());
  const MergedMesh m = mergeRegions(base, p->groups());
  expectMergeInvariants(base, m, p->lines);
  ASSERT_EQ(m.stats.group_clipped, std::vector<char>{1});
  EXPECT_GT(m.stats.clipped_region_triangles, 0);
  // Seam vertices (u = 0 and u = 1 columns) keep index and data: checked in the invariants.
  // Fade: 0 on the clip, 1 far from it, and it grows with the distance from the seam.
  int zero = 0, one = 0;
  for (int v : m.line_vertices[0]) {
    const double fade = m.wrinkle.clip_fade(v);
    zero += fade == 0.0;
    one += fade == 1.0;
  }
  EXPECT_GT(zero, 0);
  EXPECT_GT(one, 0);
  // No region vertex is left within the clip margin of the seam.
  for (int v : m.line_vertices[0]) EXPECT_GT(m.mesh.uvs(v, 0), 0.0);
}

TEST(MergeFinger, SameInputGivesBitIdenticalOutput) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerSeamCrease());
  const MergedMesh a = mergeRegions(base, p->groups()), b = mergeRegions(base, p->groups());
  ASSERT_EQ(a.mesh.vertexCount(), b.mesh.vertexCount());
  ASSERT_EQ(a.mesh.triangleCount(), b.mesh.triangleCount());
  EXPECT_TRUE(sameBits(a.mesh.positions.data(), b.mesh.positions.data(), static_cast<size_t>(a.mesh.positions.size())));
  EXPECT_TRUE(sameBits(a.mesh.normals.data(), b.mesh.normals.data(), static_cast<size_t>(a.mesh.normals.size())));
  EXPECT_TRUE(sameBits(a.mesh.weights.data(), b.mesh.weights.data(), static_cast<size_t>(a.mesh.weights.size())));
  EXPECT_TRUE(sameBits(a.wrinkle.clip_fade.data(), b.wrinkle.clip_fade.data(), static_cast<size_t>(a.wrinkle.clip_fade.size())));
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.mesh.joints, b.mesh.joints);
}

// Flat lifting keeps every new vertex on the base surface; the 3-D area of the cut part then
// only loses the corners cut across base edges, which shrinks with the region's edge length.
TEST(MergeFinger, AreaChangeOfTheCutShrinksWithTheEdgeLength) {
  const mesh::TriangleMesh base = finger();
  MergeOptions flat;
  flat.lift = LiftMode::Flat;
  double change[2] = {0, 0};
  const double spacing[2] = {0.0015 / 2, 0.0015 / 4};  // a0 / 2 (default), a0 / 4
  for (int i = 0; i < 2; ++i) {
    region::RemeshOptions ro;
    ro.spacing = spacing[i];
    const auto p = buildPipeline(base, fingerCrease(), ro);
    const MergedMesh m = mergeRegions(base, p->groups(), flat);
    const CutAreas a = cutAreas(base, m);
    change[i] = std::abs(a.area3_added - a.area3_removed) / a.area3_removed;
    std::printf("finger, flat lift, spacing %.5f m: %d vertices added, relative 3-D area change of the cut %.3e\n", spacing[i],
                m.stats.added_vertices, change[i]);
    RecordProperty(i == 0 ? "area_change_spacing_a0_over_2" : "area_change_spacing_a0_over_4", std::to_string(change[i]));
  }
  EXPECT_LT(change[0], 5e-3);
  EXPECT_LT(change[1], change[0]);
}

// PN triangles from the radial normals put the new vertices much nearer the true cylinder than
// the flat 16-gon does, where the lift is fully smooth (within 0.25 A of the line: LiftFade); the
// faded vertices lie between the facet and the PN patch.
// x0 on the skin (skin_distance.h): the finger's side is a cylinder and the crease nearly a ring
// around it (its UV line is straight in u but for a 0.004 kink), so within 2 a0 of the line the
// distance on the skin is the distance along the finger's axis to the line's lifted points,
// whatever the UV map's scales (the fixture's sigma is 1: UV units, not the skin's).
TEST(MergeFinger, ProfileDistanceIsTheDistanceOnTheCylinder) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerCrease());
  const MergedMesh m = mergeRegions(base, p->groups());
  MergeOptions uv_option;
  uv_option.profile_distance = ProfileDistance::Uv;
  const MergedMesh uv = mergeRegions(base, p->groups(), uv_option);
  const region::WrinkleLine& line = p->lines.lines[0];
  // The side of the finger unrolled (a cylinder is developable: distances on it are plane
  // distances in (radius * angle, y)); per merged mesh the largest |x0 - distance on the
  // cylinder to its line vertices (in order around the finger)| over its vertices within 2 a0.
  const auto unrolled = [](const Eigen::Vector3d& x) { return Eigen::Vector2d(0.008 * std::atan2(x.x(), x.z()), x.y()); };
  int checked = 0;
  const auto worstOf = [&](const MergedMesh& mm) {
    std::vector<Eigen::Vector2d> on_line;
    for (int v : mm.line_vertices[0])
      if (mm.wrinkle.distance(v) == 0.0) on_line.push_back(unrolled(mm.mesh.positions.row(v).transpose()));
    std::sort(on_line.begin(), on_line.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
    EXPECT_GE(on_line.size(), 10u);
    double worst = 0;
    checked = 0;
    for (int v = 0; v < mm.mesh.vertexCount(); ++v) {
      if (mm.origin[static_cast<size_t>(v)].kind != VertexOrigin::Kind::Region || !(mm.wrinkle.distance(v) <= 2 * line.a0))
        continue;
      if (mm.wrinkle.endpoint[static_cast<size_t>(v)] == 0 || mm.wrinkle.endpoint[static_cast<size_t>(v)] == 2)
        continue;  // round ends
      const Eigen::Vector2d x = unrolled(mm.mesh.positions.row(v).transpose());
      double on_skin = 1e9;
      for (size_t i = 0; i + 1 < on_line.size(); ++i) {
        const Eigen::Vector2d a = on_line[i], d = on_line[i + 1] - a;
        const double t = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        on_skin = std::min(on_skin, (a + t * d - x).norm());
      }
      worst = std::max(worst, std::abs(mm.wrinkle.distance(v) - on_skin) / line.a0);
      ++checked;
    }
    return worst;
  };
  const double worst_uv = worstOf(uv), worst = worstOf(m);
  std::printf("finger: %d vertices within 2 a0, |x0 - distance on the cylinder| max %.3f a0 (UV * sigma: %.3f a0)\n", checked,
              worst, worst_uv);
  // Measured 0.020 a0 (the PN surface of the 16-gon is not quite the cylinder); UV * sigma 1.49 a0.
  EXPECT_GE(checked, 50);
  EXPECT_LE(worst, 0.03);
  EXPECT_GE(worst_uv, 0.3);
}

TEST(MergeFinger, PnLiftFollowsTheCylinder) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerCrease());
  // Both with x0 = UV * sigma, so that the vertices sit at the same UV in both (placed on the skin,
  // the flat and the PN surface would measure their distances differently).
  MergeOptions flat, smooth_lift;
  flat.lift = LiftMode::Flat;
  flat.profile_distance = smooth_lift.profile_distance = ProfileDistance::Uv;
  const MergedMesh pn = mergeRegions(base, p->groups(), smooth_lift), fl = mergeRegions(base, p->groups(), flat);
  const double radius = 0.008;
  double err_pn = 0, err_flat = 0;
  for (int v = 0; v < pn.mesh.vertexCount(); ++v) {
    if (pn.origin[static_cast<size_t>(v)].kind != VertexOrigin::Kind::Region) continue;
    const auto r = [&](const mesh::TriangleMesh& m) { return std::hypot(m.positions(v, 0), m.positions(v, 2)); };
    // The lift fades with the region mesh's own distance (UV * sigma) towards the region boundary.
    const int rv = pn.origin[static_cast<size_t>(v)].region_vertex;
    const bool smooth = p->meshes[0].distance_model(rv) <= 0.25 * region::reachModel(p->lines.lines[0]);
    if (smooth) err_pn = std::max(err_pn, std::abs(r(pn.mesh) - radius));
    err_flat = std::max(err_flat, std::abs(r(fl.mesh) - radius));
    EXPECT_LE(r(fl.mesh), r(pn.mesh) + 1e-15) << "vertex " << v;  // PN bulges out from the chord
    EXPECT_LE(r(pn.mesh), radius + 1e-6) << "vertex " << v;
    // Both lift to the same height along the finger (the side chart's v is linear in y).
    EXPECT_NEAR(pn.mesh.positions(v, 1), fl.mesh.positions(v, 1), 1e-12);
  }
  std::printf("max radial error: flat %.3e m, PN %.3e m\n", err_flat, err_pn);
  EXPECT_GT(err_flat, 1e-5);  // the 16-gon's sagitta is r (1 - cos(pi/16)) = 1.5e-4 m
  EXPECT_LT(err_pn, 0.1 * err_flat);
}

}  // namespace
}  // namespace furrow::merge::test
