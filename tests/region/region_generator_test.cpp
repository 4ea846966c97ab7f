// Issue 11: generated line sets of every kind a user draws go through the region stage and are
// checked against brute force (region_set_checks.h), each meshed both ways (isotropic and the
// default anisotropic mesh). 1,000 sets here (FURROW_REGION_SETS
// overrides); the long run is the furrow_region_stress program.
#include "line_set_generator.h"
#include "region_set_checks.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace furrow::region {
namespace {

// A regression set passes every check of checkLineSet meshed isotropically and anisotropically.
void expectValidBothWays(const std::vector<WrinkleLine>& lines, unsigned samples) {
  for (const bool anisotropic : {false, true}) {
    const test::SetResult r = test::checkLineSet(lines, samples, 1, anisotropic);
    EXPECT_TRUE(r.failures.empty()) << (anisotropic ? "anisotropic: " : "isotropic: ") << r.failures.front();
  }
}

int setCount() {
  const char* s = std::getenv("FURROW_REGION_SETS");
  return s ? std::max(1, std::atoi(s)) : 1000;
}

// The long run (100,000 sets and more, other seeds) is furrow_region_stress.
TEST(RegionGenerator, EveryGeneratedSetGivesAValidRegionMesh) {
  test::LineSetGenerator generator(20261216);
  const int count = setCount();
  int failed = 0, per_kind[test::kSetKinds] = {}, failed_kind[test::kSetKinds] = {};
  double slowest = 0.0;
  for (int k = 0; k < count; ++k) {
    const test::GeneratedSet set = generator.next();
    ++per_kind[static_cast<int>(set.kind)];
    for (const bool anisotropic : {false, true}) {
      const test::SetResult r = test::checkLineSet(set.lines, 200, static_cast<std::uint64_t>(k), anisotropic);
      slowest = std::max(slowest, r.seconds);
      if (r.failures.empty()) continue;
      ++failed;
      ++failed_kind[static_cast<int>(set.kind)];
      if (failed <= 5)
        ADD_FAILURE() << "set " << k << " (" << test::kindName(set.kind) << ", " << (anisotropic ? "anisotropic" : "isotropic")
                      << "): " << r.failures.front();
    }
  }
  for (int k = 0; k < test::kSetKinds; ++k)
    std::printf("  %-22s %4d sets, %d failed\n", test::kindName(static_cast<test::SetKind>(k)), per_kind[k], failed_kind[k]);
  std::printf("  slowest set: %.3f s; sets drawn again as overlaps: %ld\n", slowest, generator.overlapRedraws());
  EXPECT_EQ(failed, 0) << "of " << count;
  EXPECT_LE(generator.overlapRedraws(), count / 100) << "the generator draws distinct creases";
}

// The smallest failing input of issue 11: one nearly straight three-point line.
TEST(RegionGenerator, NearlyStraightThreePointLine) {
  WrinkleLine l;
  l.name = "l0";
  l.points = {{0.7973821688452454, 0.6497545869706524},
              {0.7894619340374656, 0.6485253432535185},
              {0.7755939268991286, 0.6463729877921346}};
  l.a0 = 0.0004018128459198581;
  l.h0 = 8.798829720452176e-05;
  l.sigma = 0.36;
  expectValidBothWays({l}, 2000);
}

// Set 66651 of furrow_region_stress (seed 1): a tiny-segments stroke whose point 8 lies 1.2e-7
// from point 7, within the snap tolerance of segment 6-7: noding puts it into that segment, and
// cleaning then dropped point 7 between the two copies of point 8, a zero-length segment the
// crossing step refused ("collapses to zero length after snapping").
TEST(RegionGenerator, TwoCopiesOfAPointLeftSideBySideByCleaning) {
  WrinkleLine l;
  l.name = "l0";
  l.points = {{0.6567134476340852, 0.681098553638956},  {0.6567096382278884, 0.6810998944362008},
              {0.676390333492002, 0.6761660373450236},  {0.6763905688499405, 0.6761653642829175},
              {0.6993351197716926, 0.6430617365317085}, {0.7038213670050033, 0.6171267225240195},
              {0.7038187939949697, 0.6171266709717133}, {0.7312876293770069, 0.5772348249202672},
              {0.7312875633156316, 0.5772349208569981}, {0.7417136723161067, 0.5620185497303066}};
  l.a0 = 0.0036879549448325423;
  l.h0 = 0.0005618335230044442;
  l.sigma = 1.1043902999979265;
  expectValidBothWays({l}, 2000);
}

// Found by furrow_fuzz_region_pipeline (tests/fuzz/regressions/region_pipeline/
// self_touching_stroke.json): a stroke that comes back through its own second point, its end
// 4.9e-7 beside it. The touch is noded (the point twice in the line); stroke cleaning moved one
// occurrence by an ulp and the remesh's constraints then crossed (std::logic_error). Both
// occurrences stay one point, and the set passes every brute-force check.
TEST(RegionGenerator, StrokeThroughItsOwnPoint) {
  WrinkleLine l = test::line("l1",
                             {{0.7973821688452450374656, 0.6675253432535185},
                              {0.7755939268992373, 0.656372497545869706523},
                              {0.7894619340374656, 0.6475253453231855},
                              {0.7755939268, 0.6475253432535185},
                              {0.7755939268992372, 0.6563729879799877993346}},
                             0.004012881459198582, 0.33);
  l.h0 = 8.798829720452176e-05;
  const LineSet set = validateLines({l});
  const auto& p = set.lines[0].points;
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[1], p[4]);  // the touch, noded: one point twice
  expectValidBothWays({l}, 2000);
}

