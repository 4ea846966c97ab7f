#pragma once
// The two rig controls a user looks for: a driver gain and a smooth depth limit.
// Method: docs/method.md#gain-and-depth-limit
//
// Why: the exact solve is very sensitive (a 10% shrink deepens a shallow crease ~12x), so a rig
// needs to map the driver's S into the range the skin really shortens (gain), and to cap the depth
// without a visible pop (smooth limit).
//
// Gain:  S_eff = 1 - g (1 - S).  g = 1 is the identity, g = 0 freezes the wrinkle at rest,
//        0 < g < 1 softens the driver, g > 1 exaggerates it. S_eff must stay > 0.
//
// Depth limit L with knee fraction c in [0, 1), knee K = c L:
//        h_out = h                                   for h <= K
//        h_out = K + (L - K) tanh((h - K) / (L - K))  for h >  K
// Chosen over a plain L tanh(h/L) because it leaves every depth below the knee, in particular
// the modelled rest depth, exactly as authored (plain tanh already shrinks a rest depth of
// 0.3 L by 3%), and over h / (1 + (h/L)^p)^(1/p) because it is exactly the identity there instead
// of approximately. Properties: continuous with continuous first and second derivatives at the
// knee (tanh has slope 1 and curvature 0 at 0), strictly increasing with h_out < L and
// h_out -> L as h -> infinity. In double precision: non-decreasing and h_out <= L (equal to L
// once tanh rounds to 1, past h ~ K + 19 (L - K)). c = 0 gives the plain L tanh(h/L).
//
// Errors: InvalidProfileInput naming the parameter: S <= 0 or not finite, g < 0 or not finite,
// S_eff <= 0 (quoting S and g), L <= 0 or not finite, c outside [0, 1), h < 0 or not finite.
// Complexity: O(1).

namespace furrow::profile {

/// S_eff = 1 - gain (1 - S). Inputs: S > 0, gain >= 0 (dimensionless).
double effectiveShrink(double shrink_ratio, double gain);

struct DepthLimit {
  double limit = 1.0;  ///< L > 0 (model units): the output depth never exceeds it.
  double knee = 0.5;   ///< c in [0, 1): depths up to c L pass unchanged.
};

/// h_out as above. Input: depth h >= 0 (model units). Output: model units, in [0, L).
double limitDepth(double depth, const DepthLimit& limit);

}  // namespace furrow::profile
