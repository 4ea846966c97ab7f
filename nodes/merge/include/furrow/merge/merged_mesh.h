#pragma once
// The merged mesh and what the wrinkle deformer needs per vertex, so that posing needs no search:
// the deformer moves vertex v by  h(line[v], t) * phi(distance[v] / a0(line[v])) * clip_fade[v]
// along rest_normal[v] (docs/method.md#displacement-at-a-pose), looping over line_vertices[line]
// per line.
// The topology is fixed here; posing never changes it.
#include "furrow/mesh/types.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace furrow::merge {

// Where an output vertex came from. The band adds no vertices.
struct VertexOrigin {
  enum class Kind : std::uint8_t { Base, Region };
  Kind kind = Kind::Base;
  int base_vertex = -1;    // Base: vertex index in the input mesh (data bit-identical)
  int group = -1;          // Region: index into the merge's groups
  int region_vertex = -1;  // Region: row of that group's RegionMesh
};

// Where an output triangle came from.
struct TriangleOrigin {
  enum class Kind : std::uint8_t { Base, Band, Region };
  Kind kind = Kind::Base;
  int index = -1;  // Base: input triangle index; Band: UV chart index; Region: group index
};

// Per output vertex (N entries each). Vertices that are not wrinkle vertices (base vertices) have
// line = segment = endpoint = -1, t = distance = arc_length = 0 and clip_fade = 0.
struct WrinkleAttributes {
  std::vector<int> line;       // LineSet line id of the nearest site, -1 = not a wrinkle vertex
  std::vector<int> segment;    // noded segment id on that line (points[s] -> points[s + 1])
  std::vector<double> t;       // parameter of the nearest point along the segment, [0, 1]
  std::vector<int> endpoint;   // line point index when the nearest site is a segment end, else -1
  Eigen::VectorXd distance;    // x0: rest distance to the site, MODEL units (MergeOptions::profile_distance)
  Eigen::VectorXd arc_length;  // arc length (model units) along the line from its first point to the foot
  mesh::Normals rest_normal;   // N x 3, unit: the direction of the displacement, rest space
  Eigen::VectorXd clip_fade;   // [0, 1]; 0 on a chart clip, 1 away from it (and on unclipped regions)
};

struct MergeStats {
  int removed_base_vertices = 0;
  int removed_base_triangles = 0;
  int added_vertices = 0;  // region vertices kept
  int band_triangles = 0;
  int region_triangles = 0;  // kept after clipping
  int clipped_region_triangles = 0;
  std::vector<char> group_clipped;  // per group: 1 if the region was clipped at its chart boundary
  // per group: 1 if the whole region was clipped away (it lies within the clip margin of its
  // chart's border everywhere): the group adds no vertex and cuts nothing, its lines no wrinkle
  std::vector<char> group_clipped_away;
  // True when every kept base vertex has its input index. New vertices first fill the indices of
  // removed base vertices (ascending), then follow at the end; only if a merge removes more
  // vertices than it adds are the remaining slots closed up (then false).
  bool base_indices_preserved = true;
};

struct MergedMesh {
  mesh::TriangleMesh mesh;  // UVs, normals and (if the base had one) skin for every vertex
  WrinkleAttributes wrinkle;
  std::vector<VertexOrigin> origin;             // N
  std::vector<TriangleOrigin> triangle_origin;  // F
  std::vector<std::vector<int>> line_vertices;  // per LineSet line: its vertices, ascending
  std::vector<int> group_chart;                 // per group: the base UV chart it lies in
  std::vector<int> removed_triangles;           // input triangles removed, ascending
  MergeStats stats;
};

}  // namespace furrow::merge
