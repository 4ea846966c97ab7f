// Push-dirty / pull-compute: laziness, caching, minimal recompute after each kind of edit.
#include "test_nodes.h"

#include <gtest/gtest.h>

namespace furrow::graph {
namespace {
using testing::testRegistry;

// a -> m1 -> m2, and a -> m3 (a branch nobody reads unless asked).
struct ChainGraph : ::testing::Test {
  Graph g{testRegistry()};
  void SetUp() override {
    g.addNode("add", "a");
    g.addNode("multiply", "m1");
    g.addNode("multiply", "m2");
    g.addNode("multiply", "m3");
    g.connect("a.sum", "m1.x");
    g.connect("m1.product", "m2.x");
    g.connect("a.sum", "m3.x");
    g.setValue("a.a", 1.0);
    g.setValue("a.b", 2.0);
  }
};

TEST_F(ChainGraph, EditsComputeNothing) {
  EXPECT_TRUE(g.computedNodes().empty());
  EXPECT_TRUE(g.isDirty("m2.product"));
}

TEST_F(ChainGraph, PullComputesOnlyWhatIsNeeded) {
  EXPECT_EQ(g.get<double>("m2.product"), 12.0);
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"a", "m1", "m2"}));
  EXPECT_TRUE(g.isDirty("m3.product"));  // the unrequested branch stays uncomputed
}

TEST_F(ChainGraph, CleanReadsComeFromTheCache) {
  g.get<double>("m2.product");
  g.resetStatistics();
  EXPECT_EQ(g.get<double>("m2.product"), 12.0);
  EXPECT_EQ(g.get<double>("m1.product"), 6.0);
  EXPECT_TRUE(g.computedNodes().empty());
}

TEST_F(ChainGraph, SetValueRecomputesOnlyDownstream) {
  g.get<double>("m2.product");
  g.get<double>("m3.product");
  g.resetStatistics();
  g.setValue("m1.factor", 3.0);
  EXPECT_FALSE(g.isDirty("a.sum"));
  EXPECT_FALSE(g.isDirty("m3.product"));
  EXPECT_TRUE(g.isDirty("m2.product"));
  EXPECT_EQ(g.get<double>("m2.product"), 18.0);
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"m1", "m2"}));
  EXPECT_EQ(g.statistics("m1").computes, 1u);
}

TEST_F(ChainGraph, ConnectAndDisconnectDirtyOnlyDownstream) {
  g.get<double>("m2.product");
  g.get<double>("m3.product");
  g.resetStatistics();
  g.disconnect("m1.x");  // m1.x reverts to its authored value 1.0
  EXPECT_FALSE(g.isDirty("m3.product"));
  EXPECT_EQ(g.get<double>("m2.product"), 4.0);
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"m1", "m2"}));
  g.resetStatistics();
  g.connect("m3.product", "m1.x");
  EXPECT_EQ(g.get<double>("m2.product"), 24.0);
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"m1", "m2"}));
}

TEST_F(ChainGraph, RemoveNodeDirtiesReaders) {
  g.get<double>("m2.product");
  g.removeNode("m1");
  EXPECT_FALSE(g.hasNode("m1"));
  EXPECT_TRUE(g.isDirty("m2.product"));
  EXPECT_EQ(g.get<double>("m2.product"), 2.0);  // m2.x back to its default 1.0
  EXPECT_FALSE(g.sourceOf("m2.x").has_value());
}

TEST_F(ChainGraph, SettingTheSameInputTwiceComputesOnce) {
  g.setValue("a.a", 5.0);
  g.setValue("a.a", 6.0);
  EXPECT_EQ(g.get<double>("m2.product"), 32.0);
  EXPECT_EQ(g.statistics("a").computes, 1u);
}

TEST(Evaluation, AffectsIsRespectedPerOutput) {
  Graph g(testRegistry());
  g.addNode("split", "s");
  g.addNode("add", "t");
  g.addNode("add", "u");
  g.connect("s.twice", "t.a");
  g.connect("s.shifted", "u.a");
  g.setValue("s.x", 3.0);
  EXPECT_EQ(g.get<double>("t.sum"), 6.0);
  EXPECT_EQ(g.get<double>("u.sum"), 3.0);  // set by the same compute: no second call
  EXPECT_EQ(g.statistics("s").computes, 1u);
  g.resetStatistics();
  g.setValue("s.offset", 1.0);  // affects "shifted" only
  EXPECT_FALSE(g.isDirty("s.twice"));
  EXPECT_FALSE(g.isDirty("t.sum"));
  EXPECT_EQ(g.get<double>("u.sum"), 4.0);
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"s", "u"}));
}

