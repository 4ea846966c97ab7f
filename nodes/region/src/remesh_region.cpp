// The only translation unit with CGAL's constrained triangulation and mesher (about 25 s).
#include "furrow/region/remesh_region.h"

#include "furrow/region/clean_strokes.h"
#include "furrow/region/separate_constraints.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "cgal_time_stamp.h"
#include "segment_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace furrow::region {
namespace {

using Eigen::Vector2d;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = detail::TimeStamped<CGAL::Delaunay_mesh_vertex_base_2<K>>;
using Fb = detail::TimeStamped<CGAL::Delaunay_mesh_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
static_assert(CGAL::internal::Has_timestamp<Tds::Vertex>::value && CGAL::internal::Has_timestamp<Tds::Face>::value);
// No intersection handling: separateConstraints hands the triangulation a planar straight-line
// graph, so an intersection needing a constructed point is a bug, reported instead of built in
// floating point (the tag throws Intersection_of_constraints_exception).
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;

// Edge-length bound at a point: spacing of its nearest line, growing with distance. Anisotropic
// meshes also grade it down towards the places where the crease changes along its line
// (junctions and corners: `features`), to a0 / 4 there, growing by a quarter of the distance.
struct SizeField {
  static constexpr double kFeatureSize = 0.25, kFeatureGrading = 0.25;
  const Region* region;
  std::vector<double> spacing, half_width;  // per line id (UV)
  double growth, max_size;
  std::vector<Vector2d> features;  // UV; empty for isotropic meshes
  double operator()(const Vector2d& p) const {
    const NearestSite s = region->nearest(p);
    double h = spacing[s.line] * (1.0 + growth * s.distance / half_width[s.line]);
    if (!features.empty()) {
      double d = INFINITY;
      for (const Vector2d& f : features) d = std::min(d, (p - f).norm());
      h = std::min(h, kFeatureSize * half_width[s.line] + kFeatureGrading * d);
    }
    return max_size > 0.0 ? std::min(h, max_size) : h;
  }
};

// Unsigned angle between two vectors, in [0, pi] (radians).
double angleBetween(const Vector2d& u, const Vector2d& v) {
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

// Turning angle of a line above which its point is a feature of the anisotropic size field.
constexpr double kFeatureTurnRadians = 3.0 * std::numbers::pi / 180.0;

// Where the crease changes along its line: the junction points and corners of the region's lines.
std::vector<Vector2d> creaseFeatures(const Region& region) {
  const LineSet& ls = *region.line_set;
  std::vector<Vector2d> out;
  for (int l : region.lines) {
    const auto& pts = ls.lines[static_cast<size_t>(l)].points;
    for (size_t i = 1; i + 1 < pts.size(); ++i) {
      if (angleBetween(pts[i] - pts[i - 1], pts[i + 1] - pts[i]) > kFeatureTurnRadians) out.push_back(pts[i]);
    }
  }
  for (const Junction& j : ls.junctions)
    if (std::find(region.lines.begin(), region.lines.end(), j.line) != region.lines.end()) out.push_back(j.point);
  return out;
}

// Delaunay_mesh_size_criteria_2 with a size field instead of one bound (MeshingCriteria_2).
class ProfileCriteria {
 public:
  using Face_handle = CDT::Face_handle;
  using Quality = CGAL::Delaunay_mesh_size_criteria_2<CDT>::Quality;

  ProfileCriteria(double bound, const SizeField* field) : bound_(bound), field_(field) {}

  class Is_bad {
   public:
    Is_bad(double bound, const SizeField* field) : B(bound), field(field) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const Face_handle& fh, Quality& q) const {
      const K::Point_2& pa = fh->vertex(0)->point();
      const K::Point_2& pb = fh->vertex(1)->point();
      const K::Point_2& pc = fh->vertex(2)->point();
      const double a = CGAL::squared_distance(pb, pc), b = CGAL::squared_distance(pc, pa), c = CGAL::squared_distance(pa, pb);
      double sq[3] = {a, b, c};
      std::sort(sq, sq + 3);
      const Vector2d centroid((pa.x() + pb.x() + pc.x()) / 3.0, (pa.y() + pb.y() + pc.y()) / 3.0);
      const double h = (*field)(centroid);
      q.second = sq[2] / (h * h);
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area = 2.0 * CGAL::area(pa, pb, pc);
      q.first = (area * area) / (sq[2] * sq[1]);
      return q.sine() < B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double B;
    const SizeField* field;
  };

  Is_bad is_bad_object() const { return Is_bad(bound_, field_); }

 private:
  double bound_;
  const SizeField* field_;
};

// Merges constraint points closer than eps onto the first one seen, so grid-rounding debris of
// the contours never forces the mesher below the spacing. Line points are registered first and
// exactly (`keep`): they are never moved, only other points onto them.
class PointSnapper {
 public:
  explicit PointSnapper(double eps) : eps_(eps) {}
  Vector2d operator()(const Vector2d& p, bool keep = false) {
    const long cx = static_cast<long>(std::floor(p.x() / eps_)), cy = static_cast<long>(std::floor(p.y() / eps_));
    if (!keep)
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy) {
          auto it = grid_.find({cx + dx, cy + dy});
          if (it == grid_.end()) continue;
          for (const Vector2d& q : it->second)
            if ((q - p).norm() <= eps_) return q;
        }
    grid_[{cx, cy}].push_back(p);
    return p;
  }

 private:
  double eps_;
  std::map<std::pair<long, long>, std::vector<Vector2d>> grid_;
};

double minAngleDeg(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  auto angle = [](const Vector2d& p, const Vector2d& q, const Vector2d& r) { return angleBetween(q - p, r - p); };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / std::numbers::pi;
}

void checkOptions(const RemeshOptions& o) {
  auto check = [](const char* name, double v, bool ok) {
    if (!std::isfinite(v) || !ok)
      throw std::invalid_argument(std::string("RemeshOptions::") + name + " = " + std::to_string(v) + " is invalid");
  };
  check("spacing", o.spacing, o.spacing >= 0.0);
  check("growth", o.growth, o.growth >= 0.0);
  check("max_size", o.max_size, o.max_size >= 0.0);
  check("angle_bound", o.angle_bound, o.angle_bound > 0.0 && o.angle_bound <= 0.125);
  if (o.max_vertices < 3)
    throw std::invalid_argument("RemeshOptions::max_vertices = " + std::to_string(o.max_vertices) + " is invalid");
}

// Edge length along the lines of an anisotropic mesh, per a0, when RemeshOptions::spacing is 0.
constexpr double kAnisotropicSpacing = 0.75;

SizeField makeSizeField(const Region& region, const RemeshOptions& o) {
  const LineSet& ls = *region.line_set;
  SizeField field{&region, {}, {}, o.growth, o.max_size, {}};
  field.spacing.assign(ls.lines.size(), 0.0);
  field.half_width.assign(ls.lines.size(), 1.0);
  for (int l : region.lines) {
    const WrinkleLine& line = ls.lines[static_cast<size_t>(l)];
    const double default_spacing = (o.anisotropic ? kAnisotropicSpacing : 0.5) * line.a0;
    field.spacing[l] = (o.spacing > 0.0 ? o.spacing : default_spacing) / line.sigma;
    field.half_width[l] = halfWidthUv(line);
  }
  if (o.anisotropic) field.features = creaseFeatures(region);
  return field;
}

double polylineLength(const std::vector<Vector2d>& pts) {
  double length = 0.0;
  for (size_t s = 0; s + 1 < pts.size(); ++s) length += (pts[s + 1] - pts[s]).norm();
  return length;
}

// The lines, each split into pieces no longer than its spacing.
std::vector<std::vector<Vector2d>> splitLines(const Region& region, const SizeField& field) {
  const LineSet& ls = *region.line_set;
  std::vector<std::vector<Vector2d>> out;
  for (int l : region.lines) {
    const auto& pts = ls.lines[static_cast<size_t>(l)].points;
    std::vector<Vector2d> poly{pts[0]};
    for (size_t s = 0; s + 1 < pts.size(); ++s) {
      const int n = std::max(1, static_cast<int>(std::ceil((pts[s + 1] - pts[s]).norm() / field.spacing[l] - 1e-9)));
      for (int k = 1; k < n; ++k) poly.push_back(pts[s] + (pts[s + 1] - pts[s]) * (static_cast<double>(k) / n));
      poly.push_back(pts[s + 1]);
    }
    out.push_back(std::move(poly));
  }
  return out;
}

// Appends the points strictly between a and b that halve [a, b] until no piece is longer than the
// size field at its midpoint (the anisotropic mesh's along-contour edges: nothing refines them
// later). Depth-bounded: 2^20 pieces of one segment at most.
void appendBisection(const Vector2d& a, const Vector2d& b, const SizeField& field, int depth, std::vector<Vector2d>& out) {
  const Vector2d m = 0.5 * (a + b);
  if (depth >= 20 || !((b - a).norm() > field(m))) return;
  appendBisection(a, m, field, depth + 1, out);
  out.push_back(m);
  appendBisection(m, b, field, depth + 1, out);
}

// A polyline with every segment bisected to the size field.
std::vector<Vector2d> splitPolyline(const std::vector<Vector2d>& poly, bool closed, const SizeField& field) {
  std::vector<Vector2d> out;
  const size_t n = poly.size(), segments = closed ? n : n - 1;
  for (size_t s = 0; s < segments && n > 1; ++s) {
    out.push_back(poly[s]);
    appendBisection(poly[s], poly[(s + 1) % n], field, 0, out);
  }
  if (!closed && n > 0) out.push_back(poly.back());
  return out;
}

// Largest chord error of an anisotropic mesh's contour ring, as a fraction of the distance to
// the nearest other level. A level's ring is the boundary of the union of the lines' discs of
// radius level x a_l (the reach for the boundary), so two levels' rings are at least the smallest
// difference of their radii over the lines apart, everywhere; the line itself is radius 0. Rings
// simplified to within a quarter of that never meet, and every band between two levels keeps at
// least half its width. Vertices stay on their levels (resampleRing keeps a subset of the ring's
// points).
constexpr double kRingChordFraction = 0.25;

double ringTolerance(const Region& region, int level) {
  const Level& at = region.levels[static_cast<size_t>(level)];
  double gap = std::numeric_limits<double>::infinity();
  for (int l : region.lines) {
    const WrinkleLine& line = region.line_set->lines[static_cast<size_t>(l)];
    const double a = halfWidthUv(line), reach = reachUv(line);
    auto used = [&](const Level& k) { return k.is_reach || k.over_a * a < reach * (1.0 - 1e-12); };
    auto radius = [&](const Level& k) { return k.is_reach ? reach : k.over_a * a; };
    if (!used(at)) continue;
    const double r = radius(at);
    double below = 0.0, above = std::numeric_limits<double>::infinity();
    for (const Level& k : region.levels) {
      if (!used(k)) continue;
      const double q = radius(k);
      if (q < r) below = std::max(below, q);
      if (q > r) above = std::min(above, q);
    }
    gap = std::min({gap, r - below, above - r});
  }
  return std::isfinite(gap) ? kRingChordFraction * gap : 0.0;
}

// An anisotropic mesh's contour ring: bisected to the size field, then every point dropped that
// a longer step can skip while its chord stays within the size field at its midpoint and within
// `tolerance` of the points it skips (greedy, from the first point). Every kept point is one of
// the ring's own, so it lies on its level; rings around line ends and along curves keep the
// points their shape needs at the level gap's scale, not at the region's arc tolerance.
std::vector<Vector2d> resampleRing(const Contour& c, const SizeField& field, double tolerance) {
  std::vector<Vector2d> dense = splitPolyline(c.points, c.closed, field);
  if (dense.size() < 4 || !(tolerance > 0.0)) return dense;
  if (c.closed) dense.push_back(dense.front());
  const int last = static_cast<int>(dense.size()) - 1;
  auto fits = [&](int i, int j) {
    return (dense[static_cast<size_t>(j)] - dense[static_cast<size_t>(i)]).norm() <=
               field(0.5 * (dense[static_cast<size_t>(i)] + dense[static_cast<size_t>(j)])) &&
           rangeDeviation(dense, i + 1, j - 1, dense[static_cast<size_t>(i)], dense[static_cast<size_t>(j)]) <= tolerance;
  };
  std::vector<Vector2d> out{dense.front()};
  for (int i = 0; i < last;) {
    int j = i + 1;
    while (j < last && fits(i, j + 1)) ++j;
    if (j < last || !c.closed) out.push_back(dense[static_cast<size_t>(j)]);
    i = j;
  }
  if (c.closed && out.size() < 3) {  // a closed ring keeps at least a triangle (it encloses its lines)
    dense.pop_back();
    return dense;
  }
  return out;
}

// Lines first (their points kept exactly), then every contour ring (the boundary's among them),
// cleaned into a planar straight-line graph (separate_constraints.h) before the triangulation
// sees them. Anisotropic: rings split at the size field too, and the separation of contours from
// other constraints follows the finest level gap's scale (a0 / 2) rather than the along spacing.
int insertConstraints(CDT& cdt, const Region& region, const SizeField& field, double region_size, bool anisotropic) {
  double min_spacing = std::numeric_limits<double>::infinity();
  for (int l : region.lines)
    min_spacing = std::min(min_spacing, anisotropic ? std::min(field.spacing[l], 0.5 * field.half_width[l]) : field.spacing[l]);
  PointSnapper snap(std::max(1e-6 * min_spacing, 4e-9 * region_size));
  std::vector<ConstraintPolyline> polylines;
  // Fixed polylines (lines, then the boundary) keep their points exactly; contour points merge
  // onto any point seen before them.
  auto add = [&](const std::vector<Vector2d>& poly, bool closed, bool fixed) {
    ConstraintPolyline c{{}, closed, fixed};
    for (const Vector2d& p : poly) c.points.push_back(snap(p, fixed));
    polylines.push_back(std::move(c));
  };
  auto isBoundary = [&](const Contour& c) { return region.levels[static_cast<size_t>(c.level)].is_reach; };
  if (anisotropic)
    for (int l : region.lines)
      add(splitPolyline(region.line_set->lines[static_cast<size_t>(l)].points, false, field), false, true);
  else
    for (const auto& line : splitLines(region, field)) add(line, false, true);
  for (const Contour& c : region.contours)
    if (isBoundary(c)) add(anisotropic ? splitPolyline(c.points, c.closed, field) : c.points, c.closed, true);
  for (const Contour& c : region.contours)
    if (!isBoundary(c)) add(anisotropic ? resampleRing(c, field, ringTolerance(region, c.level)) : c.points, c.closed, false);
  // Contours kept a twentieth of the finest spacing from every other constraint.
  const SeparatedConstraints clean = separateConstraints(polylines, 0.05 * min_spacing);
  int count = 0;
  for (const ConstraintPolyline& c : clean.polylines) {
    std::vector<K::Point_2> pts;
    for (const Vector2d& p : c.points) pts.emplace_back(p.x(), p.y());
    if (c.closed) pts.push_back(pts.front());
    if (pts.size() < 2) continue;
    try {
      cdt.insert_constraint(pts.begin(), pts.end());
    } catch (const CDT::Intersection_of_constraints_exception&) {
      throw std::logic_error("remeshRegion: group " + std::to_string(region.group) +
                             ": constraints intersect after separateConstraints (a bug: please report the lines)");
    }
    ++count;
  }
  return count;
}

// Faces inside the region polygon: flood from the infinite faces, switching sides across the
// constrained edges that lie on a boundary ring (closed contours inside the region also close
// loops, so plain odd/even nesting over all constraints would be wrong).
std::unordered_map<const void*, int> insideFaces(const CDT& cdt, const Region& region, double region_size) {
  std::vector<detail::GridSegment> ring_segments;
  for (const auto& poly : region.boundary) {
    auto add = [&](const std::vector<Vector2d>& ring) {
      for (size_t k = 0; k < ring.size(); ++k) ring_segments.push_back({ring[k], ring[(k + 1) % ring.size()], 0, 0});
    };
    add(poly.outer);
    for (const auto& h : poly.holes) add(h);
  }
  detail::SegmentGrid rings;
  rings.build(std::move(ring_segments));
  const double on_ring = 1e-10 * region_size;
  auto isBoundary = [&](CDT::Face_handle f, int i) {
    if (!cdt.is_constrained({f, i})) return false;
    const auto& a = f->vertex((i + 1) % 3)->point();
    const auto& b = f->vertex((i + 2) % 3)->point();
    const Vector2d m(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()));
    double best = INFINITY;
    rings.visitNearest(m, [&](const detail::GridSegment& g) { return best = std::min(best, pointSegmentDistance(m, g.a, g.b)); });
    return best <= on_ring;
  };
  std::unordered_map<const void*, int> side;
  std::deque<CDT::Face_handle> queue;
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    if (cdt.is_infinite(f)) {
      side[&*f] = 0;
      queue.push_back(f);
    }
  while (!queue.empty()) {
    const CDT::Face_handle f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const CDT::Face_handle g = f->neighbor(i);
      if (side.count(&*g)) continue;
      side[&*g] = side[&*f] ^ (isBoundary(f, i) ? 1 : 0);
      queue.push_back(g);
    }
  }
  return side;
}

