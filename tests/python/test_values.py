"""Python <-> plug value conversion: every type round-trips, wrong values are refused with the
plug named, and a refused edit changes nothing."""
import json
import math
import unittest

import numpy as np

import furrow


class ValueRoundTrip(unittest.TestCase):
    def setUp(self):
        self.g = furrow.Graph()
        self.g.add_node("jointAngleDriver", "drv")
        self.g.add_node("wrinkleLines", "lines")
        self.g.add_node("profileSolver", "solver")
        self.g.add_node("meshSource", "src")

    def test_scalars_round_trip_with_their_python_types(self):
        self.g.set("src.requireSkin", True)
        self.assertIs(self.g.get("src.requireSkin"), True)
        self.g.set("solver.a0", 0.25)
        self.assertEqual(self.g.get("solver.a0"), 0.25)
        self.g.set("solver.a0", 3)  # an int is a valid double
        self.assertIsInstance(self.g.get("solver.a0"), float)
        self.assertEqual(self.g.get("solver.a0"), 3.0)
        self.g.set("solver.gain", np.float32(0.5))
        self.assertEqual(self.g.get("solver.gain"), 0.5)
        self.g.set("solver.method", "approx")
        self.assertEqual(self.g.get("solver.method"), "approx")

    def test_vectors_and_matrices_round_trip_row_major(self):
        self.g.set("lines.chartMin", (0.125, 0.25))
        np.testing.assert_array_equal(self.g.get("lines.chartMin"), [0.125, 0.25])
        self.g.set("drv.childBoneAxis", np.array([0.0, 1.0, 0.0]))
        np.testing.assert_array_equal(self.g.get("drv.childBoneAxis"), [0, 1, 0])
        m = np.arange(16, dtype=float).reshape(4, 4)  # not symmetric: a transpose would show
        self.g.set("drv.jointRest", m)
        np.testing.assert_array_equal(self.g.get("drv.jointRest"), m)
        # The rig file writes a mat4 as its rows: the module's convention is the file's.
        saved = json.loads(self.g.save_rig_text())
        values = next(n["values"] for n in saved["nodes"] if n["name"] == "drv")
        np.testing.assert_array_equal(np.array(values["jointRest"]), m)

    def test_arrays_round_trip_from_lists_and_numpy(self):
        pts = [[0.0, 0.1, 0.2], [1.0, 1.1, 1.2]]
        self.g.set("drv.points", pts)
        got = self.g.get("drv.points")
        self.assertEqual(got.shape, (2, 3))
        np.testing.assert_array_equal(got, pts)
        self.g.set("drv.points", np.zeros((0, 3)))
        self.assertEqual(self.g.get("drv.points").shape, (0, 3))
        self.g.set("solver.shrink", np.array([1.0, 0.5], dtype=np.float32))
        np.testing.assert_array_equal(self.g.get("solver.shrink"), [1.0, 0.5])
        self.g.set("solver.shrink", [1, 2])
        self.assertEqual(self.g.get("solver.shrink").dtype, np.float64)

    def test_json_round_trips_nested_values(self):
        record = [{"name": "crease", "points": [[0.1, 0.2], [0.3, 0.4]], "a0": 0.001, "h0": 0.0004,
                   "joint": "wrist", "flags": [True, False, None], "count": 3}]
        self.g.set("lines.lines", record)
        self.assertEqual(self.g.get("lines.lines"), record)
        self.g.set("lines.lines", [{"name": "np", "points": np.array([[0.5, 0.5], [0.6, 0.6]]),
                                    "a0": np.float64(0.002), "h0": 1e-4}])
        self.assertEqual(self.g.get("lines.lines")[0]["points"], [[0.5, 0.5], [0.6, 0.6]])
        self.assertEqual(self.g.get("lines.lines")[0]["a0"], 0.002)

    def test_plug_objects_read_and_write_the_same_values(self):
        plug = self.g["solver"]["h0"]
        plug.value = 0.02
        self.assertEqual(self.g.get("solver.h0"), 0.02)
        self.assertEqual(self.g.plug("solver.h0").value, 0.02)
        plug.reset()
        self.assertEqual(plug.value, plug.default)


