#pragma once
// WrinkleLines ("wrinkleLines", version 1): the rig's wrinkle lines, validated and grouped.
//
// Reads:    lines (JSON array, one record per line: the fields of furrow/region/line_fields.h,
//           kLineFields, which also gives nodes/region/line_record.schema.json and README.md's
//           "Wrinkle lines" table), mesh (optional base
//           Mesh: when connected, each line's UV-to-model scale sigma is measured on it and every
//           point must lie in one of its UV charts), sigma (the scale used without a mesh, for
//           lines that give none), chartMin/chartMax (the UV chart without a mesh),
//           snapTolerance (UV distance under which line ends snap together or onto a line),
//           simplifyTolerance (stroke cleaning tolerance, a fraction of each line's a0, default
//           1/20: drawn points within it of the cleaned line are dropped; clean_strokes.h).
//           stationSpacing / junctionBlend (where each line's depth is sampled: at most
//           stationSpacing reaches apart, and junctionBlend a0 either side of every point where
//           lines meet; furrow/region/line_stations.h).
//           With a mesh, the lines of one group share one scale (the length-weighted mean of
//           their measured ones), so a group's region is one offset distance in UV.
// Computes: lineSet (a LineSet object: noded lines, junctions, groups), groupCount, lineNames,
//           lineSigma (per line), anisotropy (per line; 1 = conformal UV layout), lineDeviation
//           (per line: largest distance, model units, of a drawn point from the cleaned line),
//           droppedPoints (per line: drawn points removed by cleaning), stationLine / stationArc
//           (per depth station: its line and arc length, model units; the lineSet carries them
//           for the drivers, the solver and the deformer), from
//           furrow::region::validateLines and furrow::rig::estimateLineScale.
// Affects:  every input affects every output.
// Errors:   everything validateLines refuses (wrinkle_lines.h: the line and the field or point
//           at fault, magnitudes out of scale with the chart, overlapping lines), unknown keys in
//           a line record; with a mesh, also everything merge would refuse later: a point
//           (drawn or junction) outside every UV triangle of the mesh (even 0.0003 UV outside),
//           a line across two UV charts, a group whose lines lie in different charts.
// Warnings: lines on a strongly anisotropic UV layout (> 1.5), whose widths across the line are
//           off by that factor.
// Threading: compute is const and stateless; one compute per graph at a time (graph.h).
#include <furrow/graph/node.h>

namespace furrow::nodes {

struct MeshObject;
struct LineSetObject;

class WrinkleLines final : public graph::Node {
 public:
  // The plugs, in declaration order (graph/plug.h).
  struct Plugs {
    static constexpr graph::Input<graph::Json> lines{"lines"};
    static constexpr graph::ObjectInput<MeshObject> mesh{"mesh"};
    static constexpr graph::Input<double> sigma{"sigma"};
    static constexpr graph::Input<graph::Vec2> chartMin{"chartMin"};
    static constexpr graph::Input<graph::Vec2> chartMax{"chartMax"};
    static constexpr graph::Input<double> snapTolerance{"snapTolerance"};
    static constexpr graph::Input<double> simplifyTolerance{"simplifyTolerance"};
    static constexpr graph::Input<double> stationSpacing{"stationSpacing"};
    static constexpr graph::Input<double> junctionBlend{"junctionBlend"};
    static constexpr graph::ObjectOutput<LineSetObject> lineSet{"lineSet"};
    static constexpr graph::Output<graph::Int> groupCount{"groupCount"};
    static constexpr graph::Output<std::vector<std::string>> lineNames{"lineNames"};
    static constexpr graph::Output<std::vector<double>> lineSigma{"lineSigma"};
    static constexpr graph::Output<std::vector<double>> anisotropy{"anisotropy"};
    static constexpr graph::Output<std::vector<double>> lineDeviation{"lineDeviation"};
    static constexpr graph::Output<std::vector<graph::Int>> droppedPoints{"droppedPoints"};
    static constexpr graph::Output<std::vector<graph::Int>> stationLine{"stationLine"};
    static constexpr graph::Output<std::vector<double>> stationArc{"stationArc"};
  };
  static void declare(graph::NodeTypeBuilder& type);
  void compute(graph::ComputeContext& context) const override;
};

}  // namespace furrow::nodes
