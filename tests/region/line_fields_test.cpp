// The line field table (line_fields.h): WrinkleLine's defaults, the reader and the writer agree
// with it, and the docs generated from it (the JSON Schema file, README's field table, the
// example record of nodes/region/README.md) are up to date.
#include "furrow/region/line_fields.h"
#include "furrow/region/read_lines.h"
#include "region_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace furrow::region {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// On a mismatch the generated text is written next to the test binary, to copy over.
void expectGenerated(const std::string& file, const std::string& found, const std::string& expected) {
  if (found == expected) return;
  const std::string out = "generated_" + file.substr(file.find_last_of('/') + 1);
  std::ofstream(out) << expected;
  ADD_FAILURE() << file << " is out of date with kLineFields (line_fields.h); the generated text is in " << out << ":\n"
                << expected;
}

// The members in which two lines differ, in table order ("" = none). Written out member by member,
// not through the table, so that a member the table leaves out shows.
std::string differingMembers(const WrinkleLine& a, const WrinkleLine& b) {
  std::string keys;
  const auto differs = [&](bool d, const char* key) {
    if (d) keys += (keys.empty() ? "" : ", ") + std::string(key);
  };
  differs(a.name != b.name, "name");
  differs(a.points != b.points, "points");
  differs(a.a0 != b.a0, "a0");
  differs(a.h0 != b.h0, "h0");
  differs(a.reach != b.reach, "reach");
  differs(a.taper != b.taper, "taper");
  differs(a.sigma != b.sigma, "sigma");
  differs(a.joint != b.joint, "joint");
  differs(a.parentJoint != b.parentJoint, "parentJoint");
  differs(a.gain != b.gain, "gain");
  differs(a.depthLimit != b.depthLimit, "depthLimit");
  return keys;
}

TEST(LineFields, KeysAreUniqueAndEachNamesOneMemberOfItsType) {
  std::set<std::string> keys;
  for (const LineField& f : kLineFields) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key;
    EXPECT_EQ(findLineField(f.key), &f);
    const int members = (f.text != nullptr) + (f.points != nullptr) + (f.number != nullptr) + (f.optional_number != nullptr);
    EXPECT_EQ(members, 1) << f.key;
    EXPECT_EQ(f.type == LineFieldType::String, f.text != nullptr) << f.key;
    EXPECT_EQ(f.type == LineFieldType::UvPoints, f.points != nullptr) << f.key;
    EXPECT_EQ(f.type == LineFieldType::Number, f.number != nullptr || f.optional_number != nullptr) << f.key;
    EXPECT_TRUE(*f.doc) << f.key;
    EXPECT_TRUE(*f.default_doc) << f.key;
    EXPECT_EQ(f.required, std::string(f.default_doc) == "required") << f.key;
  }
  EXPECT_EQ(findLineField("sigmaa"), nullptr);
  EXPECT_EQ(lineFieldKeys(), "name, points, a0, h0, reach, taper, sigma, joint, parentJoint, gain, depthLimit");
}

TEST(LineFields, EveryMemberOfWrinkleLineIsInTheTable) {
  // Each field set through the table to a value other than its default: the line then differs
  // from WrinkleLine{} in every member, so no member is left out (compared member by member).
  WrinkleLine l;
  double value = 2.5;
  for (const LineField& f : kLineFields) {
    if (f.text) l.*f.text = std::string("x") + f.key;
    if (f.points) l.*f.points = {{0.1, 0.2}, {0.3, 0.4}};
    if (f.number) l.*f.number = value += 1.0;
    if (f.optional_number) l.*f.optional_number = value += 1.0;
  }
  EXPECT_EQ(differingMembers(l, WrinkleLine{}), lineFieldKeys());
  EXPECT_EQ(kLineFields.size(), 11u) << "a new WrinkleLine member: compare it in differingMembers";
}

TEST(LineFields, DefaultsAreWrinkleLinesDefaults) {
  const WrinkleLine d;
  for (const LineField& f : kLineFields) {
    if (f.number) { EXPECT_EQ(d.*f.number, f.default_value) << f.key; }
    if (f.optional_number) {
      EXPECT_FALSE(d.*f.optional_number) << f.key;
      EXPECT_TRUE(std::isnan(f.default_value)) << f.key;
    }
    if (f.text) { EXPECT_EQ(d.*f.text, "") << f.key; }
  }
}

