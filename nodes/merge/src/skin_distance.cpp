#include "furrow/merge/skin_distance.h"

#include <algorithm>
#include <cmath>

namespace furrow::merge {

double skinOffsetLength(const Eigen::Matrix<double, 3, 2>& jacobian, const Eigen::Vector2d& offset,
                        const Eigen::Vector2d* tangent) {
  Eigen::Vector3d across = jacobian * offset;
  if (tangent) {
    const Eigen::Vector3d along = jacobian * *tangent;
    const double n2 = along.squaredNorm();
    if (n2 > 0) across -= (across.dot(along) / n2) * along;
  }
  return across.norm();
}

double uvShare(double x_uv, double x_skin, double a0, double reach) {
  const double start = 2.0 * a0;
  const double s = std::clamp((std::max(x_uv, x_skin) - start) / (reach - start), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

double profileDistance(double x_uv, double x_skin, double a0, double reach) {
  return x_skin + uvShare(x_uv, x_skin, a0, reach) * (x_uv - x_skin);
}

}  // namespace furrow::merge
