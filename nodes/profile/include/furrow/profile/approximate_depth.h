#pragma once
// The approximate depth of paper Eq. 9: the section [0, a] is replaced by a straight segment of
// constant length, h^2 + a^2 = h0^2 + a0^2 with a = S a0 (docs/method.md#approximate-depth-eq-9):
//   h = sqrt(h0^2 + (1 - S^2) a0^2)   while S < sqrt(1 + h0^2 / a0^2),   else h = 0 (stretched).
// Limits: S -> 0 gives the deepest crease sqrt(h0^2 + a0^2); S = 1 gives h0.
// The reach does not enter. The branch is taken as printed, S >= sqrt(1 + (h0/a0)^2) in double,
// and also where rounding makes the radicand <= 0 just below it (then h = 0 too).
//
// Inputs: rest half-width a0 > 0, rest depth h0 >= 0 (model units), shrink ratio S > 0.
// Outputs: depth h (model units) and whether the skin is stretched past flat.
// Errors: InvalidProfileInput naming the parameter for a0 <= 0, h0 < 0, S <= 0, non-finite input.
// Complexity: O(1).

namespace furrow::profile {

struct ApproximateDepth {
  double depth = 0.0;      ///< h (model units).
  bool stretched = false;  ///< S >= sqrt(1 + h0^2/a0^2): h = 0.
};

ApproximateDepth approximateDepth(double rest_half_width, double rest_depth, double shrink_ratio);

}  // namespace furrow::profile
