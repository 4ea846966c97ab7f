// Loop subdivision: counts (V' = V + E, F' = 4F), topology, the attributes' vertex order (affine
// attributes must stay the same affine function of the subdivided positions, since Loop's stencils
// are affine), limit-point invariance (Loop's closed-form limit stencil), skin weights, errors.
#include "furrow/mesh/loop_subdivision.h"
#include "furrow/mesh/edge_topology.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/weld.h"
#include "test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>

using namespace furrow::mesh;

namespace {

TriangleMesh icosahedron() {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriangleMesh m;
  m.positions.resize(12, 3);
  m.positions << -1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, 0, 0, -1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, t, 0, -1, t, 0, 1, -t, 0, -1, -t,
      0, 1;
  m.positions.rowwise().normalize();
  m.triangles.resize(20, 3);
  m.triangles << 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4,
      2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1;
  return m;
}

// Sorted neighbour lists from the triangles.
std::vector<std::vector<int>> neighbours(const TriangleMesh& m) {
  std::vector<std::set<int>> ring(static_cast<size_t>(m.vertexCount()));
  for (int t = 0; t < m.triangleCount(); ++t)
    for (int c = 0; c < 3; ++c) {
      ring[static_cast<size_t>(m.triangles(t, c))].insert(m.triangles(t, (c + 1) % 3));
      ring[static_cast<size_t>(m.triangles(t, (c + 1) % 3))].insert(m.triangles(t, c));
    }
  std::vector<std::vector<int>> out;
  for (const auto& r : ring) out.emplace_back(r.begin(), r.end());
  return out;
}

// Loop's limit position of an interior vertex of valence n with beta = (5/8 - (3/8 + cos(2pi/n)/4)^2) / n:
// (1 - n chi) p + chi sum(q), chi = 1 / (n + 3 / (8 beta)).
Eigen::Vector3d limitPoint(const TriangleMesh& m, const std::vector<std::vector<int>>& ring, int v) {
  const auto& r = ring[static_cast<size_t>(v)];
  const double n = static_cast<double>(r.size());
  const double c = 3.0 / 8.0 + std::cos(2 * M_PI / n) / 4;
  const double beta = (5.0 / 8.0 - c * c) / n;
  const double chi = 1.0 / (n + 3.0 / (8.0 * beta));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int q : r) sum += m.positions.row(q).transpose();
  return (1 - n * chi) * m.positions.row(v).transpose() + chi * sum;
}

int edgeCount(const TriangleMesh& m) { return countEdges(m.triangles).edge_count; }

}  // namespace

TEST(MeshLoopSubdivision, CountsFollowVPlusEAndFourF) {
  TriangleMesh m = icosahedron();
  for (int step = 1; step <= 3; ++step) {
    const TriangleMesh s = loopSubdivide(m, 1);
    EXPECT_EQ(s.vertexCount(), m.vertexCount() + edgeCount(m)) << "step " << step;
    EXPECT_EQ(s.triangleCount(), 4 * m.triangleCount()) << "step " << step;
    EXPECT_EQ(loopSubdivide(icosahedron(), step).vertexCount(), s.vertexCount());
    m = s;
  }
  EXPECT_EQ(m.vertexCount(), 642);  // 10 * 4^3 + 2
}

TEST(MeshLoopSubdivision, ClosedStaysClosedAndConsistentlyOriented) {
  const TriangleMesh s = loopSubdivide(icosahedron(), 2);
  const EdgeTopology e = countEdges(s.triangles);
  EXPECT_EQ(e.boundary_edges, 0);
  EXPECT_EQ(e.non_manifold_edges, 0);
  EXPECT_EQ(e.inconsistently_oriented_edges, 0);
  EXPECT_EQ(e.degenerate_triangles, 0);
  EXPECT_EQ(s.vertexCount() - e.edge_count + s.triangleCount(), 2);
  // Winding is kept: every triangle still faces outwards on the convex subdivided sphere.
  for (int t = 0; t < s.triangleCount(); ++t) {
    const Eigen::Vector3d a = s.positions.row(s.triangles(t, 0)), b = s.positions.row(s.triangles(t, 1)),
                          c = s.positions.row(s.triangles(t, 2));
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0) << "triangle " << t;
  }
}

