"""Smoke test: the C API used from Python through ctypes (no compiled glue).

usage: ctypes_smoke.py LIBFURROW_C PROBE_PLUGIN
"""
import ctypes as C
import sys
import unittest

LIB = C.CDLL(sys.argv[1])
PLUGIN = sys.argv[2].encode()
del sys.argv[1:]

OK, UNKNOWN_NODE_TYPE, WRONG_TYPE, COMPUTE = 0, 2, 5, 8

LIB.furrow_version.restype = C.c_char_p
LIB.furrow_last_error.restype = C.c_char_p
LIB.furrow_status_name.restype = C.c_char_p


class MeshView(C.Structure):
    _fields_ = [("vertex_count", C.c_int32), ("triangle_count", C.c_int32),
                ("positions", C.POINTER(C.c_double)), ("normals", C.POINTER(C.c_double)),
                ("uvs", C.POINTER(C.c_double)), ("triangles", C.POINTER(C.c_int32))]


class CtypesSmoke(unittest.TestCase):
    def setUp(self):
        self.assertEqual(LIB.furrow_load_plugin(PLUGIN), OK, LIB.furrow_last_error())
        self.graph = C.c_void_p()
        self.assertEqual(LIB.furrow_graph_create(C.byref(self.graph)), OK)

    def tearDown(self):
        LIB.furrow_graph_destroy(self.graph)

    def test_version_and_types(self):
        self.assertRegex(LIB.furrow_version().decode(), r"^\d+\.\d+\.\d+$")
        count = C.c_size_t()
        self.assertEqual(LIB.furrow_node_type_count(C.byref(count)), OK)
        self.assertGreaterEqual(count.value, 7)

    def test_values_and_errors(self):
        g = self.graph
        self.assertEqual(LIB.furrow_graph_add_node(g, b"cProbe", b"p"), OK)
        self.assertEqual(LIB.furrow_graph_set_double(g, b"p.x", C.c_double(0.75)), OK)
        y = C.c_double()
        self.assertEqual(LIB.furrow_graph_get_double(g, b"p.y", C.byref(y)), OK)
        self.assertEqual(y.value, 1.5)
        m = (C.c_double * 16)(*range(16))
        self.assertEqual(LIB.furrow_graph_set_mat4(g, b"p.transform", m), OK)
        out = (C.c_double * 16)()
        self.assertEqual(LIB.furrow_graph_get_mat4(g, b"p.transformOut", out), OK)
        self.assertEqual(list(out), list(range(16)))
        status = LIB.furrow_graph_add_node(g, b"noSuchType", b"q")
        self.assertEqual(status, UNKNOWN_NODE_TYPE)
        self.assertIn(b"noSuchType", LIB.furrow_last_error())
        self.assertEqual(LIB.furrow_status_name(status), b"FURROW_ERROR_UNKNOWN_NODE_TYPE")
        status = LIB.furrow_graph_set_vec3(g, b"p.x", (C.c_double * 3)(1, 2, 3))
        self.assertEqual(status, WRONG_TYPE)
        self.assertIn(b"p.x", LIB.furrow_last_error())
        self.assertEqual(LIB.furrow_graph_add_node(g, b"cFail", b"f"), OK)
        self.assertEqual(LIB.furrow_graph_evaluate(g, b"f.out"), COMPUTE)
        self.assertIn(b"f", LIB.furrow_last_error())
        self.assertEqual(LIB.furrow_graph_get_double(g, b"p.y", C.byref(y)), OK)  # still usable

    def test_object_handles(self):
        g = self.graph
        self.assertEqual(LIB.furrow_graph_add_node(g, b"cProbe", b"p"), OK)
        obj = C.c_void_p()
        self.assertEqual(LIB.furrow_graph_get_object(g, b"p.token", C.byref(obj)), OK)
        view = MeshView()
        self.assertEqual(LIB.furrow_object_mesh_view(obj, C.byref(view)), 12)  # NOT_A_MESH
        LIB.furrow_object_release(obj)


if __name__ == "__main__":
    unittest.main()
