// Region, contours and boundary of a group: unions of round-ended offsets (Clipper), and the
// group's segment Voronoi edges clipped to the region (CGAL, in sdg_edges.cpp).
#include "furrow/region/voronoi_region.h"

#include "offset_union.h"
#include "sdg_edges.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace furrow::region {
namespace {

using detail::RawEdge;
using Eigen::Vector2d;

double cross(const Vector2d& u, const Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// Per line of the group, in UV: the quantities every step reads.
struct GroupGeometry {
  std::vector<double> reach, half_width, chord_tolerance;  // indexed by line id (0 outside the group)
  detail::OffsetFrame frame;
  double grid_resolution = 0.0;  // UV size of one unit of the integer grid
};

void checkArguments(const LineSet& lines, int group, const RegionOptions& options) {
  if (group < 0 || group >= static_cast<int>(lines.groups.size()))
    throw std::invalid_argument("buildRegion: group " + std::to_string(group) + " out of range [0, " +
                                std::to_string(lines.groups.size()) + ")");
  // Below 1e-4 a the arcs would need thousands of points per circle for no visible gain.
  if (!(options.arc_tolerance >= RegionOptions::kMinArcTolerance && options.arc_tolerance <= 0.5))
    throw std::invalid_argument("RegionOptions::arc_tolerance = " + std::to_string(options.arc_tolerance) +
                                " must be in [1e-4, 0.5] (a fraction of the line's half-width a)");
  for (double k : options.levels)
    if (!(k > 0.0) || !std::isfinite(k))
      throw std::invalid_argument("RegionOptions::levels: level " + std::to_string(k) + " must be > 0");
}

GroupGeometry measureGroup(const LineSet& lines, const std::vector<int>& ids, const RegionOptions& options) {
  GroupGeometry g;
  const size_t n = lines.lines.size();
  g.reach.assign(n, 0.0);
  g.half_width.assign(n, 0.0);
  g.chord_tolerance.assign(n, 0.0);
  Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  double max_reach = 0.0;
  for (int l : ids) {
    const WrinkleLine& line = lines.lines[static_cast<size_t>(l)];
    g.reach[l] = reachUv(line);
    g.half_width[l] = halfWidthUv(line);
    g.chord_tolerance[l] = options.arc_tolerance * g.half_width[l];
    max_reach = std::max(max_reach, g.reach[l]);
    for (const Vector2d& p : line.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  g.frame.centre = 0.5 * (lo + hi);
  // Margin: Clipper's round joins overshoot the radius by at most its rounding.
  g.frame.extent = 0.5 * (hi - lo).maxCoeff() + 1.25 * max_reach;
  g.grid_resolution = g.frame.extent / 536870912.0;
  return g;
}

// Distinct levels x / a (the reach last), each with the lines it applies to.
struct LevelPlan {
  Level level;
  std::vector<int> lines;
};

std::vector<LevelPlan> planLevels(const std::vector<int>& ids, const GroupGeometry& g, const RegionOptions& o) {
  std::vector<double> ratios = o.levels;
  std::sort(ratios.begin(), ratios.end());
  ratios.erase(std::unique(ratios.begin(), ratios.end()), ratios.end());
  std::vector<LevelPlan> plan;
  for (double k : ratios) {
    LevelPlan p;
    for (int l : ids)
      if (k * g.half_width[l] < g.reach[l] * (1.0 - 1e-12)) p.lines.push_back(l);
    if (p.lines.empty()) continue;
    p.level = {k * g.half_width[p.lines.front()], k, false};
    plan.push_back(std::move(p));
  }
  LevelPlan reach{{g.reach[ids.front()], g.reach[ids.front()] / g.half_width[ids.front()], true}, ids};
  plan.push_back(std::move(reach));
  return plan;
}

double levelRadius(const LevelPlan& p, const GroupGeometry& g, int line) {
  return p.level.is_reach ? g.reach[line] : p.level.over_a * g.half_width[line];
}

// One nearest-site index per line of the group (a level set's point lies on the offset of the
// line that minimises d_l - radius_l, which need not be its nearest line: lines of different
// reach, and ties at shared ends).
struct PerLineSites {
  std::vector<int> ids;
  std::vector<SiteIndex> index;
  PerLineSites(const LineSet& lines, const std::vector<int>& group_ids) : ids(group_ids) {
    for (int l : ids) index.emplace_back(lines, std::vector<int>{l});
  }
};

// Moves ring points onto the exact level of the lines whose offsets they lie on: points Clipper
// built on a level (off by the grid's rounding) and points outside it (a concave corner where
// two nearly parallel offsets meet is ill-conditioned on the grid: moving it inwards onto the
// level keeps both edges inside). The line is the one whose level is nearest from outside among
// those within the window [-8 grid units, +chord tolerance]: at a corner where two offsets meet,
// the point is deep inside one and on the other, and its edge along the other must not run
// outside. A second move fixes a point left just outside another line's level by the first.
// Points inside every level by more than the rounding stay where they are: they are where two
// offsets' chords cross, and pushing such a corner out along one line's normal would make its
// edges cut outside the other line's offset.
void snapOntoLevel(std::vector<Vector2d>& ring, const LevelPlan& p, const GroupGeometry& g, const PerLineSites& sites) {
  const double below = 8.0 * g.grid_resolution;
  for (Vector2d& q : ring) {
    for (int pass = 0; pass < 2; ++pass) {
      NearestSite best;
      double best_excess = -std::numeric_limits<double>::infinity(), target = 0.0;
      for (size_t k = 0; k < sites.ids.size(); ++k) {
        const int l = sites.ids[k];
        if (std::find(p.lines.begin(), p.lines.end(), l) == p.lines.end()) continue;
        const NearestSite s = sites.index[k].nearest(q);
        const double radius = levelRadius(p, g, l), excess = s.distance - radius;
        if (excess >= -below && excess <= g.chord_tolerance[l] && excess > best_excess && s.distance > 0.0)
          best_excess = excess, best = s, target = radius;
      }
      if (best.line < 0 || (pass > 0 && !(best_excess > 0.0))) break;
      q = best.foot + (q - best.foot) * (target / best.distance);
    }
  }
}

// min over the level's lines of d_l(q) - radius_l: <= 0 inside the level set.
double levelExcess(const Vector2d& q, const LevelPlan& p, const GroupGeometry& g, const PerLineSites& sites) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < sites.ids.size(); ++k) {
    const int l = sites.ids[k];
    if (std::find(p.lines.begin(), p.lines.end(), l) == p.lines.end()) continue;
    best = std::min(best, sites.index[k].nearest(q).distance - levelRadius(p, g, l));
  }
  return best;
}

// Undoes the snap of both ends of every ring edge that the snap pushed outside the level set (its
// quarter points beyond it by more than `slack`): at a corner where two offsets meet, moving the
// corner onto one line's level along that line's normal can swing its edge along the other
// offset outwards. Clipper's own corner, where two inscribed chords cross, is inside both.
void restoreEdgesOutside(std::vector<Vector2d>& ring, const std::vector<Vector2d>& unsnapped, const LevelPlan& p,
                         const GroupGeometry& g, const PerLineSites& sites, double slack) {
  const size_t n = ring.size();
  std::vector<char> restore(n, 0);
  for (size_t k = 0; k < n; ++k) {
    const size_t j = (k + 1) % n;
    if (ring[k] == unsnapped[k] && ring[j] == unsnapped[j]) continue;
    for (const double t : {0.25, 0.5, 0.75})
      if (levelExcess(ring[k] + t * (ring[j] - ring[k]), p, g, sites) > slack) {
        restore[k] = restore[j] = 1;
        break;
      }
  }
  for (size_t k = 0; k < n; ++k)
    if (restore[k]) ring[k] = unsnapped[k];
}

// Cuts small loops out of a ring: where edge k crosses or touches edge j at most kLoopWindow
// edges later, the vertices between them are replaced by the point where the edges meet (so the
// ring keeps its shape: a fold's tip or a bow-tie's crossing goes, a notch beside it stays).
// Snapping and restoring vertices a few grid units apart at a corner can swap two of them or
// fold one back along its edge; the triangulation must never see a self-crossing boundary.
void cutSmallLoops(std::vector<Vector2d>& ring) {
  constexpr size_t kLoopWindow = 16;
  auto orient = [&](const Vector2d& a, const Vector2d& b, const Vector2d& c) { return cross(b - a, c - a); };
  auto meet = [&](const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    return o1 * o2 <= 0.0 && o3 * o4 <= 0.0 && (o1 != 0.0 || o2 != 0.0);  // collinear disjoint: no
  };
  auto meetingPoint = [&](const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
    const double den = cross(b - a, d - c);
    if (den == 0.0) return c;  // parallel edges touching: at c (o1 or o2 is 0 there)
    const double t = std::clamp(cross(c - a, d - c) / den, 0.0, 1.0);
    return Vector2d(a + t * (b - a));
  };
  for (size_t k = 0; ring.size() > 3 && k < ring.size(); ++k) {
    const size_t n = ring.size();
    for (size_t step = 2; step <= std::min(kLoopWindow, n - 2); ++step) {
      const size_t j = (k + step) % n;
      const Vector2d &a = ring[k], &b = ring[(k + 1) % n], &c = ring[j], &d = ring[(j + 1) % n];
      if (!meet(a, b, c, d)) continue;
      if (n - step + 1 < 3) break;
      const Vector2d x = meetingPoint(a, b, c, d);
      // The vertices k+1 .. j (cyclically) give way to x.
      std::vector<Vector2d> kept;
      for (size_t i = 0; i < n; ++i) {
        const size_t offset = (i + n - (k + 1)) % n;  // position after k
        if (offset == 0 && x != ring[k] && x != ring[(j + 1) % n]) kept.push_back(x);
        if (offset >= step) kept.push_back(ring[i]);
      }
      ring = std::move(kept);
      k = static_cast<size_t>(-1);  // look again from the start
      break;
    }
  }
}

// Removes vertices where a ring folds back onto itself: it turns by more than 179 degrees and
// the shorter of its two edges ends within `fold_offset` of the longer one's line, so the two
// edges overlap (snapping two vertices of a hook Clipper's grid left at a flat concave corner onto
// the same level line does that, and an overlapping constraint crashes the triangulation). The
// exact level set has no such vertex; removing it moves the ring by no more than `fold_offset`.
// A narrow notch where two offsets meet at a sharp angle is a real corner and stays.
void removeFolds(std::vector<Vector2d>& ring, double fold_offset) {
  const double cos_limit = std::cos(179.0 * std::numbers::pi / 180.0);
  bool removed = true;
  while (removed && ring.size() > 3) {
    removed = false;
    for (size_t k = 0; k < ring.size() && ring.size() > 3; ++k) {
      const size_t n = ring.size();
      const Vector2d u = ring[k] - ring[(k + n - 1) % n], v = ring[(k + 1) % n] - ring[k];
      const double nu = u.norm(), nv = v.norm();
      if (nu > 0.0 && nv > 0.0) {
        if (u.dot(v) > cos_limit * nu * nv) continue;                          // not turning back
        if (std::abs(cross(u, v)) / std::max(nu, nv) > fold_offset) continue;  // a narrow notch
      }
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      removed = true;
    }
  }
}

// Removes one vertex of every pair of ring neighbours closer than `min_edge`, keeping at least a
// triangle. Snapping onto the level and cutting small loops can leave two vertices of a sharp
// concave corner a hundredth of the chord tolerance apart or less; the mesher would make a needle
// of them (edges of 0.006-0.03 chord tolerances beside ones of 100, found by
// tests/nodes/drawn_strokes_rig_test.cpp on the hand and the body). The ring keeps its region on
// its left, so removing a vertex where it turns left moves it inward, into the region; removing
// one where it turns right moves it outward by the vertex's distance to its neighbours' chord,
// allowed only up to `max_outward` (the region stays within its reach by what the union's merge
// allows). Of a pair, a vertex that turns left goes first. O(n) per removal.
void mergeCloseNeighbours(std::vector<Vector2d>& ring, double min_edge, double max_outward) {
  auto removable = [&](size_t k) {
    const size_t n = ring.size();
    const Vector2d &p = ring[(k + n - 1) % n], &v = ring[k], &q = ring[(k + 1) % n];
    const double turn = cross(v - p, q - v);
    if (turn >= 0) return true;
    const double chord = (q - p).norm();
    return chord > 0 && std::abs(cross(q - p, v - p)) / chord <= max_outward;
  };
  bool removed = true;
  while (removed && ring.size() > 3) {
    removed = false;
    for (size_t k = 0; k < ring.size() && ring.size() > 3; ++k) {
      const size_t next = (k + 1) % ring.size();
      if ((ring[next] - ring[k]).norm() > min_edge) continue;
      const size_t victim = removable(next) ? next : (removable(k) ? k : ring.size());
      if (victim == ring.size()) continue;
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(victim));
      removed = true;
    }
  }
}

std::vector<BoundaryPolygon> levelSet(const LineSet& lines, const LevelPlan& p, const GroupGeometry& g, const PerLineSites& sites,
                                      double merge_distance, double min_edge) {
  std::vector<detail::OffsetPath> paths;
  for (int l : p.lines) {
    const auto& pts = lines.lines[static_cast<size_t>(l)].points;
    detail::OffsetPath path;
    path.closed = pts.size() > 2 && pts.front() == pts.back();
    path.points.assign(pts.begin(), pts.end() - (path.closed ? 1 : 0));
    path.radius = levelRadius(p, g, l);
    path.chord_tolerance = g.chord_tolerance[l];
    paths.push_back(std::move(path));
  }
  std::vector<BoundaryPolygon> rings = detail::unionOfOffsets(paths, g.frame, merge_distance);
  for (BoundaryPolygon& poly : rings) {
    const double slack = 8.0 * g.grid_resolution;
    auto settle = [&](std::vector<Vector2d>& ring) {
      const std::vector<Vector2d> unsnapped = ring;
      snapOntoLevel(ring, p, g, sites);
      restoreEdgesOutside(ring, unsnapped, p, g, sites, slack);
      cutSmallLoops(ring);
      removeFolds(ring, slack);
      mergeCloseNeighbours(ring, min_edge, merge_distance);
    };
    settle(poly.outer);
    for (auto& h : poly.holes) settle(h);
  }
  return rings;
}

// Adds a level's rings as contours. A line whose reach is below the level takes no part in it, so
// the level's rings may run across that line's own region and the line itself: those stretches
// are left out (a ring becomes open pieces ending short of that region), so no contour crosses a
// line or runs along another constraint.
void appendContours(std::vector<Contour>& out, int level, const std::vector<BoundaryPolygon>& rings, const SiteIndex* dropped,
                    double dropped_reach, double step) {
  // Edges no longer than `step`, and vertices kept only at least step / 2 beyond every dropped
  // line's reach: since a distance is 1-Lipschitz, every point of a kept edge is then beyond it,
  // so a kept piece never crosses the lower levels of a dropped line (nor the line).
  auto inDroppedRegion = [&](const Vector2d& p) {
    if (!dropped) return false;
    const NearestSite s = dropped->nearest(p);
    return s.line >= 0 && s.distance < dropped_reach + 0.5 * step;
  };
  auto add = [&](const std::vector<Vector2d>& coarse) {
    if (!dropped) {
      out.push_back({level, true, coarse});
      return;
    }
    std::vector<Vector2d> ring;
    for (size_t k = 0; k < coarse.size(); ++k) {
      const Vector2d a = coarse[k], b = coarse[(k + 1) % coarse.size()];
      const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
      for (int j = 0; j < pieces; ++j) ring.push_back(a + (b - a) * (static_cast<double>(j) / pieces));
    }
    const size_t n = ring.size();
    std::vector<bool> off(n);
    size_t start = n;
    for (size_t k = 0; k < n; ++k) {
      off[k] = inDroppedRegion(ring[k]);
      if (off[k] && start == n) start = k;
    }
    if (start == n) {
      out.push_back({level, true, coarse});
      return;
    }
    std::vector<Vector2d> piece;  // runs of kept vertices, starting after a left-out one
    for (size_t step_k = 1; step_k <= n; ++step_k) {
      const size_t k = (start + step_k) % n;
      if (!off[k]) piece.push_back(ring[k]);
      if ((off[k] || step_k == n) && !piece.empty()) {
        if (piece.size() >= 2) out.push_back({level, false, piece});
        piece.clear();
      }
    }
  };
  for (const BoundaryPolygon& poly : rings) {
    add(poly.outer);
    for (const auto& h : poly.holes) add(h);
  }
}

// t in [lo, hi] minimising f (golden section; f unimodal on a Voronoi edge).
template <class F>
double goldenMin(F&& f, double lo, double hi) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi, c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 200 && b - a > 1e-17; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  double t = 0.5 * (a + b), ft = f(t);
  if (f(lo) <= ft) t = lo, ft = f(lo);
  if (f(hi) < ft) t = hi;
  return t;
}