RegionMesh extractMesh(const CDT& cdt, const Region& region, const std::unordered_map<const void*, int>& side) {
  const LineSet& ls = *region.line_set;
  RegionMesh mesh;
  std::unordered_map<const void*, int> index;  // vertex -> mesh index, in face order
  std::vector<Eigen::Vector3i> tris;
  std::vector<Vector2d> uv;
  mesh.min_angle_deg = 180.0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (side.at(&*f) != 1) continue;
    Vector2d p[3];
    for (int k = 0; k < 3; ++k) p[k] = {f->vertex(k)->point().x(), f->vertex(k)->point().y()};
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = index.try_emplace(&*f->vertex(k), static_cast<int>(uv.size()));
      if (inserted) uv.push_back(p[k]);
      t[k] = it->second;
    }
    tris.push_back(t);
    mesh.min_angle_deg = std::min(mesh.min_angle_deg, minAngleDeg(p[0], p[1], p[2]));
  }
  mesh.uv.resize(static_cast<Eigen::Index>(uv.size()), 2);
  mesh.site.resize(uv.size());
  mesh.distance_model.resize(static_cast<Eigen::Index>(uv.size()));
  for (size_t i = 0; i < uv.size(); ++i) {
    mesh.uv.row(static_cast<Eigen::Index>(i)) = uv[i].transpose();
    mesh.site[i] = region.nearest(uv[i]);
    mesh.distance_model[static_cast<Eigen::Index>(i)] = mesh.site[i].distance * ls.lines[mesh.site[i].line].sigma;
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t i = 0; i < tris.size(); ++i) mesh.triangles.row(static_cast<Eigen::Index>(i)) = tris[i].transpose();
  if (tris.empty()) mesh.min_angle_deg = 0.0;
  return mesh;
}

