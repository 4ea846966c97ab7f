// Typed plug handles (graph/plug.h): a type declared through handles is the type declared by
// name; get / set / previous / isRequested through handles read and write the same plugs; and
// what a handle's type forbids does not compile (checked with requires-expressions).
#include "furrow/graph/furrow_graph.h"

#include <gtest/gtest.h>

#include <concepts>
#include <utility>

namespace furrow::graph {
namespace {

struct Tally final : Object {
  std::vector<double> values;
  static constexpr std::string_view kTypeName = "Tally";
  std::string_view typeName() const override { return kTypeName; }
};

// Every kind of plug and declaration, by name.
struct ByName final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.doc("every plug kind");
    t.input("count", Int(3)).range(0, 1e6).doc("how many");
    t.input("gain", 1.0).minimum(0.0);
    t.input("enabled", true);
    t.input("mode", "linear").choices({"linear", "square"});
    t.input("file", "").path();
    t.input("weights", std::vector<Vec3>{});
    t.input("orientation", Quat::Identity());
    t.input("record", Json::object());
    t.input("noise", 0.0).allowNonFinite();
    t.objectInput("tally", "Tally").doc("a tally");
    t.objectInput("anything", "");
    t.objectOutput("result", "Tally");
    t.output("total", ValueType::Double);
    t.output("names", ValueType::StringArray);
    t.output("clock", ValueType::Double);
    t.output("version", ValueType::String);
    t.affects({"count", "gain", "enabled", "mode", "weights", "orientation", "record", "noise", "tally", "anything"},
              {"result", "total", "names"});
    t.affects({"file", "gain"}, {"clock"});
    t.timeDependent({"clock"});
    t.constant({"version"});
  }
  void compute(ComputeContext&) const override {}
};

// The same type through handles.
struct ByHandle final : Node {
  struct Plugs {
    static constexpr Input<Int> count{"count"};
    static constexpr Input<double> gain{"gain"};
    static constexpr Input<bool> enabled{"enabled"};
    static constexpr Input<std::string> mode{"mode"};
    static constexpr Input<std::string> file{"file"};
    static constexpr Input<std::vector<Vec3>> weights{"weights"};
    static constexpr Input<Quat> orientation{"orientation"};
    static constexpr Input<Json> record{"record"};
    static constexpr Input<double> noise{"noise"};
    static constexpr ObjectInput<Tally> tally{"tally"};
    static constexpr ObjectInput<Object> anything{"anything"};
    static constexpr ObjectOutput<Tally> result{"result"};
    static constexpr Output<double> total{"total"};
    static constexpr Output<std::vector<std::string>> names{"names"};
    static constexpr Output<double> clock{"clock"};
    static constexpr Output<std::string> version{"version"};
  };
  static void declare(NodeTypeBuilder& t) {
    t.doc("every plug kind");
    t.input(Plugs::count, 3).range(0, 1e6).doc("how many");
    t.input(Plugs::gain, 1).minimum(0.0);  // the default converts to the handle's type
    t.input(Plugs::enabled, true);
    t.input(Plugs::mode, "linear").choices({"linear", "square"});
    t.input(Plugs::file, "").path();
    t.input(Plugs::weights, {});
    t.input(Plugs::orientation, Quat::Identity());
    t.input(Plugs::record, Json::object());
    t.input(Plugs::noise, 0.0).allowNonFinite();
    t.objectInput(Plugs::tally).doc("a tally");
    t.objectInput(Plugs::anything);
    t.objectOutput(Plugs::result);
    t.output(Plugs::total);
    t.output(Plugs::names);
    t.output(Plugs::clock);
    t.output(Plugs::version);
    t.affects({Plugs::count, Plugs::gain, Plugs::enabled, Plugs::mode, Plugs::weights, Plugs::orientation, Plugs::record,
               Plugs::noise, Plugs::tally, Plugs::anything},
              {Plugs::result, Plugs::total, Plugs::names});
    t.affects({Plugs::file, Plugs::gain}, {Plugs::clock});
    t.timeDependent({Plugs::clock});
    t.constant({Plugs::version});
  }
  void compute(ComputeContext&) const override {}
};

