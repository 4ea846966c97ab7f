#include "furrow/mesh/procedural_finger.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace furrow::mesh {

namespace {

// Throws std::invalid_argument naming the first out-of-range option and its value.
void checkOptions(const FingerOptions& o) {
  auto bad = [](const std::string& name, double value) {
    throw std::invalid_argument("makeProceduralFinger: " + name + " = " + std::to_string(value) + " is out of range");
  };
  if (!(o.radius > 0)) bad("radius", o.radius);
  if (!(o.length > 0)) bad("length", o.length);
  if (o.bones < 1 || o.bones > 8) bad("bones", o.bones);
  if (o.around < 3) bad("around", o.around);
  if (o.along < 1) bad("along", o.along);
  if (!(o.blend_width >= 0) || o.blend_width > o.length / o.bones) bad("blend_width", o.blend_width);
}

// Angle of column `col` around the cylinder, growing from +x towards -z.
double columnAngle(const FingerOptions& o, int col) { return 2 * M_PI * col / o.around; }

// The point of column `col` on the ring at height y; column `around` is column 0 exactly (the seam).
Eigen::RowVector3d ringPoint(const FingerOptions& o, int col, double y) {
  const double a = col == o.around ? 0.0 : columnAngle(o, col);  // exact coincidence at the seam
  return Eigen::RowVector3d(o.radius * std::cos(a), y, -o.radius * std::sin(a));
}

// Side grid (around+1) x (along+1): positions, radial normals, UVs, and its triangles from row 0
// of m.triangles; returns the number of triangles written.
int writeSide(const FingerOptions& o, TriangleMesh& m) {
  const int cols = o.around + 1, rows = o.along + 1;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int v = r * cols + c;
      const double y = o.length * r / o.along;
      m.positions.row(v) = ringPoint(o, c, y);
      m.normals.row(v) = Eigen::RowVector3d(m.positions(v, 0), 0, m.positions(v, 2)) / o.radius;
      m.uvs.row(v) << static_cast<double>(c) / o.around, 0.5 - 0.5 * r / o.along;
    }
  int f = 0;
  // Angle grows from +x towards -z, i.e. counter-clockwise seen from +y, so (c, r) -> (c+1, r)
  // -> (c+1, r+1) is counter-clockwise seen from outside.
  for (int r = 0; r < o.along; ++r)
    for (int c = 0; c < o.around; ++c) {
      const int a = r * cols + c, b = a + 1, d = a + cols, e = d + 1;
      m.triangles.row(f++) << a, b, e;
      m.triangles.row(f++) << a, e, d;
    }
  return f;
}

// Both caps after the side's vertices (from side_vertices) and triangles (from f): the end rings
// with axial normals, a centre vertex, a UV disc each, fans wound outwards.
void writeCaps(const FingerOptions& o, TriangleMesh& m, int side_vertices, int f) {
  for (int cap = 0; cap < 2; ++cap) {
    const double y = cap == 0 ? 0.0 : o.length;
    const double sign = cap == 0 ? -1.0 : 1.0;
    const int centre = side_vertices + cap * (o.around + 1), first = centre + 1;
    const Eigen::Vector2d uv_centre(cap == 0 ? 0.25 : 0.75, 0.75);
    m.positions.row(centre) << 0, y, 0;
    m.uvs.row(centre) = uv_centre.transpose();
    for (int c = 0; c < o.around; ++c) {
      m.positions.row(first + c) = ringPoint(o, c, y);
      m.uvs.row(first + c) << uv_centre.x() + 0.2 * std::cos(columnAngle(o, c)),
          uv_centre.y() + 0.2 * std::sin(columnAngle(o, c));
    }
    for (int k = 0; k <= o.around; ++k) m.normals.row(centre + k) << 0, sign, 0;
    for (int c = 0; c < o.around; ++c) {
      const int a = first + c, b = first + (c + 1) % o.around;
      if (cap == 0) m.triangles.row(f++) << centre, b, a;  // seen from -y
      else m.triangles.row(f++) << centre, a, b;           // seen from +y
    }
  }
}

// Skin by height: each vertex to the bone whose span holds it, blended linearly with the
// neighbour bone inside the blend zone around an interior joint (weights sum to 1, <= 2 influences).
void skinByHeight(const FingerOptions& o, TriangleMesh& m) {
  const int n = static_cast<int>(m.positions.rows());
  const double bone_length = o.length / o.bones;
  m.joints = JointIndices::Zero(n, 4);
  m.weights = JointWeights::Zero(n, 4);
  for (int v = 0; v < n; ++v) {
    const double y = m.positions(v, 1);
    const int bone = std::clamp(static_cast<int>(std::floor(y / bone_length)), 0, o.bones - 1);
    m.joints(v, 0) = bone;
    m.weights(v, 0) = 1.0;
    // Blend with the neighbour bone inside the zone around the nearer interior joint.
    for (int j = std::max(bone, 1); j <= std::min(bone + 1, o.bones - 1); ++j) {
      const double t =
          o.blend_width > 0 ? (y - (j * bone_length - 0.5 * o.blend_width)) / o.blend_width : (y >= j * bone_length ? 1 : 0);
      if (t <= 0 || t >= 1) continue;
      m.joints.row(v) << j - 1, j, 0, 0;
      m.weights.row(v) << 1.0 - t, t, 0, 0;
    }
  }
}

// The chain "finger_0".."finger_{bones-1}" up +y, joint 1 twisted about y by joint1_twist.
Skeleton makeFingerSkeleton(const FingerOptions& o) {
  const double bone_length = o.length / o.bones;
  std::vector<JointSpec> specs;
  for (int b = 0; b < o.bones; ++b) {
    JointSpec s;
    s.name = "finger_" + std::to_string(b);
    s.parent = b - 1;
    s.local.translation = Eigen::Vector3d(0, b == 0 ? 0.0 : bone_length, 0);
    if (b == 1) s.local.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(o.joint1_twist, Eigen::Vector3d::UnitY()));
    specs.push_back(s);
  }
  return makeSkeleton(specs, "finger_root", "finger_mesh");
}

}  // namespace

ProceduralFinger makeProceduralFinger(const FingerOptions& o) {
  checkOptions(o);
  const int side_vertices = (o.around + 1) * (o.along + 1);
  const int n = side_vertices + (o.caps ? 2 * (o.around + 1) : 0);
  const int nf = 2 * o.around * o.along + (o.caps ? 2 * o.around : 0);
  ProceduralFinger result;
  TriangleMesh& m = result.mesh;
  m.positions.resize(n, 3);
  m.normals.resize(n, 3);
  m.uvs.resize(n, 2);
  m.triangles.resize(nf, 3);
  const int side_triangles = writeSide(o, m);
  if (o.caps) writeCaps(o, m, side_vertices, side_triangles);
  skinByHeight(o, m);
  result.skeleton = makeFingerSkeleton(o);
  return result;
}

}  // namespace furrow::mesh
