#include "furrow/region/nearest_site.h"

#include "segment_grid.h"

#include <numeric>

namespace furrow::region {

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double* t) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  double s = len2 > 0.0 ? (p - a).dot(d) / len2 : 0.0;
  Eigen::Vector2d foot;
  if (s <= 0.0) {
    s = 0.0;
    foot = a;
  } else if (s >= 1.0) {
    s = 1.0;
    foot = b;
  } else {
    foot = a + s * d;
  }
  if (t) *t = s;
  return (p - foot).norm();
}

struct SiteIndex::Impl {
  const LineSet* lines = nullptr;
  std::vector<int> line_ids;
  detail::SegmentGrid grid;
};

SiteIndex::SiteIndex(const LineSet& lines, const std::vector<int>& line_ids) : impl_(std::make_unique<Impl>()) {
  impl_->lines = &lines;
  impl_->line_ids = line_ids;
  if (impl_->line_ids.empty()) {
    impl_->line_ids.resize(lines.lines.size());
    std::iota(impl_->line_ids.begin(), impl_->line_ids.end(), 0);
  }
  std::vector<detail::GridSegment> segments;
  for (int l : impl_->line_ids) {
    const auto& pts = lines.lines[l].points;
    for (int s = 0; s + 1 < static_cast<int>(pts.size()); ++s) segments.push_back({pts[s], pts[s + 1], l, s});
  }
  impl_->grid.build(std::move(segments));
}

SiteIndex::~SiteIndex() = default;
SiteIndex::SiteIndex(SiteIndex&&) noexcept = default;
SiteIndex& SiteIndex::operator=(SiteIndex&&) noexcept = default;

const std::vector<int>& SiteIndex::lineIds() const { return impl_->line_ids; }

NearestSite SiteIndex::nearest(const Eigen::Vector2d& p) const {
  NearestSite best;
  impl_->grid.visitNearest(p, [&](const detail::GridSegment& g) {
    double t = 0.0;
    const double d = pointSegmentDistance(p, g.a, g.b, &t);
    const bool better =
        d < best.distance || (d == best.distance && (g.line < best.line || (g.line == best.line && g.segment < best.segment)));
    if (better) {
      best.distance = d;
      best.line = g.line;
      best.segment = g.segment;
      best.t = t;
    }
    return best.distance;
  });
  if (best.line >= 0) {
    const auto& pts = impl_->lines->lines[best.line].points;
    const Eigen::Vector2d& a = pts[best.segment];
    const Eigen::Vector2d& b = pts[best.segment + 1];
    best.vertex = best.t <= 0.0 ? best.segment : (best.t >= 1.0 ? best.segment + 1 : -1);
    best.foot = best.t <= 0.0 ? a : (best.t >= 1.0 ? b : Eigen::Vector2d(a + best.t * (b - a)));
  }
  return best;
}

}  // namespace furrow::region