TEST(TypedPlugs, DeclareTheSameTypeAsNames) {
  Registry registry;
  registry.add<ByName>("node", 1);
  Registry typed;
  typed.add<ByHandle>("node", 1);
  EXPECT_EQ(registry.require("node").describe().dump(), typed.require("node").describe().dump());
  const NodeType& t = typed.require("node");
  EXPECT_EQ(t.plugs()[static_cast<size_t>(t.findPlug("count"))].type, ValueType::Int);
  EXPECT_EQ(t.plugs()[static_cast<size_t>(t.findPlug("gain"))].type, ValueType::Double);
  EXPECT_EQ(t.plugs()[static_cast<size_t>(t.findPlug("tally"))].objectType, "Tally");
  EXPECT_EQ(t.plugs()[static_cast<size_t>(t.findPlug("anything"))].objectType, "");
}

// Makes a Tally of `count` values (0, 1, ...) and counts its own computes through previous().
struct MakeTally final : Node {
  struct Plugs {
    static constexpr Input<Int> count{"count"};
    static constexpr ObjectOutput<Tally> tally{"tally"};
    static constexpr Output<Int> computes{"computes"};
    static constexpr Output<std::string> requested{"requested"};
    static constexpr Output<Int> previousSize{"previousSize"};
  };
  static void declare(NodeTypeBuilder& t) {
    t.input(Plugs::count, 3).minimum(0);
    t.objectOutput(Plugs::tally);
    t.output(Plugs::computes);
    t.output(Plugs::requested);
    t.output(Plugs::previousSize);
    t.affects({Plugs::count}, {Plugs::tally, Plugs::computes, Plugs::requested, Plugs::previousSize});
  }
  void compute(ComputeContext& c) const override {
    const Int* before = c.previous(Plugs::computes);
    const std::shared_ptr<const Tally> old = c.previous(Plugs::tally);
    auto tally = std::make_shared<Tally>();
    for (Int i = 0; i < c.get(Plugs::count); ++i) tally->values.push_back(static_cast<double>(i));
    c.set(Plugs::tally, std::move(tally));
    c.set(Plugs::computes, before ? *before + 1 : 1);
    c.set(Plugs::requested, c.isRequested(Plugs::tally) ? "tally" : c.requested());
    c.set(Plugs::previousSize, old ? Int(old->values.size()) : Int(-1));
  }
};

// Sums a Tally; the optional object input is counted only when connected.
struct SumTally final : Node {
  struct Plugs {
    static constexpr ObjectInput<Tally> tally{"tally"};
    static constexpr ObjectInput<Tally> extra{"extra"};
    static constexpr Output<double> sum{"sum"};
  };
  static void declare(NodeTypeBuilder& t) {
    t.objectInput(Plugs::tally);
    t.objectInput(Plugs::extra).doc("optional");
    t.output(Plugs::sum);
    t.affects({Plugs::tally, Plugs::extra}, {Plugs::sum});
  }
  void compute(ComputeContext& c) const override {
    double sum = 0;
    for (double v : c.get(Plugs::tally)->values) sum += v;
    if (const auto extra = c.getOptional(Plugs::extra))
      for (double v : extra->values) sum += v;
    c.set(Plugs::sum, sum);
  }
};

const Registry& tallyRegistry() {
  static const Registry registry = [] {
    Registry r;
    r.add<MakeTally>("makeTally", 1);
    r.add<SumTally>("sumTally", 1);
    return r;
  }();
  return registry;
}

