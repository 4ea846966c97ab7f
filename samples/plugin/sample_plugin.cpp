// A sample Furrow node plugin: one node type, "smoothstep", registered from a shared library.
#include <furrow/graph/furrow_graph.h>

#include <algorithm>

namespace {

using namespace furrow::graph;

// Hermite smoothstep of x between edge0 and edge1: a typical helper for shaping driver curves.
class SmoothstepNode final : public Node {
 public:
  // The plugs, declared once (furrow/graph/plug.h): declare and compute use these handles, so a
  // misspelt plug or a value of the wrong type does not compile.
  struct Plugs {
    static constexpr Input<double> x{"x"};
    static constexpr Input<double> edge0{"edge0"};
    static constexpr Input<double> edge1{"edge1"};
    static constexpr Output<double> out{"out"};
  };

  static void declare(NodeTypeBuilder& t) {
    t.doc("Smooth Hermite step of x from edge0 to edge1 (0 below, 1 above).");
    t.input(Plugs::x, 0.0).doc("Value to shape.");
    t.input(Plugs::edge0, 0.0).doc("Where the step starts.");
    t.input(Plugs::edge1, 1.0).doc("Where the step ends; must differ from edge0.");
    t.output(Plugs::out).doc("The stepped value, in [0, 1].");
    t.affects({Plugs::x, Plugs::edge0, Plugs::edge1}, {Plugs::out});
  }
  void compute(ComputeContext& c) const override {
    const double e0 = c.get(Plugs::edge0), e1 = c.get(Plugs::edge1);
    if (e0 == e1) throw std::invalid_argument("edge0 and edge1 are equal");
    const double t = std::clamp((c.get(Plugs::x) - e0) / (e1 - e0), 0.0, 1.0);
    c.set(Plugs::out, t * t * (3 - 2 * t));
  }
};

void initialize(Registry& registry) { registry.add<SmoothstepNode>("smoothstep", 1); }

}  // namespace

FURROW_PLUGIN("furrowSamplePlugin", "1.0", initialize)
