#include "skin_placement.h"

#include "group_part.h"

#include "furrow/merge/skin_distance.h"
#include "furrow/merge/surface_lift.h"
#include "furrow/mesh/uv_jacobian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace furrow::merge::detail {

namespace {

double signedArea(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

// The skin distance each kept vertex is moved to: its level's (the UV distance times sigma) in
// full within 2 a0, none at the reach or on a clip edge.
double targetDistance(const LiftInputs& in, long i, double skin) {
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(in.rm.site[static_cast<size_t>(i)].line)];
  const double x_uv = in.rm.distance_model(i);
  const double share = uvShare(x_uv, skin, line.a0, region::reachModel(line));
  return skin + (1.0 - share) * clipFadeOf(in, i) * (x_uv - skin);
}

// Region triangles whose corners' moves turn them over or leave them under a quarter of their UV area.
std::vector<int> squashedTriangles(const LiftInputs& in, const std::vector<char>& keep_triangle, const std::vector<int>& slot,
                                   const std::vector<Eigen::Vector2d>& placed) {
  std::vector<int> bad;
  const region::RegionMesh& rm = in.rm;
  for (long f = 0; f < rm.triangles.rows(); ++f) {
    if (!keep_triangle[static_cast<size_t>(f)]) continue;
    Eigen::Vector2d before[3], after[3];
    for (int c = 0; c < 3; ++c) {
      const int v = rm.triangles(f, c);
      before[c] = rm.uv.row(v).transpose(), after[c] = placed[static_cast<size_t>(slot[static_cast<size_t>(v)])];
    }
    const double a0 = signedArea(before[0], before[1], before[2]), a1 = signedArea(after[0], after[1], after[2]);
    if (!(a1 * (a0 > 0 ? 1 : -1) >= 0.25 * std::abs(a0))) bad.push_back(static_cast<int>(f));
  }
  return bad;
}

}  // namespace

mesh::UvLocation locateInChart(const LiftInputs& in, const Eigen::Vector2d& uv) {
  const std::optional<mesh::UvLocation> loc = in.index.locator.locate(uv, in.chart);
  return loc ? *loc : *in.index.locator.nearest(uv, in.chart);
}

double footArcUv(const LiftInputs& in, const region::NearestSite& site) {
  const auto& cum = in.cumulative[static_cast<size_t>(site.line)];
  const size_t s = static_cast<size_t>(site.segment);
  return cum[s] + site.t * (cum[s + 1] - cum[s]);
}

double pnWeightOf(const LiftInputs& in, long i) {
  if (in.options.lift != LiftMode::PnTriangles) return 0.0;
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(in.rm.site[static_cast<size_t>(i)].line)];
  const double reach = region::reachModel(line);
  // Distance to the region boundary: to the reach of the nearest line, or to a clip edge.
  const double to_clip = pointDistance(in.fade_grid, in.rm.uv.row(i).transpose(), reach / line.sigma);
  return pnLiftWeight(std::min(reach - in.rm.distance_model(i), to_clip * line.sigma), reach);
}

double clipFadeOf(const LiftInputs& in, long i) {
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(in.rm.site[static_cast<size_t>(i)].line)];
  const double length = in.options.clip_fade_length > 0 ? in.options.clip_fade_length : region::reachModel(line);
  const double fade_uv = length / line.sigma;
  const double d = pointDistance(in.fade_grid, in.rm.uv.row(i).transpose(), fade_uv);
  const double s = std::isfinite(d) ? std::min(d / fade_uv, 1.0) : 1.0;
  return s * s * (3.0 - 2.0 * s);
}

