#pragma once
// Input checks shared by the kernels (internal). Messages follow errors.h.
#include "furrow/profile/errors.h"

#include <cmath>
#include <sstream>
#include <string>

namespace furrow::profile::detail {

inline std::string formatValue(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

[[noreturn]] inline void fail(const std::string& what, double value) {
  throw InvalidProfileInput("furrow::profile: " + what + " (got " + formatValue(value) + ")");
}

inline void requirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) fail(std::string(name) + " must be finite and > 0", value);
}

inline void requireNonNegative(double value, const char* name) {
  if (!(std::isfinite(value) && value >= 0.0)) fail(std::string(name) + " must be finite and >= 0", value);
}

// T = C / a of the depth solve: T > 1e150 only comes from an absurd shrink ratio, and would
// overflow r^2 in the quadrature.
inline void requireTargetLength(double T) {
  requirePositive(T, "normalised target length T = C/a");
  if (T > 1e150) fail("normalised target length T = C/a must be <= 1e150 (shrink ratio too small)", T);
}

}  // namespace furrow::profile::detail
