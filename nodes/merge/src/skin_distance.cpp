#include "furrow/merge/skin_distance.h"

#include <algorithm>
#include <cmath>

namespace furrow::merge {

double acrossLineLength(const Eigen::Vector3d& step, const Eigen::Vector3d* along) {
  return along ? (step - step.dot(*along) * *along).norm() : step.norm();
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
