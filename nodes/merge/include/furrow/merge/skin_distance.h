#pragma once
// The profile's distance x0 measured on the rest skin, not in UV (issue 12, item 1).
// Method: docs/method.md#distance-on-the-skin
//
// A line has one UV-to-model scale sigma, but a UV map stretches: where it does, x0 = UV
// distance * sigma makes the crease wider or narrower than a0. The merge measures x0 on the rest
// surface instead, from each region vertex's UV offset to its line (the foot the region mesh
// found), and keeps the region boundary where the UV region put it.
//
// skinOffsetLength
//   Inputs:  J, the UV -> 3-D Jacobian (mesh/uv_jacobian.h) averaged along the UV segment from
//            the foot q to the point p; offset = p - q (UV); tangent, the line's UV direction at
//            a foot inside a segment, or null at an end or corner of the line.
//   Output:  the model length of the offset on the rest surface: |J offset| at an end, and inside
//            a segment the part of J offset perpendicular to the line's 3-D direction J tangent
//            (the distance from p to the line on the surface; exact where J is constant on the
//            path, whatever the UV map's scale, anisotropy or shear there).
//
// profileDistance
//   Inputs:  x_uv = UV distance * sigma, x_skin = skinOffsetLength, a0 > 0, reach > 2 a0.
//   Output:  x_skin where both are within 2 a0 (the crease and its shoulder: phi(1) = 0 is the
//            crease's edge, phi'(2) = 0 its shoulder), x_uv at and beyond the reach (the region
//            boundary lies at x_uv = reach, where the profile must end: phi(k) = 0), blended by a
//            smoothstep of max(x_uv, x_skin) / a0 over [2, reach / a0] in between. Continuous in
//            both arguments, so the merged surface stays continuous.
// Complexity: O(1). Pure.
#include <Eigen/Core>

namespace furrow::merge {

double skinOffsetLength(const Eigen::Matrix<double, 3, 2>& jacobian, const Eigen::Vector2d& offset,
                        const Eigen::Vector2d* tangent);

double profileDistance(double x_uv, double x_skin, double a0, double reach);

// The share of x_uv in profileDistance: 0 while both are within 2 a0, 1 from the reach on.
double uvShare(double x_uv, double x_skin, double a0, double reach);

}  // namespace furrow::merge
