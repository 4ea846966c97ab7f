// Per-frame cost of the wrinkle rig on the sample hand: FrameEvaluator (FK + wrinkle displacement
// + LBS, fused) against bare LBS of the same mesh, and DQS against LBS. BM_HandRatios measures all
// three interleaved in the same loop (thread CPU time) and reports the ratios as counters (goal:
// frame / LBS <= 1.2). The argument is a number of Loop subdivision steps (mesh::loopSubdivide:
// 2 steps = 16x the triangles, skin weights carried through); BM_Growth runs the hand and its
// 2-step subdivision interleaved and reports how the cost grows against the vertex count.
//
// The kernels are measured on their own here, so the hand gets synthetic lines: a ring crease at
// every finger MCP / PIP / DIP joint (12 lines), the vertices within the reach A = k a0 of the
// joint's plane (a fixed width in metres, so the same fraction of any density). The whole rig
// through the graph is bench/nodes/hand_rig_bench.cpp.
#include "furrow/animation/dual_quaternion_skinning.h"
#include "furrow/animation/frame_evaluator.h"
#include "furrow/animation/linear_blend_skinning.h"
#include "furrow/animation/pose_file.h"
#include "furrow/mesh/loop_subdivision.h"
#include "furrow/mesh/read_mesh.h"

#include "../common/thread_clock.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>

using namespace furrow;
using bench::threadNanoseconds;
using namespace furrow::animation;

namespace {

struct Rig {
  mesh::TriangleMesh mesh;
  mesh::Skeleton skeleton;
  WrinkleBinding binding;
  std::vector<Pose> poses;
  std::vector<Eigen::VectorXd> depths;
  std::vector<JointTransforms> skinning;  // per pose, for bare LBS
  double wrinkle_fraction = 0;
};

const Rig& rig(int loop_steps) {
  static std::map<int, Rig> cache;
  auto it = cache.find(loop_steps);
  if (it != cache.end()) return it->second;
  Rig& r = cache[loop_steps];
  const mesh::LoadedMesh hand = mesh::readMesh(FURROW_SOURCE_DIR "/samples/assets/left.glb");
  r.mesh = loop_steps == 0 ? hand.mesh : mesh::loopSubdivide(hand.mesh, loop_steps);
  r.skeleton = *hand.skeleton;
  const JointTransforms rest = mesh::jointGlobalRestTransforms(r.skeleton);
  std::vector<int> crease_joints;
  for (const char* f : {"index", "middle", "ring", "pinky"})
    for (const char* j : {"phalanx-proximal", "phalanx-intermediate", "phalanx-distal"})
      crease_joints.push_back(requireJoint(r.skeleton, std::string(f) + "-finger-" + j));
  const double a0 = 0.0012, k = 20.0 / 3.0;
  const int n = r.mesh.vertexCount();
  WrinkleVertexAttributes a;
  a.line = Eigen::VectorXi::Constant(n, -1);
  a.rest_distance = Eigen::VectorXd::Zero(n);
  a.rest_normal = r.mesh.normals;
  a.taper = Eigen::VectorXd::Ones(n);
  for (int v = 0; v < n; ++v) {
    double best = 0.02;  // only vertices within 2 cm of a crease joint
    for (size_t l = 0; l < crease_joints.size(); ++l) {
      const Eigen::Matrix4d& g = rest[static_cast<size_t>(crease_joints[l])];
      const Eigen::Vector3d d = r.mesh.positions.row(v).transpose() - g.topRightCorner<3, 1>();
      const double along = std::abs(d.dot(g.block<3, 1>(0, 2)));  // WebXR: z along the bone
      if (d.norm() < best && along < a0 * k) {
        best = d.norm();
        a.line[v] = static_cast<int>(l);
        a.rest_distance[v] = along;
      }
    }
  }
  std::vector<WrinkleLineShape> lines(crease_joints.size(), WrinkleLineShape{a0, k});
  r.binding = bindWrinkles(a, lines);
  computeWrinkleNormalDeltas(r.binding, r.mesh.positions, r.mesh.triangles);
  r.wrinkle_fraction = static_cast<double>(r.binding.vertices.size()) / n;
  const PoseAnimation fist = readPoseAnimation(FURROW_SOURCE_DIR "/samples/poses/fist.json", r.skeleton);
  for (int f = 0; f <= 48; ++f) {
    r.poses.push_back(samplePoseAnimation(fist, f));
    r.depths.push_back(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(lines.size()), 0.0002 + 0.00002 * f));
    r.skinning.push_back(skinningMatrices(r.skeleton, r.poses.back()));
  }
  return r;
}

