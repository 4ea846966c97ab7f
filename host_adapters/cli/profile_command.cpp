// `furrow profile`: solve one wrinkle cross-section (or a sweep of shrink ratios) and print JSON,
// so a TD can tune a0, h0, gain and depth limit and plot the profile.
//
//   furrow profile --a0 X --h0 Y --s S [--reach A] [--method exact|approx] [--gain G]
//                  [--depth-limit L] [--depth-limit-knee C] [--samples N]
//
// --s takes a number or START:STOP:N (N >= 1 values, evenly spaced, ends included); a range
// prints a JSON array (each exact solve starts from the precomputed inverse of the arc length).
#include "cli_inputs.h"
#include "cli_registry.h"

#include "furrow/profile/errors.h"
#include "furrow/profile/shape_function.h"
#include "furrow/profile/solve_profile.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

using furrow::cli::UsageError;
namespace profile = furrow::profile;

struct ProfileArguments {
  double a0 = 0.0, h0 = 0.0;
  std::string shrink;
  std::optional<double> reach, depth_limit;
  double knee = 0.5;
  std::string method = "exact";
  double gain = 1.0;
  int samples = 0;
};

double parseNumber(const std::string& text, const std::string& what) { return furrow::cli::parseDecimal(text, "--s: " + what); }

// "S" or "START:STOP:N".
std::vector<double> parseShrinkValues(const std::string& text, bool& is_range) {
  const auto first = text.find(':');
  is_range = first != std::string::npos;
  if (!is_range) return {parseNumber(text, "shrink ratio")};
  const auto second = text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos)
    throw UsageError("--s: expected S or START:STOP:N, got '" + text + "'");
  const double start = parseNumber(text.substr(0, first), "START");
  const double stop = parseNumber(text.substr(first + 1, second - first - 1), "STOP");
  const int count = static_cast<int>(furrow::cli::parseInteger(text.substr(second + 1), "--s: N", 1, 1000000));
  std::vector<double> values(count);
  for (int i = 0; i < count; ++i)
    values[i] = count == 1 ? start : start + (stop - start) * (static_cast<double>(i) / (count - 1));
  return values;
}

nlohmann::json toJson(double shrink, const profile::ProfileSolution& s, int samples) {
  nlohmann::json out;
  out["S"] = shrink;
  out["S_eff"] = s.effective_shrink;
  out["method"] = s.method == profile::SolveMethod::exact ? "exact" : "approx";
  out["a"] = s.half_width;
  out["h"] = s.depth;
  out["A"] = s.reach;
  out["C"] = s.rest_arc_length;
  out["G"] = s.arc_length;
  out["iterations"] = s.iterations;
  out["stretched"] = s.stretched;
  out["net_area"] = s.net_area;
  out["h_unlimited"] = s.unlimited_depth;
  out["depth_limit_active"] = s.depth_limit_active;
  if (samples > 0) {
    const profile::ShapeParameters shape{s.half_width, s.depth, s.reach};
    nlohmann::json points = nlohmann::json::array();
    for (int i = 0; i < samples; ++i) {
      // The last sample is exactly A (f(A) = 0), not A * (N-1)/(N-1) rounded.
      const double x = i + 1 == samples ? s.reach : s.reach * (static_cast<double>(i) / (samples - 1));
      points.push_back({x, profile::shapeValue(x, shape)});
    }
    out["samples"] = points;
  }
  return out;
}

void runProfile(const ProfileArguments& args) {
  profile::ProfileSolveOptions options;
  if (args.method == "exact") {
    options.method = profile::SolveMethod::exact;
  } else if (args.method == "approx") {
    options.method = profile::SolveMethod::approximate;
  } else {
    throw UsageError("--method must be exact or approx, got '" + args.method + "'");
  }
  options.rest_reach = args.reach;
  options.gain = args.gain;
  if (args.depth_limit) options.depth_limit = profile::DepthLimit{*args.depth_limit, args.knee};
  if (args.samples == 1 || args.samples < 0 || args.samples > 1000000)
    throw UsageError("--samples must be 0 or in [2, 1000000], got " + std::to_string(args.samples));

  bool is_range = false;
  const std::vector<double> shrinks = parseShrinkValues(args.shrink, is_range);
  nlohmann::json results = nlohmann::json::array();
  for (const double shrink : shrinks) {
    profile::ProfileSolution solution;
    try {
      solution = profile::solveProfile(args.a0, args.h0, shrink, options);
    } catch (const profile::InvalidProfileInput& e) { throw UsageError(e.what()); }
    results.push_back(toJson(shrink, solution, args.samples));
  }
  std::cout << (is_range ? results : results.front()).dump(2) << "\n";
}

void addProfileCommand(CLI::App& app) {
  auto args = std::make_shared<ProfileArguments>();
  CLI::App* command = app.add_subcommand("profile", "Solve a wrinkle cross-section at shrink ratio S and print it as JSON");
  command->add_option("--a0", args->a0, "Rest half-width a0 > 0 (model units)")->required()->check(furrow::cli::decimalNumber());
  command->add_option("--h0", args->h0, "Rest depth h0 >= 0 (model units)")->required()->check(furrow::cli::decimalNumber());
  command->add_option("--s", args->shrink, "Shrink ratio S > 0, or a range START:STOP:N")->required();
  command->add_option("--reach", args->reach, "Rest reach A0 > 2 a0 (default 20 a0 / 3, volume preserving)")
      ->check(furrow::cli::decimalNumber());
  command->add_option("--method", args->method, "exact (Eq. 6, safeguarded Newton-Halley) or approx (Eq. 9)")
      ->capture_default_str();
  command->add_option("--gain", args->gain, "Driver gain g >= 0: S_eff = 1 - g (1 - S)")
      ->capture_default_str()
      ->check(furrow::cli::decimalNumber());
  command->add_option("--depth-limit", args->depth_limit, "Smooth depth limit L > 0 (model units)")
      ->check(furrow::cli::decimalNumber());
  command->add_option("--depth-limit-knee", args->knee, "Depths below knee * L pass unchanged, in [0, 1)")
      ->capture_default_str()
      ->check(furrow::cli::decimalNumber());
  command->add_option("--samples", args->samples, "Also print N >= 2 samples [x, f(x)] over [0, A]")
      ->check(furrow::cli::integerNumber());
  command->callback([args] { runProfile(*args); });
}

}  // namespace

FURROW_CLI_COMMAND(addProfileCommand)
