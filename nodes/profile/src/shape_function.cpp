#include "furrow/profile/shape_function.h"

#include "validate.h"

#include <cmath>

namespace furrow::profile {
namespace {

void requireDistance(double x, const char* name) {
  if (!(std::isfinite(x) && x >= 0.0)) detail::fail(std::string(name) + " must be finite and >= 0", x);
}

void requireReachRatio(double k) {
  if (!(std::isfinite(k) && k > 2.0)) detail::fail("reach ratio k = A/a must be finite and > 2", k);
}

}  // namespace

void validateShape(const ShapeParameters& shape) {
  detail::requirePositive(shape.half_width, "half-width a");
  detail::requireNonNegative(shape.depth, "depth h");
  if (!std::isfinite(shape.reach)) detail::fail("reach A must be finite", shape.reach);
  if (!(shape.reach > 2.0 * shape.half_width))
    detail::fail("reach A must be > 2a = " + detail::formatValue(2.0 * shape.half_width), shape.reach);
}

// Both sections in factored/Horner form, algebraically identical to the printed Eq. 1 and Eq. 2.
// Section 2 about its double root at x = A, f = h (x - A)^2 (2x + A - 6a) / (8 (A - 2a)^3): the
// printed expansion cancels catastrophically when A is close to 2a (terms ~ h (A/(A-2a))^3).
double shapeValue(double x, const ShapeParameters& shape) {
  validateShape(shape);
  requireDistance(x, "distance x");
  const double a = shape.half_width, h = shape.depth, A = shape.reach;
  if (x <= 2.0 * a) {
    const double t = x / a;
    return h * (((5.0 / 32.0 * t - 29.0 / 32.0) * t + 7.0 / 4.0) * t - 1.0);
  }
  if (x >= A) return 0.0;
  const double span = A - 2.0 * a;
  return h * (x - A) * (x - A) * (2.0 * x + A - 6.0 * a) / (8.0 * span * span * span);
}

double shapeSlope(double x, const ShapeParameters& shape) {
  validateShape(shape);
  requireDistance(x, "distance x");
  const double a = shape.half_width, h = shape.depth, A = shape.reach;
  if (x <= 2.0 * a) {
    const double t = x / a;
    return h / a * ((15.0 / 32.0 * t - 29.0 / 16.0) * t + 7.0 / 4.0);
  }
  if (x >= A) return 0.0;
  const double span = A - 2.0 * a;
  return 0.75 * h * (x - 2.0 * a) * (x - A) / (span * span * span);
}

double normalizedShape(double t, double reach_ratio) {
  requireReachRatio(reach_ratio);
  requireDistance(t, "normalised distance t");
  const double k = reach_ratio;
  if (t <= 2.0) return ((5.0 / 32.0 * t - 29.0 / 32.0) * t + 7.0 / 4.0) * t - 1.0;
  if (t >= k) return 0.0;
  // Factored about the double root at t = k (phi(k) = phi'(k) = 0): no cancellation near the reach.
  const double km2 = k - 2.0;
  return (t - k) * (t - k) * (2.0 * t + k - 6.0) / (8.0 * km2 * km2 * km2);
}

double normalizedShapeSlope(double t, double reach_ratio) {
  requireReachRatio(reach_ratio);
  requireDistance(t, "normalised distance t");
  const double k = reach_ratio;
  if (t <= 2.0) return (15.0 / 32.0 * t - 29.0 / 16.0) * t + 7.0 / 4.0;
  if (t >= k) return 0.0;
  const double km2 = k - 2.0;
  return 0.75 * (t - 2.0) * (t - k) / (km2 * km2 * km2);
}

double netArea(const ShapeParameters& shape) {
  validateShape(shape);
  return shape.depth * (3.0 * shape.reach - 20.0 * shape.half_width) / 48.0;
}

}  // namespace furrow::profile