// One bare skinning kernel (LBS or DQS) of the rig's mesh over its poses.
template <class Skinning>
void runBareSkinning(benchmark::State& state, Skinning skinning) {
  const Rig& r = rig(static_cast<int>(state.range(0)));
  mesh::Positions p;
  mesh::Normals n;
  size_t f = 0;
  for (auto _ : state) {
    skinning(r.mesh.positions, r.mesh.normals, r.mesh.joints, r.mesh.weights, r.skinning[f], p, n);
    benchmark::DoNotOptimize(p.data());
    f = (f + 1) % r.poses.size();
  }
  state.SetItemsProcessed(state.iterations() * r.mesh.vertexCount());
}

void BM_HandBareLbs(benchmark::State& state) {
  runBareSkinning(state, [](auto&&... args) { linearBlendSkinning(args...); });
}

void BM_HandFrame(benchmark::State& state) {
  const Rig& r = rig(static_cast<int>(state.range(0)));
  FrameEvaluator evaluator(r.mesh, r.skeleton, r.binding);
  mesh::Positions p;
  mesh::Normals n;
  size_t f = 0;
  for (auto _ : state) {
    evaluator.evaluate(r.poses[f], r.depths[f], p, n);
    benchmark::DoNotOptimize(p.data());
    f = (f + 1) % r.poses.size();
  }
  state.SetItemsProcessed(state.iterations() * r.mesh.vertexCount());
  state.counters["wrinkle_vertices"] = r.wrinkle_fraction;
}

// The evaluator with no wrinkle lines: FK + the fused loop's own overhead over bare LBS.
void BM_HandFrameNoWrinkles(benchmark::State& state) {
  const Rig& r = rig(static_cast<int>(state.range(0)));
  FrameEvaluator evaluator(r.mesh, r.skeleton, WrinkleBinding{});
  mesh::Positions p;
  mesh::Normals n;
  size_t f = 0;
  for (auto _ : state) {
    evaluator.evaluate(r.poses[f], Eigen::VectorXd(), p, n);
    benchmark::DoNotOptimize(p.data());
    f = (f + 1) % r.poses.size();
  }
  state.SetItemsProcessed(state.iterations() * r.mesh.vertexCount());
}

void BM_HandForwardKinematics(benchmark::State& state) {
  const Rig& r = rig(0);
  JointTransforms g, k;
  size_t f = 0;
  for (auto _ : state) {
    globalJointTransforms(r.skeleton, r.poses[f], g);
    skinningMatrices(r.skeleton, g, k);
    benchmark::DoNotOptimize(k.data());
    f = (f + 1) % r.poses.size();
  }
}

void BM_HandBareDqs(benchmark::State& state) {
  runBareSkinning(state, [](auto&&... args) { dualQuaternionSkinning(args...); });
}

