"""Mesh outputs as numpy arrays: zero-copy read-only views that keep their object alive."""
import gc
import unittest

import numpy as np

import furrow
import support


def data_pointer(array):
    return array.__array_interface__["data"][0]


class MeshViews(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        support.require_sample_hand(cls)
        cls.g = furrow.load_rig(support.HAND_RIG)
        cls.g.set("pose.file", "")

    def test_two_reads_share_memory_without_a_copy(self):
        first, second = self.g.mesh("merge.merged"), self.g["merge"]["merged"].mesh
        for name in ("positions", "normals", "uvs", "triangles"):
            a, b = getattr(first, name), getattr(second, name)
            self.assertEqual(data_pointer(a), data_pointer(b), name)
            self.assertTrue(np.shares_memory(a, b), name)
            self.assertFalse(a.flags.owndata, name)  # a view: the memory belongs to the graph object
            self.assertTrue(a.flags.c_contiguous, name)

    def test_views_are_read_only_with_the_documented_shapes(self):
        mesh = self.g.mesh("merge.merged")
        n, f = mesh.vertex_count, mesh.triangle_count
        self.assertEqual(mesh.positions.shape, (n, 3))
        self.assertEqual(mesh.normals.shape, (n, 3))
        self.assertEqual(mesh.uvs.shape, (n, 2))
        self.assertEqual(mesh.triangles.shape, (f, 3))
        self.assertEqual(mesh.positions.dtype, np.float64)
        self.assertEqual(mesh.triangles.dtype, np.int32)
        self.assertEqual(self.g.get("merge.vertexCount"), n)
        with self.assertRaises(ValueError):
            mesh.positions[0, 0] = 1.0
        self.assertGreaterEqual(mesh.triangles.min(), 0)
        self.assertLess(mesh.triangles.max(), n)
        np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-6)  # float32 input

    def test_merged_base_vertices_are_the_input_vertices(self):
        merged, hand = self.g.mesh("merge.merged"), self.g.mesh("hand.mesh")
        base = merged.base_vertex
        kept = base >= 0
        self.assertGreater(kept.sum(), 0)
        # The merge keeps base vertices bit-identical (merged_mesh.h).
        np.testing.assert_array_equal(merged.positions[kept], hand.positions[base[kept]])
        np.testing.assert_array_equal(merged.uvs[kept], hand.uvs[base[kept]])
        self.assertIsNone(hand.base_vertex)
        self.assertTrue(np.all(merged.wrinkle_line[~kept] >= 0), "every added vertex belongs to a line")

    def test_arrays_outlive_the_graph(self):
        g = furrow.load_rig(support.HAND_RIG)
        g.set("pose.file", "")
        positions = g.mesh("skin.mesh").positions
        expected = positions.copy()
        # Two graphs of one rig in one process build the same topology (hosts rely on it: a
        # bound Blender mesh is compared with `furrow eval` in another process).
        np.testing.assert_array_equal(g.mesh("merge.merged").triangles, self.g.mesh("merge.merged").triangles)
        del g
        gc.collect()
        np.testing.assert_array_equal(positions, expected)  # ASan would flag a freed buffer here

    def test_a_recompute_publishes_a_new_buffer_and_old_views_keep_their_frame(self):
        g = self.g
        before = g.mesh("skin.mesh").positions
        copy = before.copy()
        g.set_pose({"index-finger-phalanx-proximal": (0.0, 0.0, 0.3826834323650898, 0.9238795325112867)})
        try:
            after = g.mesh("skin.mesh").positions
            self.assertNotEqual(data_pointer(after), data_pointer(before))
            np.testing.assert_array_equal(before, copy)
            self.assertGreater(np.abs(after - before).max(), 1e-3)
        finally:
            g.set_pose({})

    def test_non_mesh_plugs_are_refused_by_name(self):
        with self.assertRaisesRegex(furrow.GraphError, "plug 'hand.skeleton' holds a Skeleton object, not a mesh"):
            self.g.mesh("hand.skeleton")
        with self.assertRaisesRegex(furrow.GraphError, "merge.vertexCount"):
            self.g.mesh("merge.vertexCount")
        skeleton = self.g.get("hand.skeleton")
        self.assertEqual(skeleton.type_name, "Skeleton")
        self.assertFalse(skeleton.is_mesh)
        self.assertTrue(self.g.get("merge.merged").is_mesh)


if __name__ == "__main__":
    unittest.main()
