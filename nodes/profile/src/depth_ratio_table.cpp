#include "furrow/profile/depth_ratio_table.h"

#include "arc_length_detail.h"
#include "furrow/profile/arc_length.h"
#include "validate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace furrow::profile {
namespace {

constexpr int kNodes = DepthRatioTable::kNodesPerPiece;
using Coefficients = DepthRatioTable::Coefficients;

// The first piece is in d itself, on [0, d_s]: z is analytic in d about 0, with the nearest
// singularity near d = -D, D = Gamma''(0) / (2 max phi'^2) (where 1 + r^2 phi'(0)^2 = 0); at
// d_s = D / 4 a degree-11 interpolant reaches ~1e-15. Then pieces in x = log d up to kHighX, where
// the bend between the asymptotes (r ~ 1 to 1e3, x ~ 0 to 8) needs the narrowest ones.
constexpr double kMaxSlopeSquared = 49.0 / 16.0;  // max phi'^2 = phi'(0)^2
constexpr double kHighX = 20.0;
constexpr double kInitialWidth = 0.5;
// Accept a piece when its last two coefficients (the interpolation error, roughly) sum below
// this, or when it is this narrow (the node values' own rounding then dominates the tail).
constexpr double kTailTolerance = 2e-15;
constexpr double kMinWidth = 1.0 / 16.0;
constexpr double kMaxExcess = 1e150;

// The straight asymptotes as the base the pieces correct, r = base(d) exp(z): z is small (|z| < 1)
// and flat at both ends, so the product carries about an ulp of rounding into r where exp(log r)
// would carry the rounding of |log r| (up to ~20).
double base(double d, bool upper, double small_coefficient, double M) { return upper ? d / M : std::sqrt(small_coefficient * d); }

// Chebyshev points of the first kind on [-1, 1], in increasing order.
const Coefficients& chebyshevPoints() {
  static const Coefficients points = [] {
    Coefficients p{};
    for (int j = 0; j < kNodes; ++j) p[j] = -std::cos(std::numbers::pi * (j + 0.5) / kNodes);
    return p;
  }();
  return points;
}

// r with Gamma(r; k) - k = d: Newton on log(excess(r) / d) = 0, bracketed by the bounds of
// arc_length.h, d / M <= r <= sqrt(d (d + 2k)) / M, bisecting when a step leaves the bracket.
// The bounds are widened by 1e-12: as r grows the root approaches the upper one (Gamma - M r -> 0)
// closer than the rounding of computing it. Converged with a step below 1e-9 r: the error after
// it is then of order (1e-9)^2 r (quadratic convergence), below rounding.
double solveRatio(double d, double k, double M, double start) {
  double lo = d / M * (1.0 - 1e-12), hi = std::sqrt(d) * std::sqrt(d + 2.0 * k) / M * (1.0 + 1e-12);
  double r = std::clamp(start, lo, hi);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const NormalizedArcLength e = detail::fineExcessLength(r, k);
    const double g = std::log(e.value / d);
    if (g == 0.0) return r;
    (g > 0.0 ? hi : lo) = r;
    double next = r - g * e.value / e.derivative;
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - r) < 1e-9 * r || lo == hi) return next;
    r = next;
  }
  throw std::runtime_error("furrow::profile: depth ratio table node did not converge (d = " + detail::formatValue(d) +
                           ", k = " + detail::formatValue(k) + ")");
}

// Interpolating Chebyshev coefficients of z = log(r / base(d)) at the nodes d = excess_at(t_j).
// `last` carries the previous node (d, r) into the next start, moved along the asymptote.
struct Node {
  double d, r;
};

template <class ExcessAt>
Coefficients fitPiece(ExcessAt excess_at, bool upper, double k, double small_coefficient, double M, Node& last) {
  const Coefficients& t = chebyshevPoints();
  Coefficients z{}, c{};
  for (int j = 0; j < kNodes; ++j) {
    const double d = excess_at(t[j]);
    // Upper side: keep the previous node's offset M r - d, which varies slowly (towards k).
    const double start = upper ? (d + M * last.r - last.d) / M : last.r * std::sqrt(d / last.d);
    last = {d, solveRatio(d, k, M, start)};
    z[j] = std::log(last.r / base(d, upper, small_coefficient, M));
  }
  // c_m = 2/n sum_j z_j T_m(t_j), with T_m(t_j) = cos(m theta_j); c_0 halved.
  for (int m = 0; m < kNodes; ++m) {
    double sum = 0.0;
    for (int j = 0; j < kNodes; ++j) sum += z[j] * std::cos(m * std::numbers::pi * (kNodes - j - 0.5) / kNodes);
    c[m] = (m == 0 ? 1.0 : 2.0) * sum / kNodes;
  }
  return c;
}

// The last two coefficients: about the interpolation error.
double tail(const Coefficients& c) { return std::fabs(c[kNodes - 1]) + std::fabs(c[kNodes - 2]); }

