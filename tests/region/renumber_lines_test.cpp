// A region and its mesh renumbered after a line before them was deleted are what building them
// anew from the new line set gives, field for field; other lines are not renumbered.
#include "furrow/region/renumber_lines.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

namespace furrow::region::test {
namespace {

// Expects `same` of every pair of elements of two vectors of equal size.
template <class T, class Same>
void expectEach(const std::vector<T>& a, const std::vector<T>& b, Same same) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) same(a[i], b[i]);
}

void expectSameRegion(const Region& a, const Region& b) {
  EXPECT_EQ(a.group, b.group);
  EXPECT_EQ(a.lines, b.lines);
  EXPECT_EQ(a.line_set, b.line_set);
  expectEach(a.levels, b.levels, [](const Level& x, const Level& y) {
    EXPECT_EQ(x.distance, y.distance);
    EXPECT_EQ(x.over_a, y.over_a);
    EXPECT_EQ(x.is_reach, y.is_reach);
  });
  expectEach(a.voronoi_edges, b.voronoi_edges, [](const VoronoiEdge& x, const VoronoiEdge& y) {
    EXPECT_EQ(x.points, y.points);
    EXPECT_EQ(x.distance, y.distance);
    EXPECT_EQ(x.parabolic, y.parabolic);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(x.sites[k].line, y.sites[k].line);
      EXPECT_EQ(x.sites[k].segment, y.sites[k].segment);
      EXPECT_EQ(x.sites[k].vertex, y.sites[k].vertex);
    }
  });
  expectEach(a.contours, b.contours, [](const Contour& x, const Contour& y) {
    EXPECT_EQ(x.level, y.level);
    EXPECT_EQ(x.closed, y.closed);
    EXPECT_EQ(x.points, y.points);
  });
  expectEach(a.boundary, b.boundary, [](const BoundaryPolygon& x, const BoundaryPolygon& y) {
    EXPECT_EQ(x.outer, y.outer);
    EXPECT_EQ(x.holes, y.holes);
  });
  EXPECT_EQ(a.arc_tolerance_uv, b.arc_tolerance_uv);
  // The site index answers alike (line ids of the new set), on a grid over the region.
  for (double u = 0.05; u < 1; u += 0.05)
    for (double v = 0.05; v < 1; v += 0.05) {
      const NearestSite s = a.nearest({u, v}), t = b.nearest({u, v});
      EXPECT_EQ(s.line, t.line);
      EXPECT_EQ(s.segment, t.segment);
      EXPECT_EQ(s.distance, t.distance);
    }
}

TEST(RenumberLines, DeletingALineRenumbersTheGroupsAfterItAsBuildingThemAnewWould) {
  const std::vector<WrinkleLine> palm = palmLines();
  const LineSet before = validateLines(palm);
  int total = 0;
  for (size_t deleted = 0; deleted < palm.size(); ++deleted) {
    std::vector<WrinkleLine> fewer = palm;
    fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(deleted));
    const LineSet now = validateLines(fewer);
    int renumbered = 0;
    for (size_t old_group = 0; old_group < before.groups.size(); ++old_group) {
      const Region built = buildRegion(before, static_cast<int>(old_group));
      const RegionMesh mesh = remeshRegion(built);
      for (size_t g = 0; g < now.groups.size(); ++g) {
        const std::optional<Region> copy = renumberRegion(built, now, static_cast<int>(g));
        if (!copy) continue;
        SCOPED_TRACE("deleted " + palm[deleted].name + ", group " + std::to_string(old_group) + " -> " + std::to_string(g));
        ++renumbered;
        const Region fresh = buildRegion(now, static_cast<int>(g));
        expectSameRegion(*copy, fresh);
        const RegionMesh renamed = renumberRegionMesh(mesh, built, *copy), remeshed = remeshRegion(fresh);
        EXPECT_EQ(renamed.uv, remeshed.uv);
        EXPECT_EQ(renamed.triangles, remeshed.triangles);
        EXPECT_EQ(renamed.distance_model, remeshed.distance_model);
        ASSERT_EQ(renamed.site.size(), remeshed.site.size());
        for (size_t v = 0; v < renamed.site.size(); ++v) {
          EXPECT_EQ(renamed.site[v].line, remeshed.site[v].line) << "vertex " << v;
          EXPECT_EQ(renamed.site[v].segment, remeshed.site[v].segment) << "vertex " << v;
        }
      }
    }
    // Every group whose lines all come after the deleted one, and that it did not touch, is
    // renumbered (the groups before it keep their ids: nothing to renumber).
    int expected = 0;
    for (const auto& group : now.groups)
      if (group.front() >= static_cast<int>(deleted)) {
        bool untouched = true;
        for (int l : group)
          untouched = untouched && before.group_of_line[static_cast<size_t>(l) + 1] != before.group_of_line[deleted];
        expected += untouched;
      }
    EXPECT_EQ(renumbered, expected) << "deleted " << palm[deleted].name;
    total += renumbered;
  }
  EXPECT_GE(total, 5);  // not vacuous: the palm's lines form several groups
}

TEST(RenumberLines, OtherLinesOrTheSameIdsAreNotRenumbered) {
  const std::vector<WrinkleLine> palm = palmLines();
  const LineSet before = validateLines(palm);
  const Region built = buildRegion(before, static_cast<int>(before.groups.size()) - 1);
  EXPECT_FALSE(renumberRegion(built, before, static_cast<int>(before.groups.size()) - 1)) << "the same ids";
  std::vector<WrinkleLine> moved = palm;
  moved.erase(moved.begin());
  for (auto& p : moved.back().points) p.x() += 1e-9;  // the last group's line, moved a little
  const LineSet now = validateLines(moved);
  for (size_t g = 0; g < now.groups.size(); ++g) EXPECT_FALSE(renumberRegion(built, now, static_cast<int>(g))) << "group " << g;
  EXPECT_FALSE(renumberRegion(built, now, -1));
  EXPECT_FALSE(renumberRegion(built, now, static_cast<int>(now.groups.size())));
}

}  // namespace
}  // namespace furrow::region::test
