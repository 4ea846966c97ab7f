"""Shared helpers of the Python tests: the source tree and the sample hand rig."""
import os
import unittest

SOURCE_DIR = os.environ.get("FURROW_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
HAND_RIG = os.path.join(SOURCE_DIR, "samples", "hand_rig.json")
HAND_GLB = os.path.join(SOURCE_DIR, "samples", "assets", "left.glb")


def require_sample_hand(test):
    """Skips `test` (a TestCase or its class) when samples/fetch_sample.sh has not been run."""
    if not os.path.exists(HAND_GLB):
        raise unittest.SkipTest("samples/assets/left.glb missing (run samples/fetch_sample.sh)")

