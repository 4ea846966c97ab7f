// Separate graphs evaluate concurrently: each thread builds and evaluates its own graph from the
// shared registry and gets exactly the single-threaded answer.
#include "test_nodes.h"

#include <gtest/gtest.h>

#include <thread>

namespace furrow::graph {
namespace {
using testing::testRegistry;

double evaluateChain(int length, double seed) {
  Graph g(testRegistry());
  g.addNode("add", "n0");
  g.setValue("n0.a", seed);
  for (int i = 1; i < length; ++i) {
    const std::string name = "n" + std::to_string(i);
    g.addNode("add", name);
    g.connect("n" + std::to_string(i - 1) + ".sum", name + ".a");
    g.setValue(name + ".b", 1.0 / i);
  }
  double total = 0;
  for (int frame = 0; frame < 20; ++frame) {
    g.setValue("n0.a", seed + frame);
    total += g.get<double>("n" + std::to_string(length - 1) + ".sum");
  }
  return total;
}

TEST(Threading, SeparateGraphsEvaluateConcurrently) {
  constexpr int kThreads = 4;
  std::vector<double> expected(kThreads), results(kThreads);
  for (int t = 0; t < kThreads; ++t) expected[t] = evaluateChain(200, t);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] { results[t] = evaluateChain(200, t); });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(results[t], expected[t]);
}

}  // namespace
}  // namespace furrow::graph
