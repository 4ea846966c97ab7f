#include "cli_inputs.h"

#include "cli_registry.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>

namespace furrow::cli {
namespace {

// The decimal grammar of parseDecimal, checked by hand: from_chars alone would take "inf" and
// "nan", and strtod (what CLI11 uses) also hex floats.
bool isDecimalSyntax(const std::string& t) {
  size_t i = 0, digits = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    size_t exponent = 0;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == t.size();
}

}  // namespace

double parseDecimal(const std::string& text, const std::string& option) {
  if (text.empty()) throw UsageError(option + ": a number is needed, got an empty value");
  if (!isDecimalSyntax(text))
    throw UsageError(option + " '" + text + "': not a decimal number (hex, nan and inf are not accepted)");
  const std::string digits = text[0] == '+' ? text.substr(1) : text;  // from_chars takes no '+'
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range || !std::isfinite(value))
    throw UsageError(option + " '" + text + "': out of the range of a double");
  if (error != std::errc() || end != digits.data() + digits.size())
    throw UsageError(option + " '" + text + "': not a decimal number");
  return value;
}

long long parseInteger(const std::string& text, const std::string& option, long long minimum, long long maximum) {
  if (text.empty()) throw UsageError(option + ": an integer is needed, got an empty value");
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range ||
      (error == std::errc() && end == text.data() + text.size() && (value < minimum || value > maximum)))
    throw UsageError(option + " '" + text + "': out of range [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
  if (error != std::errc() || end != text.data() + text.size()) throw UsageError(option + " '" + text + "': not an integer");
  return value;
}

CLI::Validator decimalNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          parseDecimal(text, "value");
        } catch (const UsageError& e) { return e.what(); }
        return {};
      },
      "NUMBER", "decimal number");
}

CLI::Validator integerNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          parseInteger(text, "value", std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
        } catch (const UsageError& e) { return e.what(); }
        return {};
      },
      "INT", "integer");
}

FrameRange parseFrameRange(const std::string& text, const std::string& option) {
  if (text.empty()) throw UsageError(option + ": a frame or a range A:B is needed, got an empty value");
  const auto colon = text.find(':');
  const std::string a = text.substr(0, colon), b = colon == std::string::npos ? a : text.substr(colon + 1);
  auto frame = [&](const std::string& part) {
    try {
      return parseInteger(part, option, 0, std::numeric_limits<int>::max());
    } catch (const UsageError&) {
      throw UsageError(option + " " + text + ": expected A:B or A, frames are integers >= 0 (got '" + part + "')");
    }
  };
  const long long first = frame(a), last = frame(b);
  if (last < first) throw UsageError(option + " " + text + ": the last frame is before the first");
  const long long count = last - first + 1;
  if (count > kMaxFramesPerCommand)
    throw UsageError(option + " " + text + ": would evaluate " + std::to_string(count) +
                     " frames; one command evaluates at most " + std::to_string(kMaxFramesPerCommand));
  return {static_cast<int>(first), static_cast<int>(last)};
}

void requireInputFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw UsageError(what + " " + path + ": is a directory, not a file");
  if (!std::filesystem::exists(status)) throw UsageError(what + " " + path + ": no such file");
}

}  // namespace furrow::cli
