#include "furrow/mesh/mesh_checks.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace furrow::mesh {
namespace {

template <typename Row>
std::string formatRow(const Row& row) {
  std::ostringstream out;
  out.precision(9);
  out << "(";
  for (int k = 0; k < row.size(); ++k) out << (k ? ", " : "") << row(k);
  out << ")";
  return out.str();
}

}  // namespace

bool floatWeightSumIsOne(const double* weights, int count) {
  float sum = 0;
  double threshold = 0;
  for (int k = 0; k < count; ++k)
    if (weights[k] > 0) {
      sum += static_cast<float>(weights[k]);
      threshold += 2e-7;
    }
  return std::abs(static_cast<double>(sum) - 1.0) <= threshold;
}

void validateMesh(const TriangleMesh& m, const Skeleton* skeleton, const std::string& context, const MeshCheckOptions& options) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument(context.empty() ? what : context + ": " + what); };
  const Eigen::Index n = m.positions.rows();
  if (n == 0) fail("mesh has no vertices");
  if (m.triangles.rows() == 0) fail("mesh has no triangles");
  auto check_rows = [&](Eigen::Index rows, bool required, const char* name) {
    if (rows == n || (!required && rows == 0)) return;
    fail(std::string(name) + " has " + std::to_string(rows) + " rows, expected " + std::to_string(n) + (required ? "" : " or 0"));
  };
  if (options.require_uvs && m.uvs.rows() == 0) fail("mesh has no UVs (TEXCOORD_0)");
  check_rows(m.uvs.rows(), options.require_uvs, "uvs");
  check_rows(m.normals.rows(), options.require_normals, "normals");
  if (m.joints.rows() != m.weights.rows()) fail("joints and weights differ in row count");
  check_rows(m.joints.rows(), false, "joints");

  for (Eigen::Index v = 0; v < n; ++v)
    if (!m.positions.row(v).allFinite())
      fail("position of vertex " + std::to_string(v) + " is not finite " + formatRow(m.positions.row(v)));
  for (Eigen::Index v = 0; v < m.uvs.rows(); ++v)
    if (!m.uvs.row(v).allFinite()) fail("UV of vertex " + std::to_string(v) + " is not finite " + formatRow(m.uvs.row(v)));
  for (Eigen::Index v = 0; v < m.normals.rows(); ++v) {
    const double len = m.normals.row(v).norm();
    if (!std::isfinite(len) || std::abs(len - 1.0) > options.normal_length_tolerance)
      fail("normal of vertex " + std::to_string(v) + " is not unit length " + formatRow(m.normals.row(v)));
  }
  for (Eigen::Index f = 0; f < m.triangles.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.triangles(f, k) < 0 || m.triangles(f, k) >= n)
        fail("triangle " + std::to_string(f) + " has vertex index " + std::to_string(m.triangles(f, k)) + " outside [0, " +
             std::to_string(n) + ")");

  const int joint_count = skeleton ? skeleton->jointCount() : -1;
  for (Eigen::Index v = 0; v < m.joints.rows(); ++v) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      const double w = m.weights(v, k);
      if (!std::isfinite(w) || w < 0)
        fail("skin weight " + std::to_string(k) + " of vertex " + std::to_string(v) + " is negative or not finite " +
             formatRow(m.weights.row(v)));
      sum += w;
      const int j = m.joints(v, k);
      if (j < 0 || (joint_count >= 0 && j >= joint_count))
        fail("joint index " + std::to_string(j) + " of vertex " + std::to_string(v) + " is out of range [0, " +
             std::to_string(joint_count) + ")");
    }
    if (std::abs(sum - 1.0) > options.weight_sum_tolerance) {
      std::ostringstream s;
      s.precision(9);
      s << "skin weights of vertex " << v << " sum to " << sum << ", not 1 (tolerance " << options.weight_sum_tolerance << ") "
        << formatRow(m.weights.row(v));
      fail(s.str());
    }
  }
}

}  // namespace furrow::mesh
