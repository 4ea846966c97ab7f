#pragma once
// What every command checks of its command line before any work: numbers, frame ranges and input
// files. Every error is a UsageError (exit code 2) naming the option and the value.
#include <CLI/CLI.hpp>

#include <string>

namespace furrow::cli {

/// The most frames one command evaluates (`eval --frames A:B`): 100,000. An animated glTF keeps
/// each frame's pose and line depths (not its mesh) until it is written; OBJ frames go to disk.
inline constexpr long long kMaxFramesPerCommand = 100'000;

/// Frames per second a command accepts (`--fps`): [0.001, 1,000,000]. Key times frame / fps stay
/// normal, finite floats (glTF stores them as float).
inline constexpr double kMinFps = 1e-3, kMaxFps = 1e6;

/// The frames of an animated glTF must be below 2^24 = 16,777,216: past it, consecutive key times
/// frame / fps are no longer distinct in float (glTF's key time type).
inline constexpr long long kMaxAnimatedFrame = 1LL << 24;

/// A decimal number as the command line accepts it: [+-]digits[.digits][(e|E)[+-]digits] (also
/// ".5", "5."), finite in double precision. Refused, naming `option` and the text: empty text, hex
/// floats (0x1p-3), nan / inf, anything trailing, a value out of double range (1e400, 1e-400).
double parseDecimal(const std::string& text, const std::string& option);

/// An integer in [minimum, maximum], decimal digits only (no sign other than '-', no spaces).
long long parseInteger(const std::string& text, const std::string& option, long long minimum, long long maximum);

/// CLI11 validators applying parseDecimal / parseInteger (int range) to an option's text before
/// CLI11 converts it; for list options they apply to each element.
CLI::Validator decimalNumber();
CLI::Validator integerNumber();

/// An inclusive frame range.
struct FrameRange {
  int first = 0, last = 0;
  int count() const { return last - first + 1; }
};

/// "A:B" (inclusive) or "A": frames are integers >= 0, B >= A, at most kMaxFramesPerCommand
/// frames (the error gives the number the range would need). `option` names the flag.
FrameRange parseFrameRange(const std::string& text, const std::string& option = "--frames");

/// An input file named on the command line: must exist and be a regular file. `what` names it in
/// the error ("rig", "--pose", "--lines"): "no such file" or "is a directory".
void requireInputFile(const std::string& path, const std::string& what);

}  // namespace furrow::cli
