#include "furrow/animation/pose_animation.h"

#include "furrow/animation/errors.h"

#include <cmath>
#include <optional>
#include <sstream>

namespace furrow::animation {
namespace {

std::string keyLabel(size_t k, double frame) {
  std::ostringstream m;
  m << "key " << k << " (frame " << frame << ")";
  return m.str();
}

/// The neighbouring keys of `frame` among those for which has(k) holds: (k0, k1, u). k0 == k1 at
/// or beyond the ends. Returns false if no key qualifies.
template <class Has>
bool bracket(const PoseAnimation& a, double frame, Has has, size_t& k0, size_t& k1, double& u) {
  std::optional<size_t> before, after;
  for (size_t k = 0; k < a.keys.size(); ++k) {
    if (!has(a.keys[k])) continue;
    if (a.keys[k].frame <= frame) before = k;
    if (a.keys[k].frame >= frame && !after) after = k;
  }
  if (!before && !after) return false;
  if (!before) before = after;
  if (!after) after = before;
  k0 = *before;
  k1 = *after;
  const double f0 = a.keys[k0].frame, f1 = a.keys[k1].frame;
  u = k0 == k1 ? 0.0 : (frame - f0) / (f1 - f0);
  return true;
}

template <class Value>
Value interpolate(const Value& a, const Value& b, double u);
template <>
Eigen::Quaterniond interpolate(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double u) {
  return u == 0.0 ? a : u == 1.0 ? b : a.slerp(u, b).normalized();
}
template <>
Eigen::Vector3d interpolate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double u) {
  return u == 0.0 ? a : u == 1.0 ? b : Eigen::Vector3d((1.0 - u) * a + u * b);
}

}  // namespace

void validatePoseAnimation(const PoseAnimation& a, const mesh::Skeleton& skeleton, double tolerance) {
  if (!(std::isfinite(a.fps) && a.fps > 0))
    throw InvalidPoseInput("pose animation: fps must be finite and > 0 (got " + std::to_string(a.fps) + ")");
  if (a.keys.empty()) throw InvalidPoseInput("pose animation: no keys");
  for (size_t k = 0; k < a.keys.size(); ++k) {
    const double f = a.keys[k].frame;
    if (!std::isfinite(f) || (k > 0 && !(f > a.keys[k - 1].frame)))
      throw InvalidPoseInput("pose animation: " + keyLabel(k, f) + ": frames must be finite and strictly increasing");
    try {
      validatePose(a.keys[k].pose, skeleton, tolerance);
    } catch (const InvalidPoseInput& e) { throw InvalidPoseInput("pose animation: " + keyLabel(k, f) + ": " + e.what()); }
  }
}

void samplePoseAnimation(const PoseAnimation& a, double frame, Pose& pose) {
  if (!std::isfinite(frame)) throw InvalidPoseInput("pose animation: sample frame must be finite");
  if (a.keys.empty()) throw InvalidPoseInput("pose animation: no keys");
  const size_t joints = a.keys.front().pose.joints.size();
  for (size_t k = 0; k < a.keys.size(); ++k)
    if (a.keys[k].pose.joints.size() != joints)
      throw InvalidPoseInput("pose animation: " + keyLabel(k, a.keys[k].frame) + " has a different joint count");
  pose.joints.resize(joints);
  for (size_t j = 0; j < joints; ++j) {
    JointPose& out = pose.joints[j];
    size_t k0 = 0, k1 = 0;
    double u = 0;
    if (bracket(
            a, frame, [j](const PoseKey& key) { return key.pose.joints[j].rotation.has_value(); }, k0, k1, u))
      out.rotation = interpolate(*a.keys[k0].pose.joints[j].rotation, *a.keys[k1].pose.joints[j].rotation, u);
    else out.rotation.reset();
    if (bracket(
            a, frame, [j](const PoseKey& key) { return key.pose.joints[j].translation.has_value(); }, k0, k1, u))
      out.translation = interpolate(*a.keys[k0].pose.joints[j].translation, *a.keys[k1].pose.joints[j].translation, u);
    else out.translation.reset();
  }
}

Pose samplePoseAnimation(const PoseAnimation& a, double frame) {
  Pose pose;
  samplePoseAnimation(a, frame, pose);
  return pose;
}

Pose samplePoseAnimationAtTime(const PoseAnimation& a, double seconds) {
  if (!(std::isfinite(a.fps) && a.fps > 0)) throw InvalidPoseInput("pose animation: fps must be finite and > 0");
  return samplePoseAnimation(a, seconds * a.fps);
}