TEST(MeshLoopSubdivision, OpenMeshKeepsItsBorderAndBorderVerticesStayOnIt) {
  TriangleMesh fan;  // a flat hexagon fan in z = 0: the border rule keeps it flat and on the hexagon's border
  fan.positions.resize(7, 3);
  fan.positions.row(0) << 0, 0, 0;
  for (int i = 0; i < 6; ++i) fan.positions.row(i + 1) << std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), 0;
  fan.triangles.resize(6, 3);
  for (int i = 0; i < 6; ++i) fan.triangles.row(i) << 0, i + 1, (i + 1) % 6 + 1;
  const TriangleMesh s = loopSubdivide(fan, 2);
  EXPECT_EQ(s.vertexCount(), 19 + 42);  // V + E after step 1: 7 + 12 vertices, 2 * 12 + 3 * 6 edges
  EXPECT_EQ(countEdges(s.triangles).boundary_edges, 24);
  EXPECT_TRUE(s.positions.col(2).isZero(0));
}

// Attributes that are affine functions of position must come out as the same affine function of
// the subdivided positions. Any mismatch in vertex order between the copies would break this.
TEST(MeshLoopSubdivision, AffineAttributesFollowThePositionsVertexForVertex) {
  TriangleMesh m = loopSubdivide(icosahedron(), 1);  // valences 5 and 6
  const int n = m.vertexCount();
  Eigen::Matrix3d normal_map;
  normal_map << 2, 0.5, 0, -0.3, 1, 0.2, 0.1, 0, 3;
  const Eigen::Vector3d normal_shift(5, -4, 6);
  Eigen::Matrix<double, 2, 3> uv_map;
  uv_map << 0.3, -0.2, 0.1, 0.05, 0.4, -0.25;
  const Eigen::Vector2d uv_shift(0.5, 0.5);
  // Four joints at the tetrahedron's directions: w_j = (1 + s_j . p) / 4 >= 0 on the unit ball, sum 1.
  Eigen::Matrix<double, 4, 3> s;
  s << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  s /= std::sqrt(3.0);
  const std::array<int, 4> joint_ids{9, 2, 7, 5};
  m.normals.resize(n, 3);
  m.uvs.resize(n, 2);
  m.joints.resize(n, 4);
  m.weights.resize(n, 4);
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3d p = m.positions.row(v);
    m.normals.row(v) = (normal_map * p + normal_shift).transpose();  // not unit: the kernel takes them as they are
    m.uvs.row(v) = (uv_map * p + uv_shift).transpose();
    for (int c = 0; c < 4; ++c) {  // rotate the slots so the dense expansion is exercised
      const int j = (c + v) % 4;
      m.joints(v, c) = joint_ids[static_cast<size_t>(j)];
      m.weights(v, c) = (1 + s.row(j).dot(p)) / 4;
    }
  }
  const TriangleMesh out = loopSubdivide(m, 2);
  ASSERT_EQ(out.normals.rows(), out.vertexCount());
  double worst_normal = 0, worst_uv = 0, worst_weight = 0;
  for (int v = 0; v < out.vertexCount(); ++v) {
    const Eigen::Vector3d p = out.positions.row(v);
    const Eigen::Vector3d expected_normal = (normal_map * p + normal_shift).normalized();
    worst_normal = std::max(worst_normal, (out.normals.row(v).transpose() - expected_normal).norm());
    worst_uv = std::max(worst_uv, (out.uvs.row(v).transpose() - (uv_map * p + uv_shift)).norm());
    EXPECT_NEAR(out.weights.row(v).sum(), 1.0, 1e-12);
    for (int c = 0; c < 4; ++c) {
      const auto slot = std::find(joint_ids.begin(), joint_ids.end(), out.joints(v, c)) - joint_ids.begin();
      ASSERT_LT(slot, 4) << "vertex " << v;
      worst_weight = std::max(worst_weight, std::abs(out.weights(v, c) - (1 + s.row(slot).dot(p)) / 4));
      if (c > 0) { EXPECT_GE(out.weights(v, c - 1), out.weights(v, c)); }
    }
  }
  EXPECT_LT(worst_normal, 1e-12);
  EXPECT_LT(worst_uv, 1e-12);
  EXPECT_LT(worst_weight, 1e-12);
}