// Found by the same fuzz run after that fix (regressions/region_pipeline/
// stroke_through_its_point_off_by_ulps.json): a stroke whose fifth point lies 8.7e-15 from its
// second; and by a later run (stroke_end_on_its_point_off_by_ulps.json): a stroke whose END lies
// 1.4e-13 from its second point (an end was never attached to its own line). The later point is
// noded onto the earlier (within 1e-12), so no two points of a stroke are an ulp apart.
TEST(RegionGenerator, StrokeThroughItsOwnPointOffByUlps) {
  const std::vector<std::vector<Eigen::Vector2d>> strokes = {{{0.7973821688452494, 0.6497540223212774},
                                                              {0.7894619350374566, 0.6675253432535185},
                                                              {0.7755939268992375, 0.656372497545869706523},
                                                              {0.789471934031688452494, 0.6497545869704136},
                                                              {0.7894619350374656, 0.6675253432535185},
                                                              {0.77559392689974656, 0.6475253432535185},
                                                              {0.7755939268992372, 0.6563700000001625696513}},
                                                             {{0.7973821688452494, 0.6193403746504136},
                                                              {0.7894619350374656, 0.6675253432535185},
                                                              {0.7700001438295437, 0.656372497545869706523},
                                                              {0.789471934031688452494, 0.6497545869704136},
                                                              {0.7894619350374656, 0.6675253432536563700000001625696513}}};
  for (const auto& points : strokes) {
    WrinkleLine l = test::line("l[", points, 0.004012881459198582, 0.33);
    l.h0 = 8.798829720452176e-05;
    const LineSet set = validateLines({l});
    const auto& p = set.lines[0].points;
    for (size_t a = 0; a < p.size(); ++a)
      for (size_t b = a + 2; b < p.size(); ++b)
        EXPECT_TRUE(p[a] == p[b] || (p[a] - p[b]).norm() > 1e-12) << a << " and " << b << " are distinct points an ulp apart";
    expectValidBothWays({l}, 2000);
  }
}

