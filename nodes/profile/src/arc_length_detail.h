#pragma once
// The arc-length quadrature as depth_ratio_table.cpp needs it to build its nodes (internal).
#include "furrow/profile/arc_length.h"

namespace furrow::profile::detail {

/// The excess length Gamma(r; k) - k (value), Gamma' and Gamma''. Two differences from
/// normalizedArcLengthWithDerivative: it integrates sqrt(1 + z) - 1 = z / (1 + sqrt(1 + z)),
/// z = r^2 phi'^2, so the value keeps its relative accuracy as r -> 0 (where Gamma - k ~
/// r^2 Gamma''(0) / 2 and subtracting k would cancel), and its panels are split until the
/// singularities lie outside the Bernstein ellipse rho = 8 instead of 3.6 (about 1.6x the
/// panels), which bounds the error by about 1e-18 of a panel's share instead of ~1e-11.
/// Measured against a long double reference (tests/profile/depth_ratio_table_test.cpp): relative
/// error of the value below 1e-15 where the rho = 3.6 one reaches 1e-12 (Gamma - k ~ 0.1). Same
/// errors as normalizedArcLengthWithDerivative for invalid input.
NormalizedArcLength fineExcessLength(double depth_ratio, double reach_ratio);

}  // namespace furrow::profile::detail
