#pragma once
// The fields of a wrinkle line record, listed once. Everything that reads, writes, checks or
// documents a line record uses this table:
//   - the reader (read_lines.cpp: parseLinesBlock): known keys, required keys, types, the
//     "sigma" a line inherits from its block;
//   - the field checks of validateLines (wrinkle_lines.cpp): each number field's valid range,
//     in table order (a bound relative to a0 after the others), with the messages naming the line
//     and the field;
//   - the writers (lineRecordJson below: `furrow lines add`, tests/region/region_stress.cpp), and
//     `furrow lines mirror`, which renames the string fields (the line's name and its joints');
//   - the JSON Schema of a line record, nodes/region/line_record.schema.json (lineRecordSchema;
//     tests/region/line_fields_test.cpp checks that the file equals it);
//   - README.md "Wrinkle lines", whose field table is lineFieldsMarkdown() (the same test checks it),
//     and the example record of nodes/region/README.md (the same test checks its keys);
//   - the wrinkleLines node's `lines` plug doc (lineFieldKeys);
//   - the Python module's furrow.line_fields(), whose string fields furrow.lines.mirror_lines
//     renames; tests/python/test_lines.py checks the rig's records and those furrow.lines writes
//     against it, tests/blender the record of a line drawn in the add-on. (The add-on's panel
//     still names the fields it edits itself.)
// A new field: add it to WrinkleLine and to kLineFields, then regenerate the schema file and the
// README table (the test prints both when they differ, and writes them next to the test binary).
#include "furrow/region/wrinkle_lines.h"

