#pragma once
// Per-vertex skinning arithmetic shared by the skinning kernels and the frame evaluator (so both
// do exactly the same floating-point operations). Internal header.

#include "furrow/animation/errors.h"
#include "furrow/animation/forward_kinematics.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace furrow::animation::detail {

[[noreturn]] inline void badJointIndex(int vertex, int index, size_t count) {
  throw InvalidPoseInput("skinning: vertex " + std::to_string(vertex) + " refers to joint " + std::to_string(index) +
                         ", outside the " + std::to_string(count) + " skinning matrices");
}

inline void requireJointIndices(const int* j, int vertex, size_t count) {
  for (int i = 0; i < 4; ++i)
    if (j[i] < 0 || static_cast<size_t>(j[i]) >= count) badJointIndex(vertex, j[i], count);
}

/// M = sum_i w_i K(j_i) (4 influences; zero weights included, they cost less than a branch).
inline void blendMatrices(const JointTransforms& k, const int* j, const double* w, Eigen::Matrix4d& m) {
  m.noalias() = w[0] * k[static_cast<size_t>(j[0])];
  m.noalias() += w[1] * k[static_cast<size_t>(j[1])];
  m.noalias() += w[2] * k[static_cast<size_t>(j[2])];
  m.noalias() += w[3] * k[static_cast<size_t>(j[3])];
}

inline Eigen::Vector3d transformPoint(const Eigen::Matrix4d& m, const Eigen::Vector3d& p) {
  return m.topLeftCorner<3, 3>() * p + m.topRightCorner<3, 1>();
}

/// sign(det A) * cofactor(A) n for A = m's 3x3 part: A^-T n up to a positive factor (finite when
/// A is singular), linear in n.
inline Eigen::Vector3d transformNormalUnnormalized(const Eigen::Matrix4d& m, const Eigen::Vector3d& n) {
  const Eigen::Vector3d a0 = m.block<3, 1>(0, 0), a1 = m.block<3, 1>(0, 1), a2 = m.block<3, 1>(0, 2);
  const Eigen::Vector3d c0 = a1.cross(a2);
  Eigen::Vector3d r = n.x() * c0 + n.y() * a2.cross(a0) + n.z() * a0.cross(a1);
  if (a0.dot(c0) < 0) r = -r;
  return r;
}

/// r / |r|, or `fallback` if r has no direction.
inline Eigen::Vector3d normalizedOr(const Eigen::Vector3d& r, const Eigen::Vector3d& fallback) {
  const double len = r.norm();
  return len > 0 && std::isfinite(len) ? Eigen::Vector3d(r / len) : fallback;
}

/// normalize(A^-T n) for A = m's 3x3 part; `fallback` if the result has no direction.
inline Eigen::Vector3d transformNormal(const Eigen::Matrix4d& m, const Eigen::Vector3d& n, const Eigen::Vector3d& fallback) {
  return normalizedOr(transformNormalUnnormalized(m, n), fallback);
}

/// A unit dual quaternion as 8 doubles: real (x, y, z, w), dual (x, y, z, w).
inline void toDualQuaternion(const Eigen::Matrix4d& k, int joint, double tolerance, double* dq) {
  const Eigen::Matrix3d r = k.topLeftCorner<3, 3>();
  const double deviation = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(deviation <= tolerance) || !(r.determinant() > 0) || !k.allFinite())
    throw InvalidPoseInput("dual quaternion skinning: skinning matrix of joint " + std::to_string(joint) +
                           " is not rigid (|R^T R - I| = " + std::to_string(deviation) +
                           ", det = " + std::to_string(r.determinant()) + "); DQS needs rotation + translation only");
  const Eigen::Quaterniond q = Eigen::Quaterniond(r).normalized();
  const Eigen::Vector3d t = k.topRightCorner<3, 1>();
  // dual = 0.5 * (t, 0) * q
  const Eigen::Quaterniond d = Eigen::Quaterniond(0.0, t.x(), t.y(), t.z()) * q;
  dq[0] = q.x();
  dq[1] = q.y();
  dq[2] = q.z();
  dq[3] = q.w();
  dq[4] = 0.5 * d.x();
  dq[5] = 0.5 * d.y();
  dq[6] = 0.5 * d.z();
  dq[7] = 0.5 * d.w();
}

/// The blended rigid transform of one vertex (Kavan et al.): rotation matrix and translation.
struct RigidBlend {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
};

inline RigidBlend blendDualQuaternions(const double* dqs, const int* j, const double* w) {
  int lead = 0;
  for (int i = 1; i < 4; ++i)
    if (w[i] > w[lead]) lead = i;
  const double* q0 = dqs + 8 * j[lead];
  Eigen::Vector4d real = Eigen::Vector4d::Zero(), dual = Eigen::Vector4d::Zero();
  for (int i = 0; i < 4; ++i) {
    const double* q = dqs + 8 * j[i];
    const double dot = q[0] * q0[0] + q[1] * q0[1] + q[2] * q0[2] + q[3] * q0[3];
    const double s = dot < 0 ? -w[i] : w[i];  // antipodality: same hemisphere as the lead
    real += s * Eigen::Map<const Eigen::Vector4d>(q);
    dual += s * Eigen::Map<const Eigen::Vector4d>(q + 4);
  }
  double len = real.norm();
  if (!(len > 1e-12)) {  // cancelled out: fall back to the lead influence alone
    real = Eigen::Map<const Eigen::Vector4d>(q0);
    dual = Eigen::Map<const Eigen::Vector4d>(q0 + 4);
    len = 1.0;
  }
  real /= len;
  dual /= len;
  const Eigen::Quaterniond qr(real[3], real[0], real[1], real[2]);
  // t = 2 * vec(dual * conj(real)) = 2 (w_r v_d - w_d v_r + v_r x v_d)
  const Eigen::Vector3d vr = real.head<3>(), vd = dual.head<3>();
  RigidBlend b;
  b.rotation = qr.toRotationMatrix();
  b.translation = 2.0 * (real[3] * vd - dual[3] * vr + vr.cross(vd));
  return b;
}

}  // namespace furrow::animation::detail