// Vertex density of a well-shaped mesh of edge length h: 2 / (sqrt(3) h^2).
constexpr double kVerticesPerSquaredEdge = 1.1547005383792517;

}  // namespace

double estimateRemeshVertices(const Region& region, const RemeshOptions& o) {
  checkOptions(o);
  const LineSet& ls = *region.line_set;
  const SizeField field = makeSizeField(region, o);
  // Gaps between consecutive levels x / a: the mesher cannot use edges much longer than twice the
  // gap across a contour band.
  std::vector<double> ratios;
  for (const Level& lev : region.levels) ratios.push_back(lev.over_a);
  std::sort(ratios.begin(), ratios.end());
  double vertices = 0.0;
  for (int l : region.lines) {
    const WrinkleLine& line = ls.lines[static_cast<size_t>(l)];
    const double length = polylineLength(line.points), a = field.half_width[l], reach = reachUv(line);
    vertices += length / field.spacing[l] + 1.0;  // the split line itself
    constexpr int kSteps = 64;
    for (int k = 0; k < kSteps; ++k) {
      const double x = (k + 0.5) / kSteps * reach;
      double gap = reach;
      double below = 0.0;
      for (double r : ratios) {
        if (r * a >= x) {
          gap = r * a - below;
          break;
        }
        below = r * a;
      }
      double h = std::min(field.spacing[l] * (1.0 + o.growth * x / a), 2.0 * gap);
      if (o.max_size > 0.0) h = std::min(h, o.max_size);
      // Area of the band [x, x + dx] around a polyline of this length, both sides and both ends.
      const double band = (2.0 * length + 2.0 * std::numbers::pi * x) * (reach / kSteps);
      vertices += kVerticesPerSquaredEdge * band / (h * h);
    }
  }
  return vertices;
}