double clenshaw(const Coefficients& c, double t) {
  double b1 = 0.0, b2 = 0.0;
  for (int m = kNodes - 1; m >= 1; --m) {
    const double b0 = 2.0 * t * b1 - b2 + c[m];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

// Pieces in x = log d from log d_s to kHighX, left to right, each as wide as the last one's tail
// predicts (the tail of an analytic function shrinks at least like width^12 on narrow pieces),
// narrowed and refitted when its own tail is too large. `last` is the node to start from.
struct LogPieces {
  std::vector<double> lower, upper;
  std::vector<Coefficients> coefficients;
};

double widthFactor(double tail) { return 0.9 * std::pow(kTailTolerance / std::max(tail, 1e-300), 1.0 / kNodes); }

LogPieces fitLogPieces(double log_start, double k, double small_coefficient, double M, Node last) {
  LogPieces pieces;
  double lo = log_start, width = kInitialWidth;
  while (lo < kHighX) {
    // Run to the end rather than leave a sliver there.
    const double hi = kHighX - (lo + width) < 0.25 * width ? kHighX : lo + width;
    Node next = last;
    const Coefficients c = fitPiece([&](double t) { return std::exp(0.5 * (lo + hi) + 0.5 * (hi - lo) * t); }, lo >= 0.0, k,
                                    small_coefficient, M, next);
    const double error = tail(c);
    if (error > kTailTolerance && hi - lo > kMinWidth) {
      width = std::max(kMinWidth, (hi - lo) * std::clamp(widthFactor(error), 0.2, 0.8));
      continue;
    }
    last = next;
    pieces.lower.push_back(lo);
    pieces.upper.push_back(hi);
    pieces.coefficients.push_back(c);
    width = (hi - lo) * std::clamp(widthFactor(error), 0.5, 2.0);
    lo = hi;
  }
  return pieces;
}

}  // namespace

DepthRatioTable::DepthRatioTable(double reach_ratio) : k_(reach_ratio) {
  if (!(std::isfinite(k_) && k_ > 2.0)) detail::fail("reach ratio k = A/a must be finite and > 2", k_);
  M_ = shapeTotalVariation();
  small_coefficient_ = 2.0 / detail::fineExcessLength(0.0, k_).second_derivative;
  // The first piece, in d: halved until its interpolant converges (never needed for the k
  // tested; the tail shrinks like d_s^12, so a few halvings would do for any).
  Node last{};
  small_limit_ = 0.25 / (small_coefficient_ * kMaxSlopeSquared);
  for (int halving = 0;; ++halving) {
    last = {1e-300, std::sqrt(small_coefficient_ * 1e-300)};
    small_piece_ = fitPiece([&](double t) { return 0.5 * small_limit_ * (1.0 + t); }, false, k_, small_coefficient_, M_, last);
    if (tail(small_piece_) <= kTailTolerance || halving == 20) break;
    small_limit_ *= 0.5;
  }
  LogPieces pieces = fitLogPieces(std::log(small_limit_), k_, small_coefficient_, M_, last);
  lower_ = std::move(pieces.lower);
  upper_ = std::move(pieces.upper);
  pieces_ = std::move(pieces.coefficients);
  // Beyond kHighX, r = (d + k - c) / M with c = Gamma(r) - M r taken from the top of the table
  // (c -> 0 like log r / r; using its value at the top errs by below 1e-16 of r beyond).
  const double top_d = std::exp(kHighX);
  large_offset_ = top_d * std::exp(clenshaw(pieces_.back(), 1.0)) - top_d;
}

double DepthRatioTable::depthRatioForExcess(double excess) const {
  const double d = excess;
  if (!(std::isfinite(d) && d > 0.0 && d <= kMaxExcess))
    detail::fail("excess length d = T - k must be finite, > 0 and <= 1e150", d);
  if (d <= small_limit_)
    return std::sqrt(small_coefficient_ * d) * std::exp(clenshaw(small_piece_, 2.0 * d / small_limit_ - 1.0));
  const double x = std::log(d);
  if (x >= kHighX) return (d + large_offset_) / M_;
  // The piece whose lower end is the last <= x (the first piece if rounding put x below it).
  const auto after = std::upper_bound(lower_.begin() + 1, lower_.end(), x);
  const std::size_t i = static_cast<std::size_t>(after - lower_.begin()) - 1;
  const double lo = lower_[i], hi = upper_[i];
  return base(d, lo >= 0.0, small_coefficient_, M_) * std::exp(clenshaw(pieces_[i], (2.0 * x - lo - hi) / (hi - lo)));
}

double DepthRatioTable::depthRatio(double target_length) const {
  const double T = target_length;
  detail::requireTargetLength(T);
  return T <= k_ ? 0.0 : depthRatioForExcess(T - k_);
}

}  // namespace furrow::profile
