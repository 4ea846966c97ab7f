// Surface strokes -> UV: strokes made from known UV positions (the UV locator gives each one's
// triangle and barycentric weights, the same weights on the 3-D corners give the stroke point)
// must map back to those UVs; strokes off the surface, far from it, or across a seam.
#include "furrow/mesh/surface_strokes.h"
#include "furrow/mesh/procedural_finger.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"
#include "furrow_test_support.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <memory>

using namespace furrow::mesh;

namespace {

// A mesh with its charts and a chart-labelled UV locator: what the tests build strokes from.
struct Surface {
  explicit Surface(TriangleMesh m)
      : mesh(std::move(m)), charts(computeUvCharts(mesh)), locator(mesh.uvs, mesh.triangles, charts.triangle_chart) {}
  TriangleMesh mesh;
  UvCharts charts;
  UvLocator locator;

  Eigen::Vector3d corner(int f, int k) const { return mesh.positions.row(mesh.triangles(f, k)).transpose(); }
  Eigen::Vector3d at(int f, const Eigen::Vector3d& w) const {
    return w[0] * corner(f, 0) + w[1] * corner(f, 1) + w[2] * corner(f, 2);
  }
  Eigen::Vector3d faceNormal(int f) const {
    return (corner(f, 1) - corner(f, 0)).cross(corner(f, 2) - corner(f, 0)).normalized();
  }

  // The 3-D point with UV `uv` (which must lie inside a triangle) and that triangle.
  std::pair<Eigen::Vector3d, int> onSurface(const Eigen::Vector2d& uv) const {
    const auto loc = locator.locate(uv);
    EXPECT_TRUE(loc) << "test UV (" << uv.transpose() << ") is outside the mesh";
    return {loc ? at(loc->triangle, loc->barycentric) : Eigen::Vector3d::Zero(), loc ? loc->triangle : 0};
  }
};

std::unique_ptr<Surface> finger() { return std::make_unique<Surface>(makeProceduralFinger().mesh); }

// Samples of a UV polyline, `per_segment` per segment, plus the last point.
std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& polyline, int per_segment) {
  std::vector<Eigen::Vector2d> out;
  for (size_t k = 0; k + 1 < polyline.size(); ++k)
    for (int s = 0; s < per_segment; ++s)
      out.push_back(polyline[k] + (polyline[k + 1] - polyline[k]) * (double(s) / per_segment));
  out.push_back(polyline.back());
  return out;
}

// Expects the stroke made from `uvs` (moved `offset` along each triangle's face normal) to map
// back to `uvs` within 1e-6, each point `|offset|` from the surface.
void expectRoundTrip(const Surface& s, const SurfaceProjector& projector, const std::string& name,
                     const std::vector<Eigen::Vector2d>& uvs, double offset) {
  SurfaceStroke stroke{name, {}};
  for (const auto& uv : uvs) {
    const auto [p, f] = s.onSurface(uv);
    stroke.points.push_back(p + offset * s.faceNormal(f));
  }
  const StrokeOnSurface mapped = projector.map(stroke, 0);
  ASSERT_EQ(mapped.points.size(), uvs.size());
  for (size_t k = 0; k < uvs.size(); ++k) {
    EXPECT_LT((mapped.points[k].uv - uvs[k]).norm(), 1e-6) << name << " point " << k;
    EXPECT_NEAR(mapped.points[k].distance, std::abs(offset), 1e-9) << name << " point " << k;
  }
  EXPECT_NEAR(mapped.max_distance, std::abs(offset), 1e-9);
}

}  // namespace

TEST(SurfaceStrokes, FingerStrokesMapToTheirUv) {
  const auto s = finger();
  const SurfaceProjector projector(s->mesh);
  // Around the side (inside the chart, not across its u = 0 / 1 seam), along it, diagonally.
  expectRoundTrip(*s, projector, "ring", densify({{0.05, 0.25}, {0.95, 0.25}}, 90), 0);
  expectRoundTrip(*s, projector, "along", densify({{0.3, 0.02}, {0.3, 0.48}}, 60), 0);
  expectRoundTrip(*s, projector, "diagonal", densify({{0.1, 0.1}, {0.6, 0.4}, {0.9, 0.05}}, 40), 0);
  // On the tip cap, a chart of its own.
  expectRoundTrip(*s, projector, "cap", densify({{0.65, 0.72}, {0.85, 0.78}}, 20), 0);
}