// t in [lo, hi] with f(t) = level, f monotone there.
template <class F>
double bisect(F&& f, double lo, double hi, double level) {
  const bool rising = f(hi) >= f(lo);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((f(mid) < level) == rising) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Parameters where the edge is inside the region of its sites (d <= the larger reach): the
// clipped edge runs between them. Empty when the edge lies outside.
std::vector<double> clippedRange(const RawEdge& e, const LineSet& lines, const GroupGeometry& g) {
  const double r_max = std::max(g.reach[e.a.line], g.reach[e.b.line]);
  auto f = [&](double t) { return detail::siteDistance(lines, e.a, e.at(t)); };
  const double tmin = goldenMin(f, 0.0, 1.0);
  if (f(tmin) > r_max) return {};
  const double t0 = f(0.0) <= r_max ? 0.0 : bisect(f, 0.0, tmin, r_max);
  const double t1 = f(1.0) <= r_max ? 1.0 : bisect(f, tmin, 1.0, r_max);
  return {t0, t1};
}

// Samples of a Voronoi edge between t0 and t1: the ends, and for a parabola as many points as the
// chord tolerance needs (bisection on the chord's deviation).
std::vector<double> edgeSamples(const RawEdge& e, double t0, double t1, double tolerance) {
  std::vector<double> ts{t0};
  if (e.parabola) {
    std::vector<std::pair<double, double>> stack{{t0, t1}};
    while (!stack.empty()) {
      const auto [ta, tb] = stack.back();
      stack.pop_back();
      const double tm = 0.5 * (ta + tb);
      const Vector2d pa = e.at(ta), pb = e.at(tb), pm = e.at(tm);
      const Vector2d d = pb - pa, w = pm - pa;
      const double dev = std::abs(d.x() * w.y() - d.y() * w.x()) / std::max(d.norm(), 1e-300);
      if (dev > tolerance && tb - ta > 1e-6) {
        stack.push_back({tm, tb});
        stack.push_back({ta, tm});
      } else if (tb < t1) {
        ts.push_back(tb);
      }
    }
  }
  ts.push_back(t1);
  return ts;
}

// The group's Voronoi edges clipped to the region, for pictures and statistics: the mesh does not
// need them (its vertices get their sites from the exact nearest-site query).
std::vector<VoronoiEdge> clippedVoronoiEdges(const LineSet& lines, const std::vector<int>& ids, const GroupGeometry& g) {
  std::vector<VoronoiEdge> out;
  for (const RawEdge& e : detail::segmentVoronoiEdges(lines, ids, g.reach)) {
    const std::vector<double> range = clippedRange(e, lines, g);
    if (range.size() != 2 || !(range[1] > range[0])) continue;
    VoronoiEdge edge;
    edge.sites[0] = e.a;
    edge.sites[1] = e.b;
    edge.parabolic = e.parabola;
    const double tolerance = std::min(g.chord_tolerance[e.a.line], g.chord_tolerance[e.b.line]);
    for (double t : edgeSamples(e, range[0], range[1], tolerance)) {
      edge.points.push_back(e.at(t));
      edge.distance.push_back(detail::siteDistance(lines, e.a, edge.points.back()));
    }
    out.push_back(std::move(edge));
  }
  return out;
}

}  // namespace

