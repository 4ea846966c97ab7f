// The only translation unit that includes CGAL's segment Delaunay graph (about 20 s to compile).
#include "sdg_edges.h"

#include "cgal_time_stamp.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>
#include <CGAL/Segment_Delaunay_graph_hierarchy_2.h>
#include <CGAL/Segment_Delaunay_graph_storage_traits_with_info_2.h>

#include <algorithm>
#include <tuple>

namespace furrow::region::detail {
namespace {

using Eigen::Vector2d;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
// With-intersections filtered traits: crossings and T-junctions are kept (never the
// without-intersections traits, which drop crossing segments).
using Gt = CGAL::Segment_Delaunay_graph_filtered_traits_2<K>;

struct ConvertInfo {
  using Info = SiteRef;
  using result_type = Info;
  // End point of a segment site.
  Info operator()(const Info& s, bool is_src) const {
    if (s.vertex >= 0) return s;
    return {s.line, -1, is_src ? s.segment : s.segment + 1};
  }
  // Sub-segment of an intersected segment: noded input has none, keep the supporting one.
  Info operator()(const Info& s0, const Info&, bool) const { return s0; }
};

struct MergeInfo {
  using Info = SiteRef;
  using result_type = Info;
  // A point shared by several segments (and lines) belongs to the lowest line, lowest vertex.
  Info operator()(const Info& a, const Info& b) const {
    return std::tie(a.line, a.vertex, a.segment) <= std::tie(b.line, b.vertex, b.segment) ? a : b;
  }
};

using ST = CGAL::Segment_Delaunay_graph_storage_traits_with_info_2<Gt, SiteRef, ConvertInfo, MergeInfo>;
using Tds = CGAL::Triangulation_data_structure_2<
    TimeStamped<CGAL::Segment_Delaunay_graph_hierarchy_vertex_base_2<CGAL::Segment_Delaunay_graph_vertex_base_2<ST>>>,
    TimeStamped<CGAL::Segment_Delaunay_graph_face_base_2<Gt>>>;
static_assert(CGAL::internal::Has_timestamp<Tds::Vertex>::value && CGAL::internal::Has_timestamp<Tds::Face>::value);
using SDG = CGAL::Segment_Delaunay_graph_hierarchy_2<Gt, ST, CGAL::Tag_false, Tds>;

bool siteLess(const SiteRef& a, const SiteRef& b) {
  return std::tie(a.line, a.vertex, a.segment) < std::tie(b.line, b.vertex, b.segment);
}
bool pointLess(const Vector2d& a, const Vector2d& b) { return std::tie(a.x(), a.y()) < std::tie(b.x(), b.y()); }

// One orientation and one order for the edges, whatever order the graph's containers hold them in.
void canonicalise(std::vector<RawEdge>& edges) {
  for (RawEdge& e : edges) {
    if (!siteLess(e.b, e.a)) continue;
    std::swap(e.a, e.b);
    std::swap(e.v0, e.v1);
    std::swap(e.exact0, e.exact1);
    std::swap(e.s0, e.s1);
  }
  std::sort(edges.begin(), edges.end(), [](const RawEdge& x, const RawEdge& y) {
    if (siteLess(x.a, y.a) || siteLess(y.a, x.a)) return siteLess(x.a, y.a);
    if (siteLess(x.b, y.b) || siteLess(y.b, x.b)) return siteLess(x.b, y.b);
    if (x.v0 != y.v0) return pointLess(x.v0, y.v0);
    return pointLess(x.v1, y.v1);
  });
}

Vector2d toEigen(const K::Point_2& p) { return {p.x(), p.y()}; }

SiteRef infoOf(SDG::Vertex_handle v) { return v->storage_site().info(); }

// One group's segment Delaunay graph, with the scale its tolerances are relative to.
struct GroupGraph {
  SDG sdg;
  double scale = 0;  // the diagonal of the group's bounding box (at least 1e-300)
  double snap = 0;   // 1e-10 scale: a Voronoi vertex this close to a site end point is that point
};

// Inserts every segment of the group's lines (info: line, segment) and sets the scales.
void insertSegments(const LineSet& lines, const std::vector<int>& group_lines, GroupGraph& g) {
  Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (int l : group_lines) {
    const auto& pts = lines.lines[l].points;
    for (const auto& p : pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    for (int s = 0; s + 1 < static_cast<int>(pts.size()); ++s) {
      const auto site =
          Gt::Site_2::construct_site_2(K::Point_2(pts[s].x(), pts[s].y()), K::Point_2(pts[s + 1].x(), pts[s + 1].y()));
      g.sdg.insert(site, SiteRef{l, s, -1});
    }
  }
  g.scale = std::max((hi - lo).norm(), 1e-300);
  g.snap = 1e-10 * g.scale;
}

// The Voronoi vertex of A, B (segments sharing an end point p) and X, solved for along their
// bisector from p (the perpendicular when collinear); false when A and B share no end point, or
// no point of the ray is (to 1e-9 scale) equidistant from all three.
bool bisectorVertex(const LineSet& lines, double scale, const SiteRef& A, const SiteRef& B, const SiteRef& X, Vector2d& vertex) {
  if (A.vertex >= 0 || B.vertex >= 0) return false;
  const auto& pa = lines.lines[A.line].points;
  const auto& pb = lines.lines[B.line].points;
  const Vector2d a0 = pa[A.segment], a1 = pa[A.segment + 1], b0 = pb[B.segment], b1 = pb[B.segment + 1];
  Vector2d p, ua, ub;
  if (a0 == b0) p = a0, ua = a1 - a0, ub = b1 - b0;
  else if (a0 == b1) p = a0, ua = a1 - a0, ub = b0 - b1;
  else if (a1 == b0) p = a1, ua = a0 - a1, ub = b1 - b0;
  else if (a1 == b1) p = a1, ua = a0 - a1, ub = b0 - b1;
  else return false;
  ua.normalize();
  ub.normalize();
  Vector2d w = ua + ub;
  const auto& px = lines.lines[X.line].points;
  Vector2d towards_x = X.vertex >= 0 ? Vector2d(px[X.vertex] - p) : Vector2d::Zero();
  if (X.vertex < 0) {
    double t = 0.0;
    pointSegmentDistance(p, px[X.segment], px[X.segment + 1], &t);
    towards_x = px[X.segment] + t * (px[X.segment + 1] - px[X.segment]) - p;
  }
  if (w.norm() < 1e-3) w = Vector2d(-ua.y(), ua.x());
  w.normalize();
  if (w.dot(towards_x) < 0.0) w = -w;
  const double rate = std::abs(ua.x() * w.y() - ua.y() * w.x());  // distance to A's line per unit
  auto g = [&](double t) { return siteDistance(lines, X, p + t * w) - rate * t; };
  double lo_t = 0.0, hi_t = 1e-3 * scale;
  while (g(hi_t) > 0.0 && hi_t < 1e3 * scale) hi_t *= 2.0;
  if (g(hi_t) > 0.0) return false;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo_t + hi_t);
    if (mid <= lo_t || mid >= hi_t) break;
    (g(mid) > 0.0 ? lo_t : hi_t) = mid;
  }
  const Vector2d v = p + 0.5 * (lo_t + hi_t) * w;
  const double dv = siteDistance(lines, X, v);
  if (std::abs(siteDistance(lines, A, v) - dv) <= 1e-9 * scale && std::abs(siteDistance(lines, B, v) - dv) <= 1e-9 * scale) {
    vertex = v;
    return true;
  }
  return false;
}

// CGAL's Voronoi vertex of three sites is ill-conditioned when two of them are (nearly)
// collinear segments sharing an end point p, as after a T-junction split. The vertex then lies
// on their bisector from p (the perpendicular when collinear): solve for it along that ray.
// Returns c when it is equidistant (to 1e-9 scale) already or no pair of sites allows the repair.
Vector2d repairVertex(const LineSet& lines, double scale, SDG::Face_handle f, const Vector2d& c) {
  SiteRef s[3] = {infoOf(f->vertex(0)), infoOf(f->vertex(1)), infoOf(f->vertex(2))};
  double d[3];
  for (int k = 0; k < 3; ++k) d[k] = siteDistance(lines, s[k], c);
  if (std::max({d[0], d[1], d[2]}) - std::min({d[0], d[1], d[2]}) <= 1e-9 * scale) return c;
  for (int i = 0; i < 3; ++i) {
    Vector2d v;
    if (bisectorVertex(lines, scale, s[(i + 1) % 3], s[(i + 2) % 3], s[i], v)) return v;
  }
  return c;
}

// Voronoi vertex of a finite face; snapped onto a site end point it (numerically) touches.
Vector2d vertexOf(const LineSet& lines, const GroupGraph& g, SDG::Face_handle f) {
  Vector2d c = toEigen(g.sdg.primal(f));
  for (int k = 0; k < 3; ++k) {
    const SiteRef s = infoOf(f->vertex(k));
    const auto& pts = lines.lines[s.line].points;
    const Vector2d* cand[2] = {s.vertex >= 0 ? &pts[s.vertex] : &pts[s.segment], s.vertex >= 0 ? nullptr : &pts[s.segment + 1]};
    for (const Vector2d* q : cand)
      if (q && (c - *q).norm() <= g.snap) return *q;
  }
  return repairVertex(lines, g.scale, f, c);
}

// A far parameter for rays/lines: beyond it the distance to site a exceeds the larger reach.
double farLength(const LineSet& lines, const std::vector<double>& reach_uv, const SiteRef& a, const SiteRef& b,
                 const Vector2d& from) {
  const auto& pts = lines.lines[a.line].points;
  const Vector2d c = a.vertex >= 0 ? pts[a.vertex] : Vector2d(0.5 * (pts[a.segment] + pts[a.segment + 1]));
  const double half = a.vertex >= 0 ? 0.0 : 0.5 * (pts[a.segment + 1] - pts[a.segment]).norm();
  return 1.01 * (std::max(reach_uv[a.line], reach_uv[b.line]) + (from - c).norm() + half) + 1e-9;
}

// A point and a segment it is not an end of: the edge v0-v1 is a parabolic arc; sets its focus,
// the segment's frame (origin, u, n) and the arc's parameters along u.
void setParabola(const LineSet& lines, RawEdge& e) {
  const SiteRef* p = e.a.vertex >= 0 ? &e.a : (e.b.vertex >= 0 ? &e.b : nullptr);
  const SiteRef* s = e.a.vertex < 0 ? &e.a : (e.b.vertex < 0 ? &e.b : nullptr);
  if (!p || !s) return;
  const Vector2d P = sitePoint(lines, *p);
  const auto& pts = lines.lines[s->line].points;
  const Vector2d A = pts[s->segment], B = pts[s->segment + 1];
  if (P == A || P == B) return;
  e.u = (B - A).normalized();
  e.n = Vector2d(-e.u.y(), e.u.x());
  if (e.n.dot(P - A) < 0.0) e.n = -e.n;
  e.yp = e.n.dot(P - A);
  if (e.yp > 1e-12 * (B - A).norm()) {
    e.parabola = true;
    e.focus = P;
    e.origin = A;
    e.sp = e.u.dot(P - A);
    e.s0 = e.u.dot(e.v0 - A);
    e.s1 = e.u.dot(e.v1 - A);
  }
}

// An edge CGAL gives as a ray, a line or a segment (an infinite face on a side, or a graph of
// dimension < 2): its ends, an unbounded end cut at farLength and marked inexact. False for
// anything else (an unbounded parabola cannot occur: it would leave its segment's slab).
bool unboundedEdge(const LineSet& lines, const std::vector<double>& reach_uv, const GroupGraph& g,
                   const SDG::Finite_edges_iterator& eit, RawEdge& e) {
  const SDG::Face_handle f = eit->first;
  const SDG::Face_handle n = f->neighbor(eit->second);
  const CGAL::Object o = g.sdg.primal(*eit);
  K::Ray_2 ray;
  K::Line_2 line;
  K::Segment_2 seg;
  if (CGAL::assign(ray, o)) {
    e.v0 = vertexOf(lines, g, g.sdg.is_infinite(f) ? n : f);
    const Vector2d d = toEigen(K::Point_2(CGAL::ORIGIN) + ray.to_vector()).normalized();
    e.v1 = e.v0 + farLength(lines, reach_uv, e.a, e.b, e.v0) * d;
    e.exact1 = false;
  } else if (CGAL::assign(line, o)) {
    const Vector2d ref = e.a.vertex >= 0 ? sitePoint(lines, e.a) : lines.lines[e.a.line].points[e.a.segment];
    const Vector2d base = toEigen(line.projection(K::Point_2(ref.x(), ref.y())));
    const Vector2d d = toEigen(K::Point_2(CGAL::ORIGIN) + line.to_vector()).normalized();
    const double len = farLength(lines, reach_uv, e.a, e.b, base);
    e.v0 = base - len * d;
    e.v1 = base + len * d;
    e.exact0 = e.exact1 = false;
  } else if (CGAL::assign(seg, o)) {
    e.v0 = toEigen(seg.source());
    e.v1 = toEigen(seg.target());
  } else {
    return false;
  }
  return true;
}

}  // namespace

