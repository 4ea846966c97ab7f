#pragma once
// The wrinkle shape function f(x; a, h, A) (paper Eq. 1 and Eq. 2, with the interval typo of Eq. 2
// corrected). Method: docs/method.md#shape-function
//
// x is the distance from the wrinkle line along the skin (x >= 0, the same on both sides of the
// line); f is the displacement along the surface normal (negative = into the skin). All lengths in
// model units (docs/method.md#units-and-sigma).
//
//   section 1, x in [0, 2a]  (Eq. 1): f = 5h/(32a^3) x^3 - 29h/(32a^2) x^2 + 7h/(4a) x - h
//   section 2, x in [2a, A]  (Eq. 2): f = h/(4D) x^3 - 3h(A+2a)/(8D) x^2 + 3hAa/(2D) x
//                                         + (hA^3 - 6hA^2 a)/(8D),   D = (A - 2a)^3
//   beyond the reach, x > A:          f = 0 (flat skin)
//
// Closed-form facts: f(0) = -h, f(a) = 0, f(2a) = h/8, f'(2a) = 0 (C1 join), f(A) = f'(A) = 0.
// Net area: integral_0^A f dx = h (3A - 20a) / 48, zero for the default reach A = 20a/3 (Eq. 5).
//
// Normalised form: f(x; a, h, A) = h * phi(x / a; k) with the reach ratio k = A / a. phi depends on
// k only, so a wrinkle keeps its k when a changes (a = S a0 and A = S A0).
// Evaluation uses a factored form of section 2 about its double root x = A, exact in algebra and
// free of the cancellation the printed expansion suffers when A is close to 2a; the tests compare
// it with the printed Eq. 2 evaluated in long double.
//
// Errors: InvalidProfileInput for a <= 0, h < 0, A <= 2a (k <= 2), x < 0 or any non-finite value.
// Complexity: O(1) per evaluation.

namespace furrow::profile {

/// The reach ratio k = A / a that preserves volume (paper Eq. 5): A = 20a/3.
inline constexpr double kDefaultReachRatio = 20.0 / 3.0;

/// Parameters of one cross-section. Units: model units.
struct ShapeParameters {
  double half_width = 1.0;            ///< a > 0: distance from the line to the zero crossing f(a) = 0.
  double depth = 0.0;                 ///< h >= 0: f(0) = -h.
  double reach = kDefaultReachRatio;  ///< A > 2a: where the profile meets the flat skin.
};

/// Throws InvalidProfileInput unless a > 0, h >= 0, A > 2a, all finite.
void validateShape(const ShapeParameters& shape);

/// f(x). Input: x >= 0 (model units). Output: displacement along the normal (model units).
double shapeValue(double x, const ShapeParameters& shape);

/// f'(x) = df/dx (dimensionless). At x = 2a both sections agree (0); at x = A it is 0.
double shapeSlope(double x, const ShapeParameters& shape);

/// phi(t; k) = f(a t; a, 1, k a). Input: t >= 0, k > 2. phi(0) = -1, phi(1) = 0, phi(2) = 1/8.
double normalizedShape(double t, double reach_ratio = kDefaultReachRatio);

/// phi'(t; k) = d phi / dt. Section 1: 15/32 t^2 - 29/16 t + 7/4 (zeros at t = 28/15 and t = 2);
/// section 2: 3/4 (t - 2)(t - k) / (k - 2)^3.
double normalizedShapeSlope(double t, double reach_ratio = kDefaultReachRatio);

/// Net signed area under the profile, h (3A - 20a) / 48 (model units^2). 0 for A = 20a/3.
double netArea(const ShapeParameters& shape);

}  // namespace furrow::profile
