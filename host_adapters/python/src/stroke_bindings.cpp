#include "stroke_bindings.h"

#include <furrow/mesh/surface_strokes.h>
#include <furrow/mesh/uv_locator.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

namespace furrow::python {

namespace {

PyObject* strokeErrorType = nullptr;

struct StrokeError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Runs a kernel call, its bad-input exceptions (std::invalid_argument) as StrokeError.
template <class F>
auto refusing(F&& call) {
  try {
    return call();
  } catch (const mesh::StrokeError&) { throw; } catch (const StrokeError&) {
    throw;
  } catch (const std::invalid_argument& e) { throw StrokeError(e.what()); }
}

// An (n, k) array of finite numbers as an Eigen row-major matrix; StrokeError naming `what`.
template <class Matrix, class Array>
Matrix matrixOf(const Array& a, long k, const std::string& what) {
  if (a.ndim() != 2 || a.shape(1) != k)
    throw StrokeError(what + " must be an (n, " + std::to_string(k) + ") array, got shape " +
                      std::string(py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))));
  Matrix m(a.shape(0), k);
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (long j = 0; j < k; ++j) m(i, j) = a.at(i, j);
  return m;
}

py::array_t<double> rows(const std::vector<Eigen::Vector3d>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t(3)});
  for (size_t i = 0; i < v.size(); ++i)
    for (int j = 0; j < 3; ++j) out.mutable_at(i, j) = v[i][j];
  return out;
}

py::dict pointDict(const mesh::SurfacePoint& p) {
  py::dict d;
  d["triangle"] = p.triangle;
  d["barycentric"] = rows({p.barycentric}).attr("reshape")(3);
  d["position"] = rows({p.position}).attr("reshape")(3);
  d["uv"] = py::make_tuple(p.uv.x(), p.uv.y());
  d["distance"] = p.distance;
  d["chart"] = p.chart;
  return d;
}

// The projector with the mesh it was built on (for lift) and a chart locator built on first use.
// Per UV point, UvLocator::nearest among the triangles labelled `label` (-1: any): {'triangle'
// (n,), 'barycentric' (n, 3)}. Shared by SurfaceProjector.locate and UvLocator.locate.
py::dict locateAll(const mesh::UvLocator& locator, const Doubles& uv_points, int label) {
  const auto m = matrixOf<mesh::Uvs>(uv_points, 2, "locate: UV points");
  const auto n = static_cast<py::ssize_t>(m.rows());
  py::array_t<int> triangle(n);
  py::array_t<double> barycentric({n, py::ssize_t(3)});
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto at = locator.nearest(m.row(i).transpose(), label);
    if (!at) throw StrokeError("locate: no UV triangle of chart " + std::to_string(label));
    triangle.mutable_at(i) = at->triangle;
    for (int j = 0; j < 3; ++j) barycentric.mutable_at(i, j) = at->barycentric[j];
  }
  py::dict d;
  d["triangle"] = triangle, d["barycentric"] = barycentric;
  return d;
}

// UV queries alone (no 3-D tree, no charts): what a host needs to place UV polylines on a mesh
// whose positions change, e.g. the Blender add-on's line overlay after every topology change.
class Locator {
 public:
  Locator(const Doubles& uvs, const py::array_t<int, py::array::c_style | py::array::forcecast>& triangles)
      : locator_(refusing([&] {
          return mesh::UvLocator(matrixOf<mesh::Uvs>(uvs, 2, "uvs"), matrixOf<mesh::Triangles>(triangles, 3, "triangles"));
        })) {}
  py::dict locate(const Doubles& uv_points) const { return locateAll(locator_, uv_points, -1); }

 private:
  mesh::UvLocator locator_;
};

