// furrow_mesh_hand_report [HAND.glb] [OUT.svg] [OUT.png]
// Prints the facts samples/README.md reports about the sample hand and draws its UV layout
// (charts coloured, chart boundaries, finger joints projected onto the palm and back charts) as
// SVG with labels, and optionally as an unlabelled PNG (uncompressed, for quick viewing).
// Projection: a ray from the joint's rest position along the joint's -Y axis (the WebXR joint
// convention: +Y points out of the back of the hand) hits the palm chart; +Y hits the back chart.
#include "furrow/mesh/edge_topology.h"
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/uv_charts.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

using namespace furrow::mesh;

namespace {

struct Hit {
  int triangle;
  Eigen::Vector3d bary;
  double distance;
};

/// Nearest ray hit (Moller-Trumbore) among the given triangles.
std::optional<Hit> castRay(const TriangleMesh& m, const std::vector<int>& tris, const Eigen::Vector3d& o,
                           const Eigen::Vector3d& d) {
  std::optional<Hit> best;
  for (int f : tris) {
    const Eigen::Vector3d a = m.positions.row(m.triangles(f, 0)), b = m.positions.row(m.triangles(f, 1)),
                          c = m.positions.row(m.triangles(f, 2));
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-18) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det, t = e2.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1 || t <= 0) continue;
    if (!best || t < best->distance) best = Hit{f, {1 - u - v, u, v}, t};
  }
  return best;
}

Eigen::Vector2d uvAt(const TriangleMesh& m, const Hit& h) {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) uv += h.bary(k) * m.uvs.row(m.triangles(h.triangle, k)).transpose();
  return uv;
}

