"""Builds furrow-blender.zip: the add-on (furrow_blender/) with the compiled furrow module and the
shared libraries it needs (furrow_blender/furrow/libs/, with load_order.txt), installable with
Blender's Preferences > Add-ons > Install.

    python3 package_addon.py --module <_furrow*.so> --addon <furrow_blender dir> --out <zip>

The furrow package's Python files are taken from the module's folder. Bundled: the Furrow
libraries and the few non-system libraries they link (tinygltf, tinyobjloader); glibc, libstdc++,
libgcc, libm and libgmp are left to the system (Debian: libgmp10 is always there). The zip is
deterministic (sorted entries, fixed timestamps).
"""
import argparse
import os
import re
import subprocess
import sys
import zipfile

BUNDLED = re.compile(r"^lib(furrow_|tinygltf|tinyobjloader)")


def runtime_libraries(binary):
    """{soname: path} of the libraries `binary` loads (transitively) that we bundle."""
    out = subprocess.run(["ldd", binary], check=True, capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        m = re.match(r"\s*(\S+) => (\S+)", line)
        if m and BUNDLED.match(m.group(1)):
            if m.group(2) == "not":
                sys.exit(f"package_addon: {binary} needs {m.group(1)}, which is not found")
            found[m.group(1)] = os.path.realpath(m.group(2))
    return found


def needed(path):
    out = subprocess.run(["objdump", "-p", path], check=True, capture_output=True, text=True).stdout
    return re.findall(r"^\s*NEEDED\s+(\S+)", out, flags=re.M)


def load_order(libraries):
    """Sonames with every library after the bundled libraries it needs (so that each one's needs
    are met by libraries already loaded, never searched for along the build tree's RUNPATH)."""
    order, state = [], {}

    def visit(name):
        if state.get(name) == "done":
            return
        if state.get(name) == "active":
            sys.exit(f"package_addon: dependency cycle through {name}")
        state[name] = "active"
        for dep in sorted(needed(libraries[name])):
            if dep in libraries:
                visit(dep)
        state[name] = "done"
        order.append(name)

    for name in sorted(libraries):
        visit(name)
    return order


def add(archive, name, data, executable=False):
    info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
    info.external_attr = (0o755 if executable else 0o644) << 16
    info.compress_type = zipfile.ZIP_DEFLATED
    archive.writestr(info, data)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--module", required=True)
    parser.add_argument("--addon", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()

    libraries = runtime_libraries(args.module)
    order = load_order(libraries)
    package = os.path.dirname(os.path.abspath(args.module))
    entries = []
    for name in sorted(os.listdir(args.addon)):
        if name.endswith(".py"):
            entries.append((f"furrow_blender/{name}", os.path.join(args.addon, name), False))
    for name in sorted(os.listdir(package)):
        if name.endswith(".py"):
            entries.append((f"furrow_blender/furrow/{name}", os.path.join(package, name), False))
    entries.append((f"furrow_blender/furrow/{os.path.basename(args.module)}", args.module, True))
    for soname in order:
        entries.append((f"furrow_blender/furrow/libs/{soname}", libraries[soname], True))

    tmp = args.out + ".tmp"
    with zipfile.ZipFile(tmp, "w") as archive:
        for name, path, executable in entries:
            with open(path, "rb") as f:
                add(archive, name, f.read(), executable)
        add(archive, "furrow_blender/furrow/libs/load_order.txt", "".join(s + "\n" for s in order))
    os.replace(tmp, args.out)
    print(f"package_addon: {args.out} ({len(entries) + 1} files, {len(order)} libraries)")


if __name__ == "__main__":
    main()
