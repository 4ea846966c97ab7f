// A sample Furrow node plugin: one node type, "smoothstep", registered from a shared library.
#include <furrow/graph/furrow_graph.h>

#include <algorithm>

namespace {

using namespace furrow::graph;

// Hermite smoothstep of x between edge0 and edge1: a typical helper for shaping driver curves.
class SmoothstepNode final : public Node {
 public:
  static void declare(NodeTypeBuilder& t) {
    t.doc("Smooth Hermite step of x from edge0 to edge1 (0 below, 1 above).");
    t.input("x", 0.0).doc("Value to shape.");
    t.input("edge0", 0.0).doc("Where the step starts.");
    t.input("edge1", 1.0).doc("Where the step ends; must differ from edge0.");
    t.output("out", ValueType::Double).doc("The stepped value, in [0, 1].");
    t.affects({"x", "edge0", "edge1"}, {"out"});
  }
  void compute(ComputeContext& c) const override {
    const double e0 = c.get<double>("edge0"), e1 = c.get<double>("edge1");
    if (e0 == e1) throw std::invalid_argument("edge0 and edge1 are equal");
    const double t = std::clamp((c.get<double>("x") - e0) / (e1 - e0), 0.0, 1.0);
    c.set("out", t * t * (3 - 2 * t));
  }
};

void initialize(Registry& registry) { registry.add<SmoothstepNode>("smoothstep", 1); }

}  // namespace

FURROW_PLUGIN("furrowSamplePlugin", "1.0", initialize)
