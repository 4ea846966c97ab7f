// The wrinkle displacement: the glTF reproduction property, the post-skin mode, the LBS loss.
#include "furrow/animation/dual_quaternion_skinning.h"
#include "furrow/animation/errors.h"
#include "furrow/animation/frame_evaluator.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/animation/pose_animation.h"
#include "furrow/animation/wrinkle_displacement.h"
#include "furrow/animation/wrinkle_morph_targets.h"
#include "furrow/profile/shape_function.h"
#include "test_support.h"
#include "wrinkled_finger.h"

#include <cmath>

using namespace furrow;
using namespace furrow::animation;
using test::kPi;

namespace {

Pose bentPose(const mesh::Skeleton& s, double angle1 = 1.2, double angle2 = 0.7) {
  Pose pose = restPose(s);
  rotateJoint(pose, s, 1, Eigen::Vector3d(1, 0, 0.2), angle1);
  rotateJoint(pose, s, 2, Eigen::Vector3d(1, 0.1, 0), angle2);
  return pose;
}

}  // namespace

TEST(WrinkleDisplacement, BindingIsPhiTimesTaperAlongTheRestNormal) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  int on_line = 0;
  for (int v = 0; v < w.finger.mesh.vertexCount(); ++v) {
    const int l = w.attributes.line[v];
    if (l < 0) {
      EXPECT_EQ(b.unit_displacement.row(v).norm(), 0.0);
      continue;
    }
    const auto& shape = w.lines[static_cast<size_t>(l)];
    const double expected =
        profile::shapeValue(w.attributes.rest_distance[v], {shape.half_width, 1.0, shape.half_width * shape.reach_ratio}) *
        w.attributes.taper[v];
    EXPECT_NEAR(b.weight[v], expected, 1e-14) << v;
    EXPECT_LT((b.unit_displacement.row(v) - b.weight[v] * w.finger.mesh.normals.row(v)).norm(), 1e-15);
    if (w.attributes.rest_distance[v] < 1e-12 && w.attributes.taper[v] == 1.0) {
      ++on_line;
      EXPECT_NEAR(b.weight[v], -1.0, 1e-12);  // phi(0) = -1: exactly h deep on the line
    }
  }
  EXPECT_GE(on_line, 16);
}

// The glTF reproduction property: rest space before skinning == LBS of (rest + sum h_l target_l).
TEST(WrinkleDisplacement, RestSpaceModeIsSkinningOfTheMorphedRestExactly) {
  const auto w = test::makeWrinkledFinger();
  WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  computeWrinkleNormalDeltas(b, w.finger.mesh.positions, w.finger.mesh.triangles);
  const Pose pose = bentPose(w.finger.skeleton);
  Eigen::VectorXd depths(2);
  depths << 0.0012, 0.0007;
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b);
  mesh::Positions p;
  mesh::Normals n;
  evaluator.evaluate(pose, depths, p, n);

  // What a glTF viewer does with the exported targets and weights h(t).
  const std::vector<mesh::MorphTarget> targets = wrinkleMorphTargets(b, wrinkleChannels(b, {depths}, {"crease_a", "crease_b"}));
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[1].name, "crease_b");
  mesh::Positions morphed = w.finger.mesh.positions;
  mesh::Normals morphed_normals = w.finger.mesh.normals;
  for (size_t l = 0; l < targets.size(); ++l) {
    morphed += depths[static_cast<Eigen::Index>(l)] * targets[l].positions;
    morphed_normals += depths[static_cast<Eigen::Index>(l)] * targets[l].normals;
  }
  for (int v : b.vertices) morphed_normals.row(v).normalize();
  mesh::Positions expected;
  mesh::Normals expected_normals;
  linearBlendSkinning(morphed, morphed_normals, w.finger.mesh.joints, w.finger.mesh.weights,
                      skinningMatrices(w.finger.skeleton, pose), expected, expected_normals);
  EXPECT_EQ(p, expected);  // bit for bit
  EXPECT_LT((n - expected_normals).cwiseAbs().maxCoeff(), 1e-15);
  // The displacement is real: wrinkle vertices moved by about h.
  mesh::Positions bare;
  mesh::Normals bare_n;
  evaluator.evaluate(pose, Eigen::VectorXd::Zero(2), bare, bare_n);
  EXPECT_GT((p - bare).rowwise().norm().maxCoeff(), 0.5 * depths[0]);
  // And the same as the in-place kernel followed by skinning.
  mesh::Positions in_place = w.finger.mesh.positions;
  displaceRestSpace(b, depths, in_place);
  EXPECT_EQ(in_place, morphed);
}