RegionMesh remeshRegion(const Region& region, const RemeshOptions& o) {
  checkOptions(o);
  // 1. Refuse at once what would exceed the vertex budget (no allocation first).
  const double estimate = estimateRemeshVertices(region, o);
  if (!(estimate <= static_cast<double>(o.max_vertices)))
    throw std::invalid_argument("remesh of group " + std::to_string(region.group) + " would need about " +
                                std::to_string(static_cast<long long>(std::min(estimate, 9e18))) +
                                " vertices, over the budget of " + std::to_string(o.max_vertices) +
                                " (RemeshOptions::max_vertices): raise the spacing or a0");
  // 2. Size field and constraints: the lines, split at their spacing, and every contour ring.
  const SizeField field = makeSizeField(region, o);
  Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& poly : region.boundary)
    for (const auto& p : poly.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double region_size = (hi - lo).norm();
  CDT cdt;
  const int constraints = insertConstraints(cdt, region, field, region_size, o.anisotropic);
  // 3. Refinement, step by step, so a pathological input fails loudly instead of refining forever.
  // Anisotropic meshes are the constrained triangulation itself: every band between two contour
  // levels is triangulated from its two rings' points (Delaunay refinement would split each ring
  // edge its neighbour ring encroaches, down to the level gap, i.e. an isotropic mesh again).
  if (o.anisotropic && static_cast<double>(cdt.number_of_vertices()) > static_cast<double>(o.max_vertices))
    throw std::runtime_error("remeshRegion: group " + std::to_string(region.group) + ": the anisotropic mesh has " +
                             std::to_string(cdt.number_of_vertices()) + " vertices, over the budget of " +
                             std::to_string(o.max_vertices) + " (RemeshOptions::max_vertices)");
  if (!o.anisotropic) {
    CGAL::Delaunay_mesher_2<CDT, ProfileCriteria> mesher(cdt, ProfileCriteria(o.angle_bound, &field));
    mesher.init();
    // The estimate is within about 4x on the generator and the sample (denser levels push it up);
    // a mesh far above it means an input feature (constraints meeting at a tiny angle or
    // distance) forces triangles far below the spacing: stop with an error instead of refining on.
    const double runaway = std::min(static_cast<double>(o.max_vertices), 16.0 * estimate + 50000.0);
    while (mesher.step_by_step_refine_mesh())
      if (static_cast<double>(cdt.number_of_vertices()) > runaway)
        throw std::runtime_error("remeshRegion: group " + std::to_string(region.group) + ": refinement passed " +
                                 std::to_string(static_cast<long long>(runaway)) + " vertices (estimate " +
                                 std::to_string(static_cast<long long>(estimate)) +
                                 "): constraints meet at a tiny angle or distance somewhere in the group");
  }
  // 4. The faces inside the boundary, with their vertices' sites.
  RegionMesh mesh = extractMesh(cdt, region, insideFaces(cdt, region, region_size));
  mesh.constraint_count = constraints;
  return mesh;
}

}  // namespace furrow::region
