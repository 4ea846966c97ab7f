#pragma once
// Stroke cleaning: a drawn polyline (hundreds or thousands of jittered points, collinear runs,
// near-duplicates, tiny segments) reduced to the few points that carry its shape.
// Method: docs/method.md#wrinkle-lines-and-stroke-cleaning
//
// Reads:    the drawn UV points, a tolerance (UV) and optional per-point "fixed" flags.
// Computes: one cleaned point per kept drawn point (`kept`), such that every drawn point lies
//           within `tolerance` of the cleaned segment that replaces it (so the two polylines are
//           within `tolerance` of each other both ways). The two end points and every fixed
//           point are kept exactly, in order; other cleaned points are their drawn point moved by
//           the jitter smoothing (at most tolerance / 2). Steps:
//             1. consecutive duplicates (|p_i+1 - p_i| <= 1e-12) are dropped: in a run of
//                coincident points an end of the line, else the first fixed point, else the
//                first point stands for the run;
//             1b. jitter smoothing: each free point moves to the mean of the drawn points within
//                4 tolerances of it along the stroke (a moving average over arc length, so the
//                order is kept), by at most tolerance / 2. Hand jitter comparable to the
//                tolerance would otherwise survive as zigzags (a 100,000-point stroke with
//                +-0.36 tolerance of jitter kept 7,617 points with turns down to 56 degrees; now
//                164 points, no turn sharper than 15 degrees). A sparse polyline or a drawn corner
//                has no neighbour that close and does not move. Steps 2-4 run on the smoothed
//                points with the tolerance t' the smoothing left (tolerance - its largest move);
//             2. Douglas-Peucker with t' / 2 between consecutive fixed points (an explicit
//                stack, no recursion: O(n log n) expected, O(n^2) worst case, O(n) memory);
//             3. small self-loops (jitter beyond the tolerance crossing itself): where a
//                segment crosses one at most 16 segments later, the free points between them
//                (with one more after or before, whichever deviates least) are dropped if the
//                shortcut keeps every point it covers within t';
//             4. tiny segments (shorter than the tolerance) are merged: a free end of the segment
//                is dropped when the points it covered stay within t' of the new segment, then
//                again checking the drawn points against the full tolerance.
//             5. consecutive kept points at one place are merged (two fixed copies of one point
//                with a spike between them whose tip the steps dropped: what noding a stroke
//                that comes back through its own point leaves), so no cleaned segment has zero
//                length; the line's last point stands for a run that ends the line.
//           O(n log n) expected overall; steps 3 and 4 cost O(points kept * 16) plus the points
//           they re-check.
//           A segment shorter than the tolerance therefore remains only when both its ends are
//           fixed (or ends of the line), or when dropping either free end would move the line
//           more than the tolerance away from the drawn stroke.
// Errors:   std::invalid_argument for a negative or non-finite tolerance or a `fixed` array of the
//           wrong size. Never for drawable input: any finite points give a result (a stroke whose
//           points all coincide keeps its first and last point).
// Determinism: same input, bit-identical output. Threading: pure function.
#include <Eigen/Core>

#include <vector>

namespace furrow::region {

struct CleanedStroke {
  std::vector<Eigen::Vector2d> points;  // cleaned polyline (>= 2 points for >= 2 input points)
  std::vector<int> kept;                // per cleaned point: index of the drawn point it stands for
  double max_deviation = 0.0;           // UV: largest distance of a drawn point from the cleaned
                                        //   segment replacing it (<= tolerance)
  int dropped = 0;                      // drawn points not kept
};

// Default tolerance fraction of a line's half-width a0 (the `simplify_tolerance` of
// LineValidationOptions and the wrinkleLines plug `simplifyTolerance`).
inline constexpr double kDefaultSimplifyFraction = 1.0 / 20.0;

CleanedStroke cleanStroke(const std::vector<Eigen::Vector2d>& points, double tolerance, const std::vector<char>& fixed = {});

// Largest distance of drawn[k] (k in [first, last]) from the segment [a, b]: the deviation a
// cleaned segment from drawn[first] to drawn[last] has. O(last - first).
double rangeDeviation(const std::vector<Eigen::Vector2d>& drawn, int first, int last, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& b);

}  // namespace furrow::region
