// What a host pays per frame through the C API, against the same work through the C++ Graph API
// in the same run (counter "ratio" = C API time / C++ time; 1.0 = no overhead).
//
// A frame is what a deformer does: set the context's frame, set the pose, pull the evaluated
// mesh, read its view and copy the positions into the host's point array.
//  - BM_HandFrame: the sample hand rig (samples/hand_rig.json), pose on 15 finger joints.
//  - BM_DriverFrame: a jointAngleDriver -> profileSolver pair, where compute is tiny and the
//    ratio shows the interface's own cost.
#include "furrow/c/furrow.h"

#include <furrow/graph/serialization.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/mesh_view.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace furrow;
using Clock = std::chrono::steady_clock;

std::filesystem::path sourceDir() {
  const char* env = std::getenv("FURROW_SOURCE_DIR");
  return env ? env : FURROW_DEFAULT_SOURCE_DIR;
}

const std::vector<const char*> kJoints = {"thumb-metacarpal",
                                          "thumb-phalanx-proximal",
                                          "thumb-phalanx-distal",
                                          "index-finger-phalanx-proximal",
                                          "index-finger-phalanx-intermediate",
                                          "index-finger-phalanx-distal",
                                          "middle-finger-phalanx-proximal",
                                          "middle-finger-phalanx-intermediate",
                                          "middle-finger-phalanx-distal",
                                          "ring-finger-phalanx-proximal",
                                          "ring-finger-phalanx-intermediate",
                                          "ring-finger-phalanx-distal",
                                          "pinky-finger-phalanx-proximal",
                                          "pinky-finger-phalanx-intermediate",
                                          "pinky-finger-phalanx-distal"};

// Frame f's pose: every joint bent about x by an angle that changes with f (quats x y z w).
void poseAt(double frame, std::vector<double>& quats) {
  quats.resize(4 * kJoints.size());
  for (size_t j = 0; j < kJoints.size(); ++j) {
    const double half = 0.5 * (0.6 + 0.5 * std::sin(0.1 * frame + 0.3 * double(j)));
    quats[4 * j] = std::sin(half);
    quats[4 * j + 1] = 0.0;
    quats[4 * j + 2] = 0.0;
    quats[4 * j + 3] = std::cos(half);
  }
}

graph::Json poseJson(const std::vector<double>& quats) {
  graph::Json joints = graph::Json::object();
  for (size_t j = 0; j < kJoints.size(); ++j) {
    const double* q = &quats[4 * j];
    joints[kJoints[j]] = {{"rotation", {q[0], q[1], q[2], q[3]}}};
  }
  return joints;
}

// Runs both sides of one frame and adds their times; which runs first alternates with the frame,
// so neither side always meets the caches the other left.
template <class A, class B>
void timePair(double frame, A&& viaC, B&& viaCpp, double& cSeconds, double& cppSeconds) {
  const bool cFirst = static_cast<long long>(frame) % 2 == 0;
  const auto t0 = Clock::now();
  if (cFirst) viaC();
  else viaCpp();
  const auto t1 = Clock::now();
  if (cFirst) viaCpp();
  else viaC();
  const auto t2 = Clock::now();
  const double first = std::chrono::duration<double>(t1 - t0).count();
  const double second = std::chrono::duration<double>(t2 - t1).count();
  cSeconds += cFirst ? first : second;
  cppSeconds += cFirst ? second : first;
}

bool check(FurrowStatus status, benchmark::State& state, const char* what) {
  if (status == FURROW_OK) return true;
  state.SkipWithError((std::string(what) + ": " + furrow_last_error()).c_str());
  return false;
}

