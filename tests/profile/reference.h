#pragma once
// High-precision references for the profile tests, independent of the library's quadrature:
// long double Gauss-Legendre (20 points) on a fixed geometric mesh graded towards every zero of
// phi' (t = 28/15, 2, k), where the arc-length integrand has its near-singularities, plus
// uniform panels elsewhere. Slow (~10^4 evaluations) and only for tests.
#include <cmath>
#include <vector>

namespace furrow::profile::test {

using Real = long double;

struct GaussLegendreLD {
  std::vector<Real> node, weight;
  explicit GaussLegendreLD(int n) : node(n), weight(n) {
    const Real pi = 3.141592653589793238462643383279502884L;
    for (int i = 0; i < n; ++i) {
      Real z = std::cos(pi * (i + 0.75L) / (n + 0.5L)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        Real p0 = 1, p1 = z;
        for (int j = 2; j <= n; ++j) {
          const Real p2 = ((2 * j - 1) * z * p1 - (j - 1) * p0) / j;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const Real step = p1 / dp;
        z -= step;
        if (std::fabs(step) < 1e-30L) break;
      }
      node[i] = z;
      weight[i] = 2 / ((1 - z * z) * dp * dp);
    }
  }
};

inline const GaussLegendreLD& rule20() {
  static const GaussLegendreLD rule(20);
  return rule;
}

// phi'(t; k) in long double, written out from the paper's polynomials.
inline Real slopeLD(Real t, Real k) {
  if (t <= 2) return 15.0L / 32 * t * t - 29.0L / 16 * t + 7.0L / 4;
  return 0.75L * (t - 2) * (t - k) / ((k - 2) * (k - 2) * (k - 2));
}

template <class F>
Real integratePanelLD(Real lo, Real hi, F&& f) {
  const auto& rule = rule20();
  const Real c = (lo + hi) / 2, h = (hi - lo) / 2;
  Real s = 0;
  for (std::size_t i = 0; i < rule.node.size(); ++i) s += rule.weight[i] * f(c + h * rule.node[i]);
  return s * h;
}

// Integral of f over [lo, hi], graded towards both ends (ratio 1/2, 45 levels) with 16 uniform
// panels in the middle half.
template <class F>
Real integrateGradedLD(Real lo, Real hi, F&& f) {
  const Real quarter = (hi - lo) / 4;
  Real s = 0;
  for (int j = 0; j < 16; ++j) s += integratePanelLD(lo + quarter + j * quarter / 8, lo + quarter + (j + 1) * quarter / 8, f);
  Real width = quarter;
  for (int level = 0; level < 45; ++level) {
    s += integratePanelLD(lo + width / 2, lo + width, f) + integratePanelLD(hi - width, hi - width / 2, f);
    width /= 2;
  }
  s += integratePanelLD(lo, lo + width, f) + integratePanelLD(hi - width, hi, f);
  return s;
}

/// Gamma(r; k) = integral_0^k sqrt(1 + r^2 phi'^2) dt to ~1e-17 relative.
inline Real referenceGamma(Real r, Real k) {
  auto integrand = [&](Real t) {
    const Real p = slopeLD(t, k);
    return std::sqrt(1 + r * r * p * p);
  };
  return integrateGradedLD(0, 28.0L / 15, integrand) + integrateGradedLD(28.0L / 15, 2, integrand) +
         integrateGradedLD(2, k, integrand);
}

/// Gamma(r; k) - k to ~1e-17 relative, without the cancellation of subtracting k: integrates
/// sqrt(1 + z) - 1 = z / (1 + sqrt(1 + z)), z = r^2 phi'^2.
inline Real referenceExcess(Real r, Real k) {
  auto integrand = [&](Real t) {
    const Real z = r * r * slopeLD(t, k) * slopeLD(t, k);
    return z / (1 + std::sqrt(1 + z));
  };
  return integrateGradedLD(0, 28.0L / 15, integrand) + integrateGradedLD(28.0L / 15, 2, integrand) +
         integrateGradedLD(2, k, integrand);
}

/// Root of referenceGamma(r; k) = T by plain bisection on [lo, hi]. Returns NaN unless the bracket
/// holds the root (Gamma(lo) < T <= Gamma(hi)), so a bad bracket fails the comparison loudly.
inline Real referenceBisection(Real T, Real k, Real lo, Real hi, int steps = 45) {
  if (!(referenceGamma(lo, k) < T && referenceGamma(hi, k) >= T)) return std::nanl("");
  for (int i = 0; i < steps; ++i) {
    const Real mid = (lo + hi) / 2;
    (referenceGamma(mid, k) < T ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

}  // namespace furrow::profile::test
