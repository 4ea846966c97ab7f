// The UV-to-model scale agrees with the known scale of meshes made for it.
#include <furrow/rig/line_scale.h>

#include <gtest/gtest.h>

namespace furrow::rig {
namespace {

// A flat grid in the xy plane, 3-D size (sx, sy), UV [0,1]^2 (so sigma = sx along u, sy along v).
mesh::TriangleMesh grid(double sx, double sy, int n = 8) {
  mesh::TriangleMesh m;
  m.positions.resize((n + 1) * (n + 1), 3);
  m.normals.resize((n + 1) * (n + 1), 3);
  m.uvs.resize((n + 1) * (n + 1), 2);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const int v = j * (n + 1) + i;
      m.uvs.row(v) << double(i) / n, double(j) / n;
      m.positions.row(v) << sx * i / n, sy * j / n, 0.0;
      m.normals.row(v) << 0, 0, 1;
    }
  }
  m.triangles.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int v = j * (n + 1) + i;
      m.triangles.row(f++) << v, v + 1, v + n + 2;
      m.triangles.row(f++) << v, v + n + 2, v + n + 1;
    }
  }
  return m;
}

TEST(LineScale, ConformalGridGivesItsScale) {
  const auto m = grid(0.05, 0.05);
  const mesh::UvLocator locator(m.uvs, m.triangles);
  const auto s = estimateLineScale(m, locator, {}, "crease", {{0.1, 0.2}, {0.8, 0.7}, {0.9, 0.1}});
  EXPECT_NEAR(s.sigma, 0.05, 1e-12);
  EXPECT_NEAR(s.anisotropy, 1.0, 1e-12);
}

TEST(LineScale, StretchedGridReportsAnisotropy) {
  const auto m = grid(0.08, 0.02);
  const mesh::UvLocator locator(m.uvs, m.triangles);
  const auto s = estimateLineScale(m, locator, {}, "crease", {{0.1, 0.5}, {0.9, 0.5}});
  EXPECT_NEAR(s.sigma, 0.04, 1e-12);  // sqrt(0.08 * 0.02)
  EXPECT_NEAR(s.anisotropy, 4.0, 1e-12);
}

TEST(LineScale, StretchedGridHasItsOwnScaleAlongTheLine) {
  const auto m = grid(0.08, 0.02);
  const mesh::UvLocator locator(m.uvs, m.triangles);
  EXPECT_NEAR(estimateLineScale(m, locator, {}, "crease", {{0.1, 0.5}, {0.9, 0.5}}).along, 0.08, 1e-12);
  EXPECT_NEAR(estimateLineScale(m, locator, {}, "crease", {{0.5, 0.1}, {0.5, 0.9}}).along, 0.02, 1e-12);
  // A repeated point adds nothing.
  EXPECT_NEAR(estimateLineScale(m, locator, {}, "crease", {{0.1, 0.5}, {0.1, 0.5}, {0.9, 0.5}}).along, 0.08, 1e-12);
}

// On a sheared, stretched layout (an affine UV-to-3-D map J), against brute force: the lifted
// polyline's 3-D length over its UV length.
TEST(LineScale, AlongIsTheLiftedLinesLengthOnAShearedLayout) {
  auto m = grid(1, 1);
  Eigen::Matrix<double, 3, 2> J;
  J << 0.05, 0.03, 0.01, 0.04, 0.02, -0.01;
  for (int v = 0; v < m.vertexCount(); ++v) m.positions.row(v) = (J * m.uvs.row(v).transpose()).transpose();
  const mesh::UvLocator locator(m.uvs, m.triangles);
  const std::vector<Eigen::Vector2d> polyline{{0.2, 0.2}, {0.8, 0.3}, {0.5, 0.9}, {0.1, 0.6}};
  double uv = 0, model = 0;
  for (size_t k = 0; k + 1 < polyline.size(); ++k) {
    uv += (polyline[k + 1] - polyline[k]).norm();
    model += (J * (polyline[k + 1] - polyline[k])).norm();
  }
  const auto s = estimateLineScale(m, locator, {}, "crease", polyline);
  EXPECT_NEAR(s.along, model / uv, 1e-12);
  EXPECT_GT(std::abs(s.along - s.sigma), 0.1 * s.sigma);  // the isotropic scale is not it
}

TEST(LineScale, LineOutsideTheChartIsNamed) {
  const auto m = grid(1, 1);
  const mesh::UvLocator locator(m.uvs, m.triangles);
  try {
    estimateLineScale(m, locator, {}, "thenar", {{0.5, 0.5}, {1.5, 0.5}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 'thenar': segment 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside every UV chart"), std::string::npos);
  }
}

TEST(LineScale, LineAcrossTwoChartsIsRefused) {
  const auto m = grid(1, 1);
  const mesh::UvLocator locator(m.uvs, m.triangles);
  std::vector<int> chart(m.triangleCount(), 0);
  for (int f = 0; f < m.triangleCount(); ++f) chart[f] = m.uvs(m.triangles(f, 0), 0) >= 0.5 ? 1 : 0;
  EXPECT_THROW(estimateLineScale(m, locator, chart, "x", {{0.1, 0.5}, {0.9, 0.5}}), std::invalid_argument);
}

}  // namespace
}  // namespace furrow::rig
