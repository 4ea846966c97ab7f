#include "furrow/region/separate_constraints.h"

#include "furrow/region/nearest_site.h"
#include "segment_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace furrow::region {
namespace {

using Eigen::Vector2d;

double cross(const Vector2d& u, const Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// 0 when the segments cross or touch, else the smallest end-to-segment distance.
double segmentSegmentDistance(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a), o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

// One polyline with its repeated points merged and the arc length at each vertex.
struct Prepared {
  std::vector<Vector2d> points;
  std::vector<double> arc;  // arc length at each vertex; arc.back() + closing segment = total when closed
  double total = 0.0;
  bool closed = false, fixed = false;
  size_t segmentCount() const { return points.size() < 2 ? 0 : (closed ? points.size() : points.size() - 1); }
};

Prepared prepare(const ConstraintPolyline& in) {
  Prepared p;
  p.closed = in.closed;
  p.fixed = in.fixed;
  for (const Vector2d& q : in.points)
    if (p.points.empty() || p.points.back() != q) p.points.push_back(q);
  if (p.closed && p.points.size() > 1 && p.points.front() == p.points.back()) p.points.pop_back();
  if (p.closed && p.points.size() < 3) p.closed = false;
  p.arc.assign(p.points.size(), 0.0);
  for (size_t k = 1; k < p.points.size(); ++k) p.arc[k] = p.arc[k - 1] + (p.points[k] - p.points[k - 1]).norm();
  p.total = p.points.empty() ? 0.0 : p.arc.back() + (p.closed ? (p.points.front() - p.points.back()).norm() : 0.0);
  return p;
}

// Distance along a polyline between vertex k and segment s (0 if k is an end of s).
double arcGap(const Prepared& p, size_t k, size_t s) {
  const double t = p.arc[k], s0 = p.arc[s], s1 = s + 1 < p.points.size() ? p.arc[s + 1] : p.total;
  double gap = t < s0 ? s0 - t : (t > s1 ? t - s1 : 0.0);
  if (p.closed) gap = std::min(gap, p.total - std::max(t, s1) + std::min(t, s0));
  return gap;
}

// Turning angle above 179 degrees at vertex k: the polyline doubles back on itself.
bool isSpike(const Prepared& p, size_t k) {
  const size_t n = p.points.size();
  if (!p.closed && (k == 0 || k + 1 == n)) return false;
  const Vector2d u = p.points[k] - p.points[(k + n - 1) % n], v = p.points[(k + 1) % n] - p.points[k];
  const double turn = std::atan2(std::abs(cross(u, v)), u.dot(v));
  return turn > 179.0 * 3.14159265358979323846 / 180.0;
}

using Dropped = std::vector<std::vector<char>>;  // per polyline, per vertex: 1 when left out

// Step 1: the polylines without repeated points, and every segment of theirs in `grid`.
std::vector<Prepared> prepareAll(const std::vector<ConstraintPolyline>& polylines, detail::SegmentGrid& grid) {
  std::vector<Prepared> lines;
  std::vector<detail::GridSegment> segments;
  for (const ConstraintPolyline& in : polylines) {
    lines.push_back(prepare(in));
    const Prepared& p = lines.back();
    const int id = static_cast<int>(lines.size()) - 1;
    for (size_t s = 0; s < p.segmentCount(); ++s)
      segments.push_back({p.points[s], p.points[(s + 1) % p.points.size()], id, static_cast<int>(s)});
  }
  grid.build(segments);
  return lines;
}

// Step 2: marks the free vertices at fault: spikes, and vertices within `separation` of another
// constraint or of a part of their own more than `fold_window` away along it.
void dropVerticesAtFault(const std::vector<Prepared>& lines, const detail::SegmentGrid& grid, double separation,
                         double fold_window, Dropped& dropped) {
  const Vector2d pad = Vector2d::Constant(separation);
  for (size_t i = 0; i < lines.size(); ++i) {
    const Prepared& p = lines[i];
    if (p.fixed) continue;
    for (size_t k = 0; k < p.points.size(); ++k) {
      if (isSpike(p, k)) {
        dropped[i][k] = 1;
        continue;
      }
      const Vector2d& q = p.points[k];
      grid.visitBox(q - pad, q + pad, [&](int j) {
        if (dropped[i][k]) return;
        const detail::GridSegment& g = grid.segments()[static_cast<size_t>(j)];
        if (g.line == static_cast<int>(i) && arcGap(p, k, static_cast<size_t>(g.segment)) <= fold_window) return;
        if (pointSegmentDistance(q, g.a, g.b) < separation) dropped[i][k] = 1;
      });
    }
  }
}

// Step 3: marks both ends of every free segment that crosses or comes within `separation` of
// another constraint's segment (for two free polylines, those of the later one).
void dropCrossingSegments(const std::vector<Prepared>& lines, const detail::SegmentGrid& grid, double separation,
                          double fold_window, Dropped& dropped) {
  const Vector2d pad = Vector2d::Constant(separation);
  for (const detail::GridSegment& a : grid.segments()) {
    const Prepared& p = lines[static_cast<size_t>(a.line)];
    if (p.fixed) continue;
    const size_t k0 = static_cast<size_t>(a.segment), k1 = (k0 + 1) % p.points.size();
    grid.visitBox(a.a.cwiseMin(a.b) - pad, a.a.cwiseMax(a.b) + pad, [&](int j) {
      const detail::GridSegment& b = grid.segments()[static_cast<size_t>(j)];
      if (b.line == a.line) {
        if (b.segment == a.segment) return;
        if (arcGap(p, k0, static_cast<size_t>(b.segment)) <= fold_window ||
            arcGap(p, k1, static_cast<size_t>(b.segment)) <= fold_window)
          return;
      } else if (!lines[static_cast<size_t>(b.line)].fixed && b.line > a.line) {
        return;  // the later polyline gives way
      }
      if (segmentSegmentDistance(a.a, a.b, b.a, b.b) < separation)
        dropped[static_cast<size_t>(a.line)][k0] = dropped[static_cast<size_t>(a.line)][k1] = 1;
    });
  }
}

// Step 4: the output in input order: untouched polylines as they are, the others as the runs of
// their kept vertices (a closed one's runs start after its first dropped vertex; runs of one point go).
SeparatedConstraints splitAtDropped(const std::vector<Prepared>& lines, const Dropped& dropped) {
  SeparatedConstraints out;
  for (size_t i = 0; i < lines.size(); ++i) {
    const Prepared& p = lines[i];
    if (p.points.size() < 2) continue;
    const size_t n = p.points.size();
    const size_t first_dropped = static_cast<size_t>(std::find(dropped[i].begin(), dropped[i].end(), 1) - dropped[i].begin());
    if (p.fixed || first_dropped == n) {
      out.polylines.push_back({p.points, p.closed, p.fixed});
      out.source.push_back(static_cast<int>(i));
      continue;
    }
    out.dropped_vertices += static_cast<int>(std::count(dropped[i].begin(), dropped[i].end(), 1));
    const size_t start = p.closed ? first_dropped + 1 : 0, count = p.closed ? n - 1 : n;
    std::vector<Vector2d> piece;
    auto flush = [&] {
      if (piece.size() >= 2) {
        out.polylines.push_back({piece, false, false});
        out.source.push_back(static_cast<int>(i));
      }
      piece.clear();
    };
    for (size_t step = 0; step < count; ++step) {
      const size_t k = (start + step) % n;
      if (dropped[i][k]) flush();
      else piece.push_back(p.points[k]);
    }
    flush();
  }
  return out;
}

}  // namespace

SeparatedConstraints separateConstraints(const std::vector<ConstraintPolyline>& polylines, double separation) {
  if (!(separation > 0.0) || !std::isfinite(separation))
    throw std::invalid_argument("separateConstraints: separation must be finite and > 0");
  detail::SegmentGrid grid;
  const std::vector<Prepared> lines = prepareAll(polylines, grid);
  const double fold_window = 4.0 * separation;
  Dropped dropped(lines.size());
  for (size_t i = 0; i < lines.size(); ++i) dropped[i].assign(lines[i].points.size(), 0);
  dropVerticesAtFault(lines, grid, separation, fold_window, dropped);
  dropCrossingSegments(lines, grid, separation, fold_window, dropped);
  return splitAtDropped(lines, dropped);
}

}  // namespace furrow::region
