// The crease as the output mesh shows it, on the procedural finger (issue 12, items 2 and 4):
// plane sections through the displaced merged mesh follow h phi(x/a0) within 1 % of h between
// vertices, and the region meets the band and the base mesh without a crease of its own.
#include "crease_measures.h"
#include "merge_checks.h"

#include "furrow/animation/wrinkle_displacement.h"
#include "furrow/merge/surface_lift.h"

#include <cstdio>

namespace furrow::merge::test {
namespace {

// The merged finger, displaced at its rest depths by the animation library's binding.
struct DisplacedMerge {
  MergedMesh merged;
  animation::WrinkleBinding binding;
  mesh::Positions displaced;
};

// With x0 = UV distance * sigma: the finger fixture's lines have sigma 1 (UV units) on a side
// chart stretched 1.78x across them, so on the skin its levels would lie 1.78x apart; these tests
// measure the levels and the lift in the metric the region placed them in. x0 on the skin is
// MergeFinger.ProfileDistanceIsTheDistanceOnTheCylinder, and on the hand rest_crease_test.cpp.
DisplacedMerge displaceAtRest(const mesh::TriangleMesh& base, const Pipeline& p) {
  MergeOptions options;
  options.profile_distance = ProfileDistance::Uv;
  DisplacedMerge d{mergeRegions(base, p.groups(), options), {}, {}};
  const MergedMesh& m = d.merged;
  animation::WrinkleVertexAttributes attributes;
  attributes.line = Eigen::Map<const Eigen::VectorXi>(m.wrinkle.line.data(), static_cast<long>(m.wrinkle.line.size()));
  attributes.rest_distance = m.wrinkle.distance;
  attributes.rest_normal = m.wrinkle.rest_normal;
  attributes.taper = m.wrinkle.clip_fade;  // the finger's lines have no end taper
  std::vector<animation::WrinkleLineShape> shapes;
  Eigen::VectorXd depths(static_cast<long>(p.lines.lines.size()));
  for (size_t l = 0; l < p.lines.lines.size(); ++l) {
    const region::WrinkleLine& line = p.lines.lines[l];
    shapes.push_back({line.a0, region::reachModel(line) / line.a0});
    depths(static_cast<long>(l)) = line.h0;
  }
  d.binding = animation::bindWrinkles(attributes, shapes);
  d.displaced = m.mesh.positions;
  animation::displaceRestSpace(d.binding, depths, d.displaced);
  return d;
}

test_support::CreaseSurface surfaceOf(const DisplacedMerge& d, const Pipeline& p) {
  test_support::CreaseSurface c;
  c.merged = &d.merged, c.flat = &d.merged.mesh.positions, c.displaced = &d.displaced;
  c.normals = &d.merged.wrinkle.rest_normal, c.weight = &d.binding.weight, c.lines = &p.lines;
  for (const region::Region& r : p.regions) c.group_region.push_back(&r);
  for (const region::WrinkleLine& l : p.lines.lines) c.depth.push_back(l.h0);
  return c;
}

// Every output triangle has a positive 3-D area and faces the way its vertex normals do.
void expectNoFlippedTriangles(const mesh::TriangleMesh& m, const mesh::Positions& x) {
  int flipped = 0, degenerate = 0;
  for (int f = 0; f < m.triangleCount(); ++f) {
    const Eigen::Vector3d p = x.row(m.triangles(f, 0)), q = x.row(m.triangles(f, 1)), r = x.row(m.triangles(f, 2));
    const Eigen::Vector3d face = (q - p).cross(r - p);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) n += m.normals.row(m.triangles(f, k)).transpose();
    degenerate += !(face.norm() > 0);
    flipped += face.dot(n) <= 0;
  }
  EXPECT_EQ(degenerate, 0);
  EXPECT_EQ(flipped, 0);
}

TEST(CreaseSection, FingerSectionsFollowTheProfileWithinOnePercentOfH) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerCrease());
  const DisplacedMerge d = displaceAtRest(base, *p);
  const test_support::SectionDeviation dev = test_support::crossSectionDeviation(surfaceOf(d, *p), 0.5);
  std::printf("finger: %d sections, %ld samples, worst deviation %.3f %% of h at x = %.3f a0\n", dev.sections, dev.samples,
              100 * dev.worst, dev.worst_x_over_a);
  EXPECT_GE(dev.sections, 20);
  EXPECT_LE(dev.worst, 0.01);
}