// The ray from a vertex's foot through its UV, lifted onto the rest surface: the distance from the
// line on the skin at fractions j / kRaySteps * kRayEnd of the UV offset (kRayEnd > 1: a vertex
// may move out), each lifted step counted across the line's 3-D direction at the foot
// (acrossLineLength), which removes a shear's share where it is.
//
// Across its foot's segment is not always the distance from the LINE: the foot is the nearest
// point in UV, and where the map is sheared or anisotropic the nearest point on the skin lies
// elsewhere. Beside a corner of a drawn line (a jittered stroke has one every few points) a point
// whose UV foot is the corner can lie closer to a neighbouring segment on the skin, and one whose
// UV foot is near a segment's end can lie beyond that end on the skin (on seeded variations of the
// hand's lines: crease edges 2.9 % too narrow and 2.6 % too wide at such corners). So each ray
// sample's distance is corrected by the 3-D distance from the line itself (the line's vertices in
// the region mesh lifted onto the smooth surface, LineOnSkin, searched within a window of its arc
// length around the foot): the
// across-the-segment length times (distance from the line / the same chord's length across the
// segment), which is 1 away from corners and keeps the arc-length measure where the surface curves.
// The correction has the vertex's PN weight (1 within 1.67 a of the line, where the lifted line
// and the ray lie on the same surface) and fades out between 2 and 3 a0 (beyond, the placement
// follows the UV distance anyway).
namespace {

// A line as the merged mesh will show it: its vertices in the region mesh (the line's own points
// and the points the remesh split it at), lifted onto the smooth rest surface, in arc order. The
// crease's floor between two of them is the straight edge joining them, not the curve the UV line
// makes on the skin: the distance from the line is measured from that edge, so the crease's edge
// lies a0 from its floor on the mesh however long the edges along the line are.
struct LineOnSkin {
  std::vector<double> arc;             // UV arc length of each point
  std::vector<Eigen::Vector3d> point;  // the lifted point (full PN weight)
};

Eigen::Vector3d liftedPoint(const LiftInputs& in, const Eigen::Vector2d& uv, double pn) {
  const mesh::UvLocation loc = locateInChart(in, uv);
  std::array<Eigen::Vector3d, 3> p, n;
  for (int c = 0; c < 3; ++c) {
    p[static_cast<size_t>(c)] = in.base.positions.row(in.base.triangles(loc.triangle, c)).transpose();
    n[static_cast<size_t>(c)] = in.base.normals.row(in.base.triangles(loc.triangle, c)).transpose();
  }
  return fadedPnPoint(p, n, loc.barycentric, pn);
}

LineOnSkin liftLine(const LiftInputs& in, int l) {
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(l)];
  const auto& cum = in.cumulative[static_cast<size_t>(l)];
  std::vector<std::pair<double, Eigen::Vector2d>> on_line;
  for (size_t i = 0; i < line.points.size(); ++i) on_line.push_back({cum[i], line.points[i]});
  for (long v = 0; v < in.rm.uv.rows(); ++v) {
    const region::NearestSite& site = in.rm.site[static_cast<size_t>(v)];
    // On the line: the remesh's split points are midpoints in floating point, a rounding off it.
    if (site.line == l && site.distance <= 1e-9 * region::halfWidthUv(line) && !site.isEndpoint())
      on_line.push_back({footArcUv(in, site), in.rm.uv.row(v).transpose()});
  }
  std::sort(on_line.begin(), on_line.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  LineOnSkin out;
  for (const auto& [arc, uv] : on_line) {
    if (!out.arc.empty() && arc <= out.arc.back()) continue;
    out.arc.push_back(arc);
    out.point.push_back(liftedPoint(in, uv, 1.0));
  }
  return out;
}

// Distance from q to the lifted line's pieces whose UV arc overlaps [lo, hi].
double distanceToLine(const LineOnSkin& line, const Eigen::Vector3d& q, double lo, double hi) {
  const size_t n = line.point.size();
  if (n == 1) return (q - line.point[0]).norm();
  size_t first = static_cast<size_t>(std::lower_bound(line.arc.begin(), line.arc.end(), lo) - line.arc.begin());
  size_t last = static_cast<size_t>(std::upper_bound(line.arc.begin(), line.arc.end(), hi) - line.arc.begin());
  first = first > 0 ? first - 1 : 0;
  last = std::min(last, n - 1);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = first; i < last; ++i) {
    const Eigen::Vector3d d = line.point[i + 1] - line.point[i];
    const double dd = d.squaredNorm();
    const double u = dd > 0 ? std::clamp((q - line.point[i]).dot(d) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, (line.point[i] + u * d - q).squaredNorm());
  }
  return std::sqrt(best);
}

constexpr int kRaySteps = 6;
constexpr double kRayEnd = 1.5;
struct SkinRay {
  std::array<double, kRaySteps + 1> distance{};  // skin distance at fraction j * kRayEnd / kRaySteps
  double at(double fraction) const {
    const double x = std::clamp(fraction, 0.0, kRayEnd) / kRayEnd * kRaySteps;
    const int j = std::min(static_cast<int>(x), kRaySteps - 1);
    return distance[static_cast<size_t>(j)] + (x - j) * (distance[static_cast<size_t>(j) + 1] - distance[static_cast<size_t>(j)]);
  }
  // The fraction where the distance is `target` (clamped to the ray; the distance grows along it).
  double fractionAt(double target) const {
    for (int j = 0; j < kRaySteps; ++j) {
      const double lo = distance[static_cast<size_t>(j)], hi = distance[static_cast<size_t>(j) + 1];
      if (target <= hi && hi > lo) return (j + std::max(0.0, target - lo) / (hi - lo)) * kRayEnd / kRaySteps;
    }
    return kRayEnd;
  }
};

// How much of the correction by the distance from the line a vertex gets (see above).
double lineCorrectionWeight(const LiftInputs& in, long i, double pn) {
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(in.rm.site[static_cast<size_t>(i)].line)];
  const double s = std::clamp(3.0 - in.rm.distance_model(i) / line.a0, 0.0, 1.0);
  return pn * s * s * (3.0 - 2.0 * s);
}

// The line's 3-D direction at a segment foot, from the UV -> 3-D map of the base triangle under
// it; none at an end or corner of the line (or on a degenerate triangle).
std::optional<Eigen::Vector3d> lineDirectionAt(const LiftInputs& in, const region::NearestSite& site) {
  if (site.isEndpoint()) return std::nullopt;
  const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(site.line)];
  const size_t s = static_cast<size_t>(site.segment);
  if (const auto jacobian = mesh::uvJacobian(in.base, locateInChart(in, site.foot).triangle)) {
    const Eigen::Vector3d t3 = *jacobian * (line.points[s + 1] - line.points[s]);
    if (t3.squaredNorm() > 0) return t3.normalized();
  }
  return std::nullopt;
}

