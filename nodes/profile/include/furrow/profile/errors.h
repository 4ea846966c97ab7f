#pragma once
// Error type of furrow::profile.
//
// Every kernel of this library validates its inputs and throws InvalidProfileInput for a value it
// cannot use (non-positive half-width, negative depth, reach <= 2a, shrink ratio <= 0 or not
// finite, NaN transforms, ...). The message names the parameter and quotes the value, e.g.
//   "furrow::profile: shrink ratio S must be finite and > 0 (got -0.5)".
// Nothing is clamped silently. Numerical failures that valid input cannot cause (a solver that
// does not converge) are std::runtime_error.
#include <stdexcept>
#include <string>

namespace furrow::profile {

struct InvalidProfileInput : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace furrow::profile