TEST(CreaseSection, TheOldLevelsMissTheProfileByMoreThanOnePercent) {
  // Not vacuous: the same measure on the levels before issue 12 finds their 2 % peak.
  const mesh::TriangleMesh base = finger();
  auto p = std::make_unique<Pipeline>();
  {
    const auto q = buildPipeline(base, fingerCrease());
    p->lines = q->lines;
  }
  region::RegionOptions old;
  old.levels = {0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0};
  for (int g = 0; g < static_cast<int>(p->lines.groups.size()); ++g) p->regions.push_back(region::buildRegion(p->lines, g, old));
  for (const region::Region& r : p->regions) p->meshes.push_back(region::remeshRegion(r));
  const DisplacedMerge d = displaceAtRest(base, *p);
  const test_support::SectionDeviation dev = test_support::crossSectionDeviation(surfaceOf(d, *p), 0.5);
  std::printf("finger, old levels: worst deviation %.3f %% of h at x = %.3f a0\n", 100 * dev.worst, dev.worst_x_over_a);
  EXPECT_GT(dev.worst, 0.015);
}

// Both region meshes. Across every region-boundary edge the dihedral is within 1 degree of the
// base facets' under the two triangles (the measure). Against the same two triangles laid
// on the facets (flat lift, a stricter measure) the isotropic mesh is within 1 degree too; the
// anisotropic one within 2.5 (measured 2.30 / 1.50 displaced: on this coarse finger, facets 3.1 mm
// wide under a reach of 10 mm, the outer band's triangles are longer than a facet and fan from a
// vertex of the 5.12 a ring, lifted 0.29 mm off the flat facets, to the boundary vertices; the
// footprint measure there is 0.000 degrees).
TEST(CreaseSection, FingerRegionMeetsBandAndBaseWithoutACreaseOfItsOwn) {
  const mesh::TriangleMesh base = finger();
  for (const bool anisotropic : {false, true})
    for (const auto& lines : {fingerCrease(), fingerSeamCrease()}) {
      region::RemeshOptions remesh;
      remesh.anisotropic = anisotropic;
      const auto p = buildPipeline(base, lines, remesh);
      const DisplacedMerge d = displaceAtRest(base, *p);
      expectMergeInvariants(base, d.merged, p->lines);
      expectNoFlippedTriangles(d.merged.mesh, d.displaced);
      MergeOptions flat;
      flat.lift = LiftMode::Flat;
      const mesh::Positions on_base = mergeRegions(base, p->groups(), flat).mesh.positions;
      for (const mesh::Positions* x : {&d.merged.mesh.positions, &d.displaced}) {
        const test_support::BoundaryDihedrals b = test_support::regionBoundaryDihedrals(base, d.merged, *x, on_base);
        std::printf(
            "finger %s%s, %s: %d region-boundary edges, worst dihedral excess %.3f deg (%.3f vs %.3f on the base), "
            "%.3f deg over the base facets; %d cut edges, worst excess %.3f deg\n",
            lines[0].name.c_str(), x == &d.displaced ? " displaced" : "", anisotropic ? "anisotropic" : "isotropic", b.edges,
            b.worst_excess_deg, b.worst_dihedral_deg, b.worst_reference_deg, b.worst_footprint_excess_deg, b.cut_edges,
            b.cut_worst_excess_deg);
        EXPECT_GT(b.edges, 20);
        EXPECT_LE(b.worst_excess_deg, anisotropic ? 2.5 : 1.0);
        EXPECT_LE(b.cut_worst_excess_deg, 1.0);
        EXPECT_LE(b.worst_footprint_excess_deg, 1.0);  // the finger's band has no slivers
      }
    }
}

