#include "furrow/mesh/strain_shrink.h"

#include "furrow/mesh/uv_jacobian.h"
#include "furrow/mesh/uv_locator.h"
#include "furrow/mesh/weld.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace furrow::mesh {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

[[noreturn]] void fail(const std::string& name, size_t line, const std::string& message) {
  const std::string which = name.empty() ? "#" + std::to_string(line) : "'" + name + "' (#" + std::to_string(line) + ")";
  throw std::invalid_argument("strain driver: line " + which + ": " + message);
}

void checkOptions(const StrainShrinkOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(o.neighbourhood))
    throw std::invalid_argument("strain driver: neighbourhood must be finite and > 0, got " + std::to_string(o.neighbourhood));
  if (!positive(o.sample_spacing))
    throw std::invalid_argument("strain driver: sample_spacing must be finite and > 0, got " + std::to_string(o.sample_spacing));
  if (!(std::isfinite(o.smoothing) && o.smoothing >= 0))
    throw std::invalid_argument("strain driver: smoothing must be finite and >= 0, got " + std::to_string(o.smoothing));
}

void checkRest(const TriangleMesh& rest, const std::vector<int>& label) {
  const int n = rest.vertexCount();
  if (rest.uvs.rows() != n) throw std::invalid_argument("strain driver: the rest mesh has no UVs (one per vertex)");
  for (int v = 0; v < n; ++v)
    if (!rest.positions.row(v).allFinite())
      throw std::invalid_argument("strain driver: rest position of vertex " + std::to_string(v) + " is not finite");
  for (int f = 0; f < rest.triangleCount(); ++f)
    for (int k = 0; k < 3; ++k)
      if (rest.triangles(f, k) < 0 || rest.triangles(f, k) >= n)
        throw std::invalid_argument("strain driver: triangle " + std::to_string(f) + " has vertex index " +
                                    std::to_string(rest.triangles(f, k)));
  if (!label.empty() && static_cast<int>(label.size()) != rest.triangleCount())
    throw std::invalid_argument("strain driver: " + std::to_string(label.size()) + " triangle labels for " +
                                std::to_string(rest.triangleCount()) + " triangles");
}

// The rest-mesh data every sample needs: corners, centroids, normals, areas, and the triangles
// around each welded vertex (the neighbourhood walk).
struct RestGeometry {
  const TriangleMesh& mesh;
  std::vector<int> weld;                      // per vertex, its welded class
  std::vector<std::vector<int>> class_faces;  // per class, its triangles (increasing)
  std::vector<Vector3d> centroid, normal;     // per triangle (normal unit, zero if degenerate)
  std::vector<double> area;

  explicit RestGeometry(const TriangleMesh& m, double weld_tolerance) : mesh(m) {
    const double tol = weld_tolerance < 0 ? defaultWeldTolerance(m.positions) : weld_tolerance;
    const WeldResult w = weldByPosition(m.positions, tol);
    weld = w.class_id;
    class_faces.resize(static_cast<size_t>(w.class_count));
    const int nf = m.triangleCount();
    centroid.resize(nf);
    normal.resize(nf);
    area.resize(nf);
    for (int f = 0; f < nf; ++f) {
      const Vector3d a = corner(f, 0), b = corner(f, 1), c = corner(f, 2);
      const Vector3d cross = (b - a).cross(c - a);
      area[f] = 0.5 * cross.norm();
      normal[f] = area[f] > 0 ? Vector3d(cross / cross.norm()) : Vector3d::Zero();
      centroid[f] = (a + b + c) / 3.0;
      for (int k = 0; k < 3; ++k) {
        auto& faces = class_faces[static_cast<size_t>(weld[static_cast<size_t>(m.triangles(f, k))])];
        if (faces.empty() || faces.back() != f) faces.push_back(f);
      }
    }
  }
  Vector3d corner(int f, int k) const { return mesh.positions.row(mesh.triangles(f, k)).transpose(); }
  Vector2d uvCorner(int f, int k) const { return mesh.uvs.row(mesh.triangles(f, k)).transpose(); }
};

