#pragma once
// Depth-ratio tables (depth_ratio_table.h) shared per reach ratio k, so that every solve for a k
// uses one table and its build (3.5-4.4 ms, bench/profile DepthRatioTableBuild) is paid once per k.
//
// DepthRatioTableCache keeps tables by the exact value of k, up to a capacity; past it, the least
// recently used is dropped (a table still held by a caller, e.g. a RestProfile of solve_profile.h,
// stays alive with it). sharedDepthRatioTable is the process-wide cache solveProfile uses:
// capacity kDepthRatioTableCapacity, plus the default k = 20/3 kept apart, built on first use and
// never dropped. A rig with more distinct k than the capacity, all solved every frame, rebuilds
// tables: the results are the same, since a table is a function of k only, but each rebuild
// costs a build.
//
// Threading: safe from any thread. A lookup takes one mutex (none for the default k through
// defaultDepthRatioTable); a miss builds outside the lock, so two threads may both build the same
// k once (one copy is kept).
// Errors: InvalidProfileInput for k not finite or <= 2; capacity 0.
// Complexity: O(1) expected per lookup, one table build per miss. Memory ~4 KB per table.
#include "furrow/profile/depth_ratio_table.h"
#include "furrow/profile/shape_function.h"

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace furrow::profile {

/// Distinct non-default reach ratios the process-wide cache keeps at once.
inline constexpr std::size_t kDepthRatioTableCapacity = 256;

class DepthRatioTableCache {
 public:
  explicit DepthRatioTableCache(std::size_t capacity);

  /// The table for reach ratio k > 2, built on a miss.
  std::shared_ptr<const DepthRatioTable> get(double reach_ratio);

  std::size_t size() const;  ///< Tables held now (<= capacity).

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<std::pair<double, std::shared_ptr<const DepthRatioTable>>> order_;  ///< Least recent first.
  std::unordered_map<double, decltype(order_)::iterator> index_;
};

/// The process-wide table for reach ratio k > 2.
std::shared_ptr<const DepthRatioTable> sharedDepthRatioTable(double reach_ratio = kDefaultReachRatio);

/// The table for the default k = 20/3, by reference: no lock and no reference count per call.
const DepthRatioTable& defaultDepthRatioTable();

}  // namespace furrow::profile
