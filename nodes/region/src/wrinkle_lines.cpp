#include "furrow/region/wrinkle_lines.h"

#include "furrow/region/nearest_site.h"
#include "segment_grid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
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

[[noreturn]] void fail(const WrinkleLine& l, int i, const std::string& what) {
  throw LineError(lineLabel(l, i) + ": " + what);
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string fmt(const Vector2d& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; }

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
double orient(const Vector2d& a, const Vector2d& b, const Vector2d& c) { return cross(b - a, c - a); }

void checkLine(const WrinkleLine& l, int i, const LineValidationOptions& o) {
  if (l.name.empty()) fail(l, i, "empty name");
  if (l.points.size() < 2)
    fail(l, i, "needs at least 2 points, has " + std::to_string(l.points.size()));
  auto param = [&](const char* field, double v, bool ok, const std::string& rule) {
    if (!std::isfinite(v)) fail(l, i, std::string(field) + " is not finite");
    if (!ok) fail(l, i, std::string(field) + " = " + fmt(v) + " must be " + rule);
  };
  param("a0", l.a0, l.a0 > 0.0, "> 0");
  param("h0", l.h0, l.h0 >= 0.0, ">= 0");
  param("taper", l.taper, l.taper >= 0.0, ">= 0");
  param("sigma", l.sigma, l.sigma > 0.0, "> 0");
  param("gain", l.gain, l.gain >= 0.0, ">= 0");
  param("depthLimit", l.depthLimit, l.depthLimit >= 0.0, ">= 0 (0 = none)");
  if (l.reach) param("reach", *l.reach, *l.reach > 2.0 * l.a0, "> 2 a0 = " + fmt(2.0 * l.a0));
  for (size_t j = 0; j < l.points.size(); ++j) {
    const Vector2d& p = l.points[j];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      fail(l, i, "point " + std::to_string(j) + " is not finite");
    if (!o.chart.contains(p)) fail(l, i, "point " + std::to_string(j) + " " + fmt(p) + " is outside the UV chart");
    if (j > 0 && (p - l.points[j - 1]).norm() <= 1e-12)
      fail(l, i, "point " + std::to_string(j) + " duplicates point " + std::to_string(j - 1) +
                     " (zero-length segment)");
  }
}

struct Split {
  double t;
  Vector2d p;
};

double segmentDistance(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d),
                   pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)});
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

double reachModel(const WrinkleLine& line) { return line.reach ? *line.reach : 20.0 / 3.0 * line.a0; }