Vector3d liftToRest(const RestGeometry& g, const UvLocation& at) {
  Vector3d p = Vector3d::Zero();
  for (int k = 0; k < 3; ++k) p += at.barycentric[k] * g.corner(at.triangle, k);
  return p;
}

// t3 = J t: the UV direction through the triangle's UV -> 3-D map (uv_jacobian.h).
Vector3d tangentOnRest(const RestGeometry& g, int f, const Vector2d& uv_tangent) {
  return *uvJacobian(g.mesh, f) * uv_tangent;  // the locator never returns a zero-UV-area triangle
}

// d_i in the rest edges of triangle f (the across-the-line direction in its plane); false
// when t3 is perpendicular to the triangle's plane.
bool acrossInTriangle(const RestGeometry& g, int f, const Vector3d& t3, StrainStencilEntry& entry, Vector3d* across) {
  const Vector3d& n = g.normal[f];
  const Vector3d in_plane = t3 - t3.dot(n) * n;
  if (!(in_plane.norm() > 1e-9 * t3.norm())) return false;
  const Vector3d d = n.cross(in_plane.normalized());
  const Vector3d e1 = g.corner(f, 1) - g.corner(f, 0), e2 = g.corner(f, 2) - g.corner(f, 0);
  Eigen::Matrix2d gram;
  gram << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
  const Vector2d coeff = gram.inverse() * Vector2d(e1.dot(d), e2.dot(d));
  entry.triangle = f;
  entry.alpha = coeff.x();
  entry.beta = coeff.y();
  if (across) *across = d;
  return true;
}

// Which triangles the current walk has visited: a stamp per triangle, so that no walk clears it.
struct WalkMarks {
  std::vector<int> stamp;
  int current = 0;
};

// N(x): a walk over welded vertex neighbours from the containing triangle, keeping triangles
// whose centroid is within `radius` of x; sorted by triangle index, weights normalised.
std::vector<StrainStencilEntry> gatherStencil(const RestGeometry& g, StrainSample& sample, const Vector3d& t3, double radius,
                                              WalkMarks& marks) {
  ++marks.current;
  std::vector<int> visited{sample.triangle}, frontier{sample.triangle};
  marks.stamp[static_cast<size_t>(sample.triangle)] = marks.current;
  while (!frontier.empty()) {
    const int f = frontier.back();
    frontier.pop_back();
    for (int k = 0; k < 3; ++k)
      for (int next : g.class_faces[static_cast<size_t>(g.weld[static_cast<size_t>(g.mesh.triangles(f, k))])]) {
        int& mark = marks.stamp[static_cast<size_t>(next)];
        if (mark == marks.current || (g.centroid[next] - sample.rest_position).norm() > radius) continue;
        mark = marks.current;
        visited.push_back(next);
        frontier.push_back(next);
      }
  }
  std::sort(visited.begin(), visited.end());
  std::vector<StrainStencilEntry> stencil;
  double total = 0;
  for (int f : visited) {
    StrainStencilEntry entry;
    if (!(g.area[f] > 0)) continue;
    Vector3d across;
    if (!acrossInTriangle(g, f, t3, entry, f == sample.triangle ? &across : nullptr)) continue;
    if (f == sample.triangle) sample.rest_across = across;
    entry.weight = g.area[f];
    total += g.area[f];
    stencil.push_back(entry);
  }
  for (auto& e : stencil) e.weight /= total;
  return stencil;
}

// The samples' UV positions and tangents: every line point, plus subdivisions of each segment.
struct PlannedSample {
  Vector2d uv, tangent;
  int point;
};

