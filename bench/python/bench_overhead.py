"""Per-frame cost of the sample hand rig driven through Python versus the same loop in C++.

Each frame: set the time, set the pose node's joint overrides, read skin.mesh (the evaluated,
wrinkled, skinned mesh). The C++ baseline (furrow._bench_eval_frames) runs that loop with the
poses converted before timing; the Python loop converts each frame's {joint: quaternion} dict
in set_pose and wraps the mesh as numpy views, which is what a host pays. Also timed: the copy a
Blender host makes per frame (positions to a flat float32 array in Blender's axes).

    PYTHONPATH=<build>/host_adapters/python python3 bench/python/bench_overhead.py [--rounds N]
"""
import argparse
import json
import os
import sys
import time

import numpy as np

import furrow

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("FURROW_SOURCE_DIR", os.path.join(HERE, "..", ".."))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rig", default=os.path.join(SOURCE, "samples", "hand_rig.json"))
    parser.add_argument("--poses", default=os.path.join(SOURCE, "samples", "poses", "fist.json"))
    parser.add_argument("--rounds", type=int, default=10, help="passes over the pose keys per measurement")
    parser.add_argument("--repeats", type=int, default=5, help="measurements; the fastest is reported")
    args = parser.parse_args()

    with open(args.poses) as f:
        keys = json.load(f)["keys"]
    poses = [{name: j["rotation"] for name, j in key["joints"].items() if "rotation" in j} for key in keys]
    graph = furrow.load_rig(args.rig)
    graph.set("pose.file", "")
    graph.set_pose({}, space="local")
    mesh = graph.mesh("skin.mesh")
    print(f"rig: {mesh.vertex_count} vertices, {mesh.triangle_count} triangles; "
          f"{len(poses)} poses x {args.rounds} rounds per measurement")

    def python_loop(readback):
        start = time.perf_counter()
        for _ in range(args.rounds):
            for frame, pose in enumerate(poses):
                graph.set_context(frame=frame)
                graph.set_pose(pose)
                positions = graph.mesh("skin.mesh").positions
                if readback:  # what the Blender add-on does: glTF Y-up -> Blender Z-up, float32
                    flat = np.empty((positions.shape[0], 3), dtype=np.float32)
                    flat[:, 0] = positions[:, 0]
                    flat[:, 1] = -positions[:, 2]
                    flat[:, 2] = positions[:, 1]
                else:
                    positions[0, 0]
        return time.perf_counter() - start

    def cpp_loop():
        return furrow._bench_eval_frames(graph, poses, rounds=args.rounds)

    python_loop(False)  # warm up: caches, allocator, the solver's warm starts
    cpp_loop()
    results = {"cpp": [], "python": [], "python_readback": []}
    for _ in range(args.repeats):
        results["cpp"].append(cpp_loop())
        results["python"].append(python_loop(False))
        results["python_readback"].append(python_loop(True))
    frames = args.rounds * len(poses)
    best = {k: min(v) / frames * 1e3 for k, v in results.items()}
    print(f"C++ loop:                 {best['cpp']:.3f} ms/frame")
    print(f"Python loop:              {best['python']:.3f} ms/frame  "
          f"(overhead {best['python'] - best['cpp']:+.3f} ms, ratio {best['python'] / best['cpp']:.3f})")
    print(f"Python + Blender readback: {best['python_readback']:.3f} ms/frame  "
          f"(ratio {best['python_readback'] / best['cpp']:.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
