#pragma once
// Reading wrinkle lines from JSON (schema in nodes/region/README.md).
//
// Accepted documents:
//   - a lines file: {"lines": [LINE, ...], "sigma": s?, "chart": CHART?}
//   - a rig:        {"format": 1, "nodes": [{"type": "wrinkleLines", "values": {"lines": [...], ...}}, ...]}
//     (the lines of every wrinkleLines node, in node order).
// LINE = {"name": str, "points": [[u, v], ...], "a0": num, "h0": num, "reach": num?, "taper": num?,
//         "joint": str?, "sigma": num?}; CHART = {"min": [u, v], "max": [u, v]} or {"polygon": [[u, v], ...]}.
// Unknown keys in a line, and unknown top-level keys of a lines file, are errors (they are usually
// typos); a rig node's values may hold other keys (its other plugs).
#include "furrow/region/wrinkle_lines.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace furrow::region {

struct LinesDocument {
  std::vector<WrinkleLine> lines;
  UvChart chart;
};

// Errors: LineError naming `source`, the line (index and name) and the field or point index.
LinesDocument parseLinesJson(const nlohmann::json& doc, const std::string& source = "lines");
// Lines files larger than this are refused before they are read (a drawn stroke of a million
// points is about 40 MB of JSON).
inline constexpr unsigned long long kMaxLinesFileBytes = 256ull << 20;
// Also LineError for a directory, a file over kMaxLinesFileBytes, unreadable or bad JSON.
LinesDocument readLinesFile(const std::string& path);

}  // namespace furrow::region