bool Region::contains(const Vector2d& p) const {
  for (int l : lines) {
    const auto& pts = line_set->lines[static_cast<size_t>(l)].points;
    const double r = reachUv(line_set->lines[static_cast<size_t>(l)]);
    for (size_t s = 0; s + 1 < pts.size(); ++s)
      if (pointSegmentDistance(p, pts[s], pts[s + 1]) <= r) return true;
  }
  return false;
}

Region buildRegion(const LineSet& lines, int group, const RegionOptions& options) {
  checkArguments(lines, group, options);
  Region region;
  region.group = group;
  region.lines = lines.groups[static_cast<size_t>(group)];
  region.line_set = &lines;
  region.sites = std::make_shared<SiteIndex>(lines, region.lines);

  // 1. Per line: reach, half-width and chord tolerance in UV; the integer grid's frame.
  const GroupGeometry geometry = measureGroup(lines, region.lines, options);
  for (int l : region.lines) region.arc_tolerance_uv = std::max(region.arc_tolerance_uv, geometry.chord_tolerance[l]);
  // 2. Levels x / a and the reach, each with the lines whose region it lies in.
  const std::vector<LevelPlan> plan = planLevels(region.lines, geometry, options);
  // 3. Every level set as a union of offsets; the reach's is the region boundary. Ring vertices
  //    closer than a hundredth of the smallest chord tolerance are merged (grid-rounding debris),
  //    and, once the rings are settled on their levels, closer than a tenth (no needle edges).
  double min_tolerance = std::numeric_limits<double>::infinity();
  for (int l : region.lines) min_tolerance = std::min(min_tolerance, geometry.chord_tolerance[l]);
  const PerLineSites line_sites(lines, region.lines);
  for (const LevelPlan& p : plan) {
    const int id = static_cast<int>(region.levels.size());
    region.levels.push_back(p.level);
    std::vector<BoundaryPolygon> rings = levelSet(lines, p, geometry, line_sites, 0.01 * min_tolerance, 0.1 * min_tolerance);
    std::vector<int> dropped;
    double dropped_reach = 0.0, min_half_width = std::numeric_limits<double>::infinity();
    for (int l : region.lines) {
      min_half_width = std::min(min_half_width, geometry.half_width[l]);
      if (std::find(p.lines.begin(), p.lines.end(), l) != p.lines.end()) continue;
      dropped.push_back(l);
      dropped_reach = std::max(dropped_reach, geometry.reach[l]);
    }
    const std::unique_ptr<SiteIndex> dropped_sites = dropped.empty() ? nullptr : std::make_unique<SiteIndex>(lines, dropped);
    appendContours(region.contours, id, rings, dropped_sites.get(), dropped_reach, 0.25 * min_half_width);
    if (p.level.is_reach) region.boundary = std::move(rings);
  }
  // 4. The Voronoi diagram of the lines, clipped to the region (pictures, statistics).
  region.voronoi_edges = clippedVoronoiEdges(lines, region.lines, geometry);
  return region;
}

}  // namespace furrow::region
