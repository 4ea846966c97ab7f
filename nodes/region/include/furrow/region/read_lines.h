#pragma once
// Reading wrinkle lines from JSON (schema in nodes/region/README.md). This reader knows the
// lines format only; the rig format ({"format": 1, "nodes": [...]}) is read by the graph library
// and the CLI, which hand a wrinkleLines node's values to parseLinesBlock.
//
// A lines file: {"lines": [LINE, ...], "sigma": s?, "chart": CHART?}
// LINE = a line record: its fields (keys, types, which are required, defaults, ranges) are the
//   table kLineFields of line_fields.h (JSON Schema: nodes/region/line_record.schema.json); a
//   line without "sigma" takes the file's "sigma", else 1;
// CHART = {"min": [u, v], "max": [u, v]} or {"polygon": [[u, v], ...]}.
// Unknown keys in a line, and unknown top-level keys of a lines file, are errors (they are usually
// typos); a block inside a larger document (a rig node's values) may hold other keys.
#include "furrow/region/wrinkle_lines.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace furrow::region {

struct LinesDocument {
  std::vector<WrinkleLine> lines;
  UvChart chart;
};

// A lines file's document. Errors: LineError naming `source`, the line (index and name) and the
// field or point index; a document that is not an object, or has a top-level key other than
// "lines", "sigma", "chart".
LinesDocument parseLinesJson(const nlohmann::json& doc, const std::string& source = "lines");
// One block {"lines": [...], "sigma"?, "chart"?} inside a larger document (`where` names it in
// errors; other keys are ignored): its lines are appended to `doc`, its chart becomes doc's chart.
// `chart_seen` carries over blocks: a second block with a chart is a LineError.
void parseLinesBlock(const nlohmann::json& block, const std::string& where, LinesDocument& doc, bool& chart_seen);
// Lines files larger than this are refused before they are read (a drawn stroke of a million
// points is about 40 MB of JSON).
inline constexpr unsigned long long kMaxLinesFileBytes = 256ull << 20;
// The JSON of a file read as a lines file: LineError for a directory, a file over
// kMaxLinesFileBytes, unreadable or bad JSON (each naming the path).
nlohmann::json readLinesFileJson(const std::string& path);
// parseLinesJson of readLinesFileJson(path), errors naming the path.
LinesDocument readLinesFile(const std::string& path);

}  // namespace furrow::region
