#pragma once
// Makes the remesh's constraints a clean planar straight-line graph (issue 11).
//
// The constrained triangulation (CGAL, inexact constructions) must never be handed constraints
// that cross, touch, overlap or fold back on themselves: it would construct intersection points
// in floating point, which can corrupt it (a crash in `star_hole`) or make its refinement chase a
// feature of size 1e-17 without end. Lines never do (validateLines nodes them), the region
// boundary never does (a Clipper union), but contour rings can: snapping ring vertices onto the
// exact level, the rounding of the union's grid, and rings of different levels built from
// different subsets of lines leave spikes, pinches and near-contacts.
//
// Contours are only guides for where the profile bends, so the cure is to leave out the few
// contour vertices at fault: a vertex of a free polyline is dropped when it lies within
// `separation` of another polyline's segment, or of a segment of its own polyline more than
// 4 separations away along it (a fold), or when a segment at it comes within `separation` of
// another constraint's segment (a crossing), or when it is a spike (the polyline turns back on
// itself by more than 179 degrees). A closed polyline that loses vertices becomes open pieces;
// pieces of one point are dropped. Removal only deletes segments, so one pass suffices: what is
// kept is at least `separation` from every other kept constraint. Fixed polylines (lines and the
// region boundary) are passed through unchanged.
//
// Consecutive repeated points are merged first. Pure function; deterministic; O((n + k) log n)-ish with a uniform segment grid (n
// segments, k candidate pairs).
#include <Eigen/Core>

#include <vector>

namespace furrow::region {

struct ConstraintPolyline {
  std::vector<Eigen::Vector2d> points;  // no repeated closing point when closed
  bool closed = false;
  bool fixed = false;  // kept as it is (lines, the region boundary)
};

struct SeparatedConstraints {
  std::vector<ConstraintPolyline> polylines;  // input order; a free polyline's pieces in its place
  std::vector<int> source;                    // per output polyline, the input polyline it came from
  int dropped_vertices = 0;                   // free vertices left out
};

// separation: > 0, in the polylines' units.
SeparatedConstraints separateConstraints(const std::vector<ConstraintPolyline>& polylines, double separation);

}  // namespace furrow::region
