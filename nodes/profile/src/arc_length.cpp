#include "furrow/profile/arc_length.h"

#include "arc_length_detail.h"
#include "validate.h"

#include <array>
#include <cmath>

namespace furrow::profile {
namespace {

constexpr int kNodes = 10;
// Bisect while a singularity lies inside the Bernstein ellipse rho = 3.6: the ellipse with foci
// at the panel ends and focal-distance sum (in units of the half-length) rho + 1/rho.
// (A type, not a double template argument: clang 14, which builds the fuzz and TSan targets, has
// no floating-point non-type template parameters.)
struct EllipseRho {
  static constexpr double value = 3.6;
};
// detail::fineExcessLength: rho = 8 bounds the error by about 8^-20 ~ 1e-18 of a panel's share.
struct FineEllipseRho {
  static constexpr double value = 8.0;
};
constexpr int kMaxDepth = 60;
// Below this r the singularities are > 1e3 panel lengths away: no analysis needed.
constexpr double kSmallRatio = 1e-6;
constexpr double kMaxRatio = 1e150;

struct GaussLegendre {
  std::array<double, kNodes> node{};
  std::array<double, kNodes> weight{};
};

// Nodes by Newton on P_n in long double, rounded once: deterministic and accurate to 1 ulp.
GaussLegendre makeGaussLegendre() {
  GaussLegendre rule;
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int i = 0; i < kNodes; ++i) {
    long double z = std::cos(pi * (i + 0.75L) / (kNodes + 0.5L));
    long double derivative = 0.0L;
    for (int iteration = 0; iteration < 100; ++iteration) {
      long double p0 = 1.0L, p1 = z;
      for (int j = 2; j <= kNodes; ++j) {
        const long double p2 = ((2 * j - 1) * z * p1 - (j - 1) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      derivative = kNodes * (z * p1 - p0) / (z * z - 1.0L);
      const long double step = p1 / derivative;
      z -= step;
      if (std::fabs(step) < 1e-30L) break;
    }
    rule.node[i] = static_cast<double>(z);
    rule.weight[i] = static_cast<double>(2.0L / ((1.0L - z * z) * derivative * derivative));
  }
  return rule;
}

const GaussLegendre& gaussLegendre() {
  static const GaussLegendre rule = makeGaussLegendre();
  return rule;
}

// phi' on one section in factored form c (t - t0)(t - t1): the expanded form cancels badly on
// section 2 when k is close to 2 (c = 3/(4 (k-2)^3) is then large).
struct Quadratic {
  double c, t0, t1;
  double operator()(double t) const { return c * (t - t0) * (t - t1); }
};

struct Accumulator {
  double value = 0.0, derivative = 0.0, second_derivative = 0.0;
  int panels = 0;
};

// Excess = true integrates sqrt(1 + z) - 1 = z / (1 + sqrt(1 + z)), z = r^2 phi'^2, instead of
// sqrt(1 + z): Gamma - k without the cancellation of subtracting k (one more division per node).
template <bool Excess>
void integratePanel(double lo, double hi, const Quadratic& slope, double r, Accumulator& sum) {
  const GaussLegendre& rule = gaussLegendre();
  const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  double value = 0.0, derivative = 0.0, second_derivative = 0.0;
  for (int i = 0; i < kNodes; ++i) {
    const double p = slope(centre + half * rule.node[i]);
    const double p2 = p * p;
    const double length = std::sqrt(1.0 + r * r * p2);
    const double inverse = 1.0 / length;
    if constexpr (Excess) {
      value += rule.weight[i] * (r * r * p2 / (1.0 + length));
    } else {
      value += rule.weight[i] * length;
    }
    derivative += rule.weight[i] * r * p2 * inverse;
    second_derivative += rule.weight[i] * p2 * inverse * inverse * inverse;
  }
  sum.value += half * value;
  sum.derivative += half * derivative;
  sum.second_derivative += half * second_derivative;
  ++sum.panels;
}

// Roots of 1 + r^2 p(t)^2 = 0 with Im >= 0 (the others are their conjugates and lie in the same
// ellipses): c (t - t0)(t - t1) = +-i/r  <=>  t = m +- sqrt(d^2 + i e),  m, d = (t1 +- t0)/2,
// e = 1/(r c). Principal square root of d^2 + i e in real arithmetic: |e| is what matters here.
struct Singularities {
  double re[2], im[2];
  int count = 0;
};

Singularities sectionSingularities(const Quadratic& slope, double r) {
  Singularities z;
  if (r <= kSmallRatio) return z;
  const double m = 0.5 * (slope.t0 + slope.t1), d = 0.5 * (slope.t1 - slope.t0);
  const double x = d * d, y = std::fabs(1.0 / (r * slope.c));
  const double modulus = std::sqrt(x * x + y * y);
  const double root_re = std::sqrt(0.5 * (modulus + x)), root_im = y / (2.0 * root_re);
  z.re[0] = m + root_re;
  z.re[1] = m - root_re;
  z.im[0] = z.im[1] = root_im;
  z.count = 2;
  return z;
}

// True if a singularity lies inside the rho-ellipse of [lo, hi] (NaN never splits).
template <class Rho>
bool needsSplit(const Singularities& z, double lo, double hi) {
  const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  constexpr double kFocalSum = Rho::value + 1.0 / Rho::value;
  constexpr double semi_major = 0.5 * kFocalSum;  // in half-lengths
  constexpr double semi_minor = 0.5 * (Rho::value - 1.0 / Rho::value);
  for (int j = 0; j < z.count; ++j) {
    const double u = (z.re[j] - centre) / half, v = z.im[j] / half;
    if (std::fabs(u) >= semi_major || v >= semi_minor) continue;  // outside the bounding box
    const double focal_sum = std::sqrt((u - 1.0) * (u - 1.0) + v * v) + std::sqrt((u + 1.0) * (u + 1.0) + v * v);
    if (focal_sum < kFocalSum) return true;
  }
  return false;
}

// Integrates one section [lo, hi], bisecting panels that hold a singularity in their ellipse.
template <bool Excess, class Rho>
void integrateSection(double lo, double hi, const Quadratic& slope, double r, Accumulator& sum) {
  const Singularities singularities = sectionSingularities(slope, r);
  struct Panel {
    double lo, hi;
    int depth;
  };
  std::array<Panel, kMaxDepth + 2> stack{};
  int top = 0;
  stack[top++] = {lo, hi, 0};
  while (top > 0) {
    const Panel panel = stack[--top];
    if (panel.depth >= kMaxDepth || !needsSplit<Rho>(singularities, panel.lo, panel.hi)) {
      integratePanel<Excess>(panel.lo, panel.hi, slope, r, sum);
      continue;
    }
    const double mid = 0.5 * (panel.lo + panel.hi);
    stack[top++] = {mid, panel.hi, panel.depth + 1};  // right pushed first: left summed first
    stack[top++] = {panel.lo, mid, panel.depth + 1};
  }
}

void validateRatios(double r, double k) {
  if (!(std::isfinite(r) && r >= 0.0 && r <= kMaxRatio)) detail::fail("depth ratio r = h/a must be finite, >= 0 and <= 1e150", r);
  if (!(std::isfinite(k) && k > 2.0)) detail::fail("reach ratio k = A/a must be finite and > 2", k);
}

// Gamma (Excess = false) or Gamma - k (Excess = true), with Gamma' and Gamma'', on the panels of
// ellipse parameter Rho.
template <bool Excess, class Rho>
NormalizedArcLength integrateArcLength(double depth_ratio, double reach_ratio) {
  validateRatios(depth_ratio, reach_ratio);
  const double r = depth_ratio, k = reach_ratio;
  const Quadratic section1{15.0 / 32.0, 28.0 / 15.0, 2.0};
  const Quadratic section2{0.75 / ((k - 2.0) * (k - 2.0) * (k - 2.0)), 2.0, k};
  if (r == 0.0) {
    // Gamma''(0) = integral phi'^2: one panel per section is exact (degree 4 <= 19).
    Accumulator flat;
    integratePanel<Excess>(0.0, 2.0, section1, 0.0, flat);
    integratePanel<Excess>(2.0, k, section2, 0.0, flat);
    return {Excess ? 0.0 : k, 0.0, flat.second_derivative, 0};
  }
  Accumulator sum;
  integrateSection<Excess, Rho>(0.0, 2.0, section1, r, sum);
  integrateSection<Excess, Rho>(2.0, k, section2, r, sum);
  return {sum.value, sum.derivative, sum.second_derivative, sum.panels};
}

}  // namespace

double shapeTotalVariation() {
  const double peak = normalizedShape(28.0 / 15.0);  // the maximum of phi (phi'(28/15) = 0)
  return 2.0 * peak + 1.0;
}

NormalizedArcLength normalizedArcLengthWithDerivative(double depth_ratio, double reach_ratio) {
  return integrateArcLength<false, EllipseRho>(depth_ratio, reach_ratio);
}

NormalizedArcLength detail::fineExcessLength(double depth_ratio, double reach_ratio) {
  return integrateArcLength<true, FineEllipseRho>(depth_ratio, reach_ratio);
}

double normalizedArcLength(double depth_ratio, double reach_ratio) {
  return normalizedArcLengthWithDerivative(depth_ratio, reach_ratio).value;
}

double arcLength(const ShapeParameters& shape) {
  validateShape(shape);
  const double a = shape.half_width;
  return a * normalizedArcLength(shape.depth / a, shape.reach / a);
}

}  // namespace furrow::profile
