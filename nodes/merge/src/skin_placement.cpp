#include "skin_placement.h"

#include "group_part.h"

#include "furrow/merge/skin_distance.h"
#include "furrow/merge/surface_lift.h"
#include "furrow/mesh/uv_jacobian.h"

#include <algorithm>
#include <array>
#include <cmath>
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
namespace {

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

SkinRay liftRay(const LiftInputs& in, const region::NearestSite& site, const Eigen::Vector2d& uv, double pn) {
  SkinRay ray;
  const Eigen::Vector2d offset = uv - site.foot;
  if (offset.squaredNorm() == 0) return ray;
  std::optional<Eigen::Vector3d> along;  // the line's 3-D direction at the foot (none at an end or corner)
  Eigen::Vector3d previous;
  for (int j = 0; j <= kRaySteps; ++j) {
    const double fraction = static_cast<double>(j) / kRaySteps * kRayEnd;
    const mesh::UvLocation loc = locateInChart(in, site.foot + fraction * offset);
    std::array<Eigen::Vector3d, 3> p, n;
    for (int c = 0; c < 3; ++c) {
      p[static_cast<size_t>(c)] = in.base.positions.row(in.base.triangles(loc.triangle, c)).transpose();
      n[static_cast<size_t>(c)] = in.base.normals.row(in.base.triangles(loc.triangle, c)).transpose();
    }
    if (j == 0 && !site.isEndpoint()) {
      const region::WrinkleLine& line = in.lines.lines[static_cast<size_t>(site.line)];
      const size_t s = static_cast<size_t>(site.segment);
      if (const auto jacobian = mesh::uvJacobian(in.base, loc.triangle)) {
        const Eigen::Vector3d t3 = *jacobian * (line.points[s + 1] - line.points[s]);
        if (t3.squaredNorm() > 0) along = t3.normalized();
      }
    }
    const Eigen::Vector3d point = fadedPnPoint(p, n, loc.barycentric, pn);
    if (j > 0) {
      const double across = acrossLineLength(point - previous, along ? &*along : nullptr);
      ray.distance[static_cast<size_t>(j)] = ray.distance[static_cast<size_t>(j) - 1] + across;
    }
    previous = point;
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
  for (size_t k = 0; k < n; ++k) {
    rays[k] = liftRay(in, site(k), original[k], pnWeightOf(in, kept[k]));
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