// Six joints (two attribute copies of weights): each vertex keeps the 4 largest of its dense Loop
// weights, renormalised; the dense weights are again affine in position, so brute force knows them.
TEST(MeshLoopSubdivision, SkinKeepsTheFourLargestDenseWeightsRenormalised) {
  TriangleMesh m = loopSubdivide(icosahedron(), 1);
  const int n = m.vertexCount();
  Eigen::Matrix<double, 6, 3> dirs;
  dirs << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  const auto dense = [&](const Eigen::Vector3d& p) { return ((dirs * p).array() + 1.0).matrix() / 6.0; };
  m.joints.resize(n, 4);
  m.weights.resize(n, 4);
  for (int v = 0; v < n; ++v) {  // input: the top 4 of the dense weights (what a glTF holds)
    const Eigen::VectorXd w = dense(m.positions.row(v).transpose());
    std::vector<int> order{0, 1, 2, 3, 4, 5};
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w[a] > w[b]; });
    for (int c = 0; c < 4; ++c) {
      m.joints(v, c) = order[static_cast<size_t>(c)];
      m.weights(v, c) = w[order[static_cast<size_t>(c)]];
    }
  }
  const TriangleMesh out = loopSubdivide(m, 1);
  for (int v = 0; v < out.vertexCount(); ++v) {
    EXPECT_NEAR(out.weights.row(v).sum(), 1.0, 1e-12) << "vertex " << v;
    EXPECT_TRUE((out.weights.row(v).array() >= 0).all());
    std::set<int> distinct;
    for (int c = 0; c < 4; ++c)
      if (out.weights(v, c) > 0) { EXPECT_TRUE(distinct.insert(out.joints(v, c)).second) << "vertex " << v; }
  }
  // The original vertices' dense weights are Loop averages of input rows (each a sum-1 top-4 row).
  const std::vector<std::vector<int>> ring = neighbours(m);
  for (int v = 0; v < m.vertexCount(); ++v) {
    const double k = static_cast<double>(ring[static_cast<size_t>(v)].size());
    const double c = 3.0 / 8.0 + std::cos(2 * M_PI / k) / 4, beta = (5.0 / 8.0 - c * c) / k;
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(6);
    const auto add = [&](int u, double f) {
      const double sum = m.weights.row(u).sum();
      for (int cc = 0; cc < 4; ++cc) expected[m.joints(u, cc)] += f * m.weights(u, cc) / sum;
    };
    add(v, 1 - k * beta);
    for (int q : ring[static_cast<size_t>(v)]) add(q, beta);
    std::vector<int> order{0, 1, 2, 3, 4, 5};
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] > expected[b]; });
    const double kept = expected[order[0]] + expected[order[1]] + expected[order[2]] + expected[order[3]];
    for (int cc = 0; cc < 4; ++cc) {
      const int joint = out.joints(v, cc);
      EXPECT_NEAR(out.weights(v, cc), expected[joint] / kept, 1e-12) << "vertex " << v;
      EXPECT_GE(expected[joint], expected[order[3]] - 1e-15);
    }
  }
}

// Loop's limit stencil gives the point of the limit surface for each vertex; subdividing does
// not move the limit surface, so an input vertex's limit point is the same on the subdivided mesh.
TEST(MeshLoopSubdivision, LimitPointsAreInvariantAndVerticesApproachTheLimitSurface) {
  TriangleMesh m = loopSubdivide(icosahedron(), 1);  // valences 5 and 6, projected back to the unit sphere
  m.positions.rowwise().normalize();
  const auto ring0 = neighbours(m);
  double previous_gap = std::numeric_limits<double>::infinity();
  for (int steps = 1; steps <= 3; ++steps) {
    const TriangleMesh s = loopSubdivide(m, steps);
    const auto ring = neighbours(s);
    for (int v = 0; v < m.vertexCount(); ++v)
      EXPECT_LT((limitPoint(s, ring, v) - limitPoint(m, ring0, v)).norm(), 1e-13) << "vertex " << v;
    double gap = 0;
    for (int v = 0; v < s.vertexCount(); ++v)
      gap = std::max(gap, (s.positions.row(v).transpose() - limitPoint(s, ring, v)).norm());
    EXPECT_LT(gap, previous_gap / 3) << "steps " << steps;  // Loop converges ~4x per step
    previous_gap = gap;
    for (int v = 0; v < s.vertexCount(); ++v) {  // sphere-ish: within a few percent of the unit sphere
      EXPECT_LT(s.positions.row(v).norm(), 1.0);
      EXPECT_GT(s.positions.row(v).norm(), 0.9);
    }
  }
}

TEST(MeshLoopSubdivision, SeamSplitsAreWeldedAndZeroStepsReturnsTheWeldedMesh) {
  TriangleMesh m = icosahedron();
  // Split vertex 0 into two copies (a seam): triangles 0..2 keep it, 3..4 use the copy.
  m.positions.conservativeResize(13, 3);
  m.positions.row(12) = m.positions.row(0);
  m.triangles(3, 0) = 12;
  m.triangles(4, 0) = 12;
  const TriangleMesh welded = loopSubdivide(m, 0);
  EXPECT_EQ(welded.vertexCount(), 12);
  EXPECT_EQ(welded.triangles, icosahedron().triangles);
  const TriangleMesh s = loopSubdivide(m, 1);
  EXPECT_EQ(s.positions, loopSubdivide(icosahedron(), 1).positions);
  EXPECT_EQ(countEdges(s.triangles).boundary_edges, 0);
}