class RefusedValues(unittest.TestCase):
    def setUp(self):
        self.g = furrow.Graph()
        self.g.add_node("jointAngleDriver", "drv")
        self.g.add_node("wrinkleLines", "lines")
        self.g.add_node("profileSolver", "solver")

    def assertRefused(self, plug, value, *fragments):
        before = self.g.save_rig_text()
        with self.assertRaises(furrow.GraphError) as caught:
            self.g.set(plug, value)
        message = str(caught.exception)
        node, name = plug.split(".")
        self.assertIn(node, message)
        self.assertIn(name, message)
        for fragment in fragments:
            self.assertIn(fragment, message)
        self.assertEqual(self.g.save_rig_text(), before, "a refused edit changed the graph")

    def test_wrong_types_name_the_plug_and_change_nothing(self):
        self.assertRefused("solver.a0", "wide", "double", "str")
        self.assertRefused("solver.a0", True, "double", "bool")
        self.assertRefused("solver.method", 3, "string")
        self.assertRefused("drv.childBoneAxis", [1.0, 2.0], "vec3", "shape (2,), need (3,)")
        self.assertRefused("drv.jointRest", np.eye(3), "mat4", "shape (3, 3), need (4, 4)")
        self.assertRefused("drv.points", [[1.0, 2.0]], "vec3[]", "shape (1, 2), need (n, 3)")
        self.assertRefused("solver.shrink", ["a", "b"], "double[]")
        self.assertRefused("solver.shrink", [[1.0]], "double[]")

    def test_graph_checks_still_apply(self):
        self.assertRefused("solver.method", "fastest", "fastest")  # not one of the choices
        self.assertRefused("solver.a0", -1.0)                      # below the minimum
        self.assertRefused("solver.gain", math.nan)                # not finite

    def test_json_without_a_json_form_names_the_element(self):
        self.assertRefused("lines.lines", [{"a0": math.inf}], "[0].a0")
        self.assertRefused("lines.lines", [{1: "x"}], "[0]", "key")
        self.assertRefused("lines.lines", [object()], "[0]")

    def test_unknown_nodes_and_plugs_are_named(self):
        with self.assertRaisesRegex(furrow.GraphError, "no node named 'nosuch'"):
            self.g.set("nosuch.x", 1.0)
        with self.assertRaisesRegex(furrow.GraphError, "has no plug 'bogus'"):
            self.g.set("solver.bogus", 1.0)
        with self.assertRaisesRegex(furrow.GraphError, "is an output"):
            self.g.set("solver.h", [1.0])
        with self.assertRaises(KeyError):
            self.g["nosuch"]
        with self.assertRaises(KeyError):
            self.g["solver"]["bogus"]


class RigText(unittest.TestCase):
    def test_save_load_save_is_identical(self):
        g = furrow.Graph()
        g.add_node("profileSolver", "solver")
        g.set("solver.a0", 0.1 + 0.2)  # shortest round-trip number form
        g.set("solver.shrink", [0.9, 0.7])
        text = g.save_rig_text()
        again = furrow.load_rig_text(text)
        self.assertEqual(again.save_rig_text(), text)
        self.assertEqual(again.get("solver.a0"), 0.1 + 0.2)

    def test_rig_files_resolve_paths_against_their_folder(self):
        import pathlib
        import tempfile
        with tempfile.TemporaryDirectory() as folder:
            g = furrow.Graph()
            g.add_node("meshSource", "hand")
            g.set("hand.file", pathlib.Path("assets") / "hand.glb")  # os.PathLike for path plugs
            path = pathlib.Path(folder) / "rig.json"
            g.save_rig(path)
            loaded = furrow.load_rig(path)
            self.assertEqual(loaded.base_directory, pathlib.Path(folder))
            self.assertEqual(loaded.get("hand.file"), "assets/hand.glb")  # kept as authored
            with self.assertRaises(furrow.ComputeError) as caught:  # resolved against the folder
                loaded.get("hand.mesh")
            self.assertIn(str(pathlib.Path(folder) / "assets" / "hand.glb"), str(caught.exception))

    def test_load_errors_list_every_problem(self):
        bad = json.dumps({"format": 1, "nodes": [
            {"type": "noSuchType", "name": "a"},
            {"type": "profileSolver", "name": "b", "values": {"bogus": 1}}]})
        with self.assertRaises(furrow.RigLoadError) as caught:
            furrow.load_rig_text(bad, source_name="bad.json")
        problems = caught.exception.problems
        self.assertEqual(len(problems), 2, problems)
        self.assertTrue(all(p.startswith("bad.json") for p in problems), problems)
        self.assertIn("noSuchType", problems[0])
        self.assertIn("bogus", problems[1])


if __name__ == "__main__":
    unittest.main()