TEST(WrinkleDisplacement, AtRestACreaseVertexSitsExactlyHBelowAlongItsNormal) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b);
  Eigen::VectorXd depths(2);
  depths << 0.001, 0.0004;
  mesh::Positions p;
  mesh::Normals n;
  evaluator.evaluate(restPose(w.finger.skeleton), depths, p, n);
  for (int v : b.vertices) {
    const Eigen::RowVector3d expected =
        w.finger.mesh.positions.row(v) + depths[w.attributes.line[v]] * b.weight[v] * w.finger.mesh.normals.row(v);
    EXPECT_LT((p.row(v) - expected).norm(), 1e-15) << v;
  }
}

TEST(WrinkleDisplacement, SkinnedNormalModeIsExactlyHPhiAlongTheSkinnedNormal) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  const Pose pose = bentPose(w.finger.skeleton, kPi / 2, 1.0);
  Eigen::VectorXd depths(2);
  depths << 0.0012, 0.0007;
  FrameEvaluatorOptions options;
  options.wrinkle_mode = WrinkleMode::SkinnedNormal;
  FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b, options);
  mesh::Positions p, bare;
  mesh::Normals n, bare_n;
  evaluator.evaluate(pose, depths, p, n);
  linearBlendSkinning(w.finger.mesh.positions, w.finger.mesh.normals, w.finger.mesh.joints, w.finger.mesh.weights,
                      skinningMatrices(w.finger.skeleton, pose), bare, bare_n);
  for (int v : b.vertices) {
    const double h = depths[w.attributes.line[v]];
    const Eigen::RowVector3d offset = p.row(v) - bare.row(v);
    EXPECT_LT((offset - h * b.weight[v] * bare_n.row(v)).norm(), 1e-15) << v;
    EXPECT_NEAR(offset.norm(), h * std::abs(b.weight[v]), 1e-15) << v;
  }
  // The kernel form gives the same.
  mesh::Positions kernel = bare;
  displaceAlongSkinnedNormals(b, depths, bare_n, kernel);
  EXPECT_EQ(kernel, p);
}

// Issue 6: LBS shortens a blended rest-space offset (up to ~30% at a 90 degree bend with 50/50
// weights). Measured on the finger's crease ring at joint 1, which has exactly 50/50 weights.
TEST(WrinkleDisplacement, LbsShortensTheRestSpaceCreaseAtABentJoint) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  Pose pose = restPose(w.finger.skeleton);
  rotateJoint(pose, w.finger.skeleton, 1, Eigen::Vector3d::UnitX(), kPi / 2);
  Eigen::VectorXd depths(2);
  depths << 0.001, 0.0;
  auto ratios = [&](SkinningMethod method, WrinkleMode mode) {
    FrameEvaluatorOptions options;
    options.skinning = method;
    options.wrinkle_mode = mode;
    FrameEvaluator evaluator(w.finger.mesh, w.finger.skeleton, b, options);
    mesh::Positions p, bare;
    mesh::Normals n;
    evaluator.evaluate(pose, depths, p, n);
    evaluator.evaluate(pose, Eigen::VectorXd::Zero(2), bare, n);
    double lo = 1e9, hi = 0;
    for (int v : b.vertices) {
      if (w.attributes.line[v] != 0 || w.attributes.rest_distance[v] > 1e-12 || w.attributes.taper[v] != 1.0) continue;
      EXPECT_NEAR(w.finger.mesh.weights.row(v).maxCoeff(), 0.5, 1e-9);
      const double r = (p.row(v) - bare.row(v)).norm() / depths[0];
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    return std::pair{lo, hi};
  };
  const auto [lbs_lo, lbs_hi] = ratios(SkinningMethod::LinearBlend, WrinkleMode::RestSpace);
  const auto [dqs_lo, dqs_hi] = ratios(SkinningMethod::DualQuaternion, WrinkleMode::RestSpace);
  const auto [post_lo, post_hi] = ratios(SkinningMethod::LinearBlend, WrinkleMode::SkinnedNormal);
  EXPECT_NEAR(lbs_lo, std::cos(kPi / 4), 1e-6);  // normal in the bend plane: 29.3% shallower
  EXPECT_NEAR(lbs_hi, 1.0, 1e-6);                // normal along the bend axis: unchanged
  EXPECT_NEAR(dqs_lo, 1.0, 1e-9);
  EXPECT_NEAR(dqs_hi, 1.0, 1e-9);
  EXPECT_NEAR(post_lo, 1.0, 1e-12);
  EXPECT_NEAR(post_hi, 1.0, 1e-12);
  std::cout << "[ measured ] crease depth kept at a 90 degree bend, 50/50 ring: LBS rest-space " << lbs_lo << ".." << lbs_hi
            << ", DQS rest-space " << dqs_lo << ".." << dqs_hi << ", LBS skinned-normal " << post_lo << "\n";
}