TEST(MeshLoopSubdivision, BadInputThrowsNamingTheCulprit) {
  const TriangleMesh good = icosahedron();
  EXPECT_THROW_WITH(loopSubdivide(good, -1), std::invalid_argument, "steps = -1");
  TriangleMesh nan = good;
  nan.positions(3, 1) = std::nan("");
  EXPECT_THROW_WITH(loopSubdivide(nan, 1), std::invalid_argument, "position of vertex 3");
  TriangleMesh out_of_range = good;
  out_of_range.triangles(7, 2) = 12;
  EXPECT_THROW_WITH(loopSubdivide(out_of_range, 1), std::invalid_argument, "triangle 7");
  TriangleMesh degenerate = good;
  degenerate.triangles(5, 1) = degenerate.triangles(5, 0);
  EXPECT_THROW_WITH(loopSubdivide(degenerate, 1), std::invalid_argument, "triangle 5", "degenerate");
  TriangleMesh isolated = good;
  isolated.positions.conservativeResize(13, 3);
  isolated.positions.row(12) << 5, 5, 5;
  EXPECT_THROW_WITH(loopSubdivide(isolated, 1), std::invalid_argument, "vertex 12");
  TriangleMesh fin = good;  // a third triangle on edge (0, 11): non-manifold
  fin.positions.conservativeResize(13, 3);
  fin.positions.row(12) << 3, 3, 3;
  fin.triangles.conservativeResize(21, 3);
  fin.triangles.row(20) << 0, 11, 12;
  EXPECT_THROW_WITH(loopSubdivide(fin, 1), std::invalid_argument, "triangle 20", "non-manifold");
  TriangleMesh bowtie;  // two triangles sharing only a vertex
  bowtie.positions.resize(5, 3);
  bowtie.positions << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
  bowtie.triangles.resize(2, 3);
  bowtie.triangles << 0, 1, 2, 0, 3, 4;
  EXPECT_THROW_WITH(loopSubdivide(bowtie, 1), std::invalid_argument, "vertex 0", "non-manifold");
  TriangleMesh bad_weights = good;
  bad_weights.joints = JointIndices::Zero(12, 4);
  bad_weights.weights = JointWeights::Zero(12, 4);
  EXPECT_THROW_WITH(loopSubdivide(bad_weights, 1), std::invalid_argument, "vertex 0", "sum to zero");
  TriangleMesh short_uvs = good;
  short_uvs.uvs = Uvs::Zero(5, 2);
  EXPECT_THROW_WITH(loopSubdivide(short_uvs, 1), std::invalid_argument, "uv has 5 rows");
}

TEST(MeshLoopSubdivision, SampleHandTwoStepsIsClosedSkinnedAndDeterministic) {
  FURROW_REQUIRE_SAMPLE_HAND(path);
  const LoadedMesh hand = readMesh(path);
  const WeldResult weld = weldByPosition(hand.mesh.positions, defaultWeldTolerance(hand.mesh.positions));
  const int v0 = weld.class_count, e0 = countEdges(hand.mesh.triangles, weld.class_id).edge_count;
  const TriangleMesh s = loopSubdivide(hand.mesh, 2);
  const int v1 = v0 + e0, f1 = 4 * hand.mesh.triangleCount(), e1 = 2 * e0 + 3 * hand.mesh.triangleCount();
  EXPECT_EQ(s.vertexCount(), v1 + e1);
  EXPECT_EQ(s.triangleCount(), 4 * f1);
  const EdgeTopology e = countEdges(s.triangles);
  EXPECT_EQ(e.boundary_edges, 0);
  EXPECT_EQ(e.non_manifold_edges, 0);
  EXPECT_EQ(e.inconsistently_oriented_edges, 0);
  const int joints = static_cast<int>(hand.skeleton->joints.size());
  for (int v = 0; v < s.vertexCount(); ++v) {
    EXPECT_NEAR(s.weights.row(v).sum(), 1.0, 1e-12);
    EXPECT_NEAR(s.normals.row(v).norm(), 1.0, 1e-12);
    EXPECT_TRUE((s.joints.row(v).array() >= 0).all() && (s.joints.row(v).array() < joints).all());
  }
  const TriangleMesh again = loopSubdivide(hand.mesh, 2);
  EXPECT_EQ(again.positions, s.positions);
  EXPECT_EQ(again.normals, s.normals);
  EXPECT_EQ(again.uvs, s.uvs);
  EXPECT_EQ(again.joints, s.joints);
  EXPECT_EQ(again.weights, s.weights);
  EXPECT_EQ(again.triangles, s.triangles);
}
