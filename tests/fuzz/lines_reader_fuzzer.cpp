// Fuzz targets: the wrinkle-lines reader (lines_reader), and the reader with the region stage
// (region_pipeline, built with FURROW_FUZZ_REGION). JSON text -> parseLinesJson -> validateLines
// [-> buildRegion and remeshRegion of every group, isotropic and anisotropic].
// Contract checked: malformed JSON is refused by the parser; the reader and validateLines either
// succeed or throw LineError; buildRegion never fails on a set validateLines accepted (issue 11);
// remeshRegion succeeds or refuses the vertex budget (std::invalid_argument up front,
// std::runtime_error from its guard); nothing else escapes (a std::logic_error is a bug), and a
// mesh that comes out has finite coordinates and in-range triangle indices.
//
// Bounds of region_pipeline (the fuzzer's, to keep one execution well under a second under ASan;
// the library's own limits are issue 16's business): at most 8 lines of at most 32 points, reach
// <= 20 a0, a line at most 40 a0 long, and the remesh stops at 5,000 vertices (environment
// variable FURROW_FUZZ_REMESH_VERTICES, for long runs: meshing is what an execution costs, so a
// smaller budget runs more line sets per second, each still built, validated and meshed up to it).
// lines_reader has no bounds but the input size: it runs at the reader's speed, so long runs reach
// tens of millions.
#include "fuzz_support.h"

#include <furrow/region/read_lines.h>
#include <furrow/region/remesh_region.h>
#include <furrow/region/voronoi_region.h>
#include <furrow/region/wrinkle_lines.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace furrow;

#ifdef FURROW_FUZZ_REGION
namespace {

constexpr size_t kMaxLines = 8;
constexpr size_t kMaxPoints = 32;
constexpr double kMaxReachOverA0 = 20.0;
constexpr double kMaxLengthOverA0 = 40.0;

double uvLength(const region::WrinkleLine& line) {
  double length = 0.0;
  for (size_t i = 1; i < line.points.size(); ++i) length += (line.points[i] - line.points[i - 1]).norm();
  return length;
}

// Inputs beyond the fuzzer's bounds (the comparisons are false for NaN: then the reader decides).
bool outsideBounds(const std::vector<region::WrinkleLine>& lines) {
  if (lines.size() > kMaxLines) return true;
  for (const auto& line : lines) {
    if (line.points.size() > kMaxPoints) return true;
    if (line.reach && *line.reach > kMaxReachOverA0 * line.a0) return true;
    if (uvLength(line) * line.sigma > kMaxLengthOverA0 * line.a0) return true;
  }
  return false;
}

// The remesh vertex budget: 5,000, or FURROW_FUZZ_REMESH_VERTICES (a whole number >= 3).
long remeshVertexBudget() {
  static const long budget = [] {
    const char* text = std::getenv("FURROW_FUZZ_REMESH_VERTICES");
    if (!text || !*text) return 5'000L;
    char* end = nullptr;
    const long value = std::strtol(text, &end, 10);
    if (*end != '\0' || value < 3) {
      std::fprintf(stderr, "fuzz: FURROW_FUZZ_REMESH_VERTICES must be a whole number >= 3, not '%s'\n", text);
      std::abort();
    }
    std::fprintf(stderr, "fuzz: remesh vertex budget %ld (FURROW_FUZZ_REMESH_VERTICES)\n", value);
    return value;
  }();
  return budget;
}

void checkMesh(const region::RegionMesh& mesh) {
  if (!mesh.uv.allFinite()) fuzz::contractViolated("remeshRegion gave a non-finite vertex");
  const long n = mesh.uv.rows();
  for (Eigen::Index i = 0; i < mesh.triangles.size(); ++i) {
    if (mesh.triangles.data()[i] < 0 || mesh.triangles.data()[i] >= n) {
      fuzz::contractViolated("remeshRegion gave a triangle index out of range");
    }
  }
}

}  // namespace
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return 0;
  try {
    region::LinesDocument parsed = region::parseLinesJson(doc, "fuzz.json");
#ifdef FURROW_FUZZ_REGION
    if (outsideBounds(parsed.lines)) return 0;
#endif
    region::LineValidationOptions validation;
    validation.chart = parsed.chart;
    const region::LineSet set = region::validateLines(std::move(parsed.lines), validation);
#ifdef FURROW_FUZZ_REGION
    region::RemeshOptions remesh;
    remesh.max_vertices = remeshVertexBudget();
    for (int g = 0; g < static_cast<int>(set.groups.size()); ++g) {
      region::Region built;
      try {
        built = region::buildRegion(set, g);
      } catch (const std::exception& e) {
        fuzz::contractViolated((std::string("buildRegion failed on validated lines: ") + e.what()).c_str());
      }
      for (const bool anisotropic : {false, true}) {
        remesh.anisotropic = anisotropic;
        try {
          checkMesh(region::remeshRegion(built, remesh));
        } catch (const std::invalid_argument&) {  // over the vertex budget, refused up front
        } catch (const std::runtime_error&) {     // the refinement guard
        }
      }
    }
#else
    (void)set;
#endif
  } catch (const region::LineError&) {}
  return 0;
}
