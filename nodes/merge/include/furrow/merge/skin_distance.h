#pragma once
// The profile's distance x0 measured on the rest skin, not in UV (issue 12, item 1).
// Method: docs/method.md#distance-on-the-skin
//
// A line has one UV-to-model scale sigma, but a UV map stretches: where it does, x0 = UV
// distance * sigma makes the crease wider or narrower than a0. The merge measures x0 on the rest
// surface instead, from each region vertex's UV offset to its line (the foot the region mesh
// found), and keeps the region boundary where the UV region put it.
//
// acrossLineLength
//   Inputs:  step, one 3-D step of a path on the rest surface from a point's foot on its line
//            (the ray through the point's UV offset, lifted); along, the line's unit 3-D direction
//            at the foot (J tangent, mesh/uv_jacobian.h), or null at an end or corner of the line.
//   Output:  the step's length across the line: |step| less its component along `along` (all of
//            |step| at an end). Summed over the lifted ray, the point's distance from the line on
//            the skin: exact where the surface is flat and the UV map affine (whatever its scale,
//            anisotropy or shear), the arc length across the line where the surface curves. Each
//            step is projected where it lies, so a UV map whose shear changes along the ray costs
//            nothing (one Jacobian averaged over the ray did: the sample body's p95 width error
//            2.3 % against 0.4 % per step).
//
// profileDistance
//   Inputs:  x_uv = UV distance * sigma, x_skin = the distance on the skin, a0 > 0, reach > 2 a0.
//   Output:  x_skin where both are within 2 a0 (the crease and its shoulder: phi(1) = 0 is the
//            crease's edge, phi'(2) = 0 its shoulder), x_uv at and beyond the reach (the region
//            boundary lies at x_uv = reach, where the profile must end: phi(k) = 0), blended by a
//            smoothstep of max(x_uv, x_skin) / a0 over [2, reach / a0] in between. Continuous in
//            both arguments, so the merged surface stays continuous.
// Complexity: O(1). Pure.
#include <Eigen/Core>

namespace furrow::merge {

double acrossLineLength(const Eigen::Vector3d& step, const Eigen::Vector3d* along);

double profileDistance(double x_uv, double x_skin, double a0, double reach);

// The share of x_uv in profileDistance: 0 while both are within 2 a0, 1 from the reach on.
double uvShare(double x_uv, double x_skin, double a0, double reach);

}  // namespace furrow::merge