TEST(WrinkleDisplacement, NormalDeltasMatchTheHeightFieldGradientOnAPlane) {
  const int cells = 60;
  const double size = 1.2, a0 = 0.2;
  const int side = cells + 1;
  mesh::Positions p(side * side, 3);
  mesh::Triangles t(2 * cells * cells, 3);
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) p.row(r * side + c) << size * (c / double(cells) - 0.5), size * (r / double(cells) - 0.5), 0;
  int f = 0;
  for (int r = 0; r < cells; ++r)
    for (int c = 0; c < cells; ++c) {
      const int v = r * side + c;
      t.row(f++) << v, v + 1, v + side + 1;
      t.row(f++) << v, v + side + 1, v + side;
    }
  WrinkleVertexAttributes a;
  const int n = side * side;
  a.line = Eigen::VectorXi::Zero(n);
  a.rest_distance = p.col(1).cwiseAbs();
  a.rest_normal = mesh::Normals::Zero(n, 3);
  a.rest_normal.col(2).setOnes();
  a.taper = Eigen::VectorXd::Ones(n);
  WrinkleBinding b = bindWrinkles(a, {{a0, 20.0 / 3.0}});
  computeWrinkleNormalDeltas(b, p, t);
  int checked = 0;
  for (int v = 0; v < n; ++v) {
    const double y = p(v, 1), x = p(v, 0);
    if (std::abs(x) > 0.5) continue;  // away from the grid's border
    if (std::abs(y) < 1e-12) {
      EXPECT_LT(b.normal_delta.row(v).norm(), 1e-12) << "on the line the two sides cancel";
    } else if (std::abs(y) > 0.08 && std::abs(y) < 0.36) {  // t in (0.4, 1.8): smooth part of section 1
      // On this grid the area-weighted mean of the linear pieces' gradients is the central
      // difference of w across the vertex; it is within O(spacing^2) of the analytic slope.
      const double sign = y > 0 ? 1 : -1, t0 = std::abs(y) / a0, dt = size / cells / a0;
      const double central = -(profile::normalizedShape(t0 + dt) - profile::normalizedShape(t0 - dt)) / (2 * dt * a0) * sign;
      const double analytic = -profile::normalizedShapeSlope(t0) / a0 * sign;
      EXPECT_NEAR(b.normal_delta(v, 1), central, 1e-12) << y;
      EXPECT_NEAR(b.normal_delta(v, 1), analytic, 0.01) << y;
      EXPECT_NEAR(b.normal_delta(v, 0), 0.0, 1e-12);
      EXPECT_EQ(b.normal_delta(v, 2), 0.0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(WrinkleDisplacement, TaperFadesSmoothlyToZeroAtFreeEnds) {
  EXPECT_EQ(wrinkleTaper(0.0, 0.01), 0.0);
  EXPECT_EQ(wrinkleTaper(0.005, 0.01), 0.5);
  EXPECT_EQ(wrinkleTaper(0.01, 0.01), 1.0);
  EXPECT_EQ(wrinkleTaper(0.5, 0.01, 0.25), 0.25);
  EXPECT_EQ(wrinkleTaper(INFINITY, 0.01), 1.0);
  EXPECT_LT(wrinkleTaper(1e-4, 0.01), 1e-3);  // zero slope at the end
  EXPECT_THROW_WITH(wrinkleTaper(-1, 0.01), InvalidPoseInput, "distance", "-1");
  EXPECT_THROW_WITH(wrinkleTaper(NAN, 0.01), InvalidPoseInput, "distance");
  EXPECT_THROW_WITH(wrinkleTaper(1, 0), InvalidPoseInput, "taper length");
  EXPECT_THROW_WITH(wrinkleTaper(1, 1, 1.5), InvalidPoseInput, "clip fade", "1.5");
}

TEST(WrinkleDisplacement, BadAttributesNameTheVertexOrLine) {
  const auto w = test::makeWrinkledFinger();
  const int v =
      w.attributes.line.size() > 0
          ? static_cast<int>(std::find(w.attributes.line.begin(), w.attributes.line.end(), 0) - w.attributes.line.begin())
          : 0;
  auto attr = w.attributes;
  attr.line[v] = 2;
  EXPECT_THROW_WITH(bindWrinkles(attr, w.lines), InvalidPoseInput, "vertex " + std::to_string(v), "line id");
  attr = w.attributes;
  attr.rest_distance[v] = -0.1;
  EXPECT_THROW_WITH(bindWrinkles(attr, w.lines), InvalidPoseInput, "vertex " + std::to_string(v), "x0");
  attr = w.attributes;
  attr.rest_distance[v] = NAN;
  EXPECT_THROW_WITH(bindWrinkles(attr, w.lines), InvalidPoseInput, "vertex " + std::to_string(v), "x0");
  attr = w.attributes;
  attr.taper[v] = 1.5;
  EXPECT_THROW_WITH(bindWrinkles(attr, w.lines), InvalidPoseInput, "vertex " + std::to_string(v), "taper");
  attr = w.attributes;
  attr.rest_normal.row(v) *= 2;
  EXPECT_THROW_WITH(bindWrinkles(attr, w.lines), InvalidPoseInput, "vertex " + std::to_string(v), "normal");
  attr = w.attributes;
  attr.taper.resize(3);
  EXPECT_THROW_WITH(bindWrinkles(attr, w.lines), InvalidPoseInput, "sizes");
  auto lines = w.lines;
  lines[1].half_width = 0;
  EXPECT_THROW_WITH(bindWrinkles(w.attributes, lines), InvalidPoseInput, "line 1", "half-width");
  lines = w.lines;
  lines[0].reach_ratio = 2;
  EXPECT_THROW_WITH(bindWrinkles(w.attributes, lines), InvalidPoseInput, "line 0", "reach");
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  Eigen::VectorXd depths(2);
  depths << 0.001, -0.001;
  mesh::Positions p = w.finger.mesh.positions;
  EXPECT_THROW_WITH(displaceRestSpace(b, depths, p), InvalidPoseInput, "line 1", "depth");
  depths[1] = NAN;
  EXPECT_THROW_WITH(displaceRestSpace(b, depths, p), InvalidPoseInput, "line 1");
  EXPECT_THROW_WITH(displaceRestSpace(b, Eigen::VectorXd::Zero(3), p), InvalidPoseInput, "3 values for 2 lines");
  EXPECT_THROW_WITH(wrinkleChannels(b, {}, {"only one"}), InvalidPoseInput, "1 names for 2 lines");
}

TEST(WrinkleMorphTargets, OneTargetPerLineAndWeightsAreTheDepths) {
  const auto w = test::makeWrinkledFinger();
  const WrinkleBinding b = bindWrinkles(w.attributes, w.lines);
  const auto channels = wrinkleChannels(b, {});
  const auto targets = wrinkleMorphTargets(b, channels);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].name, "wrinkle_0");
  EXPECT_EQ(targets[0].normals.rows(), 0);  // no normal deltas computed
  for (int v = 0; v < w.finger.mesh.vertexCount(); ++v)
    for (int l = 0; l < 2; ++l) {
      const Eigen::RowVector3d expected =
          w.attributes.line[v] == l ? Eigen::RowVector3d(b.unit_displacement.row(v)) : Eigen::RowVector3d::Zero();
      EXPECT_EQ(targets[static_cast<size_t>(l)].positions.row(v), expected);
    }
  Eigen::VectorXd d0(2), d1(2);
  d0 << 0.001, 0.0;
  d1 << 0.002, 0.0005;
  const mesh::MorphWeightTrack track = wrinkleWeightTrack(b, channels, {0.0, 0.5}, {d0, d1});
  EXPECT_EQ(sampleMorphWeights(track, 0.0), d0);
  EXPECT_EQ(sampleMorphWeights(track, 0.5), d1);
  EXPECT_LT((sampleMorphWeights(track, 0.25) - 0.5 * (d0 + d1)).norm(), 1e-18);
  EXPECT_EQ(sampleMorphWeights(track, 9.0), d1);  // clamped
  EXPECT_THROW_WITH(wrinkleWeightTrack(b, channels, {0.0, 0.0}, {d0, d1}), InvalidPoseInput, "increasing");
}