// Exactly collinear interior points, and lines of different reach sharing an end point.
TEST(RegionGenerator, CollinearPointsAndSharedEndsOfDifferentReach) {
  WrinkleLine a;
  a.name = "a";
  a.points = {{0.3, 0.5}, {0.35, 0.5}, {0.4, 0.5}, {0.45, 0.5}};
  a.a0 = 0.01;
  a.h0 = 0.004;
  WrinkleLine b = a;
  b.name = "b";
  b.points = {{0.45, 0.5}, {0.5, 0.55}, {0.55, 0.6}};
  b.a0 = 0.006;
  b.reach = 0.09;
  expectValidBothWays({a, b}, 4000);
}

// Found by the generator: two branches of different widths from one point, whose level ring
// Clipper's grid left with a hook at a flat concave corner; snapping folded it into a spike and
// the constrained triangulation crashed (SIGSEGV in star_hole).
TEST(RegionGenerator, BranchesOfDifferentWidthsDoNotFoldAContour) {
  WrinkleLine a;
  a.name = "l0";
  a.points = {{0.375088684211958, 0.6454485331976416},
              {0.37742072889026224, 0.6590935531333333},
              {0.39009216672348945, 0.670547437114428},
              {0.4015229606530239, 0.6778543931294458}};
  a.sigma = 1.6769976831831654;
  a.a0 = 0.027649448284756253;
  a.h0 = 0.01026976940277936;
  a.taper = 0.04993913510671774;
  WrinkleLine b = a;
  b.name = "l1";
  b.points = {{0.375088684211958, 0.6454485331976416},
              {0.40772877001487523, 0.6470370084046899},
              {0.43686856, 0.664647801},
              {0.457286649, 0.675647471}};
  b.a0 = 0.010427154247202723;
  b.h0 = 0.003593597135259206;
  b.taper = 0.0;
  expectValidBothWays({a, b}, 2000);
}

// Found by the generator: two strokes continuing each other whose ends overlap by 1.9e-4 UV
// (more than the snap tolerance apart, each within it of the other's segment) attached to each
// other and were refused as a collinear overlap. Now they share an end.
TEST(RegionGenerator, StrokesWhoseEndsOverlapShareAnEnd) {
  auto make = [](const char* name, std::vector<Eigen::Vector2d> pts, double a0) {
    WrinkleLine l;
    l.name = name;
    l.points = std::move(pts);
    l.sigma = 0.87936806231869102;
    l.a0 = a0;
    l.h0 = 0.3 * a0;
    return l;
  };
  const std::vector<WrinkleLine> lines{
      make("l0", {{0.502451118, 0.582852633}, {0.486045762, 0.603684604}}, 0.011568516603817299),
      make("l2", {{0.502321594, 0.582988928}, {0.532849827, 0.545338286}, {0.545794086, 0.514683074}}, 0.0092787950142183828)};
  const LineSet set = validateLines(lines);
  ASSERT_EQ(set.lines.size(), 2u);
  EXPECT_EQ(set.lines[0].points.front(), set.lines[1].points.front()) << "the two strokes share their end";
  expectValidBothWays(lines, 2000);
}

// Found by the long run (seed 1, set 27951): two crossing lines of different widths, whose reach
// rings meet in a notch; snapping folded a vertex of the notch back along its edge and cutting
// that loop took the notch's corner with it, so the boundary cut 24 chord tolerances outside the
// reach. The loop is now replaced by the point where its edges meet.
TEST(RegionGenerator, AFoldBesideANotchKeepsTheNotch) {
  WrinkleLine a;
  a.name = "l0";
  a.points = {{0.6408152396643418, 0.32893158545411755}, {0.6375789988271388, 0.5067702464220547}};
  a.sigma = 0.6284398653482695;
  a.a0 = 0.00514539429803433;
  a.h0 = 0.0023162435974922136;
  WrinkleLine b = a;
  b.name = "l1";
  b.points = {{0.6917756654291849, 0.41110924788254094}, {0.5846248932758465, 0.42459258399363137}};
  b.a0 = 0.005932074468083636;
  b.h0 = 0.0017172222058825274;
  expectValidBothWays({a, b}, 4000);
}

}  // namespace
}  // namespace furrow::region