#include <nlohmann/json.hpp>

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furrow::region {

enum class LineFieldType {
  String,    // a JSON string (WrinkleLine std::string member)
  UvPoints,  // [[u, v], ...] (WrinkleLine::points)
  Number,    // a JSON number (a double member, or an optional one: unset when the key is absent)
};

// Valid values of a number field: bound `lo` (inclusive unless lo_open) to `hi` (likewise);
// with lo_times_a0 the lower bound is lo * a0 of the same line. `rule` is how messages and docs
// say it ("> 0", "in [0, 100]"; for a bound relative to a0 messages add " = <the bound>").
struct LineFieldRange {
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_open = false;
  double hi = std::numeric_limits<double>::infinity();
  bool hi_open = false;
  bool lo_times_a0 = false;
  const char* rule = "";
};

struct LineField {
  const char* key;  // the JSON key, also the name messages give the field
  LineFieldType type;
  const char* unit;  // "model units", "UV", "model length / UV length", "" (none)
  bool required;
  // Number fields: the value of a record without the key (WrinkleLine{}'s); NaN for an optional
  // member (unset). With block_default, a line without the key takes its block's value of the
  // same key (a lines file's top-level "sigma"), else this one.
  double default_value;
  bool block_default;
  const char* default_doc;  // the default as docs say it ("required", "20/3 a0 (preserves volume)")
  LineFieldRange range;     // number fields only
  const char* doc;          // what it is, without unit and range (docs add them)
  // Where the field lives in WrinkleLine: the member of its type, the others null.
  std::string WrinkleLine::*text = nullptr;
  std::vector<Eigen::Vector2d> WrinkleLine::*points = nullptr;
  double WrinkleLine::*number = nullptr;
  std::optional<double> WrinkleLine::*optional_number = nullptr;
};

namespace line_fields_detail {
constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr LineFieldRange atLeast(double lo, const char* rule) { return {lo, false, kInf, false, false, rule}; }
constexpr LineFieldRange above(double lo, const char* rule) { return {lo, true, kInf, false, false, rule}; }
constexpr LineField text(const char* key, bool required, const char* default_doc, const char* doc,
                         std::string WrinkleLine::*member) {
  return {key, LineFieldType::String, "", required, kUnset, false, default_doc, {}, doc, member, nullptr, nullptr, nullptr};
}
constexpr LineField number(const char* key, const char* unit, bool required, double default_value, const char* default_doc,
                           LineFieldRange range, const char* doc, double WrinkleLine::*member, bool block_default = false) {
  return {key,           LineFieldType::Number,
          unit,          required,
          default_value, block_default,
          default_doc,   range,
          doc,           nullptr,
          nullptr,       member,
          nullptr};
}
}  // namespace line_fields_detail

// The fields in the order the reader reads them and validateLines checks them (README's order).
inline constexpr std::array<LineField, 11> kLineFields = [] {
  using namespace line_fields_detail;
  constexpr bool kRequired = true, kOptional = false;
  return std::array<LineField, 11>{{
      text("name", kRequired, "required", "unique, non-empty", &WrinkleLine::name),
      {"points",
       LineFieldType::UvPoints,
       "UV",
       kRequired,
       kUnset,
       false,
       "required",
       {},
       ">= 2 UV points inside the chart, as drawn (jitter, duplicates, collinear runs and tiny segments are cleaned, "
       "see below); at most 1,000,000",
       nullptr,
       &WrinkleLine::points,
       nullptr,
       nullptr},
      number("a0", "model units", kRequired, 0.0, "required", above(0.0, "> 0"), "rest half-width", &WrinkleLine::a0),
      number("h0", "model units", kRequired, 0.0, "required", atLeast(0.0, ">= 0"), "rest depth", &WrinkleLine::h0),
      {"reach",
       LineFieldType::Number,
       "model units",
       kOptional,
       kUnset,
       false,
       "20/3 a0 (preserves volume)",
       {2.0, true, kInf, false, true, "> 2 a0"},
       "A",
       nullptr,
       nullptr,
       nullptr,
       &WrinkleLine::reach},
      number("taper", "model units", kOptional, 0.0, "0", atLeast(0.0, ">= 0"), "depth fade length at free ends",
             &WrinkleLine::taper),
      number("sigma", "model length / UV length", kOptional, 1.0, "the file's `sigma`, else the mesh's, else 1",
             above(0.0, "> 0"), "UV-to-model scale of this line", &WrinkleLine::sigma, true),
      text("joint", kOptional, "none", "the driving joint (a glTF joint name)", &WrinkleLine::joint),
      text("parentJoint", kOptional, "the skeleton parent (required in a flat rig such as the WebXR hand)",
           "the joint it bends against", &WrinkleLine::parentJoint),
      number("gain", "", kOptional, 1.0, "1", {0.0, false, 100.0, false, false, "in [0, 100]"},
             "driver gain g: S_eff = 1 - g (1 - S)", &WrinkleLine::gain),
      number("depthLimit", "model units", kOptional, 0.0, "0", atLeast(0.0, ">= 0 (0 = none)"), "smooth depth limit",
             &WrinkleLine::depthLimit),
  }};
}();

// The field of that key, or null.
const LineField* findLineField(std::string_view key);
// "name, points, a0, ...": the keys in table order.
std::string lineFieldKeys();

// Whether `value` (finite) is in the field's range; `a0` is the line's (for a bound relative to it).
bool inLineFieldRange(const LineField& field, double value, double a0);
// The lower bound of a range relative to a0 (lo * a0), else lo.
double lineFieldLowerBound(const LineField& field, double a0);

// A line as a record: the required fields, and each optional one whose value differs from what a
// record without it reads as (an unset reach, an empty joint, taper 0, gain 1, depthLimit 0; sigma
// equal to `block_sigma`, the sigma of the block it will sit in). Keys in table order. Reading the
// record in a block of that sigma gives back `line`.
nlohmann::ordered_json lineRecordJson(const WrinkleLine& line, double block_sigma = 1.0);

// The JSON Schema (draft 2020-12) of one line record: nodes/region/line_record.schema.json.
nlohmann::ordered_json lineRecordSchema();
// README.md's field table (| field | meaning | default |), one row per field, "\n" after each row.
std::string lineFieldsMarkdown();

}  // namespace furrow::region
