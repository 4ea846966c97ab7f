#pragma once
// Seeded strokes drawn anywhere on a real mesh, as a user draws them on the surface: a start point
// drawn by area over every triangle (so on fingers, the palm, the back of the hand, near UV
// seams and chart borders, beside the mesh's open boundary), then a walk over the surface in
// steps of about a0, each step turning a little (a drawn stroke's wobble and bend), snapped to the
// surface by the projector. Kinds: one stroke; a branch leaving a point of the first; a second
// stroke crossing the first; a second stroke beside the first, 2-6 a0 away (close parallels); one
// stroke sampled every 0.1 a0 with its points up to 0.03 a0 off the path and off the surface
// (jittered, as a tablet draws).
// Widths are drawn relative to the mesh: a0 in [1/600, 1/150] of its bounding-box diagonal
// (0.4-1.5 mm on the sample hand, 3-12 mm on the body), h0 in [0.1, 0.5] a0.
// Every draw comes from the generator's raw 32-bit outputs: the same seed gives the same strokes
// on every platform.
#include <furrow/mesh/surface_strokes.h>
#include <furrow/mesh/types.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace furrow::test_support {

struct DrawnStrokeSet {
  std::string kind;
  std::vector<mesh::SurfaceStroke> strokes;
  std::vector<double> a0, h0;  // per stroke, model units
};

class SurfaceStrokeGenerator {
 public:
  SurfaceStrokeGenerator(const mesh::TriangleMesh& mesh, const mesh::SurfaceProjector& projector, unsigned seed)
      : mesh_(mesh), projector_(projector), rng_(seed) {
    double total = 0;
    for (int f = 0; f < mesh.triangleCount(); ++f) {
      total += faceNormal(f).norm();
      cumulative_area_.push_back(total);
    }
    diagonal_ = projector.boundingBoxDiagonal();
  }

  DrawnStrokeSet next() {
    static const char* const kinds[] = {"single", "branch", "crossing", "parallel", "jittered"};
    DrawnStrokeSet set;
    set.kind = kinds[rng_() % 5];
    const double a0 = diagonal_ * uniform(1.0 / 600.0, 1.0 / 150.0);
    const auto add = [&](mesh::SurfaceStroke stroke) {
      stroke.name = "s" + std::to_string(set.strokes.size());
      set.strokes.push_back(std::move(stroke));
      set.a0.push_back(a0 * uniform(0.7, 1.3));
      set.h0.push_back(set.a0.back() * uniform(0.1, 0.5));
    };
    const mesh::SurfacePoint start = randomSurfacePoint();
    const Eigen::Vector3d direction = randomTangent(start);
    const double length = a0 * uniform(4.0, 30.0);
    if (set.kind == std::string("jittered")) {
      add(walk(start, direction, length, a0, 0.1, 0.03));
      return set;
    }
    add(walk(start, direction, length, a0));
    const std::vector<Eigen::Vector3d>& first = set.strokes[0].points;
    if (set.kind == std::string("branch") && first.size() >= 3) {
      const mesh::SurfacePoint from = projector_.closest(first[first.size() / 2]);
      add(walk(from, randomTangent(from), a0 * uniform(3.0, 15.0), a0));
    } else if (set.kind == std::string("crossing") && first.size() >= 3) {
      const mesh::SurfacePoint middle = projector_.closest(first[first.size() / 2]);
      const Eigen::Vector3d along = (first[first.size() / 2 + 1] - first[first.size() / 2 - 1]).normalized();
      const Eigen::Vector3d across = faceNormal(middle.triangle).normalized().cross(along).normalized();
      const double half = a0 * uniform(2.0, 8.0);
      const mesh::SurfacePoint back = projector_.closest(middle.position - half * across);
      add(walk(back, across, 2 * half, a0));
    } else if (set.kind == std::string("parallel") && first.size() >= 2) {
      const Eigen::Vector3d along = (first[1] - first[0]).normalized();
      const Eigen::Vector3d across = faceNormal(start.triangle).normalized().cross(along).normalized();
      const mesh::SurfacePoint beside = projector_.closest(start.position + a0 * uniform(2.0, 6.0) * across);
      add(walk(beside, along, length * uniform(0.5, 1.0), a0));
    }
    return set;
  }

 private:
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng_()) / 4294967296.0); }

  Eigen::Vector3d faceNormal(int f) const {
    const auto& p = mesh_.positions;
    const auto& t = mesh_.triangles;
    const Eigen::Vector3d a = p.row(t(f, 0)).transpose(), b = p.row(t(f, 1)).transpose(), c = p.row(t(f, 2)).transpose();
    return (b - a).cross(c - a);
  }

  mesh::SurfacePoint randomSurfacePoint() {
    const double r = uniform(0.0, cumulative_area_.back());
    const int f =
        static_cast<int>(std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), r) - cumulative_area_.begin());
    double u = uniform(0.0, 1.0), v = uniform(0.0, 1.0);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const auto& p = mesh_.positions;
    const auto& t = mesh_.triangles;
    const int face = std::min(f, mesh_.triangleCount() - 1);
    const Eigen::Vector3d q =
        (1 - u - v) * p.row(t(face, 0)).transpose() + u * p.row(t(face, 1)).transpose() + v * p.row(t(face, 2)).transpose();
    return projector_.closest(q);
  }

  Eigen::Vector3d randomTangent(const mesh::SurfacePoint& at) {
    const Eigen::Vector3d n = faceNormal(at.triangle).normalized();
    const Eigen::Vector3d any = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d e1 = n.cross(any).normalized(), e2 = n.cross(e1);
    const double angle = uniform(0.0, 2.0 * 3.141592653589793);
    return std::cos(angle) * e1 + std::sin(angle) * e2;
  }

  // Steps of 0.5-1.5 `step` a0 over the surface, each turned by up to 0.3 rad about the surface
  // normal; stops early where the surface ends (a step that barely moves). With `jitter` > 0 each
  // drawn point lies up to jitter a0 off the path, across it and off the surface (a tablet's
  // stroke, sampled densely: step 0.1).
  mesh::SurfaceStroke walk(mesh::SurfacePoint at, Eigen::Vector3d direction, double length, double a0, double step_a0 = 1.0,
                           double jitter = 0.0) {
    mesh::SurfaceStroke stroke;
    stroke.points.push_back(at.position);
    double drawn = 0;
    const double turn = uniform(0.0, 0.3);
    while (drawn < length) {
      const double step = a0 * step_a0 * uniform(0.5, 1.5);
      const mesh::SurfacePoint next = projector_.closest(at.position + step * direction, &at);
      const Eigen::Vector3d moved = next.position - at.position;
      if (moved.norm() < 0.25 * step) break;
      const Eigen::Vector3d n = faceNormal(next.triangle).normalized();
      direction = (moved - moved.dot(n) * n).normalized();
      direction = Eigen::AngleAxisd(uniform(-turn, turn), n) * direction;
      drawn += moved.norm();
      at = next;
      const Eigen::Vector3d across = n.cross(direction);
      stroke.points.push_back(at.position + jitter * a0 * (uniform(-1, 1) * across + uniform(-1, 1) * n));
    }
    return stroke;
  }

  const mesh::TriangleMesh& mesh_;
  const mesh::SurfaceProjector& projector_;
  std::mt19937 rng_;
  std::vector<double> cumulative_area_;
  double diagonal_ = 0;
};

}  // namespace furrow::test_support
