#include "furrow/animation/posed_distance.h"

#include "furrow/animation/errors.h"
#include "furrow/profile/shape_function.h"

#include <Eigen/Core>

#include <cmath>
#include <string>

namespace furrow::animation {
namespace {

[[noreturn]] void fail(const std::string& what) { throw InvalidPoseInput("posed-distance binding: " + what); }

void requirePoint(const SurfacePoint& p, int vertex_count, const std::string& what) {
  double sum = 0;
  for (int c = 0; c < 3; ++c) {
    if (p.corner[c] < 0 || p.corner[c] >= vertex_count)
      fail(what + ": corner " + std::to_string(p.corner[c]) + " outside [0, " + std::to_string(vertex_count) + ")");
    if (!std::isfinite(p.weight[c])) fail(what + ": a barycentric weight is not finite");
    sum += p.weight[c];
  }
  if (!(std::abs(sum - 1.0) <= 1e-6)) fail(what + ": barycentric weights sum to " + std::to_string(sum) + ", not 1");
}

Eigen::Vector3d posed(const SurfacePoint& p, const double* x) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) r += p.weight[c] * Eigen::Map<const Eigen::Vector3d>(x + 3 * p.corner[c]);
  return r;
}

double smoothstep(double u) {
  if (u <= 0) return 0.0;
  if (u >= 1) return 1.0;
  return u * u * (3.0 - 2.0 * u);
}

// |d| across the unit tangent t (all of d where t has no direction).
double across(Eigen::Vector3d d, const Eigen::Vector3d& t) {
  if (t.squaredNorm() > 0) d -= d.dot(t) * t;
  return d.norm();
}

// Step of posedDistanceWeights: every sample's posed foot, unit tangent and its anchors' chords
// from the foot across the tangent (0 where it has none), so that skin sliding along the line
// does not read as stretch across it.
void poseSamples(const PosedDistanceBinding& b, const double* x, PosedDistanceWorkspace& w) {
  const size_t samples = b.foot.size();
  w.foot.resize(3 * samples);
  w.tangent.resize(3 * samples);
  w.anchor_chord.resize(2 * samples);
  for (size_t s = 0; s < samples; ++s) Eigen::Map<Eigen::Vector3d>(w.foot.data() + 3 * s) = posed(b.foot[s], x);
  for (size_t s = 0; s < samples; ++s) {
    const Eigen::Map<const Eigen::Vector3d> foot(w.foot.data() + 3 * s);
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(w.foot.data() + 3 * b.tangent_to[s]) -
                              Eigen::Map<const Eigen::Vector3d>(w.foot.data() + 3 * b.tangent_from[s]);
    const double len = d.norm();
    const Eigen::Vector3d t = len > 0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d::Zero();
    Eigen::Map<Eigen::Vector3d>(w.tangent.data() + 3 * s) = t;
    for (int side = 0; side < 2; ++side)
      w.anchor_chord[2 * s + side] = b.has_anchor[side][s] ? across(posed(b.anchor[side][s], x) - foot, t) : 0.0;
  }
}

// The compression S of sample s: its anchors' posed chords over their rest ones (1 without any).
double shrinkOf(const PosedDistanceBinding& b, const PosedDistanceWorkspace& w, size_t s) {
  double posed_sum = 0, rest_sum = 0;
  for (int side = 0; side < 2; ++side)
    if (b.has_anchor[side][s]) posed_sum += w.anchor_chord[2 * s + side], rest_sum += b.anchor_rest_chord[side][s];
  return rest_sum > 0 ? posed_sum / rest_sum : 1.0;
}

}  // namespace

