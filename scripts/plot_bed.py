#!/usr/bin/env python3
"""Draw a bed (particles_*.csv from `fluidbed run`) as a PNG, front view (Y-Z), in the lab frame:
the column is drawn tilted by its angle, gravity points down the picture. Pure Python (zlib only),
for README pictures until the VTK renderer exists.

usage: plot_bed.py particles.csv out.png --angle 30 [--width 0.15 --height 0.5 --px-per-m 2000]
"""
import argparse
import csv
import math

from pngimage import GROUP_COLOURS as COLOURS, Canvas


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--angle", type=float, default=0.0)
    ap.add_argument("--width", type=float, default=0.15)
    ap.add_argument("--height", type=float, default=0.5, help="column height drawn, m")
    ap.add_argument("--px-per-m", type=float, default=2000.0)
    a = ap.parse_args()
    th = math.radians(a.angle)
    c, s = math.cos(th), math.sin(th)
    # Lab frame: up = -g/|g| = (0, -sin, cos) in (y, z); across = (cos, sin).
    def lab(y, z):
        return (y * c + z * s, -y * s + z * c)
    corners = [lab(0, 0), lab(a.width, 0), lab(a.width, a.height), lab(0, a.height)]
    xmin = min(p[0] for p in corners) - 0.01
    xmax = max(p[0] for p in corners) + 0.01
    ymin = min(p[1] for p in corners) - 0.01
    ymax = max(p[1] for p in corners) + 0.01
    k = a.px_per_m
    W, H = int((xmax - xmin) * k), int((ymax - ymin) * k)
    img = Canvas(W, H)
    depth = []
    with open(a.csv) as f:
        for r in csv.DictReader(f):
            depth.append((float(r["x"]), float(r["y"]), float(r["z"]), float(r["radius"]), int(r["group"])))
    depth.sort(key=lambda p: -p[0])  # far (large x) first
    for x, y, z, rad, g in depth:
        if z > a.height:
            continue
        u, v = lab(y, z)
        cx, cy, rp = (u - xmin) * k, (ymax - v) * k, rad * k
        col = COLOURS[g % len(COLOURS)]
        shade = 0.75 + 0.25 * (1 - x / 0.02)
        img.disc(cx, cy, rp, [int(ch * shade) for ch in col])
    # Column outline.
    for i in range(4):
        (x0, y0), (x1, y1) = corners[i], corners[(i + 1) % 4]
        n = int(max(abs(x1 - x0), abs(y1 - y0)) * k * 2) + 1
        for t in range(n + 1):
            px = int((x0 + (x1 - x0) * t / n - xmin) * k)
            py = int((ymax - (y0 + (y1 - y0) * t / n)) * k)
            for ox in (0, 1):
                img.put(px + ox, py, (40, 40, 40))
    img.save(a.png)


if __name__ == "__main__":
    main()
