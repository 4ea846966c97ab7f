#include "furrow/merge/surface_lift.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace furrow::merge {

using Eigen::Vector3d;

Vector3d pnTrianglePoint(const std::array<Vector3d, 3>& p, const std::array<Vector3d, 3>& n, const Vector3d& b) {
  // Edge control point next to corner i towards corner j: (2 p_i + p_j - w_ij n_i) / 3, with
  // w_ij = (p_j - p_i) . n_i, i.e. the edge third point projected into corner i's tangent plane.
  const auto edge = [&](int i, int j) { return ((2.0 * p[i] + p[j]) - (p[j] - p[i]).dot(n[i]) * n[i]) / 3.0; };
  const Vector3d b210 = edge(0, 1), b120 = edge(1, 0), b021 = edge(1, 2), b012 = edge(2, 1), b102 = edge(2, 0), b201 = edge(0, 2);
  const Vector3d e = (b210 + b120 + b021 + b012 + b102 + b201) / 6.0;
  const Vector3d v = (p[0] + p[1] + p[2]) / 3.0;
  const Vector3d b111 = e + (e - v) / 2.0;
  const double s = b(0), t = b(1), r = b(2);
  return p[0] * (s * s * s) + p[1] * (t * t * t) + p[2] * (r * r * r) + b210 * (3 * s * s * t) + b120 * (3 * s * t * t) +
         b201 * (3 * s * s * r) + b021 * (3 * t * t * r) + b102 * (3 * s * r * r) + b012 * (3 * t * r * r) +
         b111 * (6 * s * t * r);
}

double pnLiftWeight(double distance_to_boundary, double reach, const LiftFade& fade) {
  if (std::isnan(distance_to_boundary)) throw std::invalid_argument("pnLiftWeight: the distance to the region boundary is NaN");
  if (!(reach > 0) || !std::isfinite(reach))
    throw std::invalid_argument("pnLiftWeight: reach must be finite and > 0 (got " + std::to_string(reach) + ")");
  if (!(fade.flat_fraction >= 0) || !std::isfinite(fade.flat_fraction))
    throw std::invalid_argument("LiftFade::flat_fraction must be finite and >= 0 (got " + std::to_string(fade.flat_fraction) +
                                ")");
  if (!(fade.ramp_fraction > 0) || !std::isfinite(fade.ramp_fraction))
    throw std::invalid_argument("LiftFade::ramp_fraction must be finite and > 0 (got " + std::to_string(fade.ramp_fraction) +
                                ")");
  const double s = (distance_to_boundary - fade.flat_fraction * reach) / (fade.ramp_fraction * reach);
  if (!(s > 0)) return 0.0;
  if (s >= 1) return 1.0;
  return s * s * (3.0 - 2.0 * s);
}

Vector3d fadedPnPoint(const std::array<Vector3d, 3>& p, const std::array<Vector3d, 3>& n, const Vector3d& b, double weight) {
  if (!(weight >= 0 && weight <= 1))
    throw std::invalid_argument("fadedPnPoint: weight must lie in [0, 1] (got " + std::to_string(weight) + ")");
  const Vector3d flat = b(0) * p[0] + b(1) * p[1] + b(2) * p[2];
  if (weight == 0) return flat;
  const Vector3d pn = pnTrianglePoint(p, n, b);
  if (weight == 1) return pn;
  return flat + weight * (pn - flat);
}

Vector3d blendNormal(const std::array<Vector3d, 3>& p, const std::array<Vector3d, 3>& n, const Vector3d& b) {
  const Vector3d sum = b(0) * n[0] + b(1) * n[1] + b(2) * n[2];
  const double len = sum.norm();
  if (len > 1e-12 && std::isfinite(len)) return sum / len;
  const Vector3d face = (p[1] - p[0]).cross(p[2] - p[0]);
  const double flen = face.norm();
  return flen > 0 ? Vector3d(face / flen) : Vector3d(0, 0, 1);
}

SkinInfluences blendSkin(const mesh::TriangleMesh& mesh, int triangle, const Vector3d& b) {
  if (!mesh.hasSkin()) throw std::invalid_argument("blendSkin: the mesh has no skin");
  if (triangle < 0 || triangle >= mesh.triangleCount())
    throw std::invalid_argument("blendSkin: triangle " + std::to_string(triangle) + " out of range");
  Vector3d c = b.cwiseMax(0.0);
  const double csum = c.sum();
  if (!(csum > 0) || !std::isfinite(csum))
    throw std::invalid_argument("blendSkin: barycentric coordinates have no positive weight");
  c /= csum;
  // 12 (joint, weight) candidates, merged per joint. Sorting by joint first makes the sums
  // independent of corner order up to rounding, and the result deterministic.
  std::vector<std::pair<int, double>> cand;
  cand.reserve(12);
  for (int k = 0; k < 3; ++k) {
    const int v = mesh.triangles(triangle, k);
    for (int i = 0; i < 4; ++i) {
      const double w = c(k) * mesh.weights(v, i);
      if (w > 0) cand.emplace_back(mesh.joints(v, i), w);
    }
  }
  std::sort(cand.begin(), cand.end());
  std::vector<std::pair<int, double>> merged;
  for (const auto& [j, w] : cand) {
    if (!merged.empty() && merged.back().first == j) merged.back().second += w;
    else merged.emplace_back(j, w);
  }
  std::stable_sort(merged.begin(), merged.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  if (merged.size() > 4) merged.resize(4);
  double total = 0;
  for (const auto& m : merged) total += m.second;
  if (!(total > 0) || !std::isfinite(total))
    throw std::invalid_argument("blendSkin: triangle " + std::to_string(triangle) + " has no positive skin weight");
  SkinInfluences out;
  for (size_t i = 0; i < merged.size(); ++i) {
    out.joints[i] = merged[i].first;
    out.weights[i] = merged[i].second / total;
  }
  return out;
}

}  // namespace furrow::merge