bool UvChart::contains(const Vector2d& p) const {
  if (polygon.empty())
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vector2d& a = polygon[j];
    const Vector2d& b = polygon[i];
    if (pointSegmentDistance(p, a, b) <= 1e-12) return true;
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

LineSet validateLines(std::vector<WrinkleLine> lines, const LineValidationOptions& options) {
  if (!(options.snap_tolerance >= 0.0) || !std::isfinite(options.snap_tolerance))
    throw LineError("snap_tolerance = " + fmt(options.snap_tolerance) + " must be finite and >= 0");
  std::set<std::string> names;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    checkLine(lines[i], i, options);
    if (!names.insert(lines[i].name).second) fail(lines[i], i, "duplicate name");
  }
  const int L = static_cast<int>(lines.size());
  const double tol = options.snap_tolerance;
  LineSet out;

  // 1. Ends within tol of an earlier end move onto it (first end in line order wins).
  std::vector<std::pair<int, int>> ends;  // (line, point index)
  for (int i = 0; i < L; ++i) {
    ends.push_back({i, 0});
    ends.push_back({i, static_cast<int>(lines[i].points.size()) - 1});
  }
  for (size_t e = 0; e < ends.size(); ++e) {
    Vector2d& p = lines[ends[e].first].points[ends[e].second];
    for (size_t f = 0; f < e; ++f) {
      const Vector2d& q = lines[ends[f].first].points[ends[f].second];
      if ((p - q).norm() <= tol) {
        if (p != q || ends[f].first != ends[e].first)
          out.junctions.push_back({Junction::Kind::SharedEnd, ends[e].first, ends[f].first, q});
        p = q;
        break;
      }
    }
  }

  // 2. Vertices on another segment's interior: ends within tol move onto it, any other vertex
  //    within 1e-12; the segment is split at the vertex (T-junction).
  std::vector<std::vector<std::vector<Split>>> splits(L);
  for (int i = 0; i < L; ++i) splits[i].resize(lines[i].points.size() - 1);
  auto buildGrid = [&]() {
    std::vector<detail::GridSegment> segs;
    for (int i = 0; i < L; ++i)
      for (int s = 0; s + 1 < static_cast<int>(lines[i].points.size()); ++s)
        segs.push_back({lines[i].points[s], lines[i].points[s + 1], i, s});
    detail::SegmentGrid g;
    g.build(std::move(segs));
    return g;
  };
  {
    const detail::SegmentGrid grid = buildGrid();
    std::map<std::pair<double, double>, Vector2d> moved;  // end clusters move together
    for (int i = 0; i < L; ++i) {
      const int n = static_cast<int>(lines[i].points.size());
      for (int j = 0; j < n; ++j) {
        const bool is_end = (j == 0 || j == n - 1);
        const double r = is_end ? std::max(tol, 1e-12) : 1e-12;
        Vector2d p = lines[i].points[j];
        const auto key = std::make_pair(p.x(), p.y());
        if (is_end && moved.count(key)) {
          lines[i].points[j] = moved[key];
          continue;
        }
        // A nearby vertex of another line wins over its segments' interiors.
        const Vector2d* best_v = nullptr;
        int best_v_line = -1;
        double best_vd = INFINITY;
        int best_k = -1;
        double best_d = INFINITY, best_t = 0.0;
        grid.visitBox(p.array() - r, p.array() + r, [&](int k) {
          const auto& g = grid.segments()[k];
          if (g.a == p || g.b == p) return;
          for (const Vector2d* v : {&g.a, &g.b}) {
            const double dv = (*v - p).norm();
            if (is_end && g.line != i && dv <= r && dv < best_vd) {
              best_vd = dv;
              best_v = v;
              best_v_line = g.line;
            }
          }
          double t = 0.0;
          const double d = pointSegmentDistance(p, g.a, g.b, &t);
          if (d <= r && d < best_d && (g.a - p).norm() > r && (g.b - p).norm() > r) {
            best_d = d;
            best_k = k;
            best_t = t;
          }
        });
        if (best_v) {
          moved[key] = *best_v;
          lines[i].points[j] = *best_v;
          out.junctions.push_back({Junction::Kind::TJunction, i, best_v_line, *best_v});
          continue;
        }
        if (best_k < 0) continue;
        const auto& g = grid.segments()[best_k];
        Vector2d foot = is_end ? Vector2d(g.a + best_t * (g.b - g.a)) : p;
        if (is_end) {
          moved[key] = foot;
          lines[i].points[j] = foot;
          out.junctions.push_back({Junction::Kind::TJunction, i, g.line, foot});
        }
        splits[g.line][g.segment].push_back({best_t, foot});
      }
    }
  }

  // 3. Proper crossings: the intersection point becomes a vertex of both segments.
  {
    const detail::SegmentGrid grid = buildGrid();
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
            throw LineError(lineLabel(lines[s.line], s.line) + " segment " + std::to_string(s.segment) +
                            " overlaps " + lineLabel(lines[u.line], u.line) + " segment " +
                            std::to_string(u.segment));
          return;
        }
        const double o1 = orient(s.a, s.b, u.a), o2 = orient(s.a, s.b, u.b);
        const double o3 = orient(u.a, u.b, s.a), o4 = orient(u.a, u.b, s.b);
        const double scale = (s.b - s.a).norm() * (u.b - u.a).norm();
        if (std::abs(o1) <= 1e-14 * scale && std::abs(o2) <= 1e-14 * scale) {
          if (segmentDistance(s.a, s.b, u.a, u.b) <= 1e-12)
            throw LineError(lineLabel(lines[s.line], s.line) + " segment " + std::to_string(s.segment) +
                            " overlaps " + lineLabel(lines[u.line], u.line) + " segment " +
                            std::to_string(u.segment));
          return;
        }
        if (!(((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))))
          return;
        const double ts = o3 / (o3 - o4), tu = o1 / (o1 - o2);
        const Vector2d x = s.a + ts * (s.b - s.a);
        // A crossing at a vertex of one segment only splits the other one at that vertex.
        auto nearVertex = [&](const detail::GridSegment& g, double t) -> const Vector2d* {
          if ((x - g.a).norm() <= 1e-12 || t <= 0.0) return &g.a;
          if ((x - g.b).norm() <= 1e-12 || t >= 1.0) return &g.b;
          return nullptr;
        };
        const Vector2d* vs = nearVertex(s, ts);
        const Vector2d* vu = nearVertex(u, tu);
        const Vector2d p = vs ? *vs : (vu ? *vu : x);
        if (!vs) splits[s.line][s.segment].push_back({ts, p});
        if (!vu) splits[u.line][u.segment].push_back({tu, p});
        out.junctions.push_back({Junction::Kind::Crossing, s.line, u.line, p});
      });
    }
  }

  // 4. Apply the splits.
  out.source_index.resize(L);
  for (int i = 0; i < L; ++i) {
    std::vector<Vector2d> pts;
    std::vector<int> src;
    const auto& in = lines[i].points;
    for (size_t s = 0; s < in.size(); ++s) {
      pts.push_back(in[s]);
      src.push_back(static_cast<int>(s));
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
    for (size_t j = 1; j < pts.size(); ++j)
      if ((pts[j] - pts[j - 1]).norm() <= 1e-12)
        fail(lines[i], i, "segment at input point " + std::to_string(std::max(src[j], src[j - 1])) +
                              " collapses to zero length after snapping (snap_tolerance " + fmt(tol) + ")");
    lines[i].points = std::move(pts);
    out.source_index[i] = std::move(src);
  }

  // 5. Groups: touching lines or lines closer than the sum of their reaches.
  std::vector<int> parent(L);
  std::iota(parent.begin(), parent.end(), 0);
  {
    const detail::SegmentGrid grid = buildGrid();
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
  out.lines = std::move(lines);
  return out;
}

}  // namespace furrow::region
