#pragma once
// Step 6's skin metric (skin_distance.h): each region vertex's distance on the rest surface, and
// where it sits there. Private to furrow_merge.
//
// The region put its vertices at UV distances level * a0 / sigma from the lines. On the skin that
// is r times the level (r the local skin-to-UV scale over sigma: 0.88 - 1.25 on the sample hand),
// so the crease's edge (phi(1) = 0) and the levels that sample phi where it bends most would sit
// off their places. placeOnSkin moves each vertex along its UV offset from its foot on the line
// until its distance on the skin is its level's (the ray from the foot through the vertex, lifted
// onto the surface at 6 points out to 1.5 times the vertex's offset, its length across the line,
// corrected beside the line's corners by the distance from the line itself, inverted),
// in full within 2 a0 of the line and fading to no move at the reach (and at a clip
// edge), so the region boundary, the band and the base stay where they are. A move that would
// turn a kept region triangle over or squash it below a quarter of its UV area is halved for its
// vertices, up to four times, then undone.
#include "merge_steps.h"

#include "furrow/merge/merge_regions.h"
#include "furrow/mesh/uv_locator.h"

#include <Eigen/Core>

#include <vector>

namespace furrow::merge {

struct MergeBaseIndex;

namespace detail {

// What step 6 reads for every vertex of a group.
struct LiftInputs {
  const mesh::TriangleMesh& base;
  const MergeBaseIndex& index;
  int chart;  // the group's UV chart
  const region::RegionMesh& rm;
  const region::LineSet& lines;
  std::vector<std::vector<double>> cumulative;  // per line of the group: UV arc length at its points
  SegmentGrid fade_grid;                        // the clip edges
  const MergeOptions& options;
};

// The base triangle of the group's chart under UV point `uv` (the nearest one for a point past
// the chart's edge).
mesh::UvLocation locateInChart(const LiftInputs& in, const Eigen::Vector2d& uv);

// The UV arc length along its line of a found site's foot (segment >= 0; the merge's per-vertex
// arc length is this times the line's alongScale).
double footArcUv(const LiftInputs& in, const region::NearestSite& site);

// Region vertex i's PN weight (surface_lift.h) and clip fade in [0, 1] (0 on a clip edge, rising
// over MergeOptions::clip_fade_length), both from its region-mesh UV.
double pnWeightOf(const LiftInputs& in, long i);
double clipFadeOf(const LiftInputs& in, long i);

struct SkinPlacement {
  std::vector<Eigen::Vector2d> uv;  // per kept vertex (part.kept order): where it sits
  std::vector<double> distance;     // its distance on the skin there
};

// The kept vertices `kept` (ascending region vertex ids) placed on the skin; `keep_triangle` per
// region triangle. With MergeOptions::profile_distance = Uv, every vertex stays where it is.
SkinPlacement placeOnSkin(const LiftInputs& in, const std::vector<int>& kept, const std::vector<char>& keep_triangle);

}  // namespace detail
}  // namespace furrow::merge