TEST(SurfaceStrokes, PointsSlightlyOffTheSurfaceStillMap) {
  const auto s = finger();
  const SurfaceProjector projector(s->mesh);
  // 20 micrometres outside the 8 mm finger: the finger is convex, so every point projects back
  // onto the point it was pushed off.
  expectRoundTrip(*s, projector, "outside", densify({{0.1, 0.1}, {0.6, 0.4}}, 40), 2e-5);
  // Inside, a point near a facet edge is closer to the next facet (that is the closest point):
  // the mapped point is then on that facet, still within the offset of where it was drawn.
  SurfaceStroke inside{"inside", {}};
  std::vector<Eigen::Vector3d> drawn;
  for (const auto& uv : densify({{0.1, 0.1}, {0.6, 0.4}}, 40)) {
    const auto [p, f] = s->onSurface(uv);
    drawn.push_back(p);
    inside.points.push_back(p - 2e-5 * s->faceNormal(f));
  }
  const StrokeOnSurface mapped = projector.map(inside, 0);
  int exact = 0;
  for (size_t k = 0; k < drawn.size(); ++k) {
    EXPECT_LE((mapped.points[k].position - drawn[k]).norm(), 2e-5 + 1e-12) << k;
    EXPECT_LE(mapped.points[k].distance, 2e-5 + 1e-12) << k;
    exact += (mapped.points[k].position - drawn[k]).norm() < 1e-9;
  }
  EXPECT_GT(exact, int(drawn.size()) / 2);  // away from the facet edges they are exact
}

TEST(SurfaceStrokes, StrokeAlongASeamStaysOnOneSide) {
  const auto s = finger();
  const SurfaceProjector projector(s->mesh);
  // The side chart meets itself at u = 0 / 1 (one 3-D line): a stroke on that line is on both
  // sides at once, and must come out on one of them, not alternating.
  SurfaceStroke stroke{"seam", {}};
  for (const auto& uv : densify({{0.0, 0.03}, {0.0, 0.47}}, 44)) stroke.points.push_back(s->onSurface(uv).first);
  const StrokeOnSurface mapped = projector.map(stroke, 0);
  const double u = mapped.points.front().uv.x();
  EXPECT_TRUE(std::abs(u) < 1e-9 || std::abs(u - 1) < 1e-9) << u;
  for (const auto& p : mapped.points) EXPECT_NEAR(p.uv.x(), u, 1e-9);
  EXPECT_NEAR(mapped.points.back().uv.y(), 0.47, 1e-6);
}

TEST(SurfaceStrokes, StrokeFarFromTheSurfaceIsRefusedWithItsDistance) {
  const auto s = finger();
  const int f = 100;
  const Eigen::Vector3d centre = s->at(f, Eigen::Vector3d::Constant(1.0 / 3));
  const SurfaceStroke good{"near", {s->onSurface({0.2, 0.2}).first, s->onSurface({0.3, 0.2}).first}};
  // The finger is convex: a point 0.02 along a face's outward normal is 0.02 from the surface.
  const SurfaceStroke far{"far",
                          {s->onSurface({0.2, 0.3}).first, s->onSurface({0.25, 0.3}).first, centre + 0.02 * s->faceNormal(f)}};
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {good, far}), StrokeError, "stroke 1 'far'", "point 2",
                    "0.02 model units from the surface", "limit 0.000831");
  SurfaceStrokeOptions wide;
  wide.max_distance = 0.03;
  EXPECT_NEAR(mapStrokesToUv(s->mesh, {good, far}, wide)[1].max_distance, 0.02, 1e-12);
}

TEST(SurfaceStrokes, StrokeAcrossASeamIsRefusedNamingThePoint) {
  const auto s = finger();
  // Around the finger through u = 0 / 1: one chart, but the UV jumps across the chart.
  SurfaceStroke ring{"wrap", {}};
  for (double u : {0.8, 0.85, 0.9, 0.95, 0.05, 0.1}) ring.points.push_back(s->onSurface({u, 0.25}).first);
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {ring}), StrokeError, "stroke 0 'wrap', point 4", "crosses a UV seam",
                    "issue 14 item 2");
  // From the side onto the tip cap: two charts. Side rows run up to the tip ring at v = 0.
  const Eigen::Vector3d tip_centre(0, 0.08, 0);
  SurfaceStroke onto_cap{"onto-cap",
                         {s->onSurface({0.25, 0.02}).first, s->onSurface({0.25, 0.001}).first,
                          0.5 * (s->onSurface({0.25, 0.001}).first + tip_centre)}};
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {onto_cap}), StrokeError, "stroke 0 'onto-cap', point 2", "lies in UV chart",
                    "crosses a UV seam");
}