TEST(LineFields, TheWriterWritesWhatTheReaderReadsBack) {
  const WrinkleLine minimal = test::line("crease", {{0.1, 0.2}, {0.4, 0.25}}, 0.01);
  EXPECT_EQ(lineRecordJson(minimal).dump(), R"({"name":"crease","points":[[0.1,0.2],[0.4,0.25]],"a0":0.01,"h0":0.005})");
  WrinkleLine full = minimal;
  full.reach = 0.07;
  full.taper = 0.02;
  full.sigma = 0.36;
  full.joint = "mcp";
  full.parentJoint = "wrist";
  full.gain = 1.5;
  full.depthLimit = 0.003;
  EXPECT_EQ(lineRecordJson(full).dump(),
            R"({"name":"crease","points":[[0.1,0.2],[0.4,0.25]],"a0":0.01,"h0":0.005,"reach":0.07,"taper":0.02,)"
            R"("sigma":0.36,"joint":"mcp","parentJoint":"wrist","gain":1.5,"depthLimit":0.003})");
  // In a block of sigma 0.36 the line's own sigma is left out, and read back from the block.
  EXPECT_FALSE(lineRecordJson(full, 0.36).contains("sigma"));
  for (const double block_sigma : {1.0, 0.36}) {
    const nlohmann::json doc = nlohmann::json::parse(
        nlohmann::ordered_json{{"sigma", block_sigma}, {"lines", {lineRecordJson(full, block_sigma)}}}.dump());
    EXPECT_EQ(differingMembers(parseLinesJson(doc).lines.at(0), full), "") << block_sigma;
  }
}

TEST(LineFields, RangesGiveTheValidationMessages) {
  // Each number field out of its range is refused by validateLines with the table's rule.
  for (const LineField& f : kLineFields) {
    if (f.type != LineFieldType::Number) continue;
    WrinkleLine l = test::line("l", {{0.1, 0.5}, {0.4, 0.5}}, 0.01);
    const double bad = f.range.lo_times_a0 ? f.range.lo * l.a0 : std::isfinite(f.range.hi) ? f.range.hi + 1.0 : f.range.lo - 1.0;
    if (f.optional_number) l.*f.optional_number = bad;
    if (f.number) l.*f.number = bad;
    EXPECT_FALSE(inLineFieldRange(f, bad, l.a0)) << f.key;
    try {
      validateLines({l});
      ADD_FAILURE() << f.key << " = " << bad << " accepted";
    } catch (const LineError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(f.key) + " = "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::string(" must be ") + f.range.rule), std::string::npos) << e.what();
    }
  }
}

TEST(LineFields, TheSchemaFileIsGeneratedFromTheTable) {
  const std::string file = test::sourceDir() + "/nodes/region/line_record.schema.json";
  expectGenerated(file, readText(file), lineRecordSchema().dump(2) + "\n");
}

TEST(LineFields, ReadmeFieldTableIsGeneratedFromTheTable) {
  const std::string file = test::sourceDir() + "/README.md";
  const std::string readme = readText(file);
  const size_t section = readme.find("\n## Wrinkle lines\n");
  ASSERT_NE(section, std::string::npos);
  const size_t start = readme.find("| field | meaning | default |", section);
  ASSERT_NE(start, std::string::npos);
  size_t end = start;
  while (end < readme.size() && readme[end] == '|') end = readme.find('\n', end) + 1;
  expectGenerated(file, readme.substr(start, end - start), lineFieldsMarkdown());
}

TEST(LineFields, RegionReadmeExampleRecordHasEveryField) {
  const std::string readme = readText(test::sourceDir() + "/nodes/region/README.md");
  const size_t start = readme.find("```json\n", readme.find("## Lines file schema"));
  ASSERT_NE(start, std::string::npos);
  const size_t end = readme.find("```\n", start + 8);
  const std::string example = std::regex_replace(readme.substr(start + 8, end - start - 8), std::regex("//[^\n]*"), "");
  const nlohmann::ordered_json doc = nlohmann::ordered_json::parse(example);
  std::string keys;
  for (const auto& item : doc.at("lines").at(0).items()) keys += (keys.empty() ? "" : ", ") + item.key();
  EXPECT_EQ(keys, lineFieldKeys());
  EXPECT_NO_THROW(parseLinesJson(nlohmann::json::parse(example)));
}

}  // namespace
}  // namespace furrow::region
