// Region, contours and boundary of a group from its segment Voronoi edges (no CGAL here).
#include "furrow/region/voronoi_region.h"

#include "chain.h"
#include "sdg_edges.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

namespace furrow::region {
namespace {

using detail::RawEdge;
using Eigen::Vector2d;

using SiteKey = std::tuple<int, int, int>;
SiteKey keyOf(const SiteRef& s) { return {s.line, s.segment, s.vertex}; }

struct Crossing {
  int level;
  Vector2d p;
};

template <class F>
double goldenMin(F&& f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 200 && b - a > 1e-17; ++it) {
    if (fc < fd) {
      b = d; d = c; fd = fc; c = b - g * (b - a); fc = f(c);
    } else {
      a = c; c = d; fc = fd; d = a + g * (b - a); fd = f(d);
    }
  }
  double t = 0.5 * (a + b), ft = f(t);
  if (f(lo) <= ft) t = lo, ft = f(lo);
  if (f(hi) < ft) t = hi;
  return t;
}

// t in [lo, hi] with f(t) = level, f monotone on the interval and level between f(lo), f(hi).
template <class F>
double bisect(F&& f, double lo, double hi, double level) {
  const bool rising = f(hi) >= f(lo);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((f(mid) < level) == rising) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Arc of radius r around c from angle t0 to t1 > t0, inscribed with chord error <= tol; the
// end points are the given ones exactly.
void appendArc(std::vector<Vector2d>& out, const Vector2d& c, double r, double t0, double t1,
               const Vector2d& p0, const Vector2d& p1, double tol) {
  const double step = std::min(std::numbers::pi / 4.0, 2.0 * std::acos(std::max(1.0 - tol / r, 0.0)));
  const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / step - 1e-9)));
  out.push_back(p0);
  for (int k = 1; k < n; ++k) {
    const double t = t0 + (t1 - t0) * k / n;
    out.push_back(c + r * Vector2d(std::cos(t), std::sin(t)));
  }
  out.push_back(p1);
}

}  // namespace

bool Region::contains(const Vector2d& p) const {
  const NearestSite s = sites->nearest(p);
  return s.line >= 0 && s.distance <= reachUv(line_set->lines[s.line]);
}

