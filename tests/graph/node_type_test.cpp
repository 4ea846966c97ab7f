// NodeTypeBuilder::build() refuses an output that nothing can dirty: no input affects it and it
// is declared neither time-dependent nor constant (a forgotten affects() would be a cache that is
// computed once and never refreshed).
#include "test_nodes.h"

#include <gtest/gtest.h>

namespace furrow::graph {
namespace {

std::string registrationError(const std::function<void(Registry&)>& add) {
  Registry registry;
  try {
    add(registry);
  } catch (const GraphError& e) { return e.what(); }
  return "";
}

// "total" is affected by x; "stale" by nothing: the mistake under test.
struct ForgottenAffects final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("x", 0.0);
    t.output("total", ValueType::Double);
    t.output("stale", ValueType::Double);
    t.affects({"x"}, {"total"});
  }
  void compute(ComputeContext& c) const override {
    c.set("total", c.get<double>("x"));
    c.set("stale", c.get<double>("x"));
  }
};

// Counts its computes, so a test can see a constant output computed once.
struct VersionNode final : Node {
  static inline int computes = 0;
  static void declare(NodeTypeBuilder& t) {
    t.input("x", 0.0);
    t.output("twice", ValueType::Double);
    t.output("version", ValueType::String);
    t.affects({"x"}, {"twice"});
    t.constant({"version"});
  }
  void compute(ComputeContext& c) const override {
    if (c.isRequested("version")) {
      ++computes;
      c.set("version", std::string("v7"));
      return;
    }
    c.set("twice", 2 * c.get<double>("x"));
  }
};

struct ConstantButAffected final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("x", 0.0);
    t.output("y", ValueType::Double);
    t.affects({"x"}, {"y"});
    t.constant({"y"});
  }
  void compute(ComputeContext& c) const override { c.set("y", c.get<double>("x")); }
};

struct ConstantButTimed final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.output("y", ValueType::Double);
    t.timeDependent({"y"});
    t.constant({"y"});
  }
  void compute(ComputeContext& c) const override { c.set("y", c.context().time); }
};

// An output with no input at all but the time: accepted as time-dependent.
struct Clock final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.output("seconds", ValueType::Double);
    t.timeDependent({"seconds"});
  }
  void compute(ComputeContext& c) const override { c.set("seconds", c.context().time); }
};

TEST(NodeTypeContract, OutputThatNoInputAffectsIsRefusedNamingTypeAndOutput) {
  const std::string message = registrationError([](Registry& r) { r.add<ForgottenAffects>("forgetful", 1); });
  EXPECT_NE(message.find("node type 'forgetful' output 'stale'"), std::string::npos) << message;
  EXPECT_NE(message.find("no input affects it"), std::string::npos) << message;
  EXPECT_EQ(message.find("'total'"), std::string::npos) << message;  // the correct output is not blamed
}

TEST(NodeTypeContract, RefusedTypeIsNotRegistered) {
  Registry registry;
  EXPECT_THROW(registry.add<ForgottenAffects>("forgetful", 1), GraphError);
  EXPECT_EQ(registry.find("forgetful"), nullptr);
}

TEST(NodeTypeContract, ConstantOrTimeDependentOutputsAreAccepted) {
  Registry registry;
  registry.add<VersionNode>("version", 1);
  registry.add<Clock>("clock", 1);
  const Json described = registry.require("version").describe();
  ASSERT_TRUE(described.contains("constant"));
  EXPECT_EQ(described["constant"], Json::array({"version"}));
  EXPECT_EQ(registry.require("clock").describe()["timeDependent"], Json::array({"seconds"}));
  EXPECT_FALSE(registry.require("clock").describe().contains("constant"));
}

TEST(NodeTypeContract, ConstantOutputIsComputedOnceAndEditsDoNotDirtyIt) {
  Registry registry;
  registry.add<VersionNode>("version", 1);
  Graph g(registry);
  g.addNode("version", "v");
  VersionNode::computes = 0;
  EXPECT_EQ(g.get<std::string>("v.version"), "v7");
  g.setValue("v.x", 3.0);
  EXPECT_EQ(g.get<double>("v.twice"), 6.0);
  EXPECT_EQ(g.get<std::string>("v.version"), "v7");
  EXPECT_EQ(VersionNode::computes, 1);
}

TEST(NodeTypeContract, ConstantMayNotAlsoBeAffectedOrTimeDependent) {
  const std::string affected = registrationError([](Registry& r) { r.add<ConstantButAffected>("both", 1); });
  EXPECT_NE(affected.find("node type 'both' output 'y' is declared constant but an input affects it"), std::string::npos)
      << affected;
  const std::string timed = registrationError([](Registry& r) { r.add<ConstantButTimed>("timed", 1); });
  EXPECT_NE(timed.find("node type 'timed' output 'y' is declared constant but is also time-dependent"), std::string::npos)
      << timed;
}

TEST(NodeTypeContract, ConstantNamingAnInputIsRefused) {
  struct ConstantInput final : Node {
    static void declare(NodeTypeBuilder& t) {
      t.input("x", 0.0);
      t.constant({"x"});
    }
    void compute(ComputeContext&) const override {}
  };
  const std::string message = registrationError([](Registry& r) { r.add<ConstantInput>("constantInput", 1); });
  EXPECT_NE(message.find("node type 'constantInput' plug 'x': no such output"), std::string::npos) << message;
}

}  // namespace
}  // namespace furrow::graph
