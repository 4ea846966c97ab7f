#include "furrow/region/region_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace furrow::region {
namespace {

using Eigen::Vector2d;
using nlohmann::json;

json uvJson(const Vector2d& p) { return json::array({p.x(), p.y()}); }

json ringJson(const std::vector<Vector2d>& ring) {
  json r = json::array();
  for (const auto& p : ring) r.push_back(uvJson(p));
  return r;
}

// Maps UV to SVG pixels, v up.
struct Frame {
  Vector2d lo, hi;
  double scale;
  std::string pt(const Vector2d& p) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f,%.2f", (p.x() - lo.x()) * scale, (hi.y() - p.y()) * scale);
    return buf;
  }
};

void polyPath(std::ostringstream& d, const Frame& fr, const std::vector<Vector2d>& pts, bool closed) {
  if (pts.size() < 2) return;
  d << "M" << fr.pt(pts[0]);
  for (size_t k = 1; k < pts.size(); ++k) d << "L" << fr.pt(pts[k]);
  if (closed) d << "Z";
}

}  // namespace

json regionResultJson(const LineSet& lines, const std::vector<Region>& regions, const std::vector<RegionMesh>& meshes) {
  json out;
  json summary;
  long vertices = 0, triangles = 0;
  double min_angle = 180.0;
  json groups = json::array();
  for (size_t g = 0; g < regions.size(); ++g) {
    const Region& r = regions[g];
    json jg;
    jg["id"] = r.group;
    jg["lines"] = json::array();
    for (int l : r.lines) jg["lines"].push_back(lines.lines[l].name);
    jg["levels"] = json::array();
    for (const auto& lev : r.levels)
      jg["levels"].push_back({{"distance_uv", lev.distance}, {"over_a", lev.over_a}, {"is_reach", lev.is_reach}});
    jg["boundary"] = json::array();
    for (const auto& poly : r.boundary) {
      json holes = json::array();
      for (const auto& h : poly.holes) holes.push_back(ringJson(h));
      jg["boundary"].push_back({{"outer", ringJson(poly.outer)}, {"holes", holes}});
    }
    jg["arc_tolerance_uv"] = r.arc_tolerance_uv;
    if (g < meshes.size()) {
      const RegionMesh& m = meshes[g];
      json jm, uv = json::array(), du = json::array(), dm = json::array(), li = json::array(), se = json::array(),
               t = json::array(), ve = json::array(), tri = json::array();
      for (Eigen::Index i = 0; i < m.uv.rows(); ++i) {
        uv.push_back(json::array({m.uv(i, 0), m.uv(i, 1)}));
        const NearestSite& s = m.site[static_cast<size_t>(i)];
        du.push_back(s.distance);
        dm.push_back(m.distance_model[i]);
        li.push_back(s.line);
        se.push_back(s.segment);
        t.push_back(s.t);
        ve.push_back(s.vertex);
      }
      for (Eigen::Index i = 0; i < m.triangles.rows(); ++i)
        tri.push_back(json::array({m.triangles(i, 0), m.triangles(i, 1), m.triangles(i, 2)}));
      jm["uv"] = uv;
      jm["distance_uv"] = du;
      jm["distance_model"] = dm;
      jm["line"] = li;
      jm["segment"] = se;
      jm["t"] = t;
      jm["vertex"] = ve;
      jm["triangles"] = tri;
      jg["mesh"] = jm;
      jg["min_angle_deg"] = m.min_angle_deg;
      vertices += m.uv.rows();
      triangles += m.triangles.rows();
      if (m.triangles.rows() > 0) min_angle = std::min(min_angle, m.min_angle_deg);
    }
    groups.push_back(jg);
  }
  summary["groups"] = regions.size();
  summary["vertices"] = vertices;
  summary["triangles"] = triangles;
  summary["min_angle_deg"] = triangles > 0 ? min_angle : 0.0;
  summary["lines"] = json::array();
  for (size_t l = 0; l < lines.lines.size(); ++l) {
    const WrinkleLine& line = lines.lines[l];
    summary["lines"].push_back({{"name", line.name},
                                {"group", lines.group_of_line[l]},
                                {"sigma", line.sigma},
                                {"sigma_along", alongScale(line)},
                                {"a_uv", halfWidthUv(line)},
                                {"reach_uv", reachUv(line)}});
  }
  out["summary"] = summary;
  out["groups"] = groups;
  return out;
}

