#include "furrow/region/wrinkle_lines.h"

#include "furrow/region/clean_strokes.h"
#include "furrow/region/line_fields.h"
#include "furrow/region/nearest_site.h"
#include "segment_grid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

namespace furrow::region {
namespace {

using Eigen::Vector2d;

std::string lineLabel(const WrinkleLine& l, int i) {
  std::ostringstream os;
  os << "line \"" << l.name << "\" (#" << i << ")";
  return os.str();
}

[[noreturn]] void fail(const WrinkleLine& l, int i, const std::string& what) { throw LineError(lineLabel(l, i) + ": " + what); }

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(15);  // 0.36 reads as 0.36, still enough to find the point
  os << v;
  return os.str();
}

std::string fmt(const Vector2d& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; }

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
double orient(const Vector2d& a, const Vector2d& b, const Vector2d& c) { return cross(b - a, c - a); }

double chartDiagonal(const UvChart& chart) {
  if (chart.polygon.empty()) return (chart.max - chart.min).norm();
  Vector2d lo = chart.polygon[0], hi = lo;
  for (const Vector2d& p : chart.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

void checkOptions(const LineValidationOptions& o, double diagonal) {
  if (!std::isfinite(diagonal) || !(diagonal > 0.0))
    throw LineError("chart: diagonal = " + fmt(diagonal) + " must be finite and > 0");
  if (!std::isfinite(o.snap_tolerance) || !(o.snap_tolerance >= 0.0) || o.snap_tolerance > 0.1 * diagonal)
    throw LineError("snap_tolerance = " + fmt(o.snap_tolerance) + " must be finite, >= 0 and <= 0.1 of the chart diagonal (" +
                    fmt(0.1 * diagonal) + ")");
  if (!std::isfinite(o.simplify_tolerance) || !(o.simplify_tolerance >= 0.0) || o.simplify_tolerance > 0.5)
    throw LineError("simplify_tolerance = " + fmt(o.simplify_tolerance) + " must be in [0, 0.5] (a fraction of a0)");
  if (o.max_points_per_line < 2) throw LineError("max_points_per_line must be >= 2");
}

// Field checks (the ranges of line_fields.h), then magnitudes against the chart diagonal D (UV):
// see wrinkle_lines.h.
void checkParameters(const WrinkleLine& l, int i, double diagonal) {
  auto param = [&](const char* field, double v, bool ok, const std::string& rule) {
    if (!std::isfinite(v)) fail(l, i, std::string(field) + " is not finite");
    if (!ok) fail(l, i, std::string(field) + " = " + fmt(v) + " must be " + rule);
  };
  // The ranges of line_fields.h in table order, those relative to a0 after a0 has passed.
  for (const bool relative : {false, true})
    for (const LineField& f : kLineFields) {
      if (f.type != LineFieldType::Number || f.range.lo_times_a0 != relative) continue;
      const std::optional<double> v = f.optional_number ? l.*f.optional_number : std::optional<double>(l.*f.number);
      if (!v) continue;
      param(f.key, *v, inLineFieldRange(f, *v, l.a0),
            relative ? std::string(f.range.rule) + " = " + fmt(lineFieldLowerBound(f, l.a0)) : std::string(f.range.rule));
    }
  // Set by the wrinkleLines node from the mesh, never read from a record: a bad value is a bug.
  if (!(std::isfinite(l.sigma_along) && l.sigma_along >= 0))
    fail(l, i, "sigma_along = " + fmt(l.sigma_along) + " must be finite and >= 0 (0: sigma)");
  const double reach = reachModel(l);
  const std::string sig = " (sigma = " + fmt(l.sigma) + ")";
  const double a_uv = l.a0 / l.sigma, reach_uv = reach / l.sigma, taper_uv = l.taper / l.sigma;
  if (!(a_uv >= 1e-6 * diagonal))
    fail(l, i,
         "a0 / sigma = " + fmt(a_uv) + " UV" + sig + " is below 1e-6 of the chart diagonal (" + fmt(diagonal) +
             "): a0 = " + fmt(l.a0) + " too small or sigma too large for this chart");
  if (!(a_uv <= 0.5 * diagonal))
    fail(l, i,
         "a0 / sigma = " + fmt(a_uv) + " UV" + sig + " exceeds half the chart diagonal (" + fmt(0.5 * diagonal) +
             "): a0 = " + fmt(l.a0) + " too large or sigma too small for this chart");
  if (!(reach_uv <= diagonal))
    fail(l, i,
         std::string(l.reach ? "reach" : "reach (default 20/3 a0)") + " / sigma = " + fmt(reach_uv) + " UV" + sig +
             " exceeds the chart diagonal (" + fmt(diagonal) + "): reach = " + fmt(reach) + " too large or sigma too small");
  if (!(taper_uv <= diagonal))
    fail(l, i, "taper / sigma = " + fmt(taper_uv) + " UV" + sig + " exceeds the chart diagonal (" + fmt(diagonal) + ")");
  if (!(l.h0 <= reach)) fail(l, i, "h0 = " + fmt(l.h0) + " exceeds the reach " + fmt(reach) + " (model units)");
  if (!(l.depthLimit <= reach))
    fail(l, i, "depthLimit = " + fmt(l.depthLimit) + " exceeds the reach " + fmt(reach) + " (model units)");
}

void checkLine(const WrinkleLine& l, int i, const LineValidationOptions& o, double diagonal) {
  if (l.name.empty()) fail(l, i, "empty name");
  if (l.points.size() < 2) fail(l, i, "needs at least 2 points, has " + std::to_string(l.points.size()));
  if (l.points.size() > static_cast<size_t>(o.max_points_per_line))
    fail(l, i,
         "has " + std::to_string(l.points.size()) +
             " points, more than max_points_per_line = " + std::to_string(o.max_points_per_line));
  checkParameters(l, i, diagonal);
  double length = 0.0;
  for (size_t j = 0; j < l.points.size(); ++j) {
    const Vector2d& p = l.points[j];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) fail(l, i, "point " + std::to_string(j) + " is not finite");
    if (!o.chart.contains(p)) fail(l, i, "point " + std::to_string(j) + " " + fmt(p) + " is outside the UV chart");
    if (j > 0) length = std::max(length, (p - l.points[0]).norm());
  }
  if (length <= 1e-12) fail(l, i, "has zero length (all " + std::to_string(l.points.size()) + " points coincide)");
}

struct Split {
  double t;
  Vector2d p;
};
using Splits = std::vector<std::vector<std::vector<Split>>>;  // per line, per segment

double segmentDistance(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

detail::SegmentGrid buildGrid(const std::vector<WrinkleLine>& lines) {
  std::vector<detail::GridSegment> segs;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i)
    for (int s = 0; s + 1 < static_cast<int>(lines[i].points.size()); ++s)
      segs.push_back({lines[i].points[s], lines[i].points[s + 1], i, s});
  detail::SegmentGrid g;
  g.build(std::move(segs));
  return g;
}

Splits emptySplits(const std::vector<WrinkleLine>& lines) {
  Splits splits(lines.size());
  for (size_t i = 0; i < lines.size(); ++i) splits[i].resize(lines[i].points.size() - 1);
  return splits;
}

[[noreturn]] void overlapError(const std::vector<WrinkleLine>& lines, const detail::GridSegment& s, const detail::GridSegment& u,
                               const std::string& how) {
  throw LineError(lineLabel(lines[s.line], s.line) + " segment " + std::to_string(s.segment) + " overlaps " +
                  lineLabel(lines[u.line], u.line) + " segment " + std::to_string(u.segment) + how);
}

// Step 2a: ends within tol of an earlier end move onto it (first end in line order wins).
void snapEnds(std::vector<WrinkleLine>& lines, double tol, std::vector<Junction>& junctions) {
  std::vector<std::pair<int, int>> ends;  // (line, point index)
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    ends.push_back({i, 0});
    ends.push_back({i, static_cast<int>(lines[i].points.size()) - 1});
  }
  for (size_t e = 0; e < ends.size(); ++e) {
    Vector2d& p = lines[ends[e].first].points[ends[e].second];
    for (size_t f = 0; f < e; ++f) {
      const Vector2d& q = lines[ends[f].first].points[ends[f].second];
      if ((p - q).norm() <= tol) {
        if (p != q || ends[f].first != ends[e].first)
          junctions.push_back({Junction::Kind::SharedEnd, ends[e].first, ends[f].first, q});
        p = q;
        break;
      }
    }
  }
}

// Step 2b: vertices on another segment's interior: ends within tol move onto it (a nearby vertex
// of another line wins over its segments' interiors), any other vertex within 1e-12; the
// segment is split at the vertex (T-junction). An end never attaches to its own line (near its
// end a drawn stroke jitters within the tolerance; a closed loop is an end snapped to the other
// end in snapEnds); an end already shared with another line's end stays.
Splits attachToSegments(std::vector<WrinkleLine>& lines, double tol, std::vector<Junction>& junctions) {
  const int L = static_cast<int>(lines.size());
  Splits splits = emptySplits(lines);
  const detail::SegmentGrid grid = buildGrid(lines);
  std::map<std::pair<double, double>, Vector2d> moved;            // end clusters move together
  std::map<std::pair<double, double>, Vector2d> interior_moved;   // interior vertices noded onto earlier ones
  std::map<std::pair<double, double>, std::set<int>> end_owners;  // shared ends (snapEnds) stay
  for (int i = 0; i < L; ++i)
    for (const Vector2d& e : {lines[i].points.front(), lines[i].points.back()}) end_owners[{e.x(), e.y()}].insert(i);
  for (int i = 0; i < L; ++i) {
    const int n = static_cast<int>(lines[i].points.size());
    for (int j = 0; j < n; ++j) {
      const bool is_end = (j == 0 || j == n - 1);
      const double r = is_end ? std::max(tol, 1e-12) : 1e-12;
      const Vector2d p = lines[i].points[j];
      const auto key = std::make_pair(p.x(), p.y());
      if (is_end && moved.count(key)) {
        lines[i].points[j] = moved[key];
        continue;
      }
      if (is_end && end_owners[key].size() > 1) continue;
      const Vector2d* best_v = nullptr;
      const Vector2d* own_v = nullptr;  // the last end on an earlier vertex of its own line
      int best_v_line = -1, best_k = -1;
      double best_vd = INFINITY, best_d = INFINITY, best_t = 0.0, own_d = INFINITY;
      grid.visitBox(p.array() - r, p.array() + r, [&](int k) {
        const auto& g = grid.segments()[k];
        if (is_end && g.line == i) {
          // Jitter at a stroke's end is not a junction, except that an end within 1e-12 of a
          // vertex of its own beyond its neighbour is that vertex (a stroke returning onto its own
          // point: two points an ulp apart with segments through both would cross in the remesh;
          // found by furrow_fuzz_region_pipeline, its end 1.4e-13 from its second point).
          for (const Vector2d* v : {&g.a, &g.b}) {
            const int v_index = g.segment + (v == &g.b ? 1 : 0);
            const double dv = (*v - p).norm();
            if (j == n - 1 && v_index < j - 1 && dv <= 1e-12 && dv < own_d) own_d = dv, own_v = v;
          }
          return;
        }
        if (g.a == p || g.b == p) {
          // An end exactly on another line's vertex (a branch drawn from a point of the line, as
          // a DCC's snapping draws it) is a T-junction there, as one within the tolerance is.
          if (is_end && best_vd > 0) best_vd = 0, best_v = g.a == p ? &g.a : &g.b, best_v_line = g.line;
          return;
        }
        if ((p.array() < g.a.array().min(g.b.array()) - r).any() || (p.array() > g.a.array().max(g.b.array()) + r).any())
          return;  // cheap box test first: dense strokes put hundreds of segments in a cell
        for (const Vector2d* v : {&g.a, &g.b}) {
          const double dv = (*v - p).norm();
          if (is_end && g.line != i && dv <= r && dv < best_vd) best_vd = dv, best_v = v, best_v_line = g.line;
          // An interior vertex within 1e-12 of another vertex (of another line, or of its own
          // beyond its neighbours) becomes that vertex: two points an ulp apart with segments
          // through both would cross in the remesh (found by furrow_fuzz_region_pipeline).
          // The earlier vertex (line, then index) stays; the later one moves onto it.
          const int v_index = g.segment + (v == &g.b ? 1 : 0);
          const bool earlier = g.line < i || (g.line == i && v_index < j - 1);
          if (!is_end && earlier && dv <= r && dv < best_vd) best_vd = dv, best_v = v, best_v_line = g.line;
        }
        double t = 0.0;
        const double d = pointSegmentDistance(p, g.a, g.b, &t);
        if (d <= r && d < best_d && (g.a - p).norm() > r && (g.b - p).norm() > r) best_d = d, best_k = k, best_t = t;
      });
      // Noded onto an earlier vertex (an interior vertex onto any line's, the last end onto its
      // own line's): where that vertex went, if it moved itself.
      if (const Vector2d* onto = is_end ? own_v : best_v) {
        const auto target = interior_moved.find({onto->x(), onto->y()});
        lines[i].points[j] = target != interior_moved.end() ? target->second : *onto;
        (is_end ? moved : interior_moved)[key] = lines[i].points[j];
        continue;
      }
      if (best_v) {
        moved[key] = *best_v;
        lines[i].points[j] = *best_v;
        junctions.push_back({Junction::Kind::TJunction, i, best_v_line, *best_v});
        continue;
      }
      if (best_k < 0) continue;
      const auto& g = grid.segments()[best_k];
      const Vector2d foot = is_end ? Vector2d(g.a + best_t * (g.b - g.a)) : p;
      if (is_end) {
        moved[key] = foot;
        lines[i].points[j] = foot;
        junctions.push_back({Junction::Kind::TJunction, i, g.line, foot});
      }
      splits[g.line][g.segment].push_back({best_t, foot});
    }
  }
  return splits;
}

// Step 2c: two strokes whose ends overlap (one stroke continued by another, drawn back over its
// end by less than the snap tolerance across) attach each end to the other's segment, so both
// lines then run along the same short segment. The end segment that duplicates the other line's
// segment is dropped: the line ends at the other vertex, which the other line shares (a shared end).
// Only short duplicates (up to 4 max(a), the overlap check's stretch) are trimmed; a longer one,
// or a two-point line whose only segment lies on another line, is left to the overlap checks.
void trimDuplicatedEndSegments(std::vector<WrinkleLine>& lines, std::vector<std::vector<int>>& source,
                               std::vector<Junction>& junctions) {
  std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, int> segment_owner;
  auto key = [](const Vector2d& a, const Vector2d& b) {
    std::pair<double, double> p{a.x(), a.y()}, q{b.x(), b.y()};
    return p < q ? std::make_pair(p, q) : std::make_pair(q, p);
  };
  for (int i = 0; i < static_cast<int>(lines.size()); ++i)
    for (size_t k = 0; k + 1 < lines[i].points.size(); ++k)
      segment_owner.emplace(key(lines[i].points[k], lines[i].points[k + 1]), i);
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    auto& pts = lines[i].points;
    for (const bool front : {true, false}) {
      if (pts.size() <= 2) break;
      const size_t end = front ? 0 : pts.size() - 1, next = front ? 1 : pts.size() - 2;
      const auto it = segment_owner.find(key(pts[end], pts[next]));
      if (it == segment_owner.end() || it->second == i) continue;
      const double limit = 4.0 * std::max(halfWidthUv(lines[i]), halfWidthUv(lines[it->second]));
      if ((pts[end] - pts[next]).norm() > limit) continue;  // a real overlap: refused in splitCrossings
      junctions.push_back({Junction::Kind::SharedEnd, i, it->second, pts[next]});
      segment_owner.erase(it);  // the other line keeps it
      pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(end));
      source[i].erase(source[i].begin() + static_cast<std::ptrdiff_t>(end));
    }
  }
}

