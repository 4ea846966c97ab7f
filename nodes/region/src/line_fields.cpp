#include "furrow/region/line_fields.h"

#include <cmath>

namespace furrow::region {

using nlohmann::ordered_json;

const LineField* findLineField(std::string_view key) {
  for (const LineField& f : kLineFields)
    if (key == f.key) return &f;
  return nullptr;
}

std::string lineFieldKeys() {
  std::string keys;
  for (const LineField& f : kLineFields) keys += (keys.empty() ? "" : ", ") + std::string(f.key);
  return keys;
}

double lineFieldLowerBound(const LineField& field, double a0) {
  return field.range.lo_times_a0 ? field.range.lo * a0 : field.range.lo;
}

bool inLineFieldRange(const LineField& field, double value, double a0) {
  const LineFieldRange& r = field.range;
  const double lo = lineFieldLowerBound(field, a0);
  return (r.lo_open ? value > lo : value >= lo) && (r.hi_open ? value < r.hi : value <= r.hi);
}

ordered_json lineRecordJson(const WrinkleLine& line, double block_sigma) {
  ordered_json record = ordered_json::object();
  for (const LineField& f : kLineFields) {
    switch (f.type) {
      case LineFieldType::String: {
        const std::string& v = line.*f.text;
        if (f.required || !v.empty()) record[f.key] = v;
        break;
      }
      case LineFieldType::UvPoints: {
        ordered_json points = ordered_json::array();
        for (const Eigen::Vector2d& p : line.*f.points) points.push_back({p.x(), p.y()});
        record[f.key] = std::move(points);
        break;
      }
      case LineFieldType::Number:
        if (f.optional_number) {
          if (const auto& v = line.*f.optional_number) record[f.key] = *v;
        } else {
          const double v = line.*f.number, unset = f.block_default ? block_sigma : f.default_value;
          if (f.required || v != unset) record[f.key] = v;
        }
        break;
    }
  }
  return record;
}

namespace {

// "rest half-width (model units), > 0": the doc, the unit of a number field, the range.
std::string meaning(const LineField& f) {
  std::string s = f.doc;
  if (f.type == LineFieldType::Number && *f.unit) s += std::string(" (") + f.unit + ")";
  if (*f.range.rule) s += std::string(", ") + f.range.rule;
  return s;
}

}  // namespace

ordered_json lineRecordSchema() {
  ordered_json properties = ordered_json::object();
  ordered_json required = ordered_json::array();
  for (const LineField& f : kLineFields) {
    ordered_json p = ordered_json::object();
    switch (f.type) {
      case LineFieldType::String:
        p["type"] = "string";
        break;
      case LineFieldType::UvPoints:
        p["type"] = "array";
        p["minItems"] = 2;
        p["items"] = {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 2}, {"maxItems", 2}};
        break;
      case LineFieldType::Number:
        p["type"] = "number";
        // Absolute bounds only: a bound relative to a0 is in the description.
        if (!f.range.lo_times_a0 && std::isfinite(f.range.lo)) p[f.range.lo_open ? "exclusiveMinimum" : "minimum"] = f.range.lo;
        if (std::isfinite(f.range.hi)) p[f.range.hi_open ? "exclusiveMaximum" : "maximum"] = f.range.hi;
        if (!f.required && !std::isnan(f.default_value)) p["default"] = f.default_value;
        break;
    }
    p["description"] = meaning(f) + (f.required ? "; required" : "; default: " + std::string(f.default_doc));
    if (*f.unit) p["x-unit"] = f.unit;
    properties[f.key] = std::move(p);
    if (f.required) required.push_back(f.key);
  }
  ordered_json schema = ordered_json::object();
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["title"] = "Furrow wrinkle line record";
  schema["description"] =
      "One record of a lines file's \"lines\" array, or of a wrinkleLines node's \"lines\" input. Generated from "
      "kLineFields (nodes/region/include/furrow/region/line_fields.h); validateLines also checks what one field alone "
      "cannot say (wrinkle_lines.h: magnitudes against the chart, h0 and depthLimit <= reach, unique names).";
  schema["type"] = "object";
  schema["required"] = std::move(required);
  schema["additionalProperties"] = false;
  schema["properties"] = std::move(properties);
  return schema;
}

std::string lineFieldsMarkdown() {
  std::string table = "| field | meaning | default |\n|---|---|---|\n";
  for (const LineField& f : kLineFields)
    table += std::string("| `") + f.key + "` | " + meaning(f) + " | " + f.default_doc + " |\n";
  return table;
}

}  // namespace furrow::region
