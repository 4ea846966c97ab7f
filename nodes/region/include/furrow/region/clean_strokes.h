#pragma once
// Stroke cleaning: a drawn polyline (hundreds or thousands of jittered points, collinear runs,
// near-duplicates, tiny segments) reduced to the few points that carry its shape.
// Method: docs/method.md#wrinkle-lines-and-stroke-cleaning
//
// Reads:    the drawn UV points, a tolerance (UV) and optional per-point "fixed" flags.
// Computes: a subsequence of the drawn points (`kept`) such that every drawn point lies within
//           `tolerance` of the cleaned segment that replaces it (so the two polylines are within
//           `tolerance` of each other both ways: each cleaned segment is a chord of the drawn
//           stroke between two of its points). The two end points and every fixed point are
//           kept, in order. Steps:
//             1. consecutive duplicates (|p_i+1 - p_i| <= 1e-12) are dropped: in a run of
//                coincident points an end of the line, else the first fixed point, else the
//                first point stands for the run;
//             2. Douglas-Peucker with tolerance / 2 between consecutive fixed points (an explicit
//                stack, no recursion: O(n log n) expected, O(n^2) worst case, O(n) memory);
//             3. small self-loops (jitter beyond the tolerance crossing itself): where a
//                segment crosses one at most 16 segments later, the free points between them
//                (with one more after or before, whichever deviates least) are dropped if the
//                shortcut keeps every drawn point it covers within `tolerance`;
//             4. tiny segments (shorter than `tolerance`) are merged: a free end of the segment is
//                dropped when the drawn points it covered stay within `tolerance` of the new
//                segment (the half tolerance left by step 2 usually makes room for that).
//           O(n log n) expected overall; steps 3 and 4 cost O(points kept * 16) plus the drawn
//           points they re-check.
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
  std::vector<int> kept;                // per cleaned point: index of the drawn point it is
  double max_deviation = 0.0;           // UV: largest distance of a drawn point from the cleaned
                                        //   segment replacing it (<= tolerance)
  int dropped = 0;                      // drawn points not kept
};

// Default tolerance fraction of a line's half-width a0 (the `simplify_tolerance` of
// LineValidationOptions and the wrinkleLines plug `simplifyTolerance`).
inline constexpr double kDefaultSimplifyFraction = 1.0 / 20.0;

CleanedStroke cleanStroke(const std::vector<Eigen::Vector2d>& points, double tolerance,
                          const std::vector<char>& fixed = {});

// Largest distance of drawn[k] (k in [first, last]) from the segment [a, b]: the deviation a
// cleaned segment from drawn[first] to drawn[last] has. O(last - first).
double rangeDeviation(const std::vector<Eigen::Vector2d>& drawn, int first, int last,
                      const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace furrow::region
