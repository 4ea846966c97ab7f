#include "geometry_2d.h"

namespace furrow::merge::detail {

SegmentGrid::SegmentGrid(std::vector<Segment2> segments, double cell) : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  Box all;
  for (const Segment2& s : segments_) all.add(s.a), all.add(s.b);
  const Vec2 extent = all.hi - all.lo;
  // At most ~4 cells per segment and at most 1024 per axis, whatever `cell` asks for.
  const double min_cell = std::sqrt(extent.x() * extent.y() / (4.0 * segments_.size()) + 1e-300);
  cell_ = std::max({cell, min_cell, extent.maxCoeff() / 1024.0, 1e-300});
  origin_ = all.lo;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)) + 1);
  std::vector<int> count(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      start_.assign(count.size(), 0);
      for (size_t i = 0; i + 1 < count.size(); ++i) start_[i + 1] = start_[i] + count[i];
      items_.resize(static_cast<size_t>(start_.back()));
      fill.assign(start_.begin(), start_.end() - 1);
    }
    for (int i = 0; i < static_cast<int>(segments_.size()); ++i)
      visit(segments_[static_cast<size_t>(i)].box(), [&](int c) {
        if (pass == 0) ++count[static_cast<size_t>(c)];
        else items_[static_cast<size_t>(fill[static_cast<size_t>(c)]++)] = i;
      });
  }
}

template <class F>
void SegmentGrid::visit(const Box& box, F&& f) const {
  const auto index = [&](double t, int n) {
    return std::clamp(static_cast<int>(std::floor(t / cell_)), 0, n - 1);
  };
  if (box.hi.x() < origin_.x() || box.hi.y() < origin_.y()) return;
  const int x0 = index(box.lo.x() - origin_.x(), nx_), x1 = index(box.hi.x() - origin_.x(), nx_);
  const int y0 = index(box.lo.y() - origin_.y(), ny_), y1 = index(box.hi.y() - origin_.y(), ny_);
  if (box.lo.x() > origin_.x() + nx_ * cell_ || box.lo.y() > origin_.y() + ny_ * cell_) return;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) f(y * nx_ + x);
}

double SegmentGrid::triangleDistance(const std::array<Vec2, 3>& t, double radius) const {
  double best = std::numeric_limits<double>::infinity();
  if (segments_.empty()) return best;
  Box box;
  for (const Vec2& p : t) box.add(p);
  box = box.inflated(radius);
  visit(box, [&](int c) {
    for (int k = start_[static_cast<size_t>(c)]; k < start_[static_cast<size_t>(c) + 1]; ++k) {
      const Segment2& s = segments_[static_cast<size_t>(items_[static_cast<size_t>(k)])];
      if (!s.box().overlaps(box)) continue;
      best = std::min(best, triangleSegmentDistance(t, s.a, s.b));
    }
  });
  return best <= radius ? best : std::numeric_limits<double>::infinity();
}

double SegmentGrid::pointDistance(const Vec2& p, double radius) const {
  double best = std::numeric_limits<double>::infinity();
  if (segments_.empty()) return best;
  Box box;
  box.add(p);
  box = box.inflated(radius);
  visit(box, [&](int c) {
    for (int k = start_[static_cast<size_t>(c)]; k < start_[static_cast<size_t>(c) + 1]; ++k) {
      const Segment2& s = segments_[static_cast<size_t>(items_[static_cast<size_t>(k)])];
      best = std::min(best, pointSegmentDistance(p, s.a, s.b));
    }
  });
  return best <= radius ? best : std::numeric_limits<double>::infinity();
}

}  // namespace furrow::merge::detail
