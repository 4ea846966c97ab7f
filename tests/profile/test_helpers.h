#pragma once
// Helpers shared by the profile tests.
#include "furrow/profile/errors.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace furrow::profile::test {

/// v to three significant figures ("%.3g"): table cells and recorded test properties.
inline std::string threeFigures(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

/// call() must throw InvalidProfileInput whose message names `name` and quotes `value`.
template <class Call>
void expectMessage(Call&& call, const std::string& name, const std::string& value) {
  try {
    call();
    ADD_FAILURE() << "no exception for " << name;
  } catch (const InvalidProfileInput& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(value), std::string::npos) << e.what();
  }
}

}  // namespace furrow::profile::test
