#pragma once
// Thread CPU time for the benchmarks that compare ways in one loop: the machine is shared (CI,
// builds on the other core), and wall time would count a preempted interval into one way's ratio.
#include <ctime>

namespace furrow::bench {

inline double threadNanoseconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

inline double threadSeconds() { return 1e-9 * threadNanoseconds(); }

}  // namespace furrow::bench
