"""set_pose: joint-name -> quaternion maps in local (glTF channel) and model space, against the
pose file path and the C++ forward kinematics; time through set_context."""
import json
import os
import unittest

import numpy as np

import furrow
import support

FIST = os.path.join(support.SOURCE_DIR, "samples", "poses", "fist.json")


def quaternion_xyzw(m):
    """Unit quaternion (x, y, z, w) of a 3x3 rotation matrix (Shepperd), computed here in Python
    so that the model-space path is checked against code independent of the module."""
    t = np.trace(m)
    if t > 0:
        s = 2.0 * np.sqrt(1.0 + t)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0] * 4
        q[i] = 0.25 * s
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
        q[3] = (m[k, j] - m[j, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q)


class Poses(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        support.require_sample_hand(cls)
        with open(FIST) as f:
            cls.fist = json.load(f)
        # One graph, driven by the pose file or by set_pose. (Two graphs of the rig may differ
        # in topology: the region remesh is not yet deterministic across runs in one process.)
        cls.g = furrow.load_rig(support.HAND_RIG)
        cls.size = np.ptp(cls.g.mesh("merge.merged").positions, axis=0).max()

    def setUp(self):
        self.g.set_pose({})
        self.g.set("pose.file", "")

    def file_pose(self, frame):
        """The skinned positions (a copy) and pose object with the pose file sampled at `frame`."""
        self.g.set("pose.file", FIST)
        self.g.set_context(frame=frame, fps=self.fist["fps"])
        positions, pose = self.g.mesh("skin.mesh").positions.copy(), self.g.get("pose.pose")
        self.g.set("pose.file", "")
        return positions, pose

    def key(self, index):
        return self.fist["keys"][index]

    # The solver warm-starts from the previous frame, so results agree to its tolerance, not bits.
    def assertSamePositions(self, got, expected):
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-10 * self.size)

    def test_local_set_pose_equals_the_pose_file_at_its_key(self):
        key = self.key(6)
        expected, _ = self.file_pose(key["frame"])
        rotations = {name: j["rotation"] for name, j in key["joints"].items() if "rotation" in j}
        translations = {name: j["translation"] for name, j in key["joints"].items() if "translation" in j}
        self.g.set_pose(rotations, translations, space="local")
        got = self.g.mesh("skin.mesh").positions
        self.assertSamePositions(got, expected)
        self.assertGreater(np.abs(got - self.g.mesh("merge.merged").positions).max(), 0.01,
                           "the fist pose should move the fingers by centimetres")

    def test_model_space_targets_from_forward_kinematics_reproduce_the_pose(self):
        expected, pose = self.file_pose(self.key(9)["frame"])
        names = pose.skeleton["joints"]
        transforms = pose.joint_transforms  # C++ forward kinematics of the file's pose
        rotations = {n: quaternion_xyzw(t[:3, :3]) for n, t in zip(names, transforms)}
        translations = {n: t[:3, 3] for n, t in zip(names, transforms)}
        self.g.set_pose(rotations, translations, space="model")
        self.assertEqual(self.g.get("pose.space"), "model")
        # The rest scales of the float32 glTF differ from 1 by ~2e-7, and a model-space target is
        # a rotation without the scale: agreement to ~1e-7, not to rounding.
        np.testing.assert_allclose(self.g.mesh("skin.mesh").positions, expected, rtol=0, atol=1e-7 * self.size)
        np.testing.assert_allclose(self.g.get("pose.pose").joint_transforms, transforms, rtol=0, atol=1e-6)

    def test_quaternions_are_x_y_z_w(self):
        # 90 degrees about z for one joint: its model transform's rotation must be exactly that.
        joint = "index-finger-phalanx-proximal"
        s = np.sqrt(0.5)
        self.g.set_pose({joint: (0.0, 0.0, s, s)}, space="model")
        pose = self.g.get("pose.pose")
        index = pose.skeleton["joints"].index(joint)
        np.testing.assert_allclose(pose.joint_transforms[index][:3, :3],
                                   [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-12)

    def test_time_samples_the_file(self):
        g = self.g
        g.set("pose.file", FIST)
        g.set_context(frame=2.0, fps=24)
        a = g.mesh("skin.mesh").positions
        self.assertEqual(g.get("pose.pose").frame, 2.0)
        g.set_context(frame=30.0)
        b = g.mesh("skin.mesh").positions
        self.assertEqual(g.get("pose.pose").frame, 30.0)
        g.set_context(frame=2.0)
        self.assertGreater(np.abs(a - b).max(), 1e-3)
        self.assertSamePositions(g.mesh("skin.mesh").positions, a)
        self.assertEqual(g.get("pose.keyCount"), len(self.fist["keys"]))

    def test_the_benchmark_baseline_runs_the_same_frame_loop(self):
        key = self.key(4)
        rotations = {name: j["rotation"] for name, j in key["joints"].items() if "rotation" in j}
        self.g.set_pose(rotations)
        expected = self.g.mesh("skin.mesh").positions.copy()
        self.g.set_pose({})
        seconds = furrow._bench_eval_frames(self.g, [rotations], rounds=2)
        self.assertGreater(seconds, 0.0)
        self.assertSamePositions(self.g.mesh("skin.mesh").positions, expected)

    def test_bad_poses_name_the_joint_and_the_graph_recovers(self):
        g = self.g
        g.set_context(frame=0)
        with self.assertRaisesRegex(furrow.GraphError, "joint 'wrist' rotation: expected 4 numbers, got 3"):
            g.set_pose({"wrist": (0.0, 0.0, 1.0)})
        with self.assertRaisesRegex(furrow.GraphError, "joint 'wrist' translation"):
            g.set_pose({}, {"wrist": (0.0, float("nan"), 0.0)})
        g.set_pose({"no-such-bone": (0.0, 0.0, 0.0, 1.0)})
        with self.assertRaises(furrow.ComputeError) as caught:
            g.mesh("skin.mesh")
        self.assertEqual(caught.exception.node, "pose")
        self.assertIn("no-such-bone", str(caught.exception))
        g.set_pose({"wrist": (0.0, 0.0, 0.0, 2.0)})  # not unit
        with self.assertRaisesRegex(furrow.ComputeError, "wrist"):
            g.mesh("skin.mesh")
        with self.assertRaises(furrow.GraphError):
            g.set_pose({}, space="world")
        g.set_pose({})
        np.testing.assert_allclose(g.mesh("skin.mesh").positions[:10], g.mesh("merge.merged").positions[:10],
                                   atol=1e-6 * self.size)


if __name__ == "__main__":
    unittest.main()