SkinRay liftRay(const LiftInputs& in, const region::NearestSite& site, const Eigen::Vector2d& uv, double pn,
                const LineOnSkin* line_on_skin, double correction) {
  SkinRay ray;
  const Eigen::Vector2d offset = uv - site.foot;
  if (offset.squaredNorm() == 0) return ray;
  // 1. The ray's samples on the surface, and the line's direction at the foot.
  std::array<Eigen::Vector3d, kRaySteps + 1> point;
  for (int j = 0; j <= kRaySteps; ++j)
    point[static_cast<size_t>(j)] = liftedPoint(in, site.foot + static_cast<double>(j) / kRaySteps * kRayEnd * offset, pn);
  const std::optional<Eigen::Vector3d> along = lineDirectionAt(in, site);
  const Eigen::Vector3d* along_ptr = along ? &*along : nullptr;
  // 2. Each step's length across the line, summed.
  for (size_t j = 1; j <= kRaySteps; ++j)
    ray.distance[j] = ray.distance[j - 1] + acrossLineLength(point[j] - point[j - 1], along_ptr);
  // 3. The correction by the distance from the line itself (see above), the line searched within
  //    two ray lengths of the foot's arc.
  if (!line_on_skin || !(correction > 0)) return ray;
  const double foot = footArcUv(in, site), window = 2.0 * kRayEnd * offset.norm();
  for (size_t j = 1; j <= kRaySteps; ++j) {
    const double chord_across = acrossLineLength(point[j] - point[0], along_ptr);
    if (!(chord_across > 0)) continue;
    const double from_line = distanceToLine(*line_on_skin, point[j], foot - window, foot + window);
    ray.distance[j] *= 1.0 + correction * (from_line / chord_across - 1.0);
  }
  return ray;
}

}  // namespace

SkinPlacement placeOnSkin(const LiftInputs& in, const std::vector<int>& kept, const std::vector<char>& keep_triangle) {
  const region::RegionMesh& rm = in.rm;
  const size_t n = kept.size();
  SkinPlacement out;
  out.uv.resize(n), out.distance.resize(n);
  std::vector<Eigen::Vector2d> original(n);
  for (size_t k = 0; k < n; ++k) original[k] = out.uv[k] = rm.uv.row(kept[k]).transpose();
  if (in.options.profile_distance == ProfileDistance::Uv) {
    for (size_t k = 0; k < n; ++k) out.distance[k] = rm.distance_model(kept[k]);
    return out;
  }
  const auto site = [&](size_t k) -> const region::NearestSite& { return rm.site[static_cast<size_t>(kept[k])]; };
  // 1. Where each vertex would go: the point of its ray whose skin distance is the target.
  std::vector<SkinRay> rays(n);
  std::vector<double> fraction(n, 1.0);
  std::vector<std::optional<LineOnSkin>> lines_on_skin(in.lines.lines.size());
  for (size_t k = 0; k < n; ++k) {
    const double pn = pnWeightOf(in, kept[k]), correction = lineCorrectionWeight(in, kept[k], pn);
    const int l = site(k).line;
    if (correction > 0 && !lines_on_skin[static_cast<size_t>(l)]) lines_on_skin[static_cast<size_t>(l)] = liftLine(in, l);
    rays[k] =
        liftRay(in, site(k), original[k], pn, correction > 0 ? &*lines_on_skin[static_cast<size_t>(l)] : nullptr, correction);
    const double skin = rays[k].at(1.0);
    if (!(skin > 0)) continue;
    fraction[k] = rays[k].fractionAt(targetDistance(in, kept[k], skin));
  }
  // 2. Halve the moves of squashed triangles' corners, up to four times, then undo them until
  //    none is left (each round undoes at least one move, and no move at all squashes nothing).
  const auto place = [&](size_t k) {
    out.uv[k] = fraction[k] == 1.0 ? original[k] : site(k).foot + fraction[k] * (original[k] - site(k).foot);
  };
  for (size_t k = 0; k < n; ++k) place(k);
  std::vector<int> slot(static_cast<size_t>(rm.uv.rows()), -1);
  for (size_t k = 0; k < n; ++k) slot[static_cast<size_t>(kept[k])] = static_cast<int>(k);
  for (int round = 0;; ++round) {
    const std::vector<int> bad = squashedTriangles(in, keep_triangle, slot, out.uv);
    if (bad.empty()) break;
    for (int f : bad)
      for (int c = 0; c < 3; ++c) {
        const size_t k = static_cast<size_t>(slot[static_cast<size_t>(rm.triangles(f, c))]);
        fraction[k] = round < 4 ? 0.5 * (fraction[k] + 1.0) : 1.0;
        place(k);
      }
  }
  // 3. The skin distance where each vertex now sits.
  for (size_t k = 0; k < n; ++k) out.distance[k] = rays[k].at(fraction[k]);
  return out;
}

}  // namespace furrow::merge::detail