void BM_HandFrame(benchmark::State& state) {
  const std::filesystem::path rig = sourceDir() / "samples/hand_rig.json";
  if (!std::filesystem::exists(sourceDir() / "samples/assets/left.glb")) {
    state.SkipWithError("samples/assets/left.glb is missing (samples/fetch_sample.sh)");
    return;
  }
  FurrowGraph* c = nullptr;
  if (!check(furrow_graph_load_rig(rig.c_str(), &c), state, "load (C API)")) return;
  std::unique_ptr<graph::Graph> cpp = graph::loadRig(rig, nodes::builtinRegistry());
  if (!cpp->hasNode("skin") || !cpp->hasNode("pose")) {
    furrow_graph_destroy(c);
    state.SkipWithError("the hand rig has no 'skin' and 'pose' nodes yet");
    return;
  }
  std::vector<double> quats, hostPoints;
  double frame = 0, cSeconds = 0, cppSeconds = 0;
  try {  // bind time: build both graphs' rest state outside the timing
    cpp->get<graph::ObjectPtr>("skin.mesh");
  } catch (const std::exception& e) {
    furrow_graph_destroy(c);
    state.SkipWithError(e.what());
    return;
  }
  if (!check(furrow_graph_evaluate(c, "skin.mesh"), state, "evaluate (C API)")) {
    furrow_graph_destroy(c);
    return;
  }

  bool failed = false;
  auto viaC = [&] {
    FurrowObject* mesh = nullptr;
    FurrowMeshView view{};
    furrow_graph_set_context(c, frame / 24.0, frame, 24.0);
    furrow_graph_set_pose(c, "pose", kJoints.size(), kJoints.data(), quats.data(), nullptr);
    if (furrow_graph_get_object(c, "skin.mesh", &mesh) != FURROW_OK || furrow_object_mesh_view(mesh, &view) != FURROW_OK) {
      failed = true;
    } else {
      hostPoints.resize(3 * size_t(view.vertex_count));
      std::memcpy(hostPoints.data(), view.positions, hostPoints.size() * sizeof(double));
    }
    furrow_object_release(mesh);
  };
  auto viaCpp = [&] {
    cpp->setContext(graph::EvaluationContext::atFrame(frame));
    cpp->setValue("pose.joints", poseJson(quats));
    const graph::ObjectPtr mesh = cpp->get<graph::ObjectPtr>("skin.mesh");
    const nodes::MeshView view = *nodes::meshViewOf(*mesh);
    hostPoints.resize(3 * size_t(view.vertex_count));
    std::memcpy(hostPoints.data(), view.positions, hostPoints.size() * sizeof(double));
  };
  for (auto _ : state) {
    frame += 1.0;
    poseAt(frame, quats);
    timePair(frame, viaC, viaCpp, cSeconds, cppSeconds);
    benchmark::DoNotOptimize(hostPoints.data());
    if (failed) {
      state.SkipWithError(furrow_last_error());
      break;
    }
  }
  furrow_graph_destroy(c);
  const double n = double(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["c_api_ms"] = 1e3 * cSeconds / n;
  state.counters["cpp_ms"] = 1e3 * cppSeconds / n;
  state.counters["ratio"] = cppSeconds > 0 ? cSeconds / cppSeconds : 0.0;
  state.counters["vertices"] = double(hostPoints.size() / 3);
}
BENCHMARK(BM_HandFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// A driver whose joint bends by `angle` about x, with its points feeding a profile solver.
constexpr const char* kDriverRig = R"({"format": 1,
  "nodes": [
    {"type": "jointAngleDriver", "typeVersion": 1, "name": "driver",
     "values": {"jointRest": [[1,0,0,0],[0,1,0,1],[0,0,1,0],[0,0,0,1]],
                "points": [[0,1,0.05],[0.01,1,0.05],[-0.01,1,0.05],[0,1,-0.05]]}},
    {"type": "profileSolver", "typeVersion": 1, "name": "solver", "values": {"a0": 0.01, "h0": 0.004}}],
  "connections": [{"from": "driver.shrink", "to": "solver.shrink"}]})";

void jointAt(double frame, double m[16]) {
  const double angle = 0.6 + 0.5 * std::sin(0.1 * frame);
  const double rows[16] = {1, 0, 0, 0, 0, std::cos(angle), -std::sin(angle), 1, 0, std::sin(angle), std::cos(angle),
                           0, 0, 0, 0, 1};
  std::memcpy(m, rows, sizeof rows);
}

void BM_DriverFrame(benchmark::State& state) {
  FurrowGraph* c = nullptr;
  if (!check(furrow_graph_load_rig_text(kDriverRig, "driver.json", nullptr, &c), state, "load (C API)")) return;
  auto cpp = graph::loadRigText(kDriverRig, "driver.json", ".", nodes::builtinRegistry());
  double frame = 0, cSeconds = 0, cppSeconds = 0, m[16], sum = 0;
  bool failed = false;
  auto viaC = [&] {
    const double* h = nullptr;
    size_t count = 0;
    furrow_graph_set_context(c, frame / 24.0, frame, 24.0);
    furrow_graph_set_mat4(c, "driver.jointCurrent", m);
    if (furrow_graph_get_double_array(c, "solver.h", &h, &count) != FURROW_OK || count == 0) {
      failed = true;
      return;
    }
    sum += h[0];
  };
  auto viaCpp = [&] {
    graph::Mat4 matrix;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) matrix(r, k) = m[4 * r + k];
    cpp->setContext(graph::EvaluationContext::atFrame(frame));
    cpp->setValue("driver.jointCurrent", matrix);
    sum += cpp->get<std::vector<double>>("solver.h")[0];
  };
  for (auto _ : state) {
    frame += 1.0;
    jointAt(frame, m);
    timePair(frame, viaC, viaCpp, cSeconds, cppSeconds);
    benchmark::DoNotOptimize(sum);
    if (failed) {
      state.SkipWithError(furrow_last_error());
      break;
    }
  }
  furrow_graph_destroy(c);
  const double n = double(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["c_api_us"] = 1e6 * cSeconds / n;
  state.counters["cpp_us"] = 1e6 * cppSeconds / n;
  state.counters["ratio"] = cppSeconds > 0 ? cSeconds / cppSeconds : 0.0;
}
BENCHMARK(BM_DriverFrame)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
