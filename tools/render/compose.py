#!/usr/bin/env python3
"""Puts PNGs side by side with a caption under each, as one PNG (Python standard library only).

    python3 tools/render/compose.py --out OUT.png A.png "caption A" B.png "caption B" ...

The images are embedded (base64) in an SVG, scaled to a common height, and rasterised with
rsvg-convert (librsvg; ImageMagick is not needed). --svg FILE keeps that SVG.
"""
import argparse
import base64
import html
import shutil
import struct
import subprocess
import sys
import tempfile
from pathlib import Path


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise SystemExit("compose: %s is not a PNG" % path)
    return struct.unpack(">II", head[16:24])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", required=True)
    p.add_argument("--height", type=int, default=540, help="height of each picture in the result (px)")
    p.add_argument("--svg", help="also keep the SVG here")
    p.add_argument("pairs", nargs="+", help="PNG caption PNG caption ...")
    a = p.parse_args()
    if len(a.pairs) % 2:
        p.error("give a caption after every PNG")
    if shutil.which("rsvg-convert") is None:
        raise SystemExit("compose: rsvg-convert not found (Debian package librsvg2-bin)")
    gap, caption_h, font = 12, 34, 18
    x, parts = gap, []
    for png, caption in zip(a.pairs[::2], a.pairs[1::2]):
        w, h = png_size(png)
        sw = round(w * a.height / h)
        data = base64.b64encode(Path(png).read_bytes()).decode("ascii")
        parts.append('<image x="%d" y="%d" width="%d" height="%d" href="data:image/png;base64,%s"/>' %
                     (x, gap, sw, a.height, data))
        parts.append('<text x="%d" y="%d" text-anchor="middle">%s</text>' %
                     (x + sw // 2, gap + a.height + caption_h - 10, html.escape(caption)))
        x += sw + gap
    width, height = x, gap + a.height + caption_h
    svg = ('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d">'
           '<rect width="100%%" height="100%%" fill="#2b2b2d"/>'
           '<g font-family="DejaVu Sans, sans-serif" font-size="%d" fill="#e8e8e8">%s</g></svg>\n' %
           (width, height, width, height, font, "".join(parts)))
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        svg_path = Path(a.svg) if a.svg else Path(tmp) / "compose.svg"
        svg_path.write_text(svg)
        subprocess.run(["rsvg-convert", "-o", str(out), str(svg_path)], check=True)
    print("compose: wrote %s (%dx%d)%s" % (out, width, height, " and " + a.svg if a.svg else ""))


if __name__ == "__main__":
    sys.exit(main())