TEST(TypedPlugs, GetSetPreviousAndRequestedThroughHandles) {
  Graph g(tallyRegistry());
  g.addNode("makeTally", "make");
  g.addNode("sumTally", "sum");
  g.connect("make.tally", "sum.tally");
  EXPECT_EQ(g.get<double>("sum.sum"), 0.0 + 1.0 + 2.0);
  EXPECT_EQ(g.get<Int>("make.computes"), 1);
  EXPECT_EQ(g.get<std::string>("make.requested"), "tally");
  EXPECT_EQ(g.get<Int>("make.previousSize"), -1);  // no previous object on the first compute
  EXPECT_EQ(g.getObject<Tally>("make.tally")->values.size(), 3u);

  g.setValue("make.count", Int(5));
  EXPECT_EQ(g.get<Int>("make.computes"), 2);  // previous(Output<Int>) saw the first compute's 1
  EXPECT_EQ(g.get<std::string>("make.requested"), "computes");
  EXPECT_EQ(g.get<Int>("make.previousSize"), 3);  // previous(ObjectOutput<Tally>) the old tally
  EXPECT_EQ(g.get<double>("sum.sum"), 10.0);

  // The optional input, connected, is counted; a name-based read sees what set() wrote.
  g.connect("make.tally", "sum.extra");
  EXPECT_EQ(g.get<double>("sum.sum"), 20.0);
}

TEST(TypedPlugs, AnUnconnectedRequiredObjectInputIsAnError) {
  Graph g(tallyRegistry());
  g.addNode("sumTally", "sum");
  EXPECT_THROW(g.value("sum.sum"), ComputeError);
}

// What the handles' types forbid, as requires-expressions: each would be a compile error.
template <class Plug, class V>
concept CanSet = requires(ComputeContext& c, const Plug& plug, V v) {
  c.set(plug, std::move(v));
};
template <class Plug>
concept CanGet = requires(ComputeContext& c, const Plug& plug) {
  c.get(plug);
};
template <class In, class Out>
concept CanAffect = requires(NodeTypeBuilder& t, const In& in, const Out& out) {
  t.affects({in}, {out});
};
template <class Plug, class V>
concept CanDeclareInput = requires(NodeTypeBuilder& t, const Plug& plug, V v) {
  t.input(plug, v);
};

static_assert(CanSet<Output<double>, double>);
static_assert(!CanSet<Output<double>, std::string>, "an output takes its own type only");
static_assert(!CanSet<Output<std::string>, std::vector<double>>);
static_assert(!CanSet<Input<double>, double>, "inputs cannot be set");
static_assert(CanSet<ObjectOutput<Tally>, std::shared_ptr<Tally>>);
static_assert(!CanSet<ObjectOutput<Tally>, ObjectPtr>, "an object output takes its object type");
static_assert(!CanGet<Output<double>>, "outputs are not read through get");
static_assert(std::same_as<decltype(std::declval<ComputeContext&>().get(Input<double>{"x"})), const double&>);
static_assert(std::same_as<decltype(std::declval<ComputeContext&>().get(ObjectInput<Tally>{"t"})), std::shared_ptr<const Tally>>);
static_assert(CanAffect<Input<double>, Output<double>>);
static_assert(CanAffect<ObjectInput<Tally>, ObjectOutput<Tally>>);
static_assert(!CanAffect<Output<double>, Input<double>>, "affects takes inputs, then outputs");
static_assert(CanDeclareInput<Input<double>, double>);
static_assert(!CanDeclareInput<Input<double>, std::string>, "a default of another type");
static_assert(!CanDeclareInput<Input<std::vector<double>>, double>);
static_assert(PlugValue<double> && PlugValue<std::vector<Mat4>> && PlugValue<Json>);
static_assert(!PlugValue<float> && !PlugValue<ObjectPtr>, "value handles take Value alternatives, objects apart");

TEST(TypedPlugs, HandlesAreConstexprNames) {
  static constexpr Input<double> a{"a"};
  constexpr InputRef ref = a;
  static_assert(ref.name == "a");
  static_assert(ByHandle::Plugs::version.name == "version");
  SUCCEED();
}

}  // namespace
}  // namespace furrow::graph