bool isEnd(const WrinkleLine& line, const Vector2d& p) { return line.points.front() == p || line.points.back() == p; }

// Step 4: proper crossings: the intersection point becomes a vertex of both segments. Collinear
// segments that overlap are refused here (both lines named).
Splits splitCrossings(const std::vector<WrinkleLine>& lines, std::vector<Junction>& junctions) {
  Splits splits = emptySplits(lines);
  const detail::SegmentGrid grid = buildGrid(lines);
  const auto& segs = grid.segments();
  for (int k = 0; k < static_cast<int>(segs.size()); ++k) {
    const auto& s = segs[k];
    std::set<int> seen;
    grid.visitBox(s.a.cwiseMin(s.b), s.a.cwiseMax(s.b), [&](int m) {
      if (m <= k || !seen.insert(m).second) return;
      const auto& u = segs[m];
      if (s.a == u.a || s.a == u.b || s.b == u.a || s.b == u.b) {
        // Sharing a vertex: only a collinear overlap is an error.
        const Vector2d& shared = (s.a == u.a || s.a == u.b) ? s.a : s.b;
        const Vector2d so = (s.a == shared ? s.b : s.a) - shared, uo = (u.a == shared ? u.b : u.a) - shared;
        if (std::abs(cross(so, uo)) <= 1e-12 * so.norm() * uo.norm() && so.dot(uo) > 0.0)
          overlapError(lines, s, u, " (collinear, from the shared point " + fmt(shared) + ")");
        // Two lines through one interior point of both (drawn through a common point) meet there
        // as a crossing does; a shared end or T-junction was recorded when it was snapped.
        if (s.line != u.line && !isEnd(lines[s.line], shared) && !isEnd(lines[u.line], shared) &&
            std::none_of(junctions.begin(), junctions.end(), [&](const Junction& j) {
              return j.point == shared &&
                     ((j.line == s.line && j.other_line == u.line) || (j.line == u.line && j.other_line == s.line));
            }))
          junctions.push_back({Junction::Kind::Crossing, s.line, u.line, shared});
        return;
      }
      const double o1 = orient(s.a, s.b, u.a), o2 = orient(s.a, s.b, u.b);
      const double o3 = orient(u.a, u.b, s.a), o4 = orient(u.a, u.b, s.b);
      const double scale = (s.b - s.a).norm() * (u.b - u.a).norm();
      if (std::abs(o1) <= 1e-14 * scale && std::abs(o2) <= 1e-14 * scale) {
        if (segmentDistance(s.a, s.b, u.a, u.b) <= 1e-12) overlapError(lines, s, u, " (collinear)");
        return;
      }
      if (!(((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))) return;
      const double ts = o3 / (o3 - o4), tu = o1 / (o1 - o2);
      const Vector2d x = s.a + ts * (s.b - s.a);
      // A crossing at a vertex of one segment, or within a thousandth of the narrower line's
      // half-width of it, only splits the other one at that vertex (a crossing drawn 6e-7 UV from
      // a kept stroke point made a needle triangle on the hand, found by
      // tests/nodes/drawn_strokes_rig_test.cpp; the other line moves by that much at most). Near
      // a vertex of each, two different ones, the crossing splits both where it is.
      const double near = std::max(1e-12, 1e-3 * std::min(halfWidthUv(lines[s.line]), halfWidthUv(lines[u.line])));
      auto nearVertex = [&](const detail::GridSegment& g, double t) -> const Vector2d* {
        if ((x - g.a).norm() <= near || t <= 0.0) return &g.a;
        if ((x - g.b).norm() <= near || t >= 1.0) return &g.b;
        return nullptr;
      };
      const Vector2d* vs = nearVertex(s, ts);
      const Vector2d* vu = nearVertex(u, tu);
      if (vs && vu && *vs != *vu) vs = vu = nullptr;
      const Vector2d p = vs ? *vs : (vu ? *vu : x);
      if (!vs) splits[s.line][s.segment].push_back({ts, p});
      if (!vu) splits[u.line][u.segment].push_back({tu, p});
      junctions.push_back({Junction::Kind::Crossing, s.line, u.line, p});
    });
  }
  return splits;
}

// Inserts the split points into their segments; `source` (per line, per point: drawn point
// index or -1) follows. With `refuse_collapse`, a segment shorter than 1e-12 afterwards is an
// error (before cleaning, drawn duplicates are expected and cleaning drops them).
void applySplits(std::vector<WrinkleLine>& lines, Splits& splits, std::vector<std::vector<int>>& source, double tol,
                 bool refuse_collapse) {
  for (size_t i = 0; i < lines.size(); ++i) {
    std::vector<Vector2d> pts;
    std::vector<int> src;
    const auto& in = lines[i].points;
    for (size_t s = 0; s < in.size(); ++s) {
      pts.push_back(in[s]);
      src.push_back(source[i][s]);
      if (s + 1 == in.size()) break;
      auto& sp = splits[i][s];
      std::sort(sp.begin(), sp.end(), [](const Split& a, const Split& b) {
        return a.t < b.t || (a.t == b.t && (a.p.x() < b.p.x() || (a.p.x() == b.p.x() && a.p.y() < b.p.y())));
      });
      for (const Split& x : sp) {
        if (x.p == pts.back() || x.p == in[s + 1]) continue;
        pts.push_back(x.p);
        src.push_back(-1);
      }
    }
    for (size_t j = 1; refuse_collapse && j < pts.size(); ++j)
      if ((pts[j] - pts[j - 1]).norm() <= 1e-12)
        fail(lines[i], static_cast<int>(i),
             "segment at input point " + std::to_string(std::max(src[j], src[j - 1])) +
                 " collapses to zero length after snapping (snap_tolerance " + fmt(tol) + ")");
    lines[i].points = std::move(pts);
    source[i] = std::move(src);
  }
}

// Step 3: each line cleaned with its ends, inserted points and points shared with another line
// fixed. Fills out.max_deviation (model units) and out.dropped_points.
void cleanLines(std::vector<WrinkleLine>& lines, std::vector<std::vector<int>>& source, const std::vector<int>& drawn_count,
                double fraction, LineSet& out) {
  // How often each point occurs: a point shared with another line, or met twice by its own line
  // (a stroke that touches itself, noded by attachToSegments), stays exactly where it is, so all
  // its occurrences stay one point (found by furrow_fuzz_region_pipeline: cleaning moved one
  // occurrence of a self-touch by an ulp, and the two then crossed in the remesh).
  // (A run of equal points, a drawn duplicate, counts once: cleaning merges it.)
  std::map<std::pair<double, double>, int> occurrences;
  for (size_t i = 0; i < lines.size(); ++i)
    for (size_t j = 0; j < lines[i].points.size(); ++j)
      if (j == 0 || lines[i].points[j] != lines[i].points[j - 1]) ++occurrences[{lines[i].points[j].x(), lines[i].points[j].y()}];
  for (size_t i = 0; i < lines.size(); ++i) {
    auto& l = lines[i];
    std::vector<char> fixed(l.points.size(), 0);
    for (size_t j = 0; j < l.points.size(); ++j)
      fixed[j] = source[i][j] < 0 || occurrences[{l.points[j].x(), l.points[j].y()}] > 1;
    const CleanedStroke c = cleanStroke(l.points, fraction * l.a0 / l.sigma, fixed);
    std::vector<int> src;
    for (int k : c.kept) src.push_back(source[i][static_cast<size_t>(k)]);
    l.points = c.points;
    source[i] = std::move(src);
    out.max_deviation.push_back(c.max_deviation * l.sigma);
    const auto kept_drawn = std::count_if(source[i].begin(), source[i].end(), [](int s) { return s >= 0; });
    out.dropped_points.push_back(drawn_count[i] - static_cast<int>(kept_drawn));
  }
}

// Arc-length intervals of segment [a, b] (parameter in [0, 1]) within `delta` of segment [c, d]:
// the distance is convex along [a, b], so the set is one interval, found by bisection.
std::optional<std::pair<double, double>> nearInterval(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d,
                                                      double delta) {
  auto f = [&](double t) { return pointSegmentDistance(a + t * (b - a), c, d); };
  double lo = 0.0, hi = 1.0;  // golden-section search for the minimum
  for (int it = 0; it < 80 && hi - lo > 1e-12; ++it) {
    const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
    if (f(m1) <= f(m2)) hi = m2;
    else lo = m1;
  }
  const double tmin = 0.5 * (lo + hi);
  if (f(tmin) > delta) return std::nullopt;
  auto edge = [&](double inside, double outside) {
    if (f(outside) <= delta) return outside;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (inside + outside);
      (f(mid) <= delta ? inside : outside) = mid;
    }
    return inside;
  };
  return std::make_pair(edge(tmin, 0.0), edge(tmin, 1.0));
}

