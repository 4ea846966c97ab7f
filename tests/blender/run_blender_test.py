"""Runs blender_addon_test.py inside Blender 3.4 headless (ctest entry point).

Exit 77 (ctest: skipped) with a message when Blender is not installed. The add-on is installed
from the zip into a private user-scripts folder (BLENDER_USER_SCRIPTS), so the user's Blender
configuration is not touched and the module is imported from the installed add-on, not from the
build tree.

    python3 run_blender_test.py --zip Z --cli FURROW --source-dir S --work-dir W
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--zip", required=True)
    parser.add_argument("--cli", required=True, help="the furrow command-line tool")
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--work-dir", required=True)
    args = parser.parse_args()

    blender = shutil.which("blender")
    if blender is None:
        print("blender is not installed: Blender add-on test skipped (Debian: apt-get install blender)")
        return 77
    for path, what in ((args.zip, "add-on zip"), (args.cli, "furrow CLI")):
        if not os.path.exists(path):
            print(f"{what} {path} missing: build the targets furrow_blender_zip and furrow first")
            return 1
    if not os.path.exists(os.path.join(args.source_dir, "samples", "assets", "left.glb")):
        print("samples/assets/left.glb missing (run samples/fetch_sample.sh): skipped")
        return 77
    os.makedirs(args.work_dir, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="furrow_blender_", dir=args.work_dir) as work:
        env = dict(os.environ, BLENDER_USER_SCRIPTS=os.path.join(work, "scripts"),
                   BLENDER_USER_CONFIG=os.path.join(work, "config"))
        env.pop("PYTHONPATH", None)  # the add-on must bring its own module
        command = [blender, "-b", "--factory-startup", "--python-exit-code", "1",
                   "--python", os.path.join(HERE, "blender_addon_test.py"), "--",
                   "--zip", args.zip, "--cli", args.cli, "--source-dir", args.source_dir, "--work-dir", work]
        result = subprocess.run(command, env=env, timeout=600)
    return result.returncode


if __name__ == "__main__":
    sys.exit(main())
