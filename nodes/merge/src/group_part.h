#pragma once
// The per-group and per-base pieces of an incremental merge (merge_regions.h). Private to
// furrow_merge.
#include "merge_steps.h"

#include "furrow/merge/merge_regions.h"

#include <array>
#include <vector>

namespace furrow::merge {

// What every group reads of the base mesh: its charts, the chart locator, per chart the grid of
// its boundary segments and its slit fans (built for every chart up front; the base is small
// beside the regions).
struct MergeBaseIndex {
  mesh::UvCharts charts;
  mesh::UvLocator locator;
  std::vector<detail::SegmentGrid> chart_boundary;
  std::vector<detail::SlitFans> slit_fans;  // per chart
  MergeBaseIndex(const mesh::TriangleMesh& base, const mesh::UvChartOptions& options);
};

// Everything the merge computes from one group alone (steps 1, 2, 3 and 6 of merge_regions.h).
struct MergeGroupPart {
  const region::Region* region = nullptr;  // what it was computed from (matched by address)
  const region::RegionMesh* mesh = nullptr;
  detail::GroupWork work;                     // chart, clip, boundary, point location
  std::vector<int> cut;                       // base triangles it removes, ascending
  std::vector<int> kept;                      // region vertices kept, ascending
  mesh::TriangleMesh lifted;                  // per kept vertex: position, normal, uv, skin
  WrinkleAttributes wrinkle;                  // per kept vertex (rest_normal unused: = normals)
  std::vector<std::array<int, 3>> triangles;  // kept region triangles (region vertex ids), oriented like the chart
};

// Computes the part of group `g` (g names the group in errors).
MergeGroupPart mergeGroupPart(const mesh::TriangleMesh& base, const MergeBaseIndex& index, const MergeGroup& group, int g,
                              const region::LineSet& lines, const MergeOptions& options);

}  // namespace furrow::merge