// Step 5a: two lines closer than delta = min(a_i, a_j) / 20 over a stretch longer than
// 4 max(a_i, a_j) (UV, along either line) are the same crease drawn twice: refused. A twentieth
// of a0 is the stroke-cleaning scale (closer than that, two strokes are one stroke drawn
// twice); lines that merely run close, cross or branch at a shallow angle are valid creases
// (a crossing is refused only below about 1.4 degrees, a branch below about 0.7 degrees).
constexpr double kOverlapDistance = 1.0 / 20.0;  // of the smaller half-width
void checkOverlaps(const std::vector<WrinkleLine>& lines) {
  const detail::SegmentGrid grid = buildGrid(lines);
  const auto& segs = grid.segments();
  std::vector<std::vector<double>> start(lines.size());  // arc length at each point
  for (size_t i = 0; i < lines.size(); ++i) {
    start[i].push_back(0.0);
    for (size_t k = 1; k < lines[i].points.size(); ++k)
      start[i].push_back(start[i].back() + (lines[i].points[k] - lines[i].points[k - 1]).norm());
  }
  std::map<std::pair<int, int>, std::vector<std::pair<double, double>>> near;  // (along, other) -> intervals
  for (const auto& s : segs) {
    const double r = kOverlapDistance * halfWidthUv(lines[s.line]);
    std::set<int> seen;
    grid.visitBox(s.a.cwiseMin(s.b).array() - r, s.a.cwiseMax(s.b).array() + r, [&](int m) {
      const auto& u = segs[m];
      if (u.line == s.line || !seen.insert(m).second) return;
      const double delta = kOverlapDistance * std::min(halfWidthUv(lines[s.line]), halfWidthUv(lines[u.line]));
      const auto iv = nearInterval(s.a, s.b, u.a, u.b, delta);
      if (!iv) return;
      const double len = (s.b - s.a).norm(), at = start[s.line][s.segment];
      near[{s.line, u.line}].push_back({at + iv->first * len, at + iv->second * len});
    });
  }
  for (auto& [pair, intervals] : near) {
    const auto& [i, j] = pair;
    const double limit = 4.0 * std::max(halfWidthUv(lines[i]), halfWidthUv(lines[j]));
    std::sort(intervals.begin(), intervals.end());
    double from = intervals[0].first, to = intervals[0].second;
    for (size_t k = 0; k <= intervals.size(); ++k) {
      if (k < intervals.size() && intervals[k].first <= to + 1e-12) {
        to = std::max(to, intervals[k].second);
        continue;
      }
      if (to - from > limit)
        throw LineError(lineLabel(lines[i], i) + " and " + lineLabel(lines[j], j) + " overlap: closer than " +
                        fmt(kOverlapDistance * std::min(halfWidthUv(lines[i]), halfWidthUv(lines[j]))) +
                        " UV (1/20 of the smaller a0 / sigma) along " + fmt(to - from) + " UV of \"" + lines[i].name +
                        "\" from arc length " + fmt(from) + " (limit 4 a0 / sigma = " + fmt(limit) +
                        "); draw one line, or keep them apart");
      if (k < intervals.size()) from = intervals[k].first, to = intervals[k].second;
    }
  }
}

