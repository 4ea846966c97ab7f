#include "furrow/profile/depth_ratio_tables.h"

#include "validate.h"

namespace furrow::profile {

DepthRatioTableCache::DepthRatioTableCache(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) detail::fail("depth ratio table cache capacity must be >= 1", 0.0);
}

std::shared_ptr<const DepthRatioTable> DepthRatioTableCache::get(double reach_ratio) {
  const double k = reach_ratio;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto found = index_.find(k); found != index_.end()) {
      order_.splice(order_.end(), order_, found->second);  // now the most recently used
      return found->second->second;
    }
  }
  auto table = std::make_shared<const DepthRatioTable>(k);  // validates k; outside the lock
  const std::lock_guard<std::mutex> lock(mutex_);
  if (index_.count(k) != 0) return table;  // another thread built it meanwhile: same content
  if (order_.size() == capacity_) {
    index_.erase(order_.front().first);
    order_.pop_front();
  }
  index_.emplace(k, order_.insert(order_.end(), {k, table}));
  return table;
}

std::size_t DepthRatioTableCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return order_.size();
}

namespace {

const std::shared_ptr<const DepthRatioTable>& defaultTable() {
  static const auto table = std::make_shared<const DepthRatioTable>(kDefaultReachRatio);
  return table;
}

}  // namespace

const DepthRatioTable& defaultDepthRatioTable() { return *defaultTable(); }

std::shared_ptr<const DepthRatioTable> sharedDepthRatioTable(double reach_ratio) {
  if (reach_ratio == kDefaultReachRatio) return defaultTable();
  static DepthRatioTableCache cache(kDepthRatioTableCapacity);
  return cache.get(reach_ratio);
}

}  // namespace furrow::profile
