#!/usr/bin/env python3
"""Side-by-side close-up of one line's region mesh, isotropic and anisotropic (README picture).

    python3 tools/render/region_closeup.py --furrow build/release/host_adapters/cli/furrow \
        --rig samples/hand_rig.json --line middle-pip --out samples/region_mesh_anisotropic.png

Runs `furrow region RIG --mesh isotropic|anisotropic --svg` and `--json --no-mesh` (line names,
reaches), crops both pictures around the left end of LINE (the window scales with the line's
reach, so any rig and line give the same framing) and renders them with rsvg-convert (Debian
librsvg2-bin) next to each other, each titled with its region vertex count. Standard library only.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

PANEL_W, PANEL_H, TITLE_H = 720, 570, 40
# The window around the line's end, in reaches: the end sits a little left of the middle so the
# cap and about two reaches of the line's straight part show.
LEFT, TOP, WIDTH = 1.19, 1.63, 3.85


def run(cmd):
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"region_closeup: {' '.join(cmd)} failed:\n{result.stderr}")
    return result.stdout


def svg_polylines(svg, layer):
    match = re.search(r'<path data-layer="%s"[^>]* d="([^"]*)"' % re.escape(layer), svg)
    if not match:
        sys.exit(f"region_closeup: no '{layer}' layer in the SVG")
    return [[tuple(map(float, p.split(","))) for p in re.findall(r"-?[\d.]+,-?[\d.]+", piece)]
            for piece in match.group(1).split("M")[1:]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--furrow", required=True, help="the furrow CLI binary")
    ap.add_argument("--rig", required=True)
    ap.add_argument("--line", required=True, help="name of the line to frame")
    ap.add_argument("--out", required=True, help="PNG to write (an SVG of the same name if rsvg-convert is missing)")
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        summary_file = os.path.join(tmp, "summary.json")
        run([args.furrow, "region", args.rig, "--no-mesh", "--json", summary_file])
        lines = json.load(open(summary_file))["summary"]["lines"]
        names = [line["name"] for line in lines]
        if args.line not in names:
            sys.exit(f"region_closeup: {args.rig} has no line '{args.line}' (lines: {', '.join(names)})")
        index = names.index(args.line)
        panels = []
        for mode in ("isotropic", "anisotropic"):
            svg_file = os.path.join(tmp, mode + ".svg")
            out = run([args.furrow, "region", args.rig, "--mesh", mode, "--svg", svg_file])
            vertices = re.search(r"groups, (\d+) vertices", out)
            svg = open(svg_file).read()
            polyline = svg_polylines(svg, "wrinkle lines")[index]
            # SVG units per UV unit: the picture's width spans the UV frame (region_io.cpp).
            line_json = json.load(open(args.rig))
            scale = svg_scale(line_json, args.line, polyline)
            reach = lines[index]["reach_uv"] * scale
            end = min(polyline[0], polyline[-1])
            box = (end[0] - LEFT * reach, end[1] - TOP * reach, WIDTH * reach, WIDTH * reach * PANEL_H / PANEL_W)
            # Strokes as thin on the close-up as on the whole picture: divided by the zoom.
            zoom = PANEL_W / box[2]
            body = re.sub(r'(stroke-width|stroke-dasharray)="([\d.,]+)"',
                          lambda m: '%s="%s"' % (m.group(1), ",".join("%.5f" % (float(x) / zoom * 2) for x in m.group(2).split(","))),
                          svg[svg.index("<path"):svg.index('<g font-family')])
            title = f"{mode}: {int(vertices.group(1)):,} region vertices" if vertices else mode
            panels.append((box, body, title))

        parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * PANEL_W + 10}" height="{PANEL_H + TITLE_H}">',
                 '<rect width="100%" height="100%" fill="white"/>']
        for k, (box, body, title) in enumerate(panels):
            x = k * (PANEL_W + 10)
            parts.append(f'<text x="{x + 10}" y="28" font-family="sans-serif" font-size="20">{title}</text>')
            parts.append(f'<svg x="{x}" y="{TITLE_H}" width="{PANEL_W}" height="{PANEL_H}" '
                         f'viewBox="{box[0]:.3f} {box[1]:.3f} {box[2]:.3f} {box[3]:.3f}">{body}</svg>')
        parts.append("</svg>\n")
        combined = os.path.join(tmp, "closeup.svg")
        open(combined, "w").write("\n".join(parts))
        if shutil.which("rsvg-convert"):
            partial = args.out + ".part"
            run(["rsvg-convert", "-o", partial, combined])
            os.replace(partial, args.out)
            print(f"region_closeup: wrote {args.out}")
        else:
            target = os.path.splitext(args.out)[0] + ".svg"
            shutil.copy(combined, target)
            print(f"region_closeup: rsvg-convert not found (apt install librsvg2-bin); wrote {target}")


def svg_scale(rig, name, polyline):
    """SVG units per UV unit, from the line's own UV points and their SVG coordinates."""
    def find(node):
        if isinstance(node, dict):
            if node.get("name") == name and "points" in node:
                return node["points"]
            values = node.values()
        elif isinstance(node, list):
            values = node
        else:
            return None
        for value in values:
            found = find(value)
            if found:
                return found
        return None
    uv = find(rig)
    if not uv:
        sys.exit(f"region_closeup: line '{name}' has no points in the rig file")
    du = ((uv[-1][0] - uv[0][0]) ** 2 + (uv[-1][1] - uv[0][1]) ** 2) ** 0.5
    ds = ((polyline[-1][0] - polyline[0][0]) ** 2 + (polyline[-1][1] - polyline[0][1]) ** 2) ** 0.5
    return ds / du


if __name__ == "__main__":
    main()