TEST(SurfaceStrokes, BadStrokesAreRefused) {
  const auto s = finger();
  const Eigen::Vector3d p = s->onSurface({0.2, 0.2}).first;
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {SurfaceStroke{"one", {p}}}), StrokeError, "stroke 0 'one'", "1 point(s)");
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {SurfaceStroke{"nan", {p, Eigen::Vector3d(0, NAN, 0)}}}), StrokeError,
                    "stroke 0 'nan', point 1", "not finite");
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {SurfaceStroke{"dot", {p, p, p}}}), StrokeError, "stroke 0 'dot'",
                    "same surface point");
  SurfaceStrokeOptions bad;
  bad.seam_jump_ratio = 1;
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {SurfaceStroke{"x", {p, p + Eigen::Vector3d(0, 0.001, 0)}}}, bad),
                    std::invalid_argument, "seam_jump_ratio");
}

// An L-shaped flat sheet (3 unit squares of the 2 x 2 square, the top-right one missing), UV =
// position / 2: one chart with a concave corner at (1, 1).
TriangleMesh lShapedSheet() {
  TriangleMesh m;
  m.positions.resize(8, 3);
  m.positions << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0, 0, 2, 0, 1, 2, 0;
  m.uvs = m.positions.leftCols(2) / 2;
  m.normals = Normals::Zero(8, 3);
  m.normals.col(2).setOnes();
  m.triangles.resize(6, 3);
  m.triangles << 0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 3, 4, 7, 3, 7, 6;
  return m;
}

TEST(SurfaceStrokes, AStrokeAroundAConcaveChartCornerKeepsItsUvInsideTheChart) {
  // Two points on the two arms: the straight UV segment between them passes the missing square.
  // The stroke on the surface goes round the corner, so the UV polyline does too: 3-D midpoints
  // snapped to the sheet go in until every UV segment stays in the chart.
  const Surface s(lShapedSheet());
  const SurfaceProjector projector(s.mesh);
  const StrokeOnSurface mapped = projector.map({"round-the-corner", {{0.5, 1.8, 0}, {1.8, 0.5, 0}}}, 0);
  ASSERT_GE(mapped.points.size(), 3u);
  EXPECT_LT((mapped.points.front().uv - Eigen::Vector2d(0.25, 0.9)).norm(), 1e-15);
  EXPECT_LT((mapped.points.back().uv - Eigen::Vector2d(0.9, 0.25)).norm(), 1e-15);
  double closest_to_corner = 1;
  for (const SurfacePoint& p : mapped.points)
    closest_to_corner = std::min(closest_to_corner, (p.uv - Eigen::Vector2d(0.5, 0.5)).norm());
  EXPECT_LT(closest_to_corner, 0.05);  // round the corner, not across the notch
  for (size_t k = 0; k + 1 < mapped.points.size(); ++k)
    for (int j = 1; j < 16; ++j) {
      const Eigen::Vector2d p = mapped.points[k].uv + (mapped.points[k + 1].uv - mapped.points[k].uv) * (j / 16.0);
      EXPECT_TRUE(s.locator.locate(p).has_value()) << "segment " << k << " at " << p.transpose();
    }
  // Longer than the straight chord, and within 10 % of the shortest path on the sheet (through
  // the corner): the snapped midpoints walk along the border to the corner.
  EXPECT_GT(mapped.length_3d, std::hypot(1.3, 1.3));
  EXPECT_LT(mapped.length_3d, 1.1 * 2 * std::hypot(0.5, 0.8));
  // A stroke inside one arm is mapped point for point, nothing inserted.
  EXPECT_EQ(projector.map({"straight", {{0.2, 0.5, 0}, {1.8, 0.5, 0}, {1.8, 0.9, 0}}}, 0).points.size(), 3u);
}

TEST(SurfaceStrokes, LiftIsTheInverseOnOneChart) {
  const auto s = finger();
  const SurfaceProjector projector(s->mesh);
  for (const auto& uv : densify({{0.1, 0.1}, {0.6, 0.4}}, 30)) {
    const Eigen::Vector3d p = liftUvPoint(s->mesh, s->locator, uv, 0, "test point");
    EXPECT_LT((projector.closest(p).uv - uv).norm(), 1e-6);
  }
  EXPECT_THROW_WITH(liftUvPoint(s->mesh, s->locator, {0.5, 0.5}, 7, "line 'x' point 3"), std::invalid_argument,
                    "line 'x' point 3", "chart 7");
}

// ---- The sample hand ---------------------------------------------------------------------------

