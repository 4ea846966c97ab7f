#include "furrow/animation/fold_guard.h"

#include "furrow/animation/errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace furrow::animation {

namespace {

using V3 = Eigen::Vector3d;

// The largest lambda in [0, 1] with a + b x + c x^2 >= 0 on [0, lambda], given a > 0.
double firstRootOrOne(double a, double b, double c) {
  // On [0, 1], b x >= min(b, 0) and c x^2 >= min(c, 0): when even their sum leaves a above 0, g
  // cannot reach 0. Nearly every triangle ends here, on one branch that is almost never taken
  // the other way (the exact tests below mispredict on the signs of b and c).
  if (a + std::min(b, 0.0) + std::min(c, 0.0) >= 0) return 1.0;
  if (a + b + c >= 0 && (c <= 0 || b >= 0 || -b / (2 * c) >= 1)) return 1.0;  // no dip below 0 on [0, 1]
  double root = 1.0;
  if (std::abs(c) < 1e-300) {
    if (b < 0) root = -a / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      // Numerically stable pair of roots.
      const double q = -0.5 * (b + (b >= 0 ? s : -s));
      double r1 = q / c, r2 = q != 0 ? a / q : r1;
      if (r1 > r2) std::swap(r1, r2);
      if (r1 > 0) root = r1;
      else if (r2 > 0) root = r2;
    }
  }
  return std::clamp(root, 0.0, 1.0);
}

}  // namespace

FoldGuard::FoldGuard(const WrinkleBinding& b, const mesh::Positions& rest, const mesh::Triangles& t,
                     const FoldGuardOptions& options)
    : options_(options) {
  const Eigen::Index n = b.line.size();
  if (rest.rows() != n)
    throw InvalidPoseInput("FoldGuard: " + std::to_string(rest.rows()) + " rest positions for a binding of " + std::to_string(n) +
                           " vertices");
  if (!(options.release_area_ratio >= 0 && options.release_area_ratio <= 1))
    throw InvalidPoseInput("FoldGuard: release_area_ratio " + std::to_string(options.release_area_ratio) + " outside [0, 1]");
  if (options.passes < 0 || options.uniform_after < 0)
    throw InvalidPoseInput("FoldGuard: passes " + std::to_string(options.passes) + " and uniform_after " +
                           std::to_string(options.uniform_after) + " must not be negative");
  std::vector<int> slot(static_cast<size_t>(n), -1);
  std::vector<int> kept;
  for (int f = 0; f < static_cast<int>(t.rows()); ++f) {
    bool touches = false;
    for (int c = 0; c < 3; ++c) touches |= t(f, c) >= 0 && t(f, c) < n && b.line[t(f, c)] >= 0;
    if (!touches) continue;
    kept.push_back(f);
    for (int c = 0; c < 3; ++c) slot[static_cast<size_t>(t(f, c))] = 0;
  }
  for (int v = 0; v < static_cast<int>(n); ++v)
    if (slot[static_cast<size_t>(v)] == 0) {
      slot[static_cast<size_t>(v)] = static_cast<int>(vertices_.size());
      vertices_.push_back(v);
    }
  for (int v : vertices_)
    vertex_depth_.push_back(b.line[v] < 0 ? VertexDepth{}
                                          : VertexDepth{b.depth_first[v], b.depth_second[v], b.depth_fraction[v]});
  for (int f : kept) {
    const std::array<int, 3> slots{slot[static_cast<size_t>(t(f, 0))], slot[static_cast<size_t>(t(f, 1))],
                                   slot[static_cast<size_t>(t(f, 2))]};
    for (int k : slots) {
      const VertexDepth& d = vertex_depth_[static_cast<size_t>(k)];
      for (int e : {d.first, d.second}) {
        if (e < 0) continue;
        if (entry_triangles_.size() <= static_cast<size_t>(e)) entry_triangles_.resize(static_cast<size_t>(e) + 1);
        auto& list = entry_triangles_[static_cast<size_t>(e)];
        if (list.empty() || list.back() != static_cast<int>(triangles_.size()))
          list.push_back(static_cast<int>(triangles_.size()));
      }
    }
    triangles_.push_back(slots);
    const V3 r0 = rest.row(t(f, 0)).transpose();
    rest_area_.push_back((rest.row(t(f, 1)).transpose() - r0).cross(rest.row(t(f, 2)).transpose() - r0).norm());
  }
}

