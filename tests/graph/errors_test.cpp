// Refused edits leave the graph unchanged; failed computes put a node in an error state that
// downstream reads report and that an upstream fix clears.
#include "test_nodes.h"

#include <gtest/gtest.h>

namespace furrow::graph {
namespace {
using testing::testRegistry;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) { return e.what(); }
  return "";
}

TEST(Errors, CycleIsRefusedWithItsNodesNamed) {
  Graph g(testRegistry());
  for (auto n : {"a", "b", "c"}) g.addNode("add", n);
  g.connect("a.sum", "b.a");
  g.connect("b.sum", "c.a");
  const std::string message = errorOf([&] { g.connect("c.sum", "a.a"); });
  EXPECT_NE(message.find("cycle: a -> b -> c -> a"), std::string::npos) << message;
  EXPECT_FALSE(g.sourceOf("a.a").has_value());
  EXPECT_NE(errorOf([&] { g.connect("a.sum", "a.b"); }).find("cycle: a -> a"), std::string::npos);
  EXPECT_EQ(g.get<double>("c.sum"), 0.0);  // still usable
}

TEST(Errors, RefusedEditsNameTheNodeAndPlug) {
  Graph g(testRegistry());
  g.addNode("multiply", "m");
  g.addNode("makeSamples", "s");
  g.addNode("add", "a");
  EXPECT_NE(errorOf([&] { g.addNode("nope", "x"); }).find("unknown node type 'nope'"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.addNode("add", "m"); }).find("already exists"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.addNode("add", "bad.name"); }).find("invalid node name"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.setValue("m.nope", 1.0); }).find("has no plug 'nope'"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.setValue("m.factor", std::string("x")); }).find("node 'm' plug 'factor': expects double, got string"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { g.setValue("m.factor", 1000.0); }).find("above the maximum 100"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.setValue("m.x", std::nan("")); }).find("not finite"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.setValue("m.product", 1.0); }).find("is an output"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.setValue("s.mode", std::string("cubic")); }).find("not one of: linear, square"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.connect("s.samples", "m.x"); }).find("types differ"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.connect("m.x", "a.a"); }).find("it is an input"), std::string::npos);
  g.connect("m.product", "a.a");
  EXPECT_NE(errorOf([&] { g.connect("m.product", "a.a"); }).find("already connected"), std::string::npos);
  EXPECT_NE(errorOf([&] { g.setValue("a.a", 1.0); }).find("disconnect it"), std::string::npos);
  EXPECT_EQ(g.get<double>("m.factor"), 2.0);  // none of the refused edits changed anything
  EXPECT_EQ(g.get<double>("a.sum"), 2.0);
  g.setValue("m.factor", Int(3));  // ints are accepted by double plugs
  EXPECT_EQ(g.get<double>("m.factor"), 3.0);
}

TEST(Errors, FailedComputeIsReportedDownstreamAndClearedByAFix) {
  Graph g(testRegistry());
  g.addNode("divide", "div");
  g.addNode("add", "after");
  g.addNode("add", "elsewhere");
  g.connect("div.quotient", "after.a");
  g.setValue("div.divisor", 0.0);
  try {
    g.get<double>("after.sum");
    FAIL() << "expected a ComputeError";
  } catch (const ComputeError& e) {
    EXPECT_EQ(e.node, "div");
    EXPECT_EQ(e.plug, "quotient");
    EXPECT_EQ(std::string(e.what()), "node 'div' plug 'quotient': division by zero");
  }
  EXPECT_EQ(g.nodeError("div"), "node 'div' plug 'quotient': division by zero");
  EXPECT_EQ(g.nodeError("after"), g.nodeError("div"));
  // The error is cached like a value: reading again does not recompute.
  g.resetStatistics();
  EXPECT_THROW(g.get<double>("after.sum"), ComputeError);
  EXPECT_TRUE(g.computedNodes().empty());
  EXPECT_EQ(g.get<double>("elsewhere.sum"), 0.0);  // the rest of the graph works on
  g.setValue("div.divisor", 4.0);
  EXPECT_EQ(g.nodeError("div"), "");
  EXPECT_EQ(g.get<double>("after.sum"), 0.25);
  EXPECT_EQ(g.nodeError("after"), "");
}

TEST(Errors, DeclarationMistakesAreRefusedAtRegistration) {
  struct BadRange final : Node {
    static void declare(NodeTypeBuilder& t) { t.input("x", 5.0).range(0.0, 1.0); }
    void compute(ComputeContext&) const override {}
  };
  struct BadAffects final : Node {
    static void declare(NodeTypeBuilder& t) {
      t.input("x", 0.0);
      t.affects({"x"}, {"missing"});
    }
    void compute(ComputeContext&) const override {}
  };
  Registry r;
  EXPECT_NE(errorOf([&] { r.add<BadRange>("badRange", 1); }).find("above the maximum"), std::string::npos);
  EXPECT_NE(errorOf([&] { r.add<BadAffects>("badAffects", 1); }).find("'missing': no such output"), std::string::npos);
  r.add<testing::AddNode>("add", 1);
  EXPECT_NE(errorOf([&] { r.add<testing::AddNode>("add", 1); }).find("already registered"), std::string::npos);
}

}  // namespace
}  // namespace furrow::graph