namespace {

std::unique_ptr<Surface> hand(const std::filesystem::path& path) { return std::make_unique<Surface>(readMesh(path).mesh); }

// The UV polylines of samples/hand_rig.json's wrinkleLines node.
std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> sampleRigLines() {
  std::ifstream in(std::filesystem::path(std::getenv("FURROW_SOURCE_DIR")) / "samples" / "hand_rig.json");
  const auto rig = nlohmann::json::parse(in);
  std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> out;
  for (const auto& node : rig["nodes"])
    if (node["type"] == "wrinkleLines")
      for (const auto& line : node["values"]["lines"]) {
        std::vector<Eigen::Vector2d> pts;
        for (const auto& p : line["points"]) pts.emplace_back(p[0].get<double>(), p[1].get<double>());
        out.emplace_back(line["name"].get<std::string>(), pts);
      }
  return out;
}

}  // namespace

TEST(SurfaceStrokesHand, EveryTrianglesInteriorMapsToItsUv) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const auto s = hand(path);
  const SurfaceProjector projector(s->mesh);
  int checked = 0;
  for (int f = 0; f < s->mesh.triangleCount(); ++f)
    for (const Eigen::Vector3d& w : {Eigen::Vector3d(0.2, 0.3, 0.5), Eigen::Vector3d(0.6, 0.25, 0.15)}) {
      Eigen::Vector2d uv = Eigen::Vector2d::Zero();
      for (int k = 0; k < 3; ++k) uv += w[k] * s->mesh.uvs.row(s->mesh.triangles(f, k)).transpose();
      const SurfacePoint p = projector.closest(s->at(f, w));
      EXPECT_LT((p.uv - uv).norm(), 1e-6) << "triangle " << f;
      EXPECT_LT(p.distance, 1e-9) << "triangle " << f;
      ++checked;
    }
  EXPECT_EQ(checked, 2 * 2314);
}

TEST(SurfaceStrokesHand, SampleRigLinesDrawnOnTheHandMapToTheirUv) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const auto s = hand(path);
  const SurfaceProjector projector(s->mesh);
  const auto lines = sampleRigLines();
  ASSERT_EQ(lines.size(), 22u);
  for (const auto& [name, uvs] : lines) {
    expectRoundTrip(*s, projector, name, densify(uvs, 16), 0);
    expectRoundTrip(*s, projector, name + " (10 um out)", densify(uvs, 16), 1e-5);
  }
}

TEST(SurfaceStrokesHand, StrokeAcrossAHandSeamIsRefused) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const auto s = hand(path);
  ASSERT_FALSE(s->charts.seam_edges.empty());
  // The two triangles on either side of the first seam edge (3-D classes a, b).
  const auto [a, b] = s->charts.seam_edges.front();
  std::vector<int> sides;
  for (int f = 0; f < s->mesh.triangleCount(); ++f) {
    int hits = 0;
    for (int k = 0; k < 3; ++k) {
      const int c = s->charts.weld.class_id[static_cast<size_t>(s->mesh.triangles(f, k))];
      hits += (c == a || c == b);
    }
    if (hits == 2) sides.push_back(f);
  }
  ASSERT_EQ(sides.size(), 2u);
  const Eigen::Vector3d third = Eigen::Vector3d::Constant(1.0 / 3);
  SurfaceStroke across{"across", {s->at(sides[0], {0.6, 0.2, 0.2}), s->at(sides[0], third), s->at(sides[1], third)}};
  EXPECT_THROW_WITH(mapStrokesToUv(s->mesh, {across}), StrokeError, "stroke 0 'across', point 2", "crosses a UV seam");
}

TEST(SurfaceStrokesHand, SameStrokesGiveBitIdenticalUv) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const auto s = hand(path);
  std::vector<SurfaceStroke> strokes;
  for (const auto& [name, uvs] : sampleRigLines()) {
    SurfaceStroke stroke{name, {}};
    for (const auto& uv : densify(uvs, 8)) stroke.points.push_back(s->onSurface(uv).first + Eigen::Vector3d(1e-6, -2e-6, 3e-6));
    strokes.push_back(stroke);
  }
  const auto first = mapStrokesToUv(s->mesh, strokes), second = mapStrokesToUv(s->mesh, strokes);
  for (size_t i = 0; i < strokes.size(); ++i)
    for (size_t k = 0; k < first[i].points.size(); ++k) {
      EXPECT_EQ(first[i].points[k].uv, second[i].points[k].uv);
      EXPECT_EQ(first[i].points[k].triangle, second[i].points[k].triangle);
    }
}