mesh::Animation toGltfAnimation(const PoseAnimation& a, const std::string& name) {
  if (!(std::isfinite(a.fps) && a.fps > 0)) throw InvalidPoseInput("pose animation: fps must be finite and > 0");
  mesh::Animation out;
  out.name = name;
  const size_t joints = a.keys.empty() ? 0 : a.keys.front().pose.joints.size();
  for (size_t j = 0; j < joints; ++j) {
    for (int path = 0; path < 2; ++path) {
      mesh::JointTrack track;
      track.joint = static_cast<int>(j);
      track.path = path == 0 ? mesh::JointTrack::Path::Rotation : mesh::JointTrack::Path::Translation;
      std::vector<Eigen::VectorXd> rows;
      for (const PoseKey& key : a.keys) {
        const JointPose& jp = key.pose.joints.at(j);
        if (path == 0 && jp.rotation) rows.push_back(jp.rotation->coeffs());
        if (path == 1 && jp.translation) rows.push_back(*jp.translation);
        if ((path == 0 && jp.rotation) || (path == 1 && jp.translation)) track.times.push_back(key.frame / a.fps);
      }
      if (rows.empty()) continue;
      track.values.resize(static_cast<Eigen::Index>(rows.size()), path == 0 ? 4 : 3);
      for (size_t r = 0; r < rows.size(); ++r) track.values.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
      out.joint_tracks.push_back(std::move(track));
    }
  }
  return out;
}

namespace {

template <class Value>
Value sampleTrack(const std::vector<double>& times, const std::vector<Value>& values, mesh::Interpolation mode, double t) {
  if (t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  size_t k = 0;
  while (times[k + 1] <= t) ++k;  // times[k] <= t < times[k+1]
  if (mode == mesh::Interpolation::Step) return values[k];
  return interpolate(values[k], values[k + 1], (t - times[k]) / (times[k + 1] - times[k]));
}

void requireTimes(const std::vector<double>& times, const std::string& who) {
  if (times.empty()) throw InvalidPoseInput(who + ": no samples");
  for (size_t k = 0; k < times.size(); ++k)
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
      throw InvalidPoseInput(who + ": times must be finite and strictly increasing (sample " + std::to_string(k) + ")");
}

}  // namespace

Pose sampleGltfAnimation(const mesh::Animation& animation, const mesh::Skeleton& skeleton, double seconds) {
  if (!std::isfinite(seconds)) throw InvalidPoseInput("glTF animation: sample time must be finite");
  Pose pose = restPose(skeleton);
  for (size_t c = 0; c < animation.joint_tracks.size(); ++c) {
    const mesh::JointTrack& track = animation.joint_tracks[c];
    const std::string who = "glTF animation '" + animation.name + "' track " + std::to_string(c);
    if (track.joint < 0 || track.joint >= skeleton.jointCount())
      throw InvalidPoseInput(who + ": joint index " + std::to_string(track.joint) + " outside the skeleton");
    requireTimes(track.times, who);
    const auto k = static_cast<Eigen::Index>(track.times.size());
    JointPose& jp = pose.joints[static_cast<size_t>(track.joint)];
    if (track.path == mesh::JointTrack::Path::Scale)
      throw InvalidPoseInput(who + " (joint '" + skeleton.joints[static_cast<size_t>(track.joint)].name +
                             "'): scale tracks are not supported (a Pose has no scale)");
    const Eigen::Index width = track.path == mesh::JointTrack::Path::Rotation ? 4 : 3;
    if (track.values.rows() != k || track.values.cols() != width)
      throw InvalidPoseInput(who + ": values must be " + std::to_string(k) + " x " + std::to_string(width));
    if (width == 4) {
      std::vector<Eigen::Quaterniond> q;
      for (Eigen::Index r = 0; r < k; ++r) {
        q.emplace_back(track.values(r, 3), track.values(r, 0), track.values(r, 1), track.values(r, 2));
        if (!q.back().coeffs().allFinite() || std::abs(q.back().norm() - 1.0) > 1e-3)
          throw InvalidPoseInput(who + ": sample " + std::to_string(r) + " is not a unit quaternion");
        if (std::abs(q.back().norm() - 1.0) > 1e-15) q.back().normalize();  // keep unit values exactly
      }
      jp.rotation = sampleTrack(track.times, q, track.interpolation, seconds);
    } else {
      std::vector<Eigen::Vector3d> t;
      for (Eigen::Index r = 0; r < k; ++r) t.emplace_back(track.values.row(r).transpose());
      jp.translation = sampleTrack(track.times, t, track.interpolation, seconds);
    }
  }
  return pose;
}

Eigen::VectorXd sampleMorphWeights(const mesh::MorphWeightTrack& track, double seconds) {
  requireTimes(track.times, "morph weight track");
  if (track.weights.rows() != static_cast<Eigen::Index>(track.times.size()))
    throw InvalidPoseInput("morph weight track: weights need one row per time");
  if (!std::isfinite(seconds)) throw InvalidPoseInput("morph weight track: sample time must be finite");
  std::vector<Eigen::VectorXd> rows;
  for (Eigen::Index r = 0; r < track.weights.rows(); ++r) rows.emplace_back(track.weights.row(r).transpose());
  const auto& t = track.times;
  if (seconds <= t.front()) return rows.front();
  if (seconds >= t.back()) return rows.back();
  size_t k = 0;
  while (t[k + 1] <= seconds) ++k;
  if (track.interpolation == mesh::Interpolation::Step) return rows[k];
  const double u = (seconds - t[k]) / (t[k + 1] - t[k]);
  return (1.0 - u) * rows[k] + u * rows[k + 1];
}

}  // namespace furrow::animation