TEST(CreaseSection, RegionVerticesNearTheBoundaryLieOnTheFlatFacetAndKeepTheInterpolatedNormal) {
  const mesh::TriangleMesh base = finger();
  const auto p = buildPipeline(base, fingerCrease());
  const MergedMesh m = mergeRegions(base, p->groups());
  const mesh::UvLocator locator(base.uvs, base.triangles);
  const double reach = region::reachModel(p->lines.lines[0]);
  int flat = 0, smooth = 0;
  for (int v = 0; v < m.mesh.vertexCount(); ++v) {
    if (m.origin[static_cast<size_t>(v)].kind != VertexOrigin::Kind::Region) continue;
    const auto loc = locator.locate(m.mesh.uvs.row(v).transpose());
    ASSERT_TRUE(loc);
    std::array<Eigen::Vector3d, 3> c, n;
    for (int k = 0; k < 3; ++k)
      c[static_cast<size_t>(k)] = base.positions.row(base.triangles(loc->triangle, k)).transpose(),
      n[static_cast<size_t>(k)] = base.normals.row(base.triangles(loc->triangle, k)).transpose();
    const Eigen::Vector3d& b = loc->barycentric;
    const Eigen::Vector3d on_facet = b(0) * c[0] + b(1) * c[1] + b(2) * c[2];
    const double off = (m.mesh.positions.row(v).transpose() - on_facet).norm();
    // The written normal is the corner normals' blend: what a renderer shades the base facet with.
    EXPECT_LT((m.mesh.normals.row(v).transpose() - blendNormal(c, n, b)).norm(), 1e-12) << "vertex " << v;
    // The lift fades with the region mesh's own distance (UV * sigma) towards the region boundary.
    const double x_uv = p->meshes[0].distance_model(m.origin[static_cast<size_t>(v)].region_vertex);
    if (x_uv >= 0.75 * reach) {
      ++flat;
      EXPECT_LT(off, 1e-12) << "vertex " << v << " at x_uv = " << x_uv;
    } else if (x_uv <= 0.25 * reach) {
      ++smooth;
      EXPECT_LT((m.mesh.positions.row(v).transpose() - pnTrianglePoint(c, n, b)).norm(), 1e-12) << "vertex " << v;
    }
  }
  EXPECT_GT(flat, 10);
  EXPECT_GT(smooth, 10);
}

TEST(CreaseSection, LiftWeightFadesSmoothlyAndRejectsBadInput) {
  EXPECT_EQ(pnLiftWeight(0.0, 1.0), 0.0);
  EXPECT_EQ(pnLiftWeight(-0.1, 1.0), 0.0);
  EXPECT_EQ(pnLiftWeight(0.25, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(pnLiftWeight(0.5, 1.0), 0.5);
  EXPECT_EQ(pnLiftWeight(0.75, 1.0), 1.0);
  EXPECT_EQ(pnLiftWeight(INFINITY, 1.0), 1.0);
  double previous = 0;
  for (int i = 0; i <= 100; ++i) {
    const double w = pnLiftWeight(i / 100.0, 1.0);
    EXPECT_GE(w, previous);
    previous = w;
  }
  EXPECT_THROW(pnLiftWeight(NAN, 1.0), std::invalid_argument);
  EXPECT_THROW(pnLiftWeight(0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(pnLiftWeight(0.5, 1.0, {0.25, 0.0}), std::invalid_argument);
  EXPECT_THROW(pnLiftWeight(0.5, 1.0, {-0.1, 0.5}), std::invalid_argument);
  const std::array<Eigen::Vector3d, 3> c{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  const std::array<Eigen::Vector3d, 3> n{Eigen::Vector3d(-0.3, -0.3, 1).normalized(), Eigen::Vector3d(0.3, 0, 1).normalized(),
                                         Eigen::Vector3d(0, 0.3, 1).normalized()};
  const Eigen::Vector3d b(0.2, 0.3, 0.5);
  EXPECT_EQ(fadedPnPoint(c, n, b, 0.0), Eigen::Vector3d(0.3, 0.5, 0));
  EXPECT_EQ(fadedPnPoint(c, n, b, 1.0), pnTrianglePoint(c, n, b));
  EXPECT_THROW(fadedPnPoint(c, n, b, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace furrow::merge::test
