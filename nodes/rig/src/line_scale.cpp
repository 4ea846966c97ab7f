#include "furrow/rig/line_scale.h"

#include <furrow/mesh/uv_jacobian.h>

#include <Eigen/SVD>

#include <sstream>
#include <stdexcept>

namespace furrow::rig {
namespace {

std::string formatPoint(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace

LineScale estimateLineScale(const mesh::TriangleMesh& mesh, const mesh::UvLocator& locator,
                            const std::vector<int>& triangle_chart, const std::string& line_name,
                            const std::vector<Eigen::Vector2d>& points, int samples_per_segment) {
  const std::string where = "line '" + line_name + "'";
  if (points.size() < 2) throw std::invalid_argument(where + ": needs at least 2 points");
  if (samples_per_segment < 1) throw std::invalid_argument("samples_per_segment must be >= 1");
  double weight = 0, sigma = 0, anisotropy = 0, along = 0;
  int chart = -1;
  for (size_t s = 0; s + 1 < points.size(); ++s) {
    const Eigen::Vector2d a = points[s], b = points[s + 1];
    const double pieceLength = (b - a).norm() / samples_per_segment;
    if (!(pieceLength > 0)) continue;  // a repeated point
    const Eigen::Vector2d t = (b - a).normalized();
    for (int k = 0; k < samples_per_segment; ++k) {
      const Eigen::Vector2d p = a + (b - a) * ((k + 0.5) / samples_per_segment);
      const auto located = locator.locate(p);
      if (!located) {
        throw std::invalid_argument(where + ": segment " + std::to_string(s) + " near " + formatPoint(p) +
                                    " lies outside every UV chart of the mesh");
      }
      const int f = located->triangle;
      const int faceChart = triangle_chart.empty() ? 0 : triangle_chart[f];
      if (chart >= 0 && faceChart != chart) {
        throw std::invalid_argument(where + ": segment " + std::to_string(s) + " near " + formatPoint(p) +
                                    " crosses from UV chart " + std::to_string(chart) + " into chart " +
                                    std::to_string(faceChart) + "; a line must stay inside one chart");
      }
      chart = faceChart;
      const std::optional<mesh::UvJacobian> jacobian = mesh::uvJacobian(mesh, f);
      if (!jacobian) {
        throw std::invalid_argument(where + ": triangle " + std::to_string(f) + " under " + formatPoint(p) + " has zero UV area");
      }
      const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>> svd(*jacobian);
      const Eigen::Vector2d singular = svd.singularValues();
      if (!(singular[1] > 0)) { throw std::invalid_argument(where + ": triangle " + std::to_string(f) + " has zero 3-D area"); }
      sigma += pieceLength * std::sqrt(singular[0] * singular[1]);
      anisotropy += pieceLength * singular[0] / singular[1];
      along += pieceLength * (*jacobian * t).norm();
      weight += pieceLength;
    }
  }
  if (!(weight > 0)) throw std::invalid_argument(where + ": has zero length");
  LineScale scale;
  scale.sigma = sigma / weight, scale.anisotropy = anisotropy / weight, scale.chart = chart;
  scale.along = along / weight;
  return scale;
}

}  // namespace furrow::rig
