// Whole rigs on many threads, within the C API's threading rules (furrow/c/furrow.h):
//  - separate graphs share nothing mutable: 8 threads each load samples/hand_rig.json and play
//    the fist (poses/fist.json) over frames 0..48; every thread gets the same meshes, bit for bit;
//  - objects may be read and released on any thread: one graph evaluates a frame, then reader
//    threads read that posed mesh and the merged mesh (views, summaries, retain/release) while
//    the owning thread keeps evaluating further frames on the graph.
// Under the tsan preset any data race is a ThreadSanitizer report (the run fails).
#include "furrow_test_support.h"

#include <furrow/c/furrow.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

namespace {

constexpr int kGraphThreads = 8;
constexpr int kFirstFrame = 0;
constexpr int kLastFrame = 48;   // the fist's last key
constexpr int kFrameStride = 1;  // every frame, 0..48: 49 evaluations per graph
constexpr int kReaderThreads = 6;
constexpr double kFps = 24.0;

std::string rigPath() {
  const char* source = std::getenv("FURROW_SOURCE_DIR");
  return std::string(source ? source : ".") + "/samples/hand_rig.json";
}

// FNV-1a over the bytes of the view's positions and normals: equal hashes = identical meshes.
uint64_t hashView(const FurrowMeshView& view) {
  uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  mix(view.positions, sizeof(double) * 3 * static_cast<size_t>(view.vertex_count));
  if (view.normals) mix(view.normals, sizeof(double) * 3 * static_cast<size_t>(view.vertex_count));
  mix(view.triangles, sizeof(int32_t) * 3 * static_cast<size_t>(view.triangle_count));
  return h;
}

// The posed mesh of `graph` at `frame`, as a new handle (nullptr and a message on failure).
FurrowObject* posedMeshAt(FurrowGraph* graph, int frame, std::string& error) {
  FurrowObject* mesh = nullptr;
  if (furrow_graph_set_context(graph, frame / kFps, frame, kFps) != FURROW_OK ||
      furrow_graph_get_object(graph, "skin.mesh", &mesh) != FURROW_OK) {
    error = furrow_last_error();
    return nullptr;
  }
  return mesh;
}

// Plays the fist on a graph of its own; one hash per evaluated frame (empty + error on failure).
std::vector<uint64_t> playFist(std::string& error) {
  std::vector<uint64_t> hashes;
  FurrowGraph* graph = nullptr;
  if (furrow_graph_load_rig(rigPath().c_str(), &graph) != FURROW_OK) {
    error = furrow_last_error();
    return hashes;
  }
  for (int frame = kFirstFrame; frame <= kLastFrame; frame += kFrameStride) {
    FurrowObject* mesh = posedMeshAt(graph, frame, error);
    FurrowMeshView view{};
    if (!mesh || furrow_object_mesh_view(mesh, &view) != FURROW_OK) {
      if (mesh) error = furrow_last_error();
      furrow_object_release(mesh);
      hashes.clear();
      break;
    }
    hashes.push_back(hashView(view));
    furrow_object_release(mesh);
  }
  furrow_graph_destroy(graph);
  return hashes;
}

TEST(ConcurrentRigs, EightGraphsPlayTheFistConcurrentlyAndAgreeBitForBit) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  std::vector<std::vector<uint64_t>> hashes(kGraphThreads);
  std::vector<std::string> errors(kGraphThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kGraphThreads; ++t) threads.emplace_back([&, t] { hashes[t] = playFist(errors[t]); });
  for (auto& thread : threads) thread.join();
  const size_t frames = (kLastFrame - kFirstFrame) / kFrameStride + 1;
  for (int t = 0; t < kGraphThreads; ++t) {
    ASSERT_EQ(hashes[t].size(), frames) << "thread " << t << ": " << errors[t];
    EXPECT_EQ(hashes[t], hashes[0]) << "thread " << t << " computed other meshes than thread 0";
  }
  EXPECT_NE(hashes[0].front(), hashes[0].back()) << "the fist did not move the hand";
}

struct MeshRead {
  uint64_t hash = 0;
  std::string type;
  std::string summary;
};

MeshRead readObject(const FurrowObject* object) {
  MeshRead read;
  FurrowMeshView view{};
  if (furrow_object_mesh_view(object, &view) == FURROW_OK) read.hash = hashView(view);
  read.type = furrow_object_type_name(object);
  read.summary = furrow_object_summary(object);
  return read;
}

TEST(ConcurrentRigs, ObjectsOfOneGraphAreReadOnManyThreadsWhileItEvaluatesOn) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  FurrowGraph* graph = nullptr;
  ASSERT_EQ(furrow_graph_load_rig(rigPath().c_str(), &graph), FURROW_OK) << furrow_last_error();
  std::string error;
  FurrowObject* posed = posedMeshAt(graph, 24, error);
  ASSERT_NE(posed, nullptr) << error;
  FurrowObject* merged = nullptr;
  ASSERT_EQ(furrow_graph_get_object(graph, "merge.merged", &merged), FURROW_OK) << furrow_last_error();
  const MeshRead expectedPosed = readObject(posed), expectedMerged = readObject(merged);
  ASSERT_NE(expectedPosed.hash, 0u);
  ASSERT_NE(expectedMerged.hash, 0u);

  std::atomic<int> mismatches{0}, errorsOnOtherThreads{0};
  std::vector<std::thread> readers;
  for (int t = 0; t < kReaderThreads; ++t) {
    readers.emplace_back([&] {
      for (int round = 0; round < 20; ++round) {
        FurrowObject* mine = furrow_object_retain(posed);  // released here, on this thread
        const MeshRead a = readObject(mine), b = readObject(merged);
        if (a.hash != expectedPosed.hash || a.summary != expectedPosed.summary || b.hash != expectedMerged.hash ||
            b.type != expectedMerged.type) {
          ++mismatches;
        }
        furrow_object_release(mine);
        // A failure on this thread sets this thread's message only.
        FurrowMeshView none{};
        if (furrow_object_mesh_view(nullptr, &none) == FURROW_OK || std::strlen(furrow_last_error()) == 0) {
          ++errorsOnOtherThreads;
        }
      }
    });
  }
  // Meanwhile the graph goes on (the one thread that uses it): new frames, new posed meshes.
  for (int frame = 25; frame <= 30; ++frame) {
    FurrowObject* next = posedMeshAt(graph, frame, error);
    EXPECT_NE(next, nullptr) << error;
    furrow_object_release(next);
  }
  EXPECT_STREQ(furrow_last_error(), "");  // the readers' failures did not leak into this thread
  for (auto& reader : readers) reader.join();
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_EQ(errorsOnOtherThreads.load(), 0);
  // Objects outlive their graph.
  furrow_graph_destroy(graph);
  EXPECT_EQ(readObject(posed).hash, expectedPosed.hash);
  furrow_object_release(posed);
  furrow_object_release(merged);
}

}  // namespace
