// Node types for the C API test, loaded through furrow_load_plugin: one input of every value
// kind the C API sets, echoed to outputs; a failing/warning node; a time-dependent output.
#include <furrow/graph/furrow_graph.h>
#include <furrow/graph/plugin.h>

using namespace furrow::graph;

namespace {

// Echoes every input to the output of the same name + "Out"; y = 2 x (for chains and cycles).
struct ProbeNode final : Node {
  static constexpr const char* kEchoed[] = {"flag",      "count",   "x",   "label",  "uv",     "point",  "color", "orientation",
                                            "transform", "weights", "ids", "points", "record", "joints", "mode",  "unit"};
  static void declare(NodeTypeBuilder& t) {
    t.doc("Echoes its inputs (C API test).");
    t.input("flag", false).doc("a bool");
    t.input("count", Int(3)).doc("an int");
    t.input("x", 1.5).doc("a double");
    t.input("label", "probe").doc("a string");
    t.input("uv", Vec2(0.25, 0.5));
    t.input("point", Vec3(1, 2, 3));
    t.input("color", Vec4(0.1, 0.2, 0.3, 1.0));
    t.input("orientation", Quat::Identity());
    t.input("transform", Mat4(Mat4::Identity()));
    t.input("weights", std::vector<double>{0.5, 0.25});
    t.input("ids", std::vector<Int>{7, 8, 9});
    t.input("points", std::vector<Vec3>{});
    t.input("record", Json::object());
    t.input("joints", Json::object()).doc("like a pose node's joints");
    t.input("mode", "linear").choices({"linear", "square"});
    t.input("unit", 0.5).range(0.0, 1.0);
    t.input("file", "").path();
    std::vector<std::string> inputs, outputs;
    for (const char* name : kEchoed) {
      inputs.push_back(name);
      outputs.push_back(std::string(name) + "Out");
    }
    t.output("flagOut", ValueType::Bool);
    t.output("countOut", ValueType::Int);
    t.output("xOut", ValueType::Double);
    t.output("labelOut", ValueType::String);
    t.output("uvOut", ValueType::Vec2);
    t.output("pointOut", ValueType::Vec3);
    t.output("colorOut", ValueType::Vec4);
    t.output("orientationOut", ValueType::Quat);
    t.output("transformOut", ValueType::Mat4);
    t.output("weightsOut", ValueType::DoubleArray);
    t.output("idsOut", ValueType::IntArray);
    t.output("pointsOut", ValueType::Vec3Array);
    t.output("recordOut", ValueType::Json);
    t.output("jointsOut", ValueType::Json);
    t.output("modeOut", ValueType::String);
    t.output("unitOut", ValueType::Double);
    t.output("y", ValueType::Double).doc("2 x");
    t.output("names", ValueType::StringArray).doc("label, mode");
    t.objectOutput("token", "Token");
    t.output("frame", ValueType::Double).doc("the context's frame");
    inputs.push_back("file");
    t.affects(inputs, outputs);
    t.affects({"x"}, {"y"});
    t.affects({"label", "mode"}, {"names"});
    t.affects({"count"}, {"token"});
    t.timeDependent({"frame"});
  }
  void compute(ComputeContext& c) const override {
    for (const char* name : kEchoed) c.set(std::string(name) + "Out", c.input(name));
    c.set("y", 2.0 * c.get<double>("x"));
    c.set("names", std::vector<std::string>{c.get<std::string>("label"), c.get<std::string>("mode")});
    struct Token final : Object {
      std::string_view typeName() const override { return "Token"; }
    };
    c.set("token", ObjectPtr(std::make_shared<Token>()));
    c.set("frame", c.context().frame);
  }
};

// Fails while `fail` is set; warns otherwise.
struct FailNode final : Node {
  static void declare(NodeTypeBuilder& t) {
    t.doc("Fails on demand (C API test).");
    t.input("fail", true);
    t.output("out", ValueType::Double);
    t.affects({"fail"}, {"out"});
  }
  void compute(ComputeContext& c) const override {
    if (c.get<bool>("fail")) throw std::runtime_error("asked to fail");
    c.warn("computed while not failing");
    c.set("out", 1.0);
  }
};

void initialize(Registry& registry) {
  registry.add<ProbeNode>("cProbe", 1);
  registry.add<FailNode>("cFail", 1);
}

}  // namespace

FURROW_PLUGIN("cApiTestNodes", "1.0", initialize)