std::vector<PlannedSample> planSamples(const RestGeometry& g, const UvLocator& locator, const StrainLine& line, size_t index,
                                       double spacing) {
  const auto& pts = line.points;
  auto locate = [&](const Vector2d& uv, const std::string& what) {
    const auto at = locator.nearest(uv, line.label);
    if (!at) fail(line.name, index, what + ": no triangle of label " + std::to_string(line.label) + " in the rest mesh");
    return *at;
  };
  std::vector<PlannedSample> planned;
  for (size_t k = 0; k < pts.size(); ++k) {
    const Vector2d in = k > 0 ? Vector2d((pts[k] - pts[k - 1]).normalized()) : Vector2d::Zero();
    const Vector2d out = k + 1 < pts.size() ? Vector2d((pts[k + 1] - pts[k]).normalized()) : Vector2d::Zero();
    Vector2d tangent = in + out;
    if (!(tangent.norm() > 1e-12)) tangent = in;  // a reversal: keep the incoming direction
    planned.push_back({pts[k], tangent.normalized(), static_cast<int>(k)});
    if (k + 1 == pts.size()) break;
    const std::string where = "segment " + std::to_string(k);
    const double chord = (liftToRest(g, locate(pts[k + 1], where)) - liftToRest(g, locate(pts[k], where))).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(chord / spacing)));
    for (int j = 1; j < pieces; ++j)
      planned.push_back({pts[k] + (pts[k + 1] - pts[k]) * (static_cast<double>(j) / pieces), out, -1});
  }
  return planned;
}

void checkLine(const StrainLine& line, size_t index) {
  if (line.points.size() < 2) fail(line.name, index, "has " + std::to_string(line.points.size()) + " points, needs >= 2");
  for (size_t k = 0; k < line.points.size(); ++k)
    if (!line.points[k].allFinite()) fail(line.name, index, "point " + std::to_string(k) + " is not finite");
  for (size_t k = 0; k + 1 < line.points.size(); ++k)
    if (line.points[k] == line.points[k + 1])
      fail(line.name, index, "points " + std::to_string(k) + " and " + std::to_string(k + 1) + " coincide");
  if (!(std::isfinite(line.reach) && line.reach > 0))
    fail(line.name, index, "reach must be finite and > 0, got " + std::to_string(line.reach));
}

StrainLineBinding bindLine(const RestGeometry& g, const UvLocator& locator, const StrainLine& line, size_t index,
                           const StrainShrinkOptions& options, WalkMarks& marks) {
  checkLine(line, index);
  StrainLineBinding out;
  out.name = line.name;
  out.smoothing_width = options.smoothing * line.reach;
  out.point_sample.assign(line.points.size(), -1);
  for (const PlannedSample& p : planSamples(g, locator, line, index, options.sample_spacing * line.reach)) {
    const auto at = locator.nearest(p.uv, line.label);
    if (!at) fail(line.name, index, "no triangle of label " + std::to_string(line.label) + " in the rest mesh");
    StrainSample s;
    s.uv = p.uv;
    s.point = p.point;
    s.triangle = at->triangle;
    s.rest_position = liftToRest(g, *at);
    const Vector3d t3 = tangentOnRest(g, at->triangle, p.tangent);
    s.stencil = gatherStencil(g, s, t3, options.neighbourhood * line.reach, marks);
    const std::string which = p.point >= 0 ? "point " + std::to_string(p.point) : "a sample of the line";
    if (s.stencil.empty())
      fail(line.name, index, which + ": no rest triangle of non-zero area around it has the line's tangent in its plane");
    if (!out.samples.empty()) s.arc = out.samples.back().arc + (s.rest_position - out.samples.back().rest_position).norm();
    if (p.point >= 0) out.point_sample[static_cast<size_t>(p.point)] = static_cast<int>(out.samples.size());
    out.samples.push_back(std::move(s));
  }
  auto& samples = out.samples;
  for (size_t k = 0; k < samples.size(); ++k) {
    const double before = k > 0 ? samples[k].arc - samples[k - 1].arc : 0;
    const double after = k + 1 < samples.size() ? samples[k + 1].arc - samples[k].arc : 0;
    samples[k].arc_share = 0.5 * (before + after);
  }
  if (!(samples.back().arc > 0)) fail(line.name, index, "has zero length on the rest mesh");
  return out;
}

double rawShrink(const StrainSample& s, const Triangles& tri, const Positions& x) {
  double sum = 0;
  for (const auto& e : s.stencil) {
    const Vector3d x0 = x.row(tri(e.triangle, 0)).transpose();
    const Vector3d across =
        e.alpha * (x.row(tri(e.triangle, 1)).transpose() - x0) + e.beta * (x.row(tri(e.triangle, 2)).transpose() - x0);
    sum += e.weight * across.norm();
  }
  return sum;
}