// Step 5b: groups: touching lines or lines closer than the sum of their reaches.
void groupLines(const std::vector<WrinkleLine>& lines, LineSet& out) {
  const int L = static_cast<int>(lines.size());
  std::vector<int> parent(L);
  std::iota(parent.begin(), parent.end(), 0);
  const detail::SegmentGrid grid = buildGrid(lines);
  double max_reach = 0.0;
  for (const auto& l : lines) max_reach = std::max(max_reach, reachUv(l));
  const auto& segs = grid.segments();
  for (const auto& s : segs) {
    const double r = reachUv(lines[s.line]) + max_reach;
    grid.visitBox(s.a.cwiseMin(s.b).array() - r, s.a.cwiseMax(s.b).array() + r, [&](int m) {
      const auto& u = segs[m];
      if (u.line <= s.line || findRoot(parent, u.line) == findRoot(parent, s.line)) return;
      if (segmentDistance(s.a, s.b, u.a, u.b) < reachUv(lines[s.line]) + reachUv(lines[u.line]))
        parent[findRoot(parent, u.line)] = findRoot(parent, s.line);
    });
  }
  out.group_of_line.assign(L, -1);
  for (int i = 0; i < L; ++i) {
    const int root = findRoot(parent, i);
    if (out.group_of_line[root] < 0) {
      out.group_of_line[root] = static_cast<int>(out.groups.size());
      out.groups.emplace_back();
    }
    out.group_of_line[i] = out.group_of_line[root];
    out.groups[out.group_of_line[i]].push_back(i);
  }
}

}  // namespace

