#pragma once
// The steps of mergeRegions (merge_regions.h): clip a group's region mesh to its chart, and cut
// a chart's base triangles around its groups. Private to furrow_merge.
#include "geometry_2d.h"

#include "furrow/mesh/types.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"
#include "furrow/region/remesh_region.h"

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace furrow::merge::detail {

using Edge = std::array<int, 2>;

// Undirected edges (lo, hi) used by exactly one of the triangles with keep[f] != 0, sorted.
std::vector<Edge> boundaryEdges(const mesh::Triangles& triangles, const std::vector<char>& keep);

// Segments of every boundary loop of a chart.
std::vector<Segment2> chartBoundarySegments(const mesh::Uvs& uvs, const mesh::UvChart& chart);

struct GroupWork {
  int chart = -1;
  double h = 0;                                           // median UV length of the region's boundary edges
  std::vector<std::optional<mesh::UvLocation>> location;  // per region vertex: base triangle in the chart
  std::vector<char> keep_triangle;                        // per region triangle
  std::vector<char> keep_vertex;                          // per region vertex: used by a kept triangle
  std::vector<Edge> boundary;                             // kept mesh's boundary edges (region vertex ids)
  std::vector<Edge> exposed;                              // the part of `boundary` the clip made
  int clipped_triangles = 0;
  Box box;                                        // UV box of the kept triangles
  std::shared_ptr<const mesh::UvLocator> inside;  // point location in the kept triangles (shared by a renumbered copy)
};

// The base triangles around the ends of a chart's slits: a vertex of the chart's border whose two
// border edges are one 3-D edge (a seam that ends inside the chart; in UV the chart wraps round the
// vertex, opened along that edge). Near such a vertex the band could only fan from a region
// vertex to both UV copies of the seam's next vertex, and the two band triangles would be one
// triangle in 3-D (a doubled triangle, a non-manifold edge after welding: found on the sample
// body by tests/nodes/drawn_strokes_rig_test.cpp). So the merge keeps these fans whole.
struct SlitFans {
  std::vector<std::array<Vec2, 3>> triangles;  // UV corners of every triangle at a slit end
  SegmentGrid edges;                           // their edges
};
SlitFans slitFans(const mesh::TriangleMesh& base, const mesh::UvCharts& charts, int chart);

// Clip: drops region triangles that leave chart `work.chart` or come closer than `margin` (UV)
// to its boundary, or closer than `fan_clearance` to a slit fan (or inside one), then triangles
// at vertices where the kept part would touch itself only at that vertex. full_boundary:
// boundaryEdges of all of rm's triangles. Fills every field of `work` but chart (input) and h
// (input).
void clipToChart(const region::RegionMesh& rm, const std::vector<Edge>& full_boundary, const mesh::UvLocator& base_locator,
                 const SegmentGrid& chart_boundary, double margin, const SlitFans& fans, double fan_clearance, GroupWork& work);

// Cut: the base triangles of the group's chart that overlap its kept region or come closer than
// cut_margin * h to it, ascending. Depends on this group alone: the merge removes the union.
std::vector<int> cutTrianglesOfGroup(const mesh::TriangleMesh& base, const std::vector<int>& triangle_chart,
                                     const region::RegionMesh& rm, const GroupWork& work, double cut_margin);

}  // namespace furrow::merge::detail
