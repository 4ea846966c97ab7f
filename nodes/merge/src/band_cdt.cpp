#include "band_cdt.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace furrow::merge::detail {
namespace {

struct VertexInfo {
  int id = -1;  // -1: a vertex CGAL made (constraint intersection)
};
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: crossing constraints would get an intersection vertex instead of
// failing a precondition; we detect that vertex and report it.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

std::string describe(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

// Inserts the points (info: their index) and the constraints; throws std::runtime_error on two
// coincident points, constraints that cross, or a point lying on a constraint.
std::vector<Cdt::Vertex_handle> insertBand(const BandInput& input, Cdt& cdt) {
  std::vector<Cdt::Vertex_handle> handle(input.points.size());
  Cdt::Face_handle hint;
  for (size_t i = 0; i < input.points.size(); ++i) {
    const Eigen::Vector2d& p = input.points[i];
    Cdt::Vertex_handle v = cdt.insert(K::Point_2(p.x(), p.y()), hint);
    if (v->info().id >= 0)
      throw std::runtime_error("merge band: points " + std::to_string(v->info().id) + " and " + std::to_string(i) +
                               " coincide at " + describe(p));
    v->info().id = static_cast<int>(i);
    handle[i] = v;
    hint = v->face();
  }
  for (const auto& c : input.constraints)
    cdt.insert_constraint(handle[static_cast<size_t>(c[0])], handle[static_cast<size_t>(c[1])]);
  for (auto v : cdt.finite_vertex_handles())
    if (v->info().id < 0)
      throw std::runtime_error("merge band: boundary constraints cross at " + describe({v->point().x(), v->point().y()}) +
                               " (cut boundary meets region boundary)");
  for (const auto& c : input.constraints)
    if (!cdt.is_edge(handle[static_cast<size_t>(c[0])], handle[static_cast<size_t>(c[1])]))
      throw std::runtime_error("merge band: constraint " + describe(input.points[static_cast<size_t>(c[0])]) + " - " +
                               describe(input.points[static_cast<size_t>(c[1])]) + " has a point on it");
  return handle;
}

// The finite faces in CGAL's order, and each one's index in it.
struct FaceList {
  std::vector<Cdt::Face_handle> faces;
  std::map<Cdt::Face_handle, int> index;
};

const Eigen::Vector2d& corner(const BandInput& input, Cdt::Face_handle f, int k) {
  return input.points[static_cast<size_t>(f->vertex(k)->info().id)];
}

double signedArea(const BandInput& input, Cdt::Face_handle f) {
  const auto& a = corner(input, f, 0);
  const auto& b = corner(input, f, 1);
  const auto& c = corner(input, f, 2);
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

// Faces connected without crossing a constraint form a component that lies entirely in the band
// or entirely outside it, so `keep` is asked once per component, at the centroid of its
// largest face: slivers between nearly collinear constraint edges are never asked. A component
// that touches the convex hull through an unconstrained edge is outside every loop.
// Returns, per face, whether its component is kept.
std::vector<char> keptFaces(const Cdt& cdt, const FaceList& list, const BandInput& input,
                            const std::function<bool(const Eigen::Vector2d&)>& keep) {
  const auto& faces = list.faces;
  std::vector<int> component(faces.size(), -1);
  std::vector<char> component_kept;
  for (size_t seed = 0; seed < faces.size(); ++seed) {
    if (component[seed] >= 0) continue;
    const int id = static_cast<int>(component_kept.size());
    std::vector<size_t> stack{seed}, members;
    bool unbounded = false;  // reaches the outside of the convex hull without crossing a constraint
    component[seed] = id;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      for (int k = 0; k < 3; ++k) {
        if (faces[i]->is_constrained(k)) continue;
        const Cdt::Face_handle g = faces[i]->neighbor(k);
        if (cdt.is_infinite(g)) {
          unbounded = true;
          continue;
        }
        const size_t j = static_cast<size_t>(list.index.at(g));
        if (component[j] < 0) component[j] = id, stack.push_back(j);
      }
    }
    size_t largest = members.front();
    for (size_t i : members)
      if (signedArea(input, faces[i]) > signedArea(input, faces[largest]) ||
          (signedArea(input, faces[i]) == signedArea(input, faces[largest]) && i < largest))
        largest = i;
    const Cdt::Face_handle f = faces[largest];
    const Eigen::Vector2d centroid = (corner(input, f, 0) + corner(input, f, 1) + corner(input, f, 2)) / 3.0;
    component_kept.push_back(!unbounded && keep(centroid) ? 1 : 0);
  }
  std::vector<char> kept(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) kept[i] = component_kept[static_cast<size_t>(component[i])];
  return kept;
}

}  // namespace

std::vector<std::array<int, 3>> triangulateBand(const BandInput& input, const std::function<bool(const Eigen::Vector2d&)>& keep) {
  Cdt cdt;
  insertBand(input, cdt);
  FaceList list;
  for (auto f : cdt.finite_face_handles()) {
    list.index.emplace(f, static_cast<int>(list.faces.size()));
    list.faces.push_back(f);
  }
  const std::vector<char> kept = keptFaces(cdt, list, input, keep);
  std::vector<std::array<int, 3>> out;
  for (size_t i = 0; i < list.faces.size(); ++i) {
    if (!kept[i]) continue;
    const Cdt::Face_handle f = list.faces[i];
    std::array<int, 3> t{f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace furrow::merge::detail