Vector2d sitePoint(const LineSet& lines, const SiteRef& s) { return lines.lines[s.line].points[s.vertex]; }

double siteDistance(const LineSet& lines, const SiteRef& s, const Vector2d& p) {
  const auto& pts = lines.lines[s.line].points;
  if (s.vertex >= 0) return (p - pts[s.vertex]).norm();
  return pointSegmentDistance(p, pts[s.segment], pts[s.segment + 1]);
}

std::vector<RawEdge> segmentVoronoiEdges(const LineSet& lines, const std::vector<int>& group_lines,
                                         const std::vector<double>& reach_uv) {
  GroupGraph g;
  insertSegments(lines, group_lines, g);
  std::vector<RawEdge> out;
  const int dim = g.sdg.dimension();
  for (auto eit = g.sdg.finite_edges_begin(); eit != g.sdg.finite_edges_end(); ++eit) {
    const SDG::Face_handle f = eit->first;
    const int i = eit->second;
    RawEdge e;
    e.a = infoOf(f->vertex((i + 1) % 3));
    e.b = infoOf(f->vertex((i + 2) % 3));
    const SDG::Face_handle n = f->neighbor(i);
    if (dim == 2 && !g.sdg.is_infinite(f) && !g.sdg.is_infinite(n)) {
      e.v0 = vertexOf(lines, g, f);
      e.v1 = vertexOf(lines, g, n);
      if (e.v0 == e.v1) continue;  // degenerate (zero-length) Voronoi edge
      setParabola(lines, e);
      out.push_back(e);
      continue;
    }
    if (!unboundedEdge(lines, reach_uv, g, eit, e)) continue;
    out.push_back(e);
  }
  canonicalise(out);
  return out;
}

}  // namespace furrow::region::detail