double reachModel(const WrinkleLine& line) { return line.reach ? *line.reach : 20.0 / 3.0 * line.a0; }

bool UvChart::contains(const Vector2d& p) const {
  if (polygon.empty()) return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vector2d& a = polygon[j];
    const Vector2d& b = polygon[i];
    if (pointSegmentDistance(p, a, b) <= 1e-12) return true;
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

LineSet validateLines(std::vector<WrinkleLine> lines, const LineValidationOptions& options) {
  const double diagonal = chartDiagonal(options.chart);
  checkOptions(options, diagonal);
  std::set<std::string> names;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    checkLine(lines[i], i, options, diagonal);
    if (!names.insert(lines[i].name).second) fail(lines[i], i, "duplicate name");
  }
  const double tol = options.snap_tolerance;
  LineSet out;
  std::vector<int> drawn_count;
  for (const auto& l : lines) {
    drawn_count.push_back(static_cast<int>(l.points.size()));
    out.source_index.emplace_back(l.points.size());
    std::iota(out.source_index.back().begin(), out.source_index.back().end(), 0);
  }
  snapEnds(lines, tol, out.junctions);
  Splits t_splits = attachToSegments(lines, tol, out.junctions);
  applySplits(lines, t_splits, out.source_index, tol, false);
  trimDuplicatedEndSegments(lines, out.source_index, out.junctions);
  cleanLines(lines, out.source_index, drawn_count, options.simplify_tolerance, out);
  Splits crossings = splitCrossings(lines, out.junctions);
  applySplits(lines, crossings, out.source_index, tol, true);
  checkOverlaps(lines);
  groupLines(lines, out);
  out.lines = std::move(lines);
  return out;
}

}  // namespace furrow::region
