// The long run of issue 11's generator: `furrow_region_stress [SETS] [SEED]` (default 100,000
// sets, seed 1) checks every set like the test suite does and prints failures per kind, the
// slowest set, and sets over 2 s. Not a ctest: it takes tens of minutes.
#include "line_set_generator.h"
#include "region_set_checks.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  using namespace furrow::region;
  const long count = argc > 1 ? std::atol(argv[1]) : 100000;
  const unsigned long long seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  test::LineSetGenerator generator(seed);
  long failed = 0, slow = 0, per_kind[test::kSetKinds] = {}, failed_kind[test::kSetKinds] = {};
  double slowest = 0.0, total = 0.0;
  long vertices = 0;
  for (long k = 0; k < count; ++k) {
    const test::GeneratedSet set = generator.next();
    ++per_kind[static_cast<int>(set.kind)];
    const test::SetResult r = test::checkLineSet(set.lines, 200, static_cast<std::uint64_t>(k));
    slowest = std::max(slowest, r.seconds);
    total += r.seconds;
    vertices += r.vertices;
    if (r.seconds > 2.0 && r.segments <= 200) ++slow;
    if (!r.failures.empty()) {
      ++failed;
      ++failed_kind[static_cast<int>(set.kind)];
      if (failed <= 20) std::printf("FAIL set %ld (%s): %s\n", k, test::kindName(set.kind), r.failures.front().c_str());
    }
    if ((k + 1) % 1000 == 0) {
      std::fprintf(stderr, "\r%ld / %ld sets, %ld failed", k + 1, count, failed);
      std::fflush(stderr);
    }
  }
  std::fprintf(stderr, "\n");
  for (int k = 0; k < test::kSetKinds; ++k)
    std::printf("%-22s %7ld sets, %ld failed\n", test::kindName(static_cast<test::SetKind>(k)), per_kind[k], failed_kind[k]);
  std::printf("sets %ld, failed %ld, over 2 s (<= 200 segments) %ld, slowest %.3f s, mean %.4f s, mean vertices %.0f\n",
              count, failed, slow, slowest, total / static_cast<double>(count),
              static_cast<double>(vertices) / static_cast<double>(count));
  return failed == 0 && slow == 0 ? 0 : 1;
}