Region buildRegion(const LineSet& lines, int group, const RegionOptions& options) {
  if (group < 0 || group >= static_cast<int>(lines.groups.size()))
    throw std::invalid_argument("buildRegion: group " + std::to_string(group) + " out of range [0, " +
                                std::to_string(lines.groups.size()) + ")");
  if (!(options.arc_tolerance > 0.0) || !std::isfinite(options.arc_tolerance))
    throw std::invalid_argument("RegionOptions::arc_tolerance = " + std::to_string(options.arc_tolerance) +
                                " must be > 0");
  for (double k : options.levels)
    if (!(k > 0.0) || !std::isfinite(k))
      throw std::invalid_argument("RegionOptions::levels: level " + std::to_string(k) + " must be > 0");

  Region region;
  region.group = group;
  region.lines = lines.groups[group];
  region.line_set = &lines;
  region.sites = std::make_shared<SiteIndex>(lines, region.lines);

  // Levels: distinct UV distances; per line the ids of its own levels.
  const int L = static_cast<int>(lines.lines.size());
  std::vector<double> reach(L, 0.0), tol(L, 0.0);
  std::map<double, Level> distinct;
  for (int l : region.lines) {
    const WrinkleLine& line = lines.lines[l];
    reach[l] = reachUv(line);
    tol[l] = options.arc_tolerance * halfWidthUv(line);
    region.arc_tolerance_uv = std::max(region.arc_tolerance_uv, tol[l]);
    for (double k : options.levels) {
      const double d = k * halfWidthUv(line);
      if (d < reach[l] * (1.0 - 1e-12)) distinct.emplace(d, Level{d, k, false});
    }
    distinct.emplace(reach[l], Level{reach[l], reach[l] / halfWidthUv(line), true});
  }
  std::map<double, int> level_id;
  for (auto& [d, lev] : distinct) {
    level_id[d] = static_cast<int>(region.levels.size());
    region.levels.push_back(lev);
  }
  std::vector<std::vector<int>> line_levels(L);
  for (int l : region.lines) {
    for (double k : options.levels) {
      const double d = k * halfWidthUv(lines.lines[l]);
      if (d < reach[l] * (1.0 - 1e-12)) line_levels[l].push_back(level_id[d]);
    }
    line_levels[l].push_back(level_id[reach[l]]);
    std::sort(line_levels[l].begin(), line_levels[l].end());
    line_levels[l].erase(std::unique(line_levels[l].begin(), line_levels[l].end()), line_levels[l].end());
  }
  auto hasLevel = [&](int line, int lev) {
    return std::binary_search(line_levels[line].begin(), line_levels[line].end(), lev);
  };

  Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (int l : region.lines)
    for (const auto& p : lines.lines[l].points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double max_reach = 0.0;
  for (int l : region.lines) max_reach = std::max(max_reach, reach[l]);
  const double scale = (hi - lo).norm() + 2.0 * max_reach;
  const double eps = 1e-9 * scale;

  // Voronoi edges, clipped, with their level crossings.
  std::map<SiteKey, std::vector<Crossing>> cells;
  std::vector<detail::Piece> boundary_pieces;
  for (const RawEdge& e : detail::segmentVoronoiEdges(lines, region.lines, reach)) {
    const double r_max = std::max(reach[e.a.line], reach[e.b.line]);
    auto f = [&](double t) { return detail::siteDistance(lines, e.a, e.at(t)); };
    const double tmin = goldenMin(f, 0.0, 1.0);
    const double dmin = f(tmin);
    if (dmin > r_max) continue;
    std::vector<int> levs = line_levels[e.a.line];
    levs.insert(levs.end(), line_levels[e.b.line].begin(), line_levels[e.b.line].end());
    std::sort(levs.begin(), levs.end());
    levs.erase(std::unique(levs.begin(), levs.end()), levs.end());
    std::vector<std::pair<double, int>> nodes;  // (t, level)
    const double f0 = f(0.0), f1 = f(1.0);
    // A Voronoi vertex at a level (to rounding) is that level's crossing, for every edge at it.
    const double level_tol = 1e-12 * scale;
    int end_level[2] = {-1, -1};
    for (int lev : levs) {
      const double d = region.levels[lev].distance;
      if (d > r_max + level_tol) continue;
      if (std::abs(f0 - d) <= level_tol) end_level[0] = lev;
      else if (f0 > d && dmin < d - level_tol && tmin > 0.0) nodes.push_back({bisect(f, 0.0, tmin, d), lev});
      if (std::abs(f1 - d) <= level_tol) end_level[1] = lev;
      else if (f1 > d && dmin < d - level_tol && tmin < 1.0) nodes.push_back({bisect(f, tmin, 1.0, d), lev});
    }
    if (f0 <= r_max + level_tol) nodes.push_back({0.0, end_level[0]});
    if (f1 <= r_max + level_tol) nodes.push_back({1.0, end_level[1]});
    // The edge passes through (or ends at) a line vertex: make that vertex an exact node, so the
    // constraint goes through the line's own point instead of 1e-17 beside it.
    Vector2d touch(0, 0);
    bool touches = false;
    if (dmin <= 1e-12 * scale) {
      const Vector2d m = e.at(tmin);
      for (const SiteRef* s : {&e.a, &e.b}) {
        const auto& sp = lines.lines[s->line].points;
        for (int v : {s->vertex, s->vertex < 0 ? s->segment : -1, s->vertex < 0 ? s->segment + 1 : -1})
          if (v >= 0 && (sp[v] - m).norm() <= 1e-9 * scale && (!touches || (sp[v] - m).norm() < (touch - m).norm())) {
            touch = sp[v];
            touches = true;
          }
      }
      if (touches && tmin > 0.0 && tmin < 1.0) nodes.push_back({tmin, -2});
    }
    std::sort(nodes.begin(), nodes.end());
    if (nodes.size() < 2) continue;
    VoronoiEdge out;
    out.sites[0] = e.a;
    out.sites[1] = e.b;
    out.parabolic = e.parabola;
    const double etol = std::min(tol[e.a.line], tol[e.b.line]);
    for (size_t k = 0; k < nodes.size(); ++k) {
      const auto [t, lev] = nodes[k];
      if (k > 0 && t == nodes[k - 1].first) continue;
      if (k > 0 && e.parabola) {  // adaptive samples within the chord tolerance
        std::vector<std::pair<double, double>> stack{{nodes[k - 1].first, t}};
        std::vector<double> extra;
        while (!stack.empty()) {
          const auto [ta, tb] = stack.back();
          stack.pop_back();
          const double tm = 0.5 * (ta + tb);
          const Vector2d pa = e.at(ta), pb = e.at(tb), pm = e.at(tm);
          const double dev = std::abs(cross(pb - pa, pm - pa)) / std::max((pb - pa).norm(), 1e-300);
          if (dev > etol && tb - ta > 1e-6) {
            stack.push_back({tm, tb});
            stack.push_back({ta, tm});
          } else if (tb < t) {
            extra.push_back(tb);
          }
        }
        for (double x : extra) {
          out.points.push_back(e.at(x));
          out.distance.push_back(f(x));
          out.level.push_back(-1);
        }
      }
      out.points.push_back(lev == -2 ? touch : e.at(t));
      out.distance.push_back(lev >= 0 ? region.levels[lev].distance : (lev == -2 ? 0.0 : f(t)));
      out.level.push_back(std::max(lev, -1));
      if (lev >= 0) {
        if (hasLevel(e.a.line, lev)) cells[keyOf(e.a)].push_back({lev, out.points.back()});
        if (hasLevel(e.b.line, lev)) cells[keyOf(e.b)].push_back({lev, out.points.back()});
      }
    }
    // Lines of different reach: the edge between the two reaches bounds the region.
    if (reach[e.a.line] != reach[e.b.line]) {
      const double r_lo = std::min(reach[e.a.line], reach[e.b.line]);
      const SiteRef& far = reach[e.a.line] > reach[e.b.line] ? e.a : e.b;
      // Maximal runs of points at or beyond the lower reach (they start and end at its crossings).
      std::vector<detail::Piece> runs(1);
      for (size_t idx = 0; idx < out.points.size(); ++idx) {
        if (out.distance[idx] >= r_lo * (1.0 - 1e-12)) {
          runs.back().points.push_back(out.points[idx]);
        } else if (!runs.back().points.empty()) {
          runs.emplace_back();
        }
      }
      for (auto& piece : runs) {
        piece.level = -1;
        if (piece.points.size() < 2) continue;
        const Vector2d m = 0.5 * (piece.points[0] + piece.points[1]);
        const Vector2d dir = piece.points[1] - piece.points[0];
        const auto& fp = lines.lines[far.line].points;
        Vector2d foot = far.vertex >= 0 ? fp[far.vertex] : fp[far.segment];
        if (far.vertex < 0) {
          double t = 0.0;
          pointSegmentDistance(m, fp[far.segment], fp[far.segment + 1], &t);
          foot = fp[far.segment] + t * (fp[far.segment + 1] - fp[far.segment]);
        }
        if (cross(dir, foot - m) < 0.0) std::reverse(piece.points.begin(), piece.points.end());
        boundary_pieces.push_back(std::move(piece));
      }
    }
    // An end point's edge to its own segment starts at that point.
    const SiteRef* p = e.a.vertex >= 0 ? &e.a : (e.b.vertex >= 0 ? &e.b : nullptr);
    const SiteRef* s = e.a.vertex < 0 ? &e.a : (e.b.vertex < 0 ? &e.b : nullptr);
    if (p && s && !e.parabola) {
      const Vector2d P = detail::sitePoint(lines, *p);
      const auto& sp = lines.lines[s->line].points;
      if (P == sp[s->segment] || P == sp[s->segment + 1]) {
        if (out.points.back() == P && out.points.front() != P) {
          std::reverse(out.points.begin(), out.points.end());
          std::reverse(out.distance.begin(), out.distance.end());
          std::reverse(out.level.begin(), out.level.end());
        }
        out.incident = out.points.front() == P;
      }
    }
    region.voronoi_edges.push_back(std::move(out));
  }

  // Level-set pieces inside each cell: parallel chords (segments) and arcs (end points).
  std::vector<detail::Piece> pieces;
  auto inCell = [&](const Vector2d& m, double d) { return region.sites->nearest(m).distance >= d * (1.0 - 1e-9); };
  for (auto& [key, crossings] : cells) {
    const auto [line, segment, vertex] = key;
    const auto& pts = lines.lines[line].points;
    std::map<int, std::vector<Vector2d>> by_level;
    for (const auto& c : crossings) by_level[c.level].push_back(c.p);
    for (auto& [lev, xs] : by_level) {
      const double d = region.levels[lev].distance;
      const bool is_boundary = d == reach[line];
      auto emit = [&, lev = lev](std::vector<Vector2d> poly) {  // clang 14 cannot capture a structured binding
        pieces.push_back({lev, poly});
        if (is_boundary) boundary_pieces.push_back({-1, std::move(poly)});
      };
      if (vertex < 0) {
        const Vector2d A = pts[segment], B = pts[segment + 1];
        const Vector2d u = (B - A).normalized(), nrm(-u.y(), u.x());
        for (int side : {1, -1}) {
          std::vector<std::pair<double, Vector2d>> xs_side;
          for (const auto& x : xs)
            if ((nrm.dot(x - A) > 0.0) == (side > 0)) xs_side.push_back({u.dot(x - A), x});
          std::sort(xs_side.begin(), xs_side.end(), [](const auto& a, const auto& b) {
            return std::tie(a.first, a.second.x(), a.second.y()) < std::tie(b.first, b.second.x(), b.second.y());
          });
          for (size_t k = 0; k + 1 < xs_side.size(); ++k) {
            const double pm = 0.5 * (xs_side[k].first + xs_side[k + 1].first);
            if (!inCell(A + pm * u + side * d * nrm, d)) continue;
            if (side > 0) emit({xs_side[k + 1].second, xs_side[k].second});
            else emit({xs_side[k].second, xs_side[k + 1].second});
          }
        }
      } else {
        const Vector2d P = pts[vertex];
        std::vector<std::pair<double, Vector2d>> xa;
        for (const auto& x : xs) xa.push_back({std::atan2(x.y() - P.y(), x.x() - P.x()), x});
        std::sort(xa.begin(), xa.end(), [](const auto& a, const auto& b) {
          return std::tie(a.first, a.second.x(), a.second.y()) < std::tie(b.first, b.second.x(), b.second.y());
        });
        for (size_t k = 0; k < xa.size(); ++k) {
          const double t0 = xa[k].first;
          const double t1 = k + 1 < xa.size() ? xa[k + 1].first : xa[0].first + 2.0 * std::numbers::pi;
          const Vector2d& p1 = k + 1 < xa.size() ? xa[k + 1].second : xa[0].second;
          const double tm = 0.5 * (t0 + t1);
          if (!inCell(P + d * Vector2d(std::cos(tm), std::sin(tm)), d)) continue;
          std::vector<Vector2d> arc;
          appendArc(arc, P, d, t0, t1, xa[k].second, p1, tol[line]);
          emit(std::move(arc));
        }
      }
    }
  }

  // Chain pieces into contours per level, and the boundary into rings.
  std::map<int, std::vector<detail::Piece>> per_level;
  for (auto& pc : pieces) per_level[pc.level].push_back(std::move(pc));
  for (auto& [lev, list] : per_level)
    for (auto& chain : detail::chainPieces(list, eps))
      if (chain.points.size() >= 2) region.contours.push_back({lev, chain.closed, std::move(chain.points)});
  std::vector<std::vector<Vector2d>> outers, holes;
  for (auto& chain : detail::chainPieces(boundary_pieces, eps)) {
    if (!chain.closed)
      throw std::runtime_error("region of group " + std::to_string(group) + ": boundary does not close near (" +
                               std::to_string(chain.points.back().x()) + ", " +
                               std::to_string(chain.points.back().y()) + ")");
    (detail::signedArea(chain.points) > 0.0 ? outers : holes).push_back(std::move(chain.points));
  }
  std::sort(outers.begin(), outers.end(), [](const auto& a, const auto& b) {
    return detail::signedArea(a) > detail::signedArea(b);
  });
  for (auto& o : outers) region.boundary.push_back({std::move(o), {}});
  for (auto& h : holes) {
    int best = -1;
    for (int k = 0; k < static_cast<int>(region.boundary.size()); ++k)
      if (detail::insideRing(region.boundary[k].outer, h[0])) best = k;  // smallest containing
    if (best < 0) best = 0;
    if (!region.boundary.empty()) region.boundary[best].holes.push_back(std::move(h));
  }
  return region;
}

}  // namespace furrow::region