// All three interleaved, so the ratios compare like with like (same caches, same clock drift).
void BM_HandRatios(benchmark::State& state) {
  const Rig& r = rig(static_cast<int>(state.range(0)));
  FrameEvaluator evaluator(r.mesh, r.skeleton, r.binding);
  mesh::Positions p;
  mesh::Normals n;
  double lbs = 0, frame = 0, dqs = 0;
  size_t f = 0;
  for (auto _ : state) {
    const auto t0 = threadNanoseconds();
    linearBlendSkinning(r.mesh.positions, r.mesh.normals, r.mesh.joints, r.mesh.weights, r.skinning[f], p, n);
    benchmark::DoNotOptimize(p.data());
    const auto t1 = threadNanoseconds();
    evaluator.evaluate(r.poses[f], r.depths[f], p, n);
    benchmark::DoNotOptimize(p.data());
    const auto t2 = threadNanoseconds();
    dualQuaternionSkinning(r.mesh.positions, r.mesh.normals, r.mesh.joints, r.mesh.weights, r.skinning[f], p, n);
    benchmark::DoNotOptimize(p.data());
    const auto t3 = threadNanoseconds();
    lbs += t1 - t0;
    frame += t2 - t1;
    dqs += t3 - t2;
    f = (f + 1) % r.poses.size();
  }
  state.counters["frame_over_lbs"] = frame / lbs;
  state.counters["dqs_over_lbs"] = dqs / lbs;
  state.counters["lbs_us"] = lbs / 1e3 / static_cast<double>(state.iterations());
  state.counters["frame_us"] = frame / 1e3 / static_cast<double>(state.iterations());
}

// Base and dense meshes interleaved: cost growth dense / base for the frame and for bare LBS.
void BM_Growth(benchmark::State& state) {
  const Rig& base = rig(0);
  const Rig& dense = rig(2);
  FrameEvaluator base_evaluator(base.mesh, base.skeleton, base.binding);
  FrameEvaluator dense_evaluator(dense.mesh, dense.skeleton, dense.binding);
  mesh::Positions base_p, dense_p;  // one buffer per mesh: a resize per call would be timed too
  mesh::Normals base_n, dense_n;
  double base_frame = 0, dense_frame = 0, base_lbs = 0, dense_lbs = 0;
  size_t f = 0;
  for (auto _ : state) {
    const double t0 = threadNanoseconds();
    base_evaluator.evaluate(base.poses[f], base.depths[f], base_p, base_n);
    benchmark::DoNotOptimize(base_p.data());
    const double t1 = threadNanoseconds();
    dense_evaluator.evaluate(dense.poses[f], dense.depths[f], dense_p, dense_n);
    benchmark::DoNotOptimize(dense_p.data());
    const double t2 = threadNanoseconds();
    linearBlendSkinning(base.mesh.positions, base.mesh.normals, base.mesh.joints, base.mesh.weights, base.skinning[f], base_p,
                        base_n);
    benchmark::DoNotOptimize(base_p.data());
    const double t3 = threadNanoseconds();
    linearBlendSkinning(dense.mesh.positions, dense.mesh.normals, dense.mesh.joints, dense.mesh.weights, dense.skinning[f],
                        dense_p, dense_n);
    benchmark::DoNotOptimize(dense_p.data());
    const double t4 = threadNanoseconds();
    base_frame += t1 - t0;
    dense_frame += t2 - t1;
    base_lbs += t3 - t2;
    dense_lbs += t4 - t3;
    f = (f + 1) % base.poses.size();
  }
  state.counters["frame_growth"] = dense_frame / base_frame;
  state.counters["lbs_growth"] = dense_lbs / base_lbs;
  state.counters["vertex_growth"] = static_cast<double>(dense.mesh.vertexCount()) / base.mesh.vertexCount();
  state.counters["triangle_growth"] = static_cast<double>(dense.mesh.triangleCount()) / base.mesh.triangleCount();
}

}  // namespace

BENCHMARK(BM_HandBareLbs)->Arg(0)->Arg(2);
BENCHMARK(BM_HandFrame)->Arg(0)->Arg(2);
BENCHMARK(BM_HandFrameNoWrinkles)->Arg(0)->Arg(2);
BENCHMARK(BM_HandForwardKinematics);
BENCHMARK(BM_HandBareDqs)->Arg(0)->Arg(2);
BENCHMARK(BM_HandRatios)->Arg(0)->Arg(2);
BENCHMARK(BM_Growth);
BENCHMARK_MAIN();
