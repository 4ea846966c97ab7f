#pragma once
// Lifting a UV point to 3-D from the base triangle that contains it: position on a PN triangle
// faded to the flat triangle near the region boundary, interpolated normal and interpolated skin
// weights.
// Method: docs/method.md#smooth-lift
#include "furrow/mesh/types.h"

#include <Eigen/Core>

#include <array>

namespace furrow::merge {

// Cubic PN triangle (Vlachos, Peters, Boyd, Mitchell 2001) through corners p[0..2] with unit
// normals n[0..2], at barycentric coordinates b (b sums to 1). Interpolates the corners exactly,
// its edge curves depend only on that edge's two corners, so neighbouring patches meet; equals
// the flat triangle when every corner normal is the face normal. O(1).
Eigen::Vector3d pnTrianglePoint(const std::array<Eigen::Vector3d, 3>& p, const std::array<Eigen::Vector3d, 3>& n,
                                const Eigen::Vector3d& b);

// Where the smooth lift of a region vertex fades to the flat base facet, as fractions of its
// line's reach A, counted inward from the region boundary. Why: the band and the base mesh around
// a region are the flat facets; a region lifted onto the PN patch everywhere meets them with a
// jump in the surface normal along the boundary, which renders as the outline of a patch. With
// the fade, the region's outer ring lies on the facets (position and normal continuous across the
// boundary) and the crease itself, near the line, still sits on the smooth patch.
// With the defaults every vertex with x0 > 0.75 A (5 a for A = 20 a / 3) lies on the facet, so the
// outermost contour of the default RegionOptions::levels (5.12 a) and every triangle between it
// and the boundary are flat; the PN weight rises to 1 between x0 = 5 a and x0 = 1.67 a, where the
// profile is its shallow foot (|phi| <= 1/8), and the crease near the line is fully smooth.
struct LiftFade {
  double flat_fraction = 0.25;  // distance to the boundary < flat_fraction A: on the flat facet
  double ramp_fraction = 0.5;   // then the PN weight rises (smoothstep, C1) to 1 over ramp_fraction A
};

// Weight of the PN patch for a vertex at `distance_to_boundary` (model units; <= 0, e.g. a vertex
// just outside the reach by the arc tolerance, gives 0) from the boundary of a region of reach
// `reach` (model units, > 0): 0 up to flat_fraction A, smoothstep to 1 at (flat + ramp) A.
// Errors: std::invalid_argument for a NaN distance, a reach <= 0 or not finite, flat_fraction < 0,
// ramp_fraction <= 0 or either not finite. O(1).
double pnLiftWeight(double distance_to_boundary, double reach, const LiftFade& fade = {});

// The flat point of the base triangle moved towards its PN point by `weight` in [0, 1]:
// flat + weight (pn - flat). Weight 0 is exactly the barycentric point and weight 1 exactly
// pnTrianglePoint (bit for bit). Errors: std::invalid_argument for a weight outside [0, 1]. O(1).
Eigen::Vector3d fadedPnPoint(const std::array<Eigen::Vector3d, 3>& p, const std::array<Eigen::Vector3d, 3>& n,
                             const Eigen::Vector3d& b, double weight);

// Barycentric blend of the corner normals, renormalised; the face normal if the blend vanishes.
Eigen::Vector3d blendNormal(const std::array<Eigen::Vector3d, 3>& p, const std::array<Eigen::Vector3d, 3>& n,
                            const Eigen::Vector3d& b);

struct SkinInfluences {
  std::array<int, 4> joints{0, 0, 0, 0};
  std::array<double, 4> weights{0, 0, 0, 0};  // descending, sum 1; unused slots joint 0, weight 0
};

// Skin of a point inside triangle `triangle` of `mesh` (which must have a skin): the corners'
// influences weighted by b (clamped to >= 0 and renormalised), summed per joint, the 4 largest
// kept (ties: smaller joint index first), renormalised to sum 1, as glTF wants.
// Errors: std::invalid_argument if the blended weights are all zero or not finite.
SkinInfluences blendSkin(const mesh::TriangleMesh& mesh, int triangle, const Eigen::Vector3d& b);

}  // namespace furrow::merge