TEST(Evaluation, UnreadSwitchBranchIsNeverComputed) {
  Graph g(testRegistry());
  g.addNode("switch", "sw");
  g.addNode("add", "left");
  g.addNode("divide", "right");
  g.connect("left.sum", "sw.first");
  g.connect("right.quotient", "sw.second");
  g.setValue("right.divisor", 0.0);  // would fail if computed
  EXPECT_EQ(g.get<double>("sw.out"), 0.0);
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"left", "sw"}));
}

TEST(Evaluation, LazilyUnreadUpstreamStillDirtiesDownstream) {
  // Regression guard: the switch read "first" only, so "right" stayed dirty while "sw" became
  // clean. Editing "right" must still dirty the switch, or flipping it would read a stale value.
  Graph g(testRegistry());
  g.addNode("switch", "sw");
  g.addNode("add", "right");
  g.connect("right.sum", "sw.second");
  g.get<double>("sw.out");
  g.setValue("right.a", 7.0);
  EXPECT_TRUE(g.isDirty("sw.out"));
  g.setValue("sw.useSecond", true);
  EXPECT_EQ(g.get<double>("sw.out"), 7.0);
}

TEST(Evaluation, TimeDirtiesOnlyTimeDependentOutputs) {
  Graph g(testRegistry());
  g.addNode("time", "clock");
  g.addNode("add", "still");
  g.addNode("add", "follower");
  g.connect("clock.value", "follower.a");
  g.setContext({1.0 / 24, 1.0, 24});
  EXPECT_EQ(g.get<double>("follower.sum"), 1.0);
  g.get<double>("still.sum");
  g.resetStatistics();
  g.setContext({2.0 / 24, 2.0, 24});
  EXPECT_FALSE(g.isDirty("still.sum"));
  EXPECT_EQ(g.get<double>("follower.sum"), 2.0);
  EXPECT_EQ(g.computedNodes(), (std::vector<std::string>{"clock", "follower"}));
  g.resetStatistics();
  g.setContext({2.0 / 24, 2.0, 24});  // unchanged time: nothing dirtied
  EXPECT_FALSE(g.isDirty("follower.sum"));
}

TEST(Evaluation, ObjectsPassWithoutCopies) {
  Graph g(testRegistry());
  g.addNode("makeSamples", "make");
  g.addNode("sumSamples", "sum");
  g.connect("make.samples", "sum.samples");
  g.setValue("make.count", Int(5));
  EXPECT_EQ(g.get<double>("sum.sum"), 10.0);
  const auto produced = g.get<ObjectPtr>("make.samples");
  EXPECT_EQ(g.get<Int>("sum.address"), Int(reinterpret_cast<std::intptr_t>(produced.get())));
  g.setValue("make.mode", std::string("square"));
  EXPECT_EQ(g.get<double>("sum.sum"), 30.0);
}

TEST(Evaluation, PathsResolveAgainstTheBaseDirectory) {
  Graph g(testRegistry());
  g.addNode("makeSamples", "make");
  g.setValue("make.file", std::string("meshes/hand.glb"));
  g.setBaseDirectory("/rigs/hand");
  EXPECT_EQ(g.get<std::string>("make.resolved"), "/rigs/hand/meshes/hand.glb");
  g.setValue("make.file", std::string("/abs/hand.glb"));
  EXPECT_EQ(g.get<std::string>("make.resolved"), "/abs/hand.glb");
}

TEST(Evaluation, DescribeListsPlugsDefaultsAndAffects) {
  const Json d = testRegistry().require("multiply").describe();
  EXPECT_EQ(d["name"], "multiply");
  EXPECT_EQ(d["plugs"][1]["name"], "factor");
  EXPECT_EQ(d["plugs"][1]["default"], 2.0);
  EXPECT_EQ(d["plugs"][1]["minimum"], -100.0);
  EXPECT_EQ(d["plugs"][1]["affects"], Json::array({"product"}));
  EXPECT_EQ(d["plugs"][2]["direction"], "out");
  EXPECT_EQ(testRegistry().describe()["types"].size(), testRegistry().typeNames().size());
}

}  // namespace
}  // namespace furrow::graph
