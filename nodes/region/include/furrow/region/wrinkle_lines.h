#pragma once
// Wrinkle lines (paper section 3.1): data, validation, snapping, junctions and groups.
//
// A wrinkle line is a polyline drawn in UV space. Its profile parameters (a0, h0, reach A, taper)
// are in MODEL units; sigma (model length per UV length around the line) converts them to UV,
// so the line's region is built in UV with radius A / sigma, and sigma_along converts arc lengths
// along it (docs/method.md#units-and-sigma).
// Method: docs/method.md#wrinkle-lines-and-stroke-cleaning
#include <Eigen/Core>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace furrow::region {

struct WrinkleLine {
  std::string name;
  std::vector<Eigen::Vector2d> points;  // UV polyline, >= 2 points
  double a0 = 0.0;                      // rest half-width (model units), > 0
  double h0 = 0.0;                      // rest depth (model units), >= 0
  std::optional<double> reach;          // A (model units), > 2 a0; default 20/3 a0 (volume-preserving)
  double taper = 0.0;                   // depth taper length at free ends (model units), >= 0
  std::string joint;                    // name of the driving joint ("" = none)
  std::string parentJoint;              // the joint it bends against ("" = the skeleton's parent)
  double gain = 1.0;                    // driver gain g >= 0: S_eff = 1 - g (1 - S)
  double depthLimit = 0.0;              // smooth depth limit (model units), 0 = none
  double sigma = 1.0;                   // UV-to-model scale around the line (model length / UV length), > 0
  // UV-to-model scale along the line (its 3-D length / its UV length); 0 = sigma. Measured on the
  // base mesh by wrinkleLines (rig/line_scale.h), where the UV layout may stretch one way more
  // than the other; a record's own "sigma" sets both.
  double sigma_along = 0.0;
};

double reachModel(const WrinkleLine& line);  // A, model units
inline double reachUv(const WrinkleLine& l) { return reachModel(l) / l.sigma; }
inline double halfWidthUv(const WrinkleLine& l) { return l.a0 / l.sigma; }
// Model length per UV length along the line: arc lengths of its points, stations and feet.
inline double alongScale(const WrinkleLine& l) { return l.sigma_along > 0 ? l.sigma_along : l.sigma; }

// True when `a` and `b` agree in every field a region (buildRegion), its mesh (remeshRegion) and
// the merge (mergeRegions: chart and error messages) read from the line set a region was built
// from: name, points (exactly), a0, reach (as authored: unset differs from an explicit value) and
// sigma. A region built from `b` is then valid for `a` (VoronoiRegion reuses it; mergeRegions
// accepts it beside the current set). The fields read only from the current set downstream (h0,
// taper, joint, parentJoint, gain, depthLimit: solver, driver, deformer; sigma_along: the merge's
// and the stations' arc lengths) are not compared, so editing them rebuilds no region. Exact
// comparison: NaN never compares equal. Pure.
inline bool sameRegionInputs(const WrinkleLine& a, const WrinkleLine& b) {
  return a.name == b.name && a.points == b.points && a.a0 == b.a0 && a.reach == b.reach && a.sigma == b.sigma;
}

// Bad input. The message names the line (by name and index) and the point or field at fault.
struct LineError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The UV chart lines must stay in: an axis-aligned rectangle (default [0,1]^2) or, when `polygon`
// is non-empty, that simple polygon (boundary inclusive).
struct UvChart {
  Eigen::Vector2d min{0.0, 0.0};
  Eigen::Vector2d max{1.0, 1.0};
  std::vector<Eigen::Vector2d> polygon;
  bool contains(const Eigen::Vector2d& p) const;
};

struct LineValidationOptions {
  UvChart chart;
  // UV distance under which a line end snaps onto another line's end (both move to the first
  // end in line order) or onto another line's interior (the end moves onto it and the other
  // line's segment is split there: a T-junction). Default 1e-4 (0.1 px of a 1k texture).
  // Must be finite, >= 0 and <= 0.1 of the chart diagonal.
  double snap_tolerance = 1e-4;
  // Stroke cleaning tolerance as a fraction of each line's a0 (model units; the UV tolerance is
  // simplify_tolerance * a0 / sigma): the cleaned line stays within it of the drawn stroke
  // (clean_strokes.h). Default 1/20; 0 drops only duplicates and exactly collinear points.
  // Must be finite and in [0, 0.5].
  double simplify_tolerance = 1.0 / 20.0;
  // Points per drawn line above this are refused (naming the count) before any work.
  int max_points_per_line = 1'000'000;
};

// How a line end was attached to another line during validation.
struct Junction {
  enum class Kind { SharedEnd, TJunction, Crossing };
  Kind kind;
  int line = -1;        // line whose end (or, for Crossing, whose segment) is involved
  int other_line = -1;  // the line it attaches to
  Eigen::Vector2d point{0.0, 0.0};
};

// Lines after validation. Points of `lines` are "noded": every crossing, T-junction and shared
// end is an explicit vertex of every line through it, so no two segments cross in their
// interiors. Segment ids used everywhere downstream refer to these noded points.
struct LineSet {
  std::vector<WrinkleLine> lines;
  std::vector<std::vector<int>> source_index;  // per line, per point: input point index, -1 if inserted
  std::vector<Junction> junctions;
  std::vector<int> group_of_line;
  // Lines that touch, or whose regions could overlap (distance < reach_i + reach_j, in UV), form
  // one group. Groups are ordered by their smallest line id; line ids ascend within a group.
  std::vector<std::vector<int>> groups;
  // Stroke cleaning, per line: the largest distance (MODEL units) of a drawn point (after
  // snapping) from the cleaned segment that replaces it, and how many drawn points were dropped.
  std::vector<double> max_deviation;
  std::vector<int> dropped_points;
};

// Validates, snaps, cleans, nodes and groups `lines`, in this order:
//   1. checks (below), all before any work;
//   2. ends snap onto earlier ends, then onto other lines' vertices or segment interiors
//      (T-junctions: the foot becomes a vertex of the other line);
//   3. stroke cleaning (cleanStroke, tolerance simplify_tolerance * a0 / sigma UV) with the ends,
//      the T-junction feet, every point shared with another line and every point a line meets
//      twice kept fixed;
//   4. crossings become shared vertices of both lines;
//   5. overlap check, groups.
// Errors (LineError naming the line by name and index, and the field or point): fewer than 2
// points or more than max_points_per_line; a non-finite coordinate or parameter; a line of zero
// length (all points coincide); a point outside the chart; a0 <= 0; h0 < 0; reach <= 2 a0;
// taper < 0; sigma <= 0; gain < 0 or > 100; depthLimit < 0; magnitudes out of scale with the
// chart (diagonal D, UV): a0 / sigma < 1e-6 D or > D / 2, reach / sigma > D, taper / sigma > D, h0 > reach,
// depthLimit > reach; empty or duplicate names; two lines that overlap (collinear segments, or
// closer than 1/20 of the smaller half-width over a stretch longer than 4 times the larger
// half-width: both lines named); a segment that collapses after snapping. Consecutive duplicate
// points, collinear runs and tiny segments are NOT errors: cleaning removes them.
// Complexity: O(n log n) expected for n points spread evenly (uniform grid), O(n^2) worst case.
LineSet validateLines(std::vector<WrinkleLine> lines, const LineValidationOptions& options = {});

}  // namespace furrow::region
