"""Graph editing, introspection, evaluation and errors through the module."""
import unittest

import numpy as np

import furrow


def solver_graph():
    g = furrow.Graph()
    g.add_node("profileSolver", "solver")
    g.set("solver.a0", 0.002)
    g.set("solver.h0", 0.0005)
    return g


class Introspection(unittest.TestCase):
    def test_node_types_and_descriptions(self):
        types = furrow.node_types()
        self.assertEqual(types, sorted(types))
        for needed in ("meshSource", "wrinkleLines", "merge", "profileSolver"):
            self.assertIn(needed, types)
        described = furrow.describe_node_type("profileSolver")
        self.assertEqual(described["name"], "profileSolver")
        with self.assertRaisesRegex(furrow.GraphError, "noSuchType"):
            furrow.describe_node_type("noSuchType")

    def test_nodes_and_plugs_describe_themselves(self):
        g = solver_graph()
        g.add_node("meshSource", "hand")
        self.assertEqual(g.node_names(), ["solver", "hand"])
        self.assertEqual([n.name for n in g.nodes], ["solver", "hand"])
        self.assertIn("hand", g)
        self.assertNotIn("foot", g)
        node = g["solver"]
        self.assertEqual(node.type, "profileSolver")
        self.assertEqual(g.node_type("hand"), "meshSource")
        names = [p.name for p in node.plugs]
        # The node's plugs in declaration order, each with its declared contract.
        self.assertEqual(names, [p["name"] for p in furrow.describe_node_type("profileSolver")["plugs"]])
        a0 = node["a0"]
        self.assertEqual((a0.path, a0.type, a0.direction), ("solver.a0", "double", "in"))
        self.assertEqual(a0.minimum, 0.0)
        self.assertTrue(a0.doc)
        self.assertEqual(node["method"].choices, ["exact", "approx"])
        self.assertEqual(node["h"].direction, "out")
        self.assertEqual(node["h"].type, "double[]")
        self.assertTrue(g["hand"]["file"].is_path)
        self.assertEqual(g["hand"]["mesh"].object_type, "Mesh")
        self.assertIn("a0", node)


class Evaluation(unittest.TestCase):
    def test_outputs_follow_closed_form_values(self):
        g = solver_graph()
        g.set("solver.shrink", [1.0, 0.8])
        # a = S_eff a0 (gain 1: S_eff = S); at S = 1 the profile is the rest profile (h = h0).
        np.testing.assert_allclose(g.get("solver.a"), [0.002, 0.0016], rtol=1e-12)
        self.assertAlmostEqual(g.get("solver.h")[0], 0.0005, delta=1e-12)
        self.assertGreater(g.get("solver.h")[1], 0.0005)  # compressed skin folds deeper
        self.assertEqual(g.get("solver.stretched").dtype, np.int64)

    def test_pull_computes_once_and_reports_statistics(self):
        g = solver_graph()
        g.set("solver.shrink", [0.9])
        g.reset_statistics()
        self.assertTrue(g.is_dirty("solver.h"))
        g.get("solver.h")
        g.get("solver.a")  # computed on the way: no second compute
        self.assertEqual(g.statistics("solver")["computes"], 1)
        self.assertEqual(g["solver"].statistics["computes"], 1)
        self.assertEqual(g.computed_nodes(), ["solver"])
        self.assertFalse(g["solver"]["h"].is_dirty)

    def test_compute_error_names_node_and_plug_and_graph_recovers(self):
        g = solver_graph()
        g.set("solver.shrink", [])
        with self.assertRaises(furrow.ComputeError) as caught:
            g.get("solver.h")
        self.assertEqual(caught.exception.node, "solver")
        self.assertEqual(caught.exception.plug, "h")
        self.assertIn("shrink", str(caught.exception))
        self.assertIn("shrink", g.node_error("solver"))
        self.assertIn("shrink", g["solver"].error)
        g.set("solver.shrink", [1.0])  # an edit upstream clears the error
        self.assertEqual(g.node_error("solver"), "")
        self.assertAlmostEqual(g.get("solver.h")[0], 0.0005, delta=1e-12)

    def test_connections_and_cycles(self):
        g = furrow.Graph()
        g.add_node("meshSource", "hand")
        g.add_node("wrinkleLines", "lines")
        g.connect("hand.mesh", "lines.mesh")
        self.assertEqual(g.connections(), [("hand.mesh", "lines.mesh")])
        self.assertEqual(g["lines"]["mesh"].source, "hand.mesh")
        with self.assertRaisesRegex(furrow.GraphError, "already connected"):
            g.connect("hand.mesh", "lines.mesh")
        with self.assertRaisesRegex(furrow.GraphError, "cannot connect"):
            g.connect("lines.lineSet", "hand.file")
        g.disconnect("lines.mesh")
        self.assertEqual(g.connections(), [])
        self.assertIsNone(g["lines"]["mesh"].source)
        g.remove_node("hand")
        self.assertEqual(g.node_names(), ["lines"])

    def test_handles_of_removed_nodes_raise(self):
        g = solver_graph()
        plug = g["solver"]["a0"]
        g.remove_node("solver")
        with self.assertRaisesRegex(furrow.GraphError, "no node named 'solver'"):
            plug.value

    def test_context_keeps_time_equal_frame_over_fps(self):
        g = furrow.Graph()
        g.set_context(frame=12, fps=24)
        self.assertEqual(g.context, {"time": 0.5, "frame": 12.0, "fps": 24.0})
        g.set_context(time=2.0)
        self.assertEqual(g.context["frame"], 48.0)
        with self.assertRaises(furrow.GraphError):
            g.set_context(fps=0)
        with self.assertRaises(furrow.GraphError):
            g.set_context(frame=1, time=1)

    def test_missing_file_is_a_compute_error_with_the_path(self):
        g = furrow.Graph()
        g.add_node("meshSource", "hand")
        g.set("hand.file", "no/such/file.glb")
        with self.assertRaises(furrow.ComputeError) as caught:
            g.get("hand.mesh")
        self.assertEqual(caught.exception.node, "hand")
        self.assertIn("file.glb", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