void validatePosedDistanceBinding(const PosedDistanceBinding& b, int vertex_count) {
  const size_t samples = b.foot.size();
  if (b.tangent_from.size() != samples || b.tangent_to.size() != samples)
    fail("tangent samples need one entry per sample (" + std::to_string(samples) + ")");
  for (int side = 0; side < 2; ++side)
    if (b.anchor[side].size() != samples || b.has_anchor[side].size() != samples || b.anchor_rest_chord[side].size() != samples)
      fail("anchors need one entry per sample (" + std::to_string(samples) + ")");
  for (size_t s = 0; s < samples; ++s) {
    const std::string label = "sample " + std::to_string(s);
    requirePoint(b.foot[s], vertex_count, label + " foot");
    for (const int t : {b.tangent_from[s], b.tangent_to[s]})
      if (t < 0 || static_cast<size_t>(t) >= samples) fail(label + ": tangent sample " + std::to_string(t) + " out of range");
    for (int side = 0; side < 2; ++side) {
      if (!b.has_anchor[side][s]) continue;
      requirePoint(b.anchor[side][s], vertex_count, label + " anchor");
      if (!(std::isfinite(b.anchor_rest_chord[side][s]) && b.anchor_rest_chord[side][s] > 0))
        fail(label + ": an anchor's rest chord must be finite and > 0");
    }
  }
  const size_t n = b.vertex.size();
  for (const size_t size :
       {b.sample_first.size(), b.sample_second.size(), b.fraction.size(), b.to_point.size(), b.rest_chord.size(),
        b.rest_distance.size(), b.half_width.size(), b.reach_ratio.size(), b.taper.size(), b.rest_weight.size()})
    if (size != n) fail("per-vertex arrays need one entry per wrinkle vertex (" + std::to_string(n) + ")");
  if (!(b.fade_start > 0 && b.fade_start < 1)) fail("fade_start must be in (0, 1), not " + std::to_string(b.fade_start));
  for (size_t i = 0; i < n; ++i) {
    const std::string label = "vertex " + std::to_string(b.vertex[i]);
    if (b.vertex[i] < 0 || b.vertex[i] >= vertex_count) fail(label + " outside the mesh");
    for (const int s : {b.sample_first[i], b.sample_second[i]})
      if (s < 0 || static_cast<size_t>(s) >= samples) fail(label + ": sample " + std::to_string(s) + " out of range");
    if (!(b.fraction[i] >= 0 && b.fraction[i] <= 1)) fail(label + ": fraction must be in [0, 1]");
    if (!(std::isfinite(b.rest_chord[i]) && b.rest_chord[i] >= 0 && std::isfinite(b.rest_distance[i]) && b.rest_distance[i] >= 0))
      fail(label + ": rest chord and distance must be finite and >= 0");
    if (!(std::isfinite(b.half_width[i]) && b.half_width[i] > 0 && std::isfinite(b.reach_ratio[i]) && b.reach_ratio[i] > 2))
      fail(label + ": half-width must be > 0 and the reach ratio > 2");
    if (!(b.taper[i] >= 0 && b.taper[i] <= 1 && std::isfinite(b.rest_weight[i])))
      fail(label + ": taper must be in [0, 1] and the rest weight finite");
  }
}

namespace {

// Wrinkle vertex i's chord from its foot on the posed samples: across the interpolated tangent,
// or to the foot itself where its site is a line point.
double footChord(const PosedDistanceBinding& b, const double* x, const PosedDistanceWorkspace& work, size_t i) {
  const int s0 = b.sample_first[i], s1 = b.sample_second[i];
  const double f = b.fraction[i];
  const Eigen::Map<const Eigen::Vector3d> foot0(work.foot.data() + 3 * s0), foot1(work.foot.data() + 3 * s1);
  Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(x + 3 * b.vertex[i]) - ((1.0 - f) * foot0 + f * foot1);
  if (!b.to_point[i]) {
    const Eigen::Map<const Eigen::Vector3d> tangent0(work.tangent.data() + 3 * s0), tangent1(work.tangent.data() + 3 * s1);
    const Eigen::Vector3d t = ((1.0 - f) * tangent0 + f * tangent1).normalized();
    if (t.allFinite()) return across(d, t);
  }
  return d.norm();
}

}  // namespace

void bindRestChords(PosedDistanceBinding& b, const double* rest_positions) {
  PosedDistanceWorkspace work;
  poseSamples(b, rest_positions, work);
  for (size_t s = 0; s < b.foot.size(); ++s)
    for (int side = 0; side < 2; ++side) {
      b.anchor_rest_chord[side][s] = work.anchor_chord[2 * s + side];
      if (!(b.anchor_rest_chord[side][s] > 0)) b.has_anchor[side][s] = 0;  // along the tangent: measures nothing across
    }
  b.rest_chord.resize(b.vertex.size());
  for (size_t i = 0; i < b.vertex.size(); ++i) b.rest_chord[i] = footChord(b, rest_positions, work, i);
}

void posedDistanceWeights(const PosedDistanceBinding& b, const double* x, PosedDistanceWorkspace& work, double* weights) {
  poseSamples(b, x, work);
  const size_t n = b.vertex.size();
  for (size_t i = 0; i < n; ++i) {
    const double reach = b.reach_ratio[i] * b.half_width[i];
    const double beta = smoothstep((b.rest_distance[i] - b.fade_start * reach) / ((1.0 - b.fade_start) * reach));
    if (beta >= 1.0) {  // at and beyond the fade's end: the bind-time weight, bit for bit
      weights[i] = b.rest_weight[i];
      continue;
    }
    const double distance =
        b.rest_chord[i] > 0 ? b.rest_distance[i] * (footChord(b, x, work, i) / b.rest_chord[i]) : b.rest_distance[i];
    const double f = b.fraction[i];
    const double shrink = (1.0 - f) * shrinkOf(b, work, static_cast<size_t>(b.sample_first[i])) +
                          f * shrinkOf(b, work, static_cast<size_t>(b.sample_second[i]));
    const double posed_phi = shrink > 0 ? profile::normalizedShape(distance / (shrink * b.half_width[i]), b.reach_ratio[i]) : 0.0;
    weights[i] = (1.0 - beta) * posed_phi * b.taper[i] + beta * b.rest_weight[i];
  }
}

}  // namespace furrow::animation
