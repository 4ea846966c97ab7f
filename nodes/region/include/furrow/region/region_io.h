#pragma once
// Writing regions and their meshes: JSON for other tools, SVG pictures like the paper's Fig. 2-4.
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"
#include "furrow/region/wrinkle_lines.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

namespace furrow::region {

// Optional base-mesh UV layout drawn under everything (triangles index into uv).
struct UvLayout {
  std::vector<Eigen::Vector2d> uv;
  std::vector<Eigen::Vector3i> triangles;
};

// regions[g] and meshes[g] belong to group g (meshes may be empty: no mesh written).
// {"summary": {"groups", "vertices", "triangles", "min_angle_deg", "lines": [{"name", "group",
//   "sigma", "a_uv", "reach_uv"}]}, "groups": [{"id", "lines": [names], "levels": [{"distance_uv",
//   "over_a", "is_reach"}], "boundary": [{"outer": [[u, v]...], "holes": [[[u, v]...]...]}],
//   "mesh": {"uv", "distance_uv", "distance_model", "line", "segment", "t", "vertex", "triangles"},
//   "min_angle_deg"}]}. Segment / vertex ids refer to the validated (noded) line points.
nlohmann::json regionResultJson(const LineSet& lines, const std::vector<Region>& regions, const std::vector<RegionMesh>& meshes);

// SVG in UV with v up: base layout, region mesh, contours, Voronoi edges, region boundary, lines,
// and a legend.
void writeRegionSvg(std::ostream& out, const LineSet& lines, const std::vector<Region>& regions,
                    const std::vector<RegionMesh>& meshes, const UvLayout* base = nullptr);

}  // namespace furrow::region
