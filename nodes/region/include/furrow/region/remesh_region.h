#pragma once
// Triangle mesh of a group's region (paper section 3.3, Fig. 4).
// Method: docs/method.md#region-mesh
//
// Constraints: every wrinkle line (split at the line spacing) and every contour ring, the region
// boundary among them (CGAL Constrained_triangulation_plus_2 over a constrained Delaunay
// triangulation with exact predicates), refined by Delaunay_mesher_2 to the angle bound and to a
// size that follows the profile: size(x) = spacing * (1 + growth * x / a), x the distance to the
// nearest site. Constraint points closer than 1e-6 of the spacing (or 4e-9 of the region) merge onto
// the first one inserted (line points are kept exactly); ring debris closer than 1 % of the chord
// tolerance is merged earlier, by the region stage, so grid-rounding debris never
// drives refinement. Faces are kept when they lie inside the region boundary polygon (flood fill
// that switches sides only across constrained edges on a boundary ring).
// Anisotropic (options.anisotropic): no refinement; lines and rings are bisected to the size field
// (spacing default 0.75 a0, graded down to a0 / 4 at junctions and line corners), and each contour
// ring inside the boundary keeps only the points whose chords would leave its size field or come
// closer than a quarter of the level gap to another level (points kept are the ring's own, on its
// level), so triangles are long along the lines and as wide as the level gaps across them, also
// around line ends (docs/method.md#region-mesh).
// Before anything is allocated, the vertex count is estimated and a mesh over the budget is refused.
// So an edge loop lies exactly on every line (the crease is a kink) and vertices lie on every
// contour level. Per vertex, the nearest site and distance are recomputed after refinement.
#include "furrow/region/nearest_site.h"
#include "furrow/region/voronoi_region.h"

#include <Eigen/Core>

#include <vector>

namespace furrow::region {

struct RemeshOptions {
  // Edge length along the lines, MODEL units; 0 = a0 / 2 of each line (0.75 a0 when anisotropic).
  // Converted with sigma.
  double spacing = 0.0;
  // Growth of the size bound with the distance from the line (in units of a). Default 0.5.
  double growth = 0.5;
  // Upper bound of any edge length (UV); 0 = none.
  double max_size = 0.0;
  // CGAL's bound B on sin^2 of the smallest angle; 0.125 ~ 20.7 degrees, the largest bound with
  // guaranteed termination. Angles between input constraints smaller than that remain.
  double angle_bound = 0.125;
  // Vertex budget of one group's mesh: a mesh whose estimate (estimateRemeshVertices) is larger is
  // refused at once; refinement that still passes it stops with std::runtime_error.
  long max_vertices = 2'000'000;
  // Anisotropic (the default): edges along the lines and contours as long as the size field,
  // across them as long as the gaps between contour levels (no Delaunay refinement; angle_bound
  // unused). false: isotropic Delaunay refinement to angle_bound (about 2.5x the vertices).
  bool anisotropic = true;
};

struct RegionMesh {
  Eigen::MatrixXd uv;              // #V x 2, UV
  Eigen::MatrixXi triangles;       // #F x 3, counter-clockwise in UV
  std::vector<NearestSite> site;   // #V: nearest site, distance (UV)
  Eigen::VectorXd distance_model;  // #V: site[i].distance * sigma of the site's line
  double min_angle_deg = 0.0;      // smallest triangle angle
  int constraint_count = 0;        // constraint polylines inserted
};

// Errors: std::invalid_argument for bad options (spacing < 0, growth < 0, angle_bound not in
// (0, 0.125], non-finite values, max_vertices < 3) and for a mesh whose estimate is over
// max_vertices (the message gives the estimate); std::runtime_error if refinement passes it anyway.
// Complexity: O(m log m) for m output vertices (Delaunay refinement), m ~ area / local size^2.
RegionMesh remeshRegion(const Region& region, const RemeshOptions& options = {});

// Vertices the isotropic mesh of `region` would have, an upper bound for the anisotropic one (measured: the real count is up to
// about 4x this on the generator's sets and the sample rig with the default levels): the integral of the vertex density 2 /
// (sqrt(3) size^2) over the region, size the size field bounded by twice the gap between contour levels. O(lines * levels);
// allocates nothing proportional to the estimate.
double estimateRemeshVertices(const Region& region, const RemeshOptions& options = {});

}  // namespace furrow::region