class Projector {
 public:
  Projector(const Doubles& positions, const Doubles& uvs,
            const py::array_t<int, py::array::c_style | py::array::forcecast>& triangles) {
    mesh_.positions = matrixOf<mesh::Positions>(positions, 3, "positions");
    mesh_.uvs = matrixOf<mesh::Uvs>(uvs, 2, "uvs");
    mesh_.triangles = matrixOf<mesh::Triangles>(triangles, 3, "triangles");
    if (mesh_.uvs.rows() != mesh_.positions.rows())
      throw StrokeError("uvs has " + std::to_string(mesh_.uvs.rows()) + " rows, positions " +
                        std::to_string(mesh_.positions.rows()));
    projector_ = refusing([&] { return std::make_unique<mesh::SurfaceProjector>(mesh_); });
  }

  py::dict map(const Doubles& points, const std::string& name, int index, double max_distance, double seam_jump_ratio) const {
    const auto m = matrixOf<mesh::Positions>(points, 3, "stroke '" + name + "' points");
    mesh::SurfaceStroke stroke{name, {}};
    for (long i = 0; i < m.rows(); ++i) stroke.points.emplace_back(m.row(i).transpose());
    mesh::SurfaceStrokeOptions options;
    options.max_distance = max_distance;
    options.seam_jump_ratio = seam_jump_ratio;
    const mesh::StrokeOnSurface s = refusing([&] { return projector_->map(stroke, index, options); });
    const auto n = static_cast<py::ssize_t>(s.points.size());
    py::array_t<double> uv({n, py::ssize_t(2)}), distance(n), barycentric({n, py::ssize_t(3)});
    py::array_t<int> triangle(n);
    std::vector<Eigen::Vector3d> position;
    for (py::ssize_t i = 0; i < n; ++i) {
      const mesh::SurfacePoint& p = s.points[static_cast<size_t>(i)];
      uv.mutable_at(i, 0) = p.uv.x(), uv.mutable_at(i, 1) = p.uv.y();
      distance.mutable_at(i) = p.distance, triangle.mutable_at(i) = p.triangle;
      for (int j = 0; j < 3; ++j) barycentric.mutable_at(i, j) = p.barycentric[j];
      position.push_back(p.position);
    }
    py::dict d;
    d["name"] = s.name, d["uv"] = uv, d["distance"] = distance, d["triangle"] = triangle;
    d["barycentric"] = barycentric, d["position"] = rows(position), d["chart"] = s.chart;
    d["max_distance"] = s.max_distance, d["length_3d"] = s.length_3d, d["length_uv"] = s.length_uv, d["scale"] = s.scale();
    return d;
  }

  py::dict closest(const Doubles& point) const {
    if (point.ndim() != 1 || point.shape(0) != 3) throw StrokeError("closest: the point must be 3 numbers");
    const Eigen::Vector3d q(point.at(0), point.at(1), point.at(2));
    if (!q.allFinite()) throw StrokeError("closest: the point has a non-finite coordinate");
    return pointDict(projector_->closest(q));
  }

  py::array_t<double> lift(const Doubles& uv_points, int chart, const std::string& what) {
    const auto m = matrixOf<mesh::Uvs>(uv_points, 2, what + " UV points");
    std::vector<Eigen::Vector3d> out;
    for (long i = 0; i < m.rows(); ++i)
      out.push_back(refusing([&] {
        return mesh::liftUvPoint(mesh_, chartLocator(), m.row(i).transpose(), chart, what + " point " + std::to_string(i));
      }));
    return rows(out);
  }

  // Per UV point, the nearest UV triangle of `chart` (-1: any) and the barycentric coordinates of
  // the nearest point in it: what lift interpolates, for a host that re-evaluates the points on
  // posed positions of the same topology.
  py::dict locate(const Doubles& uv_points, int chart) { return locateAll(chartLocator(), uv_points, chart); }

  double distanceLimit(double max_distance) const {
    mesh::SurfaceStrokeOptions options;
    options.max_distance = max_distance;
    return refusing([&] { return projector_->distanceLimit(options); });
  }
  double diagonal() const { return projector_->boundingBoxDiagonal(); }
  int chartCount() const { return static_cast<int>(projector_->charts().charts.size()); }

