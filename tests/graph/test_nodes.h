#pragma once
// Node types that exist only in the tests: small arithmetic and probes for laziness, errors,
// time and objects.
#include "furrow/graph/furrow_graph.h"

#include <cmath>

namespace furrow::graph::testing {

struct AddNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.doc("a + b");
    t.input("a", 0.0).doc("first term");
    t.input("b", 0.0).doc("second term");
    t.output("sum", ValueType::Double).doc("a + b");
    t.affects({"a", "b"}, {"sum"});
  }
  void compute(ComputeContext& c) const override { c.set("sum", c.get<double>("a") + c.get<double>("b")); }
};

struct MultiplyNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("x", 1.0);
    t.input("factor", 2.0).range(-100.0, 100.0);
    t.output("product", ValueType::Double);
    t.affects({"x", "factor"}, {"product"});
  }
  void compute(ComputeContext& c) const override { c.set("product", c.get<double>("x") * c.get<double>("factor")); }
};

// Throws on a zero divisor, so tests can put a node in an error state and recover.
struct DivideNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("x", 1.0);
    t.input("divisor", 1.0);
    t.output("quotient", ValueType::Double);
    t.affects({"x", "divisor"}, {"quotient"});
  }
  void compute(ComputeContext& c) const override {
    const double d = c.get<double>("divisor");
    if (d == 0.0) throw std::invalid_argument("division by zero");
    c.set("quotient", c.get<double>("x") / d);
  }
};

// Reads only the selected input: the other branch must never be computed.
struct SwitchNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("useSecond", false);
    t.input("first", 0.0);
    t.input("second", 0.0);
    t.output("out", ValueType::Double);
    t.affects({"useSecond", "first", "second"}, {"out"});
  }
  void compute(ComputeContext& c) const override {
    c.set("out", c.get<bool>("useSecond") ? c.get<double>("second") : c.get<double>("first"));
  }
};

// Two outputs from one compute, and an input that affects only one of them.
struct SplitNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("x", 0.0);
    t.input("offset", 0.0);
    t.output("twice", ValueType::Double);
    t.output("shifted", ValueType::Double);
    t.affects({"x"}, {"twice", "shifted"});
    t.affects({"offset"}, {"shifted"});
  }
  void compute(ComputeContext& c) const override {
    const double x = c.get<double>("x");
    c.set("twice", 2.0 * x);
    c.set("shifted", x + c.get<double>("offset"));
  }
};

struct TimeNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("scale", 1.0);
    t.output("value", ValueType::Double);
    t.affects({"scale"}, {"value"});
    t.timeDependent({"value"});
  }
  void compute(ComputeContext& c) const override { c.set("value", c.context().frame * c.get<double>("scale")); }
};

struct Samples final : Object {
  std::vector<double> values;
  std::string_view typeName() const override { return "Samples"; }
};

// Produces an immutable object; SumSamples reads it without copying.
struct MakeSamplesNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("count", Int(3)).range(0, 1e6);
    t.input("label", "samples").doc("a free string");
    t.input("file", "").path();
    t.input("mode", "linear").choices({"linear", "square"});
    t.input("weights", std::vector<Vec3>{});
    t.input("orientation", Quat::Identity());
    t.input("record", Json::object());
    t.objectOutput("samples", "Samples");
    t.output("resolved", ValueType::String);
    t.affects({"count", "mode"}, {"samples"});
    t.affects({"file"}, {"resolved"});
  }
  void compute(ComputeContext& c) const override {
    if (c.isRequested("resolved")) {
      c.set("resolved", c.resolvePath(c.get<std::string>("file")).string());
      return;
    }
    auto samples = std::make_shared<Samples>();
    const bool square = c.get<std::string>("mode") == "square";
    for (Int i = 0; i < c.get<Int>("count"); ++i) samples->values.push_back(square ? double(i * i) : double(i));
    c.set("samples", ObjectPtr(samples));
  }
};

struct SumSamplesNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.objectInput("samples", "Samples");
    t.output("sum", ValueType::Double);
    t.output("address", ValueType::Int);
    t.affects({"samples"}, {"sum", "address"});
  }
  void compute(ComputeContext& c) const override {
    auto samples = c.getObject<Samples>("samples");
    double sum = 0;
    for (double v : samples->values) sum += v;
    c.set("sum", sum);
    c.set("address", Int(reinterpret_cast<std::intptr_t>(samples.get())));
  }
};

// Version 2 renamed "gain" to "factor"; its migration rewrites version-1 files.
struct ScaleNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.input("x", 0.0);
    t.input("factor", 1.0);
    t.output("out", ValueType::Double);
    t.affects({"x", "factor"}, {"out"});
    t.migration([](int from, Json& values) {
      if (from < 2 && values.contains("gain")) {
        values["factor"] = values["gain"];
        values.erase("gain");
      }
    });
  }
  void compute(ComputeContext& c) const override { c.set("out", c.get<double>("x") * c.get<double>("factor")); }
};

inline void registerTestNodes(Registry& r) {
  r.add<AddNode>("add", 1);
  r.add<MultiplyNode>("multiply", 1);
  r.add<DivideNode>("divide", 1);
  r.add<SwitchNode>("switch", 1);
  r.add<SplitNode>("split", 1);
  r.add<TimeNode>("time", 1);
  r.add<MakeSamplesNode>("makeSamples", 1);
  r.add<SumSamplesNode>("sumSamples", 1);
  r.add<ScaleNode>("scale", 2);
}

inline const Registry& testRegistry() {
  static const Registry registry = [] {
    Registry r;
    registerTestNodes(r);
    return r;
  }();
  return registry;
}

}  // namespace furrow::graph::testing