std::vector<double> smoothAlongLine(const StrainLineBinding& line, const std::vector<double>& raw) {
  const auto& s = line.samples;
  if (!(line.smoothing_width > 0)) return raw;
  std::vector<double> out(raw.size());
  const double h = line.smoothing_width;
  for (size_t k = 0; k < s.size(); ++k) {
    // Samples are in arc-length order: only those within h of sample k have a weight.
    size_t first = k, last = k;
    while (first > 0 && s[k].arc - s[first - 1].arc < h) --first;
    while (last + 1 < s.size() && s[last + 1].arc - s[k].arc < h) ++last;
    double sum = 0, weight = 0;
    for (size_t j = first; j <= last; ++j) {
      const double w = (1.0 - std::abs(s[j].arc - s[k].arc) / h) * s[j].arc_share;
      sum += w * raw[j];
      weight += w;
    }
    out[k] = sum / weight;  // weight > 0: sample k's own share is > 0 on a line of positive length
  }
  return out;
}

}  // namespace

StrainShrinkBinding bindStrainShrink(const TriangleMesh& rest, const std::vector<StrainLine>& lines,
                                     const std::vector<int>& triangle_label, const StrainShrinkOptions& options) {
  checkOptions(options);
  checkRest(rest, triangle_label);
  const RestGeometry geometry(rest, options.weld_tolerance);
  const UvLocator locator(rest.uvs, rest.triangles, triangle_label);
  WalkMarks marks{std::vector<int>(static_cast<size_t>(rest.triangleCount()), 0), 0};
  StrainShrinkBinding binding;
  binding.vertex_count = rest.vertexCount();
  binding.triangles = rest.triangles;
  for (size_t l = 0; l < lines.size(); ++l) {
    if (lines[l].label >= 0 && triangle_label.empty()) fail(lines[l].name, l, "has a label but no triangle labels were given");
    binding.lines.push_back(bindLine(geometry, locator, lines[l], l, options, marks));
  }
  return binding;
}

std::vector<LineStrainShrink> measureStrainShrink(const StrainShrinkBinding& binding, const Positions& deformed) {
  if (deformed.rows() != binding.vertex_count)
    throw std::invalid_argument("strain driver: the deformed mesh has " + std::to_string(deformed.rows()) +
                                " vertices, the rest mesh " + std::to_string(binding.vertex_count));
  for (Eigen::Index v = 0; v < deformed.rows(); ++v)
    if (!deformed.row(v).allFinite())
      throw std::invalid_argument("strain driver: deformed position of vertex " + std::to_string(v) + " is not finite");
  std::vector<LineStrainShrink> out(binding.lines.size());
  for (size_t l = 0; l < binding.lines.size(); ++l) {
    const StrainLineBinding& line = binding.lines[l];
    LineStrainShrink& r = out[l];
    r.sample_raw.reserve(line.samples.size());
    for (size_t k = 0; k < line.samples.size(); ++k) {
      const double s = rawShrink(line.samples[k], binding.triangles, deformed);
      if (!(s > 0)) {
        std::ostringstream os;
        os << "sample " << k << " (UV " << line.samples[k].uv.x() << ", " << line.samples[k].uv.y()
           << "): the skin across the line collapsed (S = " << s << ")";
        fail(line.name, l, os.str());
      }
      r.sample_raw.push_back(s);
    }
    r.sample_shrink = smoothAlongLine(line, r.sample_raw);
    for (int k : line.point_sample) r.point_shrink.push_back(r.sample_shrink[static_cast<size_t>(k)]);
    double sum = 0, length = 0;
    for (size_t k = 0; k < line.samples.size(); ++k) {
      sum += line.samples[k].arc_share * r.sample_shrink[k];
      length += line.samples[k].arc_share;
    }
    r.shrink = sum / length;
  }
  return out;
}

std::vector<LineStrainShrink> strainShrinkRatios(const TriangleMesh& rest, const Positions& deformed,
                                                 const std::vector<StrainLine>& lines, const std::vector<int>& triangle_label,
                                                 const StrainShrinkOptions& options) {
  return measureStrainShrink(bindStrainShrink(rest, lines, triangle_label, options), deformed);
}

}  // namespace furrow::mesh