 private:
  const mesh::UvLocator& chartLocator() {
    if (!locator_) locator_ = std::make_unique<mesh::UvLocator>(mesh_.uvs, mesh_.triangles, projector_->charts().triangle_chart);
    return *locator_;
  }

  mesh::TriangleMesh mesh_;
  std::unique_ptr<mesh::SurfaceProjector> projector_;
  std::unique_ptr<mesh::UvLocator> locator_;
};

}  // namespace

void bindStrokes(py::module_& m) {
  strokeErrorType = PyErr_NewExceptionWithDoc("furrow.StrokeError", "A stroke or mesh the surface-stroke kernel refuses.",
                                              m.attr("Error").ptr(), nullptr);
  if (!strokeErrorType) throw py::error_already_set();
  m.add_object("StrokeError", py::handle(strokeErrorType));
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const mesh::StrokeError& e) { PyErr_SetString(strokeErrorType, e.what()); } catch (const StrokeError& e) {
      PyErr_SetString(strokeErrorType, e.what());
    }
  });

  // SurfaceStrokeOptions' default distance limit, as a fraction of the mesh's bounding-box diagonal.
  m.attr("MAX_DISTANCE_FRACTION") = mesh::SurfaceStrokeOptions{}.max_distance_fraction;

  py::class_<Projector>(m, "SurfaceProjector",
                        "Closest-point queries on one mesh (furrow/mesh/surface_strokes.h): 3-D strokes -> UV polylines.")
      .def(py::init<const Doubles&, const Doubles&, const py::array_t<int, py::array::c_style | py::array::forcecast>&>(),
           py::arg("positions"), py::arg("uvs"), py::arg("triangles"),
           "Builds the AABB tree and UV charts of the mesh (copied in): positions (N, 3), uvs (N, 2), triangles (F, 3).")
      .def("map", &Projector::map, py::arg("points"), py::arg("name") = "", py::arg("index") = 0, py::arg("max_distance") = 0.0,
           py::arg("seam_jump_ratio") = mesh::SurfaceStrokeOptions{}.seam_jump_ratio,
           "A stroke (n, 3) -> {'uv' (n, 2), 'distance', 'triangle', 'barycentric', 'position', 'chart', 'max_distance', "
           "'length_3d', 'length_uv', 'scale'}. max_distance <= 0: 1/100 of the bounding-box diagonal.")
      .def("closest", &Projector::closest, py::arg("point"),
           "{'triangle', 'barycentric', 'position', 'uv', 'distance', 'chart'}.")
      .def("lift", &Projector::lift, py::arg("uv_points"), py::arg("chart"), py::arg("what") = "lift",
           "UV points (n, 2) of one chart (-1: any) -> their 3-D points (n, 3) on the mesh (mesh::liftUvPoint).")
      .def("locate", &Projector::locate, py::arg("uv_points"), py::arg("chart") = -1,
           "UV points (n, 2) -> {'triangle' (n,), 'barycentric' (n, 3)}: the nearest UV triangle of the chart (-1: any).")
      .def("distance_limit", &Projector::distanceLimit, py::arg("max_distance") = 0.0)
      .def_property_readonly("bounding_box_diagonal", &Projector::diagonal)
      .def_property_readonly("chart_count", &Projector::chartCount);

  py::class_<Locator>(m, "UvLocator", "Nearest-UV-triangle queries on one UV layout (furrow/mesh/uv_locator.h).")
      .def(py::init<const Doubles&, const py::array_t<int, py::array::c_style | py::array::forcecast>&>(), py::arg("uvs"),
           py::arg("triangles"), "Builds the UV grid (copied in): uvs (N, 2), triangles (F, 3).")
      .def("locate", &Locator::locate, py::arg("uv_points"),
           "UV points (n, 2) -> {'triangle' (n,), 'barycentric' (n, 3)}: the nearest UV triangle, as "
           "SurfaceProjector.locate with chart -1.");
}

}  // namespace furrow::python