void writeRegionSvg(std::ostream& out, const LineSet& lines, const std::vector<Region>& regions,
                    const std::vector<RegionMesh>& meshes, const UvLayout* base) {
  Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& r : regions)
    for (const auto& poly : r.boundary)
      for (const auto& p : poly.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (const auto& l : lines.lines)
    for (const auto& p : l.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (!(lo.x() <= hi.x())) lo = Vector2d(0, 0), hi = Vector2d(1, 1);
  const Vector2d margin = 0.05 * (hi - lo).cwiseMax(1e-9);
  lo -= margin;
  hi += margin;
  const double width = 1000.0;
  const Frame fr{lo, hi, width / (hi.x() - lo.x())};
  const double height = (hi.y() - lo.y()) * fr.scale;

  std::ostringstream base_d, mesh_d, contour_d, voronoi_d, boundary_d, line_d;
  if (base)
    for (const auto& t : base->triangles) polyPath(base_d, fr, {base->uv[t[0]], base->uv[t[1]], base->uv[t[2]]}, true);
  for (const auto& m : meshes)
    for (Eigen::Index i = 0; i < m.triangles.rows(); ++i) {
      std::vector<Vector2d> tri;
      for (int k = 0; k < 3; ++k) tri.push_back(m.uv.row(m.triangles(i, k)).transpose());
      polyPath(mesh_d, fr, tri, true);
    }
  for (const auto& r : regions) {
    for (const auto& c : r.contours)
      if (!r.levels[c.level].is_reach) polyPath(contour_d, fr, c.points, c.closed);
    for (const auto& e : r.voronoi_edges) polyPath(voronoi_d, fr, e.points, false);
    for (const auto& poly : r.boundary) {
      polyPath(boundary_d, fr, poly.outer, true);
      for (const auto& h : poly.holes) polyPath(boundary_d, fr, h, true);
    }
  }
  for (const auto& l : lines.lines) polyPath(line_d, fr, l.points, false);

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width
      << " " << height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  struct Layer {
    const char* name;
    std::string d;
    const char* style;
  };
  const Layer layers[] = {
      {"base mesh UV", base_d.str(), "fill=\"none\" stroke=\"#cccccc\" stroke-width=\"0.5\""},
      {"region mesh", mesh_d.str(), "fill=\"#eef3fb\" stroke=\"#7f9cc8\" stroke-width=\"0.3\""},
      {"offset contours", contour_d.str(), "fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"0.8\""},
      {"Voronoi edges", voronoi_d.str(), "fill=\"none\" stroke=\"#d62728\" stroke-width=\"0.8\" stroke-dasharray=\"3,2\""},
      {"region boundary", boundary_d.str(), "fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\""},
      {"wrinkle lines", line_d.str(), "fill=\"none\" stroke=\"#1f3fbf\" stroke-width=\"2.5\" stroke-linecap=\"round\""},
  };
  int row = 0, visible = 0;
  for (const auto& layer : layers) {
    if (layer.d.empty()) continue;
    ++visible;
    out << "<path data-layer=\"" << layer.name << "\" " << layer.style << " d=\"" << layer.d << "\"/>\n";
  }
  out << "<g font-family=\"sans-serif\" font-size=\"14\">\n"
      << "<rect x=\"8\" y=\"8\" width=\"190\" height=\"" << 22 * visible + 8 << "\" fill=\"white\" stroke=\"#888\"/>\n";
  for (const auto& layer : layers) {
    if (layer.d.empty()) continue;
    const double y = 26 + 22 * row++;
    out << "<path d=\"M16," << y - 4 << "L46," << y - 4 << "\" " << layer.style << "/>"
        << "<text x=\"54\" y=\"" << y << "\">" << layer.name << "</text>\n";
  }
  out << "</g>\n</svg>\n";
}

}  // namespace furrow::region
