// The long run of issue 11's generator: `furrow_region_stress [SETS] [SEED] [--from K] [--dump K]`
// (default 100,000 sets, seed 1) checks every set like the test suite does and prints failures
// per kind, the slowest set, and sets over 2 s. Not a ctest: it takes tens of minutes.
//   --from K   skip the first K sets (they are still generated, so set numbers stay the same)
//   --dump K   print set K as a lines file (for `furrow region --lines`) and stop
//   --verbose  print each set's number and kind before checking it (find a set that hangs)
//   --isotropic  mesh every set isotropically (default: anisotropic, the library's default)
#include "line_set_generator.h"
#include "region_set_checks.h"

#include <furrow/region/line_fields.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace {

nlohmann::ordered_json linesJson(const furrow::region::test::GeneratedSet& set) {
  nlohmann::ordered_json lines = nlohmann::ordered_json::array();
  for (const auto& l : set.lines) lines.push_back(furrow::region::lineRecordJson(l));
  return {{"chart", {{"min", {0, 0}}, {"max", {1, 1}}}}, {"lines", lines}};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace furrow::region;
  long count = 100000, from = 0, dump = -1;
  unsigned long long seed = 1;
  bool verbose = false, anisotropic = true;
  int positional = 0;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--from") && k + 1 < argc) from = std::atol(argv[++k]);
    else if (!std::strcmp(argv[k], "--dump") && k + 1 < argc) dump = std::atol(argv[++k]);
    else if (!std::strcmp(argv[k], "--verbose")) verbose = true;
    else if (!std::strcmp(argv[k], "--isotropic")) anisotropic = false;
    else if (positional == 0 && ++positional) count = std::atol(argv[k]);
    else if (positional == 1 && ++positional) seed = std::strtoull(argv[k], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: furrow_region_stress [SETS] [SEED] [--from K] [--dump K] [--verbose] [--isotropic]\n");
      return 2;
    }
  }
  test::LineSetGenerator generator(seed);
  long failed = 0, slow = 0, checked = 0, per_kind[test::kSetKinds] = {}, failed_kind[test::kSetKinds] = {};
  double slowest = 0.0, total = 0.0;
  long slowest_set = -1, vertices = 0, small_angle_triangles = 0;
  double min_angle = 180.0;
  for (long k = 0; k < count; ++k) {
    const test::GeneratedSet set = generator.next();
    if (k == dump) {
      std::cout << linesJson(set).dump(1) << "\n";
      return 0;
    }
    if (k < from || dump >= 0) continue;
    if (verbose) std::fprintf(stderr, "set %ld (%s)\n", k, test::kindName(set.kind));
    ++checked;
    ++per_kind[static_cast<int>(set.kind)];
    const test::SetResult r = test::checkLineSet(set.lines, 200, static_cast<std::uint64_t>(k), anisotropic);
    if (r.seconds > slowest) slowest = r.seconds, slowest_set = k;
    total += r.seconds;
    vertices += r.vertices;
    small_angle_triangles += r.small_angle_triangles;
    if (r.failures.empty()) min_angle = std::min(min_angle, r.min_angle_deg);
    if (r.seconds > 2.0 && r.segments <= 200) {
      ++slow;
      std::printf("SLOW set %ld (%s): %.2f s\n", k, test::kindName(set.kind), r.seconds);
    }
    if (!r.failures.empty()) {
      ++failed;
      ++failed_kind[static_cast<int>(set.kind)];
      if (failed <= 50) std::printf("FAIL set %ld (%s): %s\n", k, test::kindName(set.kind), r.failures.front().c_str());
      std::fflush(stdout);
    }
    if (checked % 1000 == 0) {
      std::fprintf(stderr, "\r%ld / %ld sets, %ld failed", k + 1, count, failed);
      std::fflush(stderr);
    }
  }
  if (dump >= 0) {
    std::fprintf(stderr, "furrow_region_stress: set %ld is beyond the %ld sets asked for\n", dump, count);
    return 2;
  }
  std::fprintf(stderr, "\n");
  for (int k = 0; k < test::kSetKinds; ++k)
    std::printf("%-22s %7ld sets, %ld failed\n", test::kindName(static_cast<test::SetKind>(k)), per_kind[k], failed_kind[k]);
  std::printf(
      "sets %ld (seed %llu, from %ld), failed %ld, over 2 s (<= 200 segments) %ld, slowest %.3f s (set %ld), "
      "mean %.4f s, mean vertices %.0f\n",
      checked, seed, from, failed, slow, slowest, slowest_set, total / static_cast<double>(std::max(checked, 1L)),
      static_cast<double>(vertices) / static_cast<double>(std::max(checked, 1L)));
  std::printf("sets drawn again because validateLines refused them as overlaps: %ld\n", generator.overlapRedraws());
  std::printf(
      "triangles below 20 degrees (all near input angles below %g degrees): %ld in all, %.2f per set; "
      "smallest angle of a passing set %.2f degrees\n",
      test::kSmallInputAngleDeg, small_angle_triangles,
      static_cast<double>(small_angle_triangles) / static_cast<double>(std::max(checked, 1L)), min_angle);
  return failed == 0 && slow == 0 ? 0 : 1;
}