double FoldGuard::limitOf(int triangle, const double* frame, bool first_pass) const {
  const std::array<int, 3>& tri = triangles_[static_cast<size_t>(triangle)];
  const double* c0 = frame + kFrameStride * tri[0];
  const double* c1 = frame + kFrameStride * tri[1];
  const double* c2 = frame + kFrameStride * tri[2];
  const V3 p0 = Eigen::Map<const V3>(c0), d0 = Eigen::Map<const V3>(c0 + 3);
  const V3 e1 = Eigen::Map<const V3>(c1) - p0, e2 = Eigen::Map<const V3>(c2) - p0;
  const V3 f1 = Eigen::Map<const V3>(c1 + 3) - d0, f2 = Eigen::Map<const V3>(c2 + 3) - d0;
  const V3 n = e1.cross(e2);
  const double a = n.squaredNorm();
  if (!(a > 0)) return 1.0;  // degenerate
  const V3 linear = e1.cross(f2) + f1.cross(e2), quadratic = f1.cross(f2);
  const double floor = options_.min_area_ratio * a;
  const double against_face = firstRootOrOne(a - floor, linear.dot(n), quadratic.dot(n));
  // Folded by bare skinning itself (its face against its corners' skinned normals): left alone.
  const V3 normalSum = Eigen::Map<const V3>(c0 + 6) + Eigen::Map<const V3>(c1 + 6) + Eigen::Map<const V3>(c2 + 6);
  const double along = n.dot(normalSum);
  if (along < 0) return 1.0;
  // Nor turned against those normals, the reference a fold is counted against: a face that bare
  // skinning leaves leaning can turn past them while staying within 90 degrees of its bare face.
  const double against_normals =
      firstRootOrOne((1 - options_.min_area_ratio) * along, linear.dot(normalSum), quadratic.dot(normalSum));
  const double lambda = std::min(against_face, against_normals);
  if (lambda >= 1.0) return 1.0;
  // Squeezed towards that fold: its say fades out on the way there.
  const double release = options_.release_area_ratio * rest_area_[static_cast<size_t>(triangle)] * normalSum.norm();
  if (!(along < release)) return lambda;
  if (!first_pass) return 1.0;
  const double x = along / release, say = x * x * (3 - 2 * x);
  return 1.0 - (1.0 - lambda) * say;
}

void FoldGuard::scaleLinkedEntriesAlike(const std::vector<int>& turned, std::vector<double>& limit) const {
  // Limits only fall, to values already present: this settles in at most turned.size() sweeps.
  for (bool spread = true; spread;) {
    spread = false;
    for (int t : turned) {
      double smallest = 1.0;
      forEachEntry(t, [&](int e) { smallest = std::min(smallest, limit[static_cast<size_t>(e)]); });
      forEachEntry(t, [&](int e) {
        if (limit[static_cast<size_t>(e)] > smallest) limit[static_cast<size_t>(e)] = smallest, spread = true;
      });
    }
  }
}

FoldGuardResult FoldGuard::cap(const double* bare, const double* unit, const double* normals, Eigen::VectorXd& depths,
                               FoldGuardWorkspace& work) const {
  FoldGuardResult result;
  const size_t entries = static_cast<size_t>(depths.size());
  std::vector<double>& limit = work.limit;
  std::vector<char>& capped = work.capped;
  std::vector<char>& changed = work.changed;
  std::vector<int>& stamp = work.stamp;
  std::vector<int>& check = work.check;
  limit.assign(entries, 1.0), capped.assign(entries, 0), changed.assign(entries, 0);
  stamp.assign(triangles_.size(), -1);
  // Per guard vertex, interleaved so a triangle corner is one read: B_v, h_v D_v, the skinned normal.
  std::vector<double>& frame = work.frame;
  frame.resize(kFrameStride * vertices_.size());
  for (size_t k = 0; k < vertices_.size(); ++k)
    for (size_t c = 0; c < 3; ++c) {
      frame[kFrameStride * k + c] = bare[3 * k + c];
      frame[kFrameStride * k + 6 + c] = normals[3 * k + c];
    }
  for (int pass = 0;; ++pass) {
    for (size_t k = 0; k < vertices_.size(); ++k) {
      const VertexDepth& v = vertex_depth_[k];
      const double h = v.first < 0 ? 0.0 : interpolateDepth(depths[v.first], depths[v.second], v.fraction);
      for (size_t c = 0; c < 3; ++c) frame[kFrameStride * k + 3 + c] = h * unit[3 * k + c];
    }
    // Pass 0 checks every triangle; later passes only those whose depths the last pass changed.
    check.clear();
    if (pass == 0) {
      for (size_t t = 0; t < triangles_.size(); ++t) check.push_back(static_cast<int>(t));
    } else {
      for (size_t e = 0; e < entries && e < entry_triangles_.size(); ++e) {
        if (!changed[e]) continue;
        for (int t : entry_triangles_[e])
          if (stamp[static_cast<size_t>(t)] != pass) stamp[static_cast<size_t>(t)] = pass, check.push_back(t);
      }
    }
    std::fill(limit.begin(), limit.end(), 1.0);
    std::vector<int>& turned = work.turned;
    turned.clear();
    for (int t : check) {
      const double lambda = limitOf(t, frame.data(), pass == 0);
      if (lambda >= 1.0) continue;
      turned.push_back(t);
      forEachEntry(t, [&](int e) { limit[static_cast<size_t>(e)] = std::min(limit[static_cast<size_t>(e)], lambda); });
    }
    if (pass >= options_.uniform_after) scaleLinkedEntriesAlike(turned, limit);
    result.unresolved_triangles = static_cast<int>(turned.size());
    result.passes = pass;
    if (turned.empty() || pass == options_.passes) break;
    for (size_t e = 0; e < entries; ++e) {
      changed[e] = limit[e] < 1.0;
      if (!changed[e]) continue;
      depths[static_cast<Eigen::Index>(e)] *= limit[e];
      capped[e] = 1;
    }
  }
  result.capped_entries = static_cast<int>(std::count(capped.begin(), capped.end(), 1));
  return result;
}

}  // namespace furrow::animation