/// A tiny RGB canvas written as PNG with stored (uncompressed) deflate blocks: no zlib needed.
class Canvas {
 public:
  explicit Canvas(int size) : n_(size), rgb_(static_cast<size_t>(3 * size * size), 255) {}
  void pixel(int x, int y, std::array<uint8_t, 3> c) {
    if (x < 0 || y < 0 || x >= n_ || y >= n_) return;
    for (int k = 0; k < 3; ++k) rgb_[static_cast<size_t>(3 * (y * n_ + x) + k)] = c[static_cast<size_t>(k)];
  }
  void triangle(Eigen::Vector2d a, Eigen::Vector2d b, Eigen::Vector2d c, std::array<uint8_t, 3> colour) {
    const auto edge = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
      return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    };
    const double area = edge(a, b, c);
    if (area == 0) return;
    const int x0 = static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))),
              x1 = static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()})));
    const int y0 = static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))),
              y1 = static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()})));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        const double w0 = edge(b, c, p) / area, w1 = edge(c, a, p) / area, w2 = edge(a, b, p) / area;
        if (w0 >= 0 && w1 >= 0 && w2 >= 0) pixel(x, y, colour);
      }
  }
  void line(Eigen::Vector2d a, Eigen::Vector2d b, std::array<uint8_t, 3> colour) {
    const int steps = static_cast<int>(std::ceil((b - a).norm())) + 1;
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
      pixel(static_cast<int>(p.x()), static_cast<int>(p.y()), colour);
    }
  }
  void disc(Eigen::Vector2d c, double r, std::array<uint8_t, 3> colour) {
    for (int y = static_cast<int>(c.y() - r); y <= static_cast<int>(c.y() + r); ++y)
      for (int x = static_cast<int>(c.x() - r); x <= static_cast<int>(c.x() + r); ++x)
        if ((Eigen::Vector2d(x + 0.5, y + 0.5) - c).norm() <= r) pixel(x, y, colour);
  }
  void writePng(const std::string& path) const {
    std::vector<uint8_t> raw;
    for (int y = 0; y < n_; ++y) {
      raw.push_back(0);  // filter: none
      raw.insert(raw.end(), rgb_.begin() + 3 * y * n_, rgb_.begin() + 3 * (y + 1) * n_);
    }
    std::vector<uint8_t> z = {0x78, 0x01};
    for (size_t at = 0; at < raw.size() || at == 0;) {
      const size_t len = std::min<size_t>(65535, raw.size() - at);
      z.push_back(at + len == raw.size() ? 1 : 0);
      z.push_back(static_cast<uint8_t>(len & 0xff));
      z.push_back(static_cast<uint8_t>(len >> 8));
      z.push_back(static_cast<uint8_t>(~len & 0xff));
      z.push_back(static_cast<uint8_t>((~len >> 8) & 0xff));
      z.insert(z.end(), raw.begin() + static_cast<long>(at), raw.begin() + static_cast<long>(at + len));
      at += len;
      if (len == 0) break;
    }
    uint32_t s1 = 1, s2 = 0;
    for (uint8_t b : raw) s1 = (s1 + b) % 65521, s2 = (s2 + s1) % 65521;
    for (int k = 3; k >= 0; --k) z.push_back(static_cast<uint8_t>(((s2 << 16) | s1) >> (8 * k)));
    std::ofstream out(path, std::ios::binary);
    const uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    out.write(reinterpret_cast<const char*>(signature), 8);
    const auto chunk = [&out](const char* type, const std::vector<uint8_t>& data) {
      const auto be32 = [&out](uint32_t v) {
        for (int k = 3; k >= 0; --k) out.put(static_cast<char>((v >> (8 * k)) & 0xff));
      };
      be32(static_cast<uint32_t>(data.size()));
      std::vector<uint8_t> crc_input(type, type + 4);
      crc_input.insert(crc_input.end(), data.begin(), data.end());
      uint32_t crc = 0xffffffffu;
      for (uint8_t b : crc_input) {
        crc ^= b;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
      }
      out.write(reinterpret_cast<const char*>(crc_input.data()), static_cast<std::streamsize>(crc_input.size()));
      be32(crc ^ 0xffffffffu);
    };
    std::vector<uint8_t> header;
    for (uint32_t v : {static_cast<uint32_t>(n_), static_cast<uint32_t>(n_)})
      for (int k = 3; k >= 0; --k) header.push_back(static_cast<uint8_t>((v >> (8 * k)) & 0xff));
    header.insert(header.end(), {8, 2, 0, 0, 0});
    chunk("IHDR", header);
    chunk("IDAT", z);
    chunk("IEND", {});
  }

 private:
  int n_;
  std::vector<uint8_t> rgb_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string in = argc > 1 ? argv[1] : "samples/assets/left.glb";
  const std::string svg_path = argc > 2 ? argv[2] : "samples/hand_uv.svg";
  const std::string png_path = argc > 3 ? argv[3] : "";
  const int png_size = 900;
  Canvas canvas(png_size);
  auto P = [&](double u, double v) { return Eigen::Vector2d(u * png_size, v * png_size); };
  const std::array<uint8_t, 3> png_fills[] = {{246, 200, 159}, {169, 200, 238}, {200, 200, 200}, {214, 240, 176}};
  const LoadedMesh hand = readMesh(in);
  const TriangleMesh& m = hand.mesh;
  const Skeleton& s = *hand.skeleton;
  const UvCharts charts = computeUvCharts(m);
  const EdgeTopology welded = countEdges(m.triangles, charts.weld.class_id);
  std::printf("file %s\nvertices %d, triangles %d, joints %d, welded positions %d\n", in.c_str(), m.vertexCount(),
              m.triangleCount(), s.jointCount(), charts.weld.class_count);
  const Eigen::RowVector3d lo = m.positions.colwise().minCoeff(), hi = m.positions.colwise().maxCoeff();
  std::printf("bbox min (%.4f, %.4f, %.4f) max (%.4f, %.4f, %.4f) size (%.4f, %.4f, %.4f) m\n", lo.x(), lo.y(), lo.z(), hi.x(),
              hi.y(), hi.z(), hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z());
  std::printf("uv range u [%.4f, %.4f] v [%.4f, %.4f]\n", m.uvs.col(0).minCoeff(), m.uvs.col(0).maxCoeff(),
              m.uvs.col(1).minCoeff(), m.uvs.col(1).maxCoeff());
  std::printf("welded edges %d: boundary %d, non-manifold %d; unwelded boundary edges %d\n", welded.edge_count,
              welded.boundary_edges, welded.non_manifold_edges, countEdges(m.triangles).boundary_edges);
  std::printf("seams: %d positions split in UV, %zu seam vertices, %zu seam edges\n", charts.seam_positions,
              charts.seam_vertices.size(), charts.seam_edges.size());
  const auto global = jointGlobalRestTransforms(s);
  const Eigen::Vector3d wrist_y = global[static_cast<size_t>(s.findJoint("wrist"))].block<3, 1>(0, 1);
  int palm = -1, back = -1;
  for (size_t c = 0; c < charts.charts.size(); ++c) {
    const UvChart& ch = charts.charts[c];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int v : ch.vertices) n += m.normals.row(v).transpose();
    n.normalize();
    const double sigma = std::sqrt(ch.area_3d / ch.uv_area);
    std::printf(
        "chart %zu: %zu triangles, %zu vertices, uv [%.3f, %.3f] x [%.3f, %.3f], uv area %.4f, 3-D area %.5f m^2, "
        "scale %.4f m per uv unit, mean normal (%.2f, %.2f, %.2f), orientation %+d, loops %zu (outer %zu vertices)\n",
        c, ch.triangles.size(), ch.vertices.size(), ch.uv_min.x(), ch.uv_max.x(), ch.uv_min.y(), ch.uv_max.y(), ch.uv_area,
        ch.area_3d, sigma, n.x(), n.y(), n.z(), ch.orientation, ch.boundary_loops.size(),
        ch.boundary_loops.empty() ? 0 : ch.boundary_loops[0].vertices.size());
    if (n.dot(-wrist_y) > 0.8) palm = static_cast<int>(c);
    if (n.dot(wrist_y) > 0.8) back = static_cast<int>(c);
  }
  std::printf("palm chart %d, back chart %d\n", palm, back);

  std::ofstream svg(svg_path);
  svg << std::fixed << std::setprecision(1);
  const double size = 1000;
  auto X = [&](double u) { return 20 + u * size; };
  auto Y = [&](double v) { return 20 + v * size; };  // glTF v points down, like SVG y
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << size + 40 << "' height='" << size + 40
      << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<rect x='20' y='20' width='" << size << "' height='" << size << "' fill='none' stroke='#999' stroke-dasharray='4'/>\n";
  const char* fills[] = {"#f6c89f", "#a9c8ee", "#c8c8c8", "#d6f0b0"};
  for (int f = 0; f < m.triangleCount(); ++f) {
    const int c = charts.triangle_chart[f];
    canvas.triangle(P(m.uvs(m.triangles(f, 0), 0), m.uvs(m.triangles(f, 0), 1)),
                    P(m.uvs(m.triangles(f, 1), 0), m.uvs(m.triangles(f, 1), 1)),
                    P(m.uvs(m.triangles(f, 2), 0), m.uvs(m.triangles(f, 2), 1)), png_fills[c % 4]);
    svg << "<polygon fill='" << fills[c % 4] << "' stroke='#666' stroke-width='0.3' points='";
    for (int k = 0; k < 3; ++k) svg << X(m.uvs(m.triangles(f, k), 0)) << ',' << Y(m.uvs(m.triangles(f, k), 1)) << ' ';
    svg << "'/>\n";
  }
  for (const UvChart& ch : charts.charts)
    for (const auto& loop : ch.boundary_loops) {
      svg << "<polygon fill='none' stroke='black' stroke-width='1.5' points='";
      for (int v : loop.vertices) svg << X(m.uvs(v, 0)) << ',' << Y(m.uvs(v, 1)) << ' ';
      svg << "'/>\n";
      for (size_t i = 0; i < loop.vertices.size(); ++i) {
        const int a = loop.vertices[i], b = loop.vertices[(i + 1) % loop.vertices.size()];
        canvas.line(P(m.uvs(a, 0), m.uvs(a, 1)), P(m.uvs(b, 0), m.uvs(b, 1)), {0, 0, 0});
      }
    }
  std::printf("\njoint projections (ray from joint along -Y onto the palm chart, +Y onto the back chart):\n");
  std::printf("%-36s %-24s %-20s %-8s %-20s %-8s\n", "joint", "rest position (m)", "palm uv", "depth", "back uv", "depth");
  for (int j = 0; j < s.jointCount(); ++j) {
    const Eigen::Vector3d o = global[static_cast<size_t>(j)].block<3, 1>(0, 3);
    const Eigen::Vector3d y = global[static_cast<size_t>(j)].block<3, 1>(0, 1).normalized();
    const auto on_palm = palm >= 0 ? castRay(m, charts.charts[static_cast<size_t>(palm)].triangles, o, -y) : std::nullopt;
    const auto on_back = back >= 0 ? castRay(m, charts.charts[static_cast<size_t>(back)].triangles, o, y) : std::nullopt;
    char palm_text[64] = "-", back_text[64] = "-", pd[16] = "-", bd[16] = "-";
    if (on_palm) {
      const Eigen::Vector2d uv = uvAt(m, *on_palm);
      std::snprintf(palm_text, sizeof palm_text, "(%.4f, %.4f)", uv.x(), uv.y());
      std::snprintf(pd, sizeof pd, "%.4f", on_palm->distance);
      canvas.disc(P(uv.x(), uv.y()), 4, {200, 0, 0});
      svg << "<circle cx='" << X(uv.x()) << "' cy='" << Y(uv.y()) << "' r='4' fill='#c00000'/>\n<text x='" << X(uv.x()) + 5
          << "' y='" << Y(uv.y()) - 3 << "' fill='#800000'>" << s.joints[static_cast<size_t>(j)].name << "</text>\n";
    }
    if (on_back) {
      const Eigen::Vector2d uv = uvAt(m, *on_back);
      std::snprintf(back_text, sizeof back_text, "(%.4f, %.4f)", uv.x(), uv.y());
      std::snprintf(bd, sizeof bd, "%.4f", on_back->distance);
      canvas.disc(P(uv.x(), uv.y()), 4, {0, 64, 192});
      svg << "<circle cx='" << X(uv.x()) << "' cy='" << Y(uv.y()) << "' r='4' fill='#0040c0'/>\n<text x='" << X(uv.x()) + 5
          << "' y='" << Y(uv.y()) - 3 << "' fill='#002080'>" << s.joints[static_cast<size_t>(j)].name << "</text>\n";
    }
    std::printf("%-36s (%7.4f, %7.4f, %7.4f)  %-20s %-8s %-20s %-8s\n", s.joints[static_cast<size_t>(j)].name.c_str(), o.x(),
                o.y(), o.z(), palm_text, pd, back_text, bd);
  }
  svg << "<text x='24' y='36' font-size='14'>furrow: " << in << " UV layout (palm = orange, back = blue, wrist cap = grey; "
      << "red = joints projected onto the palm, blue = onto the back)</text>\n</svg>\n";
  std::printf("\nwrote %s\n", svg_path.c_str());
  if (!png_path.empty()) {
    canvas.writePng(png_path);
    std::printf("wrote %s\n", png_path.c_str());
  }
  return 0;
}
