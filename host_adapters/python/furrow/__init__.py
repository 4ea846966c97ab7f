"""Furrow: animated skin wrinkles as a node graph.

    import furrow
    rig = furrow.load_rig("samples/hand_rig.json")
    rig.set_pose({"index-finger-phalanx-proximal": (0.0, 0.0, 0.38, 0.92)})
    rig.set_context(frame=12)
    mesh = rig.mesh("skin.mesh")        # zero-copy, read-only numpy views
    mesh.positions, mesh.triangles      # (N, 3) float64, (F, 3) int32

Plugs are addressed as "node.plug" (rig.get / rig.set) or rig["node"]["plug"].value.
Errors raise furrow.GraphError, furrow.ComputeError (.node, .plug) or furrow.RigLoadError
(.problems) with the graph's own message.
"""
import ctypes as _ctypes
import os as _os


def _preload_bundled_libraries():
    # In the Blender add-on zip the Furrow shared libraries ship in furrow/libs, listed in
    # load_order.txt with every library after those it needs. Loading them in that order makes
    # each library's needs resolve to the copies already loaded (by soname), never to the build
    # tree's RUNPATH; the extension then finds them all loaded. Nothing to do in a build tree.
    libs = _os.path.join(_os.path.dirname(__file__), "libs")
    order = _os.path.join(libs, "load_order.txt")
    if not _os.path.exists(order):
        return
    with open(order) as f:
        for name in f.read().split():
            _ctypes.CDLL(_os.path.join(libs, name), mode=_ctypes.RTLD_GLOBAL)


_preload_bundled_libraries()

from ._furrow import (  # noqa: E402
    ComputeError, Error, Graph, GraphError, Mesh, Node, Object, Plug, PluginError, RigLoadError,
    StrokeError, SurfaceProjector, UvLocator, describe_node_type, line_fields, load_rig, load_rig_text,
    node_types, sdk_version, _bench_eval_frames)
from . import lines  # noqa: E402

__all__ = ["ComputeError", "Error", "Graph", "GraphError", "Mesh", "Node", "Object", "Plug",
           "PluginError", "RigLoadError", "StrokeError", "SurfaceProjector", "UvLocator", "describe_node_type",
           "line_fields", "lines", "load_rig", "load_rig_text", "node_types", "sdk_version"]
