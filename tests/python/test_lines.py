"""furrow.SurfaceProjector, furrow.UvLocator and furrow.lines on the sample rig: strokes drawn on the surface become
lines, mirror equals `furrow lines mirror`, edits are refused with the kernel's message."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import furrow
import support

CLI = os.path.join(os.environ.get("FURROW_BINARY_DIR", ""), "host_adapters", "cli", "furrow")


class Lines(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        support.require_sample_hand(cls)
        cls.g = furrow.load_rig(support.HAND_RIG)
        cls.g.set("pose.file", "")
        cls.rest = furrow.lines.base_mesh(cls.g)
        cls.projector = furrow.lines.projector_of(cls.rest)
        cls.records = cls.g.get("lines.lines")
        cls.charts = cls.g.get("lines.lineSet").line_charts

    def setUp(self):
        self.g.set("lines.lines", self.records)

    def lifted(self, index):
        return self.projector.lift(np.array(self.records[index]["points"]), self.charts[index])

    def test_a_lifted_line_maps_back_to_its_uv_points(self):
        for index in range(len(self.records)):
            mapped = self.projector.map(self.lifted(index), name=self.records[index]["name"])
            error = np.abs(mapped["uv"] - np.array(self.records[index]["points"])).max()
            self.assertLess(error, 1e-9, self.records[index]["name"])
            self.assertLess(mapped["max_distance"], 1e-9)
            self.assertEqual(mapped["chart"], self.charts[index])

    def test_strokes_mapped_near_equal_the_whole_surfaces_mapping(self):
        # furrow.lines.map_strokes_near (the Blender add-on's redraw and add): a projector on the
        # triangles near the strokes only, on the wrinkled merged mesh; the same UV, positions,
        # distances and (whole-mesh) triangles as a projector on every triangle, for every line
        # lifted onto it and for a stroke beside the surface; a stroke too far refused with the
        # whole surface's message.
        merged = self.g.mesh("skin.mesh")
        whole = furrow.SurfaceProjector(merged.positions, merged.uvs, merged.triangles)
        strokes = []
        for index, record in enumerate(self.records):
            points = whole.lift(np.array(record["points"]), -1)
            strokes.append((record["name"], index, points + 1e-4 * np.sin(np.arange(len(points)))[:, None]))
        near = furrow.lines.map_strokes_near(merged, strokes)
        self.assertEqual(len(near), len(strokes))
        for (name, index, points), ours in zip(strokes, near):
            theirs = whole.map(points, name=name, index=index)
            for key in ("uv", "position", "distance", "triangle", "barycentric"):
                np.testing.assert_array_equal(ours[key], theirs[key], err_msg=f"{name}: {key}")
        part = furrow.lines.SurfacePart(merged, [strokes[4][2]], 0.002)
        self.assertLess(len(part.triangles), len(np.asarray(merged.triangles)) / 4)
        # Too far: the whole stroke well outside the hand (no triangle near it), and a stroke whose
        # last point leaves the surface by 1 cm (the part's projector refuses it first).
        centre = np.asarray(merged.positions).mean(axis=0)
        lifted = strokes[4][2].copy()
        outward = (lifted[-1] - centre) / np.linalg.norm(lifted[-1] - centre)
        leaving = lifted.copy()
        leaving[-1] += 0.01 * outward
        for name, far in (("outside", lifted + 0.5 * outward), ("leaving", leaving)):
            with self.assertRaises(furrow.StrokeError) as ours:
                furrow.lines.map_strokes_near(merged, [(name, 0, far)])
            with self.assertRaises(furrow.StrokeError) as theirs:
                whole.map(far, name=name, index=0)
            self.assertEqual(str(ours.exception), str(theirs.exception))

    def test_a_uv_locator_places_points_as_the_projector_does(self):
        # The merged mesh (what the Blender overlay locates the lines on): every line's points and
        # points between them, located by both, give the same triangles and weights; a point
        # outside the layout still gets its nearest triangle; bad arrays are refused.
        merged = self.g.mesh("skin.mesh")
        locator = furrow.UvLocator(merged.uvs, merged.triangles)
        projector = furrow.SurfaceProjector(merged.positions, merged.uvs, merged.triangles)
        points = np.concatenate([np.array(r["points"]) for r in self.records])
        points = np.concatenate([points, 0.5 * (points[1:] + points[:-1]), [[-5.0, -5.0]]])
        ours, theirs = locator.locate(points), projector.locate(points)
        np.testing.assert_array_equal(ours["triangle"], theirs["triangle"])
        np.testing.assert_array_equal(ours["barycentric"], theirs["barycentric"])
        self.assertGreater(ours["barycentric"].min(), -1e-12)
        np.testing.assert_allclose(ours["barycentric"].sum(axis=1), 1.0, atol=1e-12)
        with self.assertRaises(furrow.StrokeError):
            furrow.UvLocator(merged.uvs, np.array([[0, 1, len(merged.uvs)]]))
        with self.assertRaises(furrow.StrokeError):
            locator.locate(np.array([[np.nan, 0.5]]))

    def test_added_strokes_get_uv_points_defaults_and_the_authored_joints_of_finger_creases(self):
        # Every line removed, then drawn again from its lifted 3-D points with no joint given.
        names = [r["name"] for r in self.records]
        strokes = [(name, self.lifted(i)) for i, name in enumerate(names)]
        self.g.set("lines.lines", [])
        added = furrow.lines.add_strokes(self.g, strokes)
        self.assertEqual([r["name"] for r in added], names)
        a0 = self.projector.bounding_box_diagonal / 200
        matches = 0
        for record, original in zip(added, self.records):
            self.assertLess(np.abs(np.array(record["points"]) - np.array(original["points"])).max(), 1e-9)
            self.assertAlmostEqual(record["a0"], a0, places=15)
            self.assertAlmostEqual(record["h0"], 0.4 * a0, places=15)
            matches += (record.get("joint"), record.get("parentJoint")) == (original["joint"], original["parentJoint"])
            if "palm" not in original["name"]:  # finger, thumb and knuckle creases: the authored joints
                self.assertEqual(record["joint"], original["joint"], original["name"])
                self.assertEqual(record["parentJoint"], original["parentJoint"], original["name"])
        self.assertEqual(matches, 19)

    def test_names_are_made_unique_and_given_joints_are_kept(self):
        self.g.set("lines.lines", self.records[:5] + self.records[6:])  # line 5 drawn again as another name
        added = furrow.lines.add_strokes(self.g, [(self.records[0]["name"], self.lifted(5))], joint="wrist",
                                         parent_joint="", a0=0.001, h0=0.0002)
        self.assertEqual(added[0]["name"], self.records[0]["name"] + "-2")
        self.assertEqual(added[0]["joint"], "wrist")
        self.assertNotIn("parentJoint", added[0])
        self.assertEqual((added[0]["a0"], added[0]["h0"]), (0.001, 0.0002))

    def test_a_stroke_off_the_surface_is_refused_and_nothing_changes(self):
        far = self.lifted(0) + np.array([0.0, 0.0, 0.05])
        with self.assertRaisesRegex(furrow.StrokeError, "in-the-air.*point 0"):
            furrow.lines.add_strokes(self.g, [("in-the-air", far)])
        self.assertEqual(self.g.get("lines.lines"), self.records)
        with self.assertRaisesRegex(furrow.StrokeError, r"must be an \(n, 3\) array"):
            self.projector.map(np.zeros((4, 2)))

    def test_a_failing_check_restores_the_records(self):
        with self.assertRaises(furrow.ComputeError):
            furrow.lines.update_line(self.g, self.records[0]["name"], {"a0": -1.0})
        self.assertEqual(self.g.get("lines.lines"), self.records)

    def test_update_and_remove(self):
        name = self.records[3]["name"]
        furrow.lines.update_line(self.g, name, {"h0": 0.0005, "reach": None})
        self.assertEqual(self.g.get("lines.lines")[3]["h0"], 0.0005)
        furrow.lines.remove_line(self.g, name)
        self.assertNotIn(name, self.g.get("lines.lineNames"))
        with self.assertRaisesRegex(furrow.GraphError, f"no line '{name}'"):
            furrow.lines.remove_line(self.g, name)

    def test_records_have_the_fields_of_the_line_field_table(self):
        # furrow.line_fields() is the C++ table (line_fields.h) the reader and the node's plug doc use:
        # the rig's records and those add_strokes writes give its required keys and no other ones.
        fields = furrow.line_fields()
        keys = [field["key"] for field in fields]
        self.assertIn(", ".join(keys), self.g.plug("lines.lines").doc)
        required = {field["key"] for field in fields if field["required"]}
        self.g.set("lines.lines", self.records[:5] + self.records[6:])
        added = furrow.lines.add_strokes(self.g, [("again", self.lifted(5))])
        for record in self.records + added:
            self.assertLessEqual(set(record), set(keys), record["name"])
            self.assertLessEqual(required, set(record), record["name"])

    @unittest.skipUnless(os.path.exists(CLI), "the furrow CLI is not built")
    def test_mirror_equals_the_command_line(self):
        right = os.path.join(support.SOURCE_DIR, "samples", "assets", "right.glb")
        mirrored = furrow.lines.mirror_lines(self.g, "x", furrow.lines.read_mesh(right), align_centers=True,
                                             renames=[("-pip", "-PIP")])
        with tempfile.TemporaryDirectory() as folder:
            # The rig's relative paths (assets/, poses/) must resolve from the copy's folder.
            for item in ("assets", "poses"):
                os.symlink(os.path.join(support.SOURCE_DIR, "samples", item), os.path.join(folder, item))
            shutil.copy(support.HAND_RIG, os.path.join(folder, "rig.json"))
            out = os.path.join(folder, "right.json")
            subprocess.run([CLI, "lines", "mirror", os.path.join(folder, "rig.json"), "--plane", "x", "--align-centers",
                            "--to", right, "--out", out, "--rename", "-pip=-PIP"], check=True, capture_output=True)
            with open(out) as f:
                cli = next(n for n in json.load(f)["nodes"] if n["type"] == "wrinkleLines")["values"]["lines"]
        self.assertEqual(len(mirrored), len(cli))
        for ours, theirs in zip(mirrored, cli):
            self.assertEqual(ours, theirs)  # the same kernel on the same input: the same numbers
        self.assertIn("index-PIP", [r["name"] for r in mirrored])
        with self.assertRaisesRegex(furrow.GraphError, "plane 'w'"):
            furrow.lines.mirror_lines(self.g, "w", self.rest)


if __name__ == "__main__":
    unittest.main()
