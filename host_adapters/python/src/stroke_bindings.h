#pragma once
// furrow.SurfaceProjector (the surface-stroke kernel, furrow/mesh/surface_strokes.h) and
// furrow.StrokeError.
//
//   p = furrow.SurfaceProjector(positions, uvs, triangles)   # (N,3), (N,2), (F,3); copied in
//   p.map(points, name="", index=0, max_distance=0.0)         # a 3-D stroke -> its UV polyline
//   p.closest(point)                                          # one closest surface point
//   p.lift(uv_points, chart)                                  # UV points of one chart -> 3-D
//   p.locate(uv_points, chart=-1)                             # UV points -> triangle, barycentric
//
// Bad meshes, strokes and arrays raise furrow.StrokeError (a furrow.Error) with the kernel's
// message (it names the stroke, the point and the distance or chart at fault).
// Threading: the projector is immutable after construction; calls hold the GIL.
#include <pybind11/pybind11.h>

namespace furrow::python {

namespace py = pybind11;

void bindStrokes(py::module_& module);

}  // namespace furrow::python
