#!/usr/bin/env python3
"""Two panels in the column frame (Y across, Z up): the particles (front view, coloured by tracer
group) and the gas void fraction of gas_final.csv (viridis, eps 0.35 dark .. 1.0 light), with the
eps = 0.8 cells outlined in red as bubbles. Pure Python; for README pictures until the VTK
renderer exists.

usage: plot_voidage.py particles.csv gas.csv out.png [--width 0.15 --height 0.8 --px-per-m 900]
"""
import argparse
import csv

from pngimage import GROUP_COLOURS as COLOURS, Canvas

VIRIDIS = [(68, 1, 84), (58, 82, 139), (32, 144, 140), (94, 201, 98), (253, 231, 37)]


def viridis(t):
    t = min(max(t, 0.0), 1.0) * (len(VIRIDIS) - 1)
    i = min(int(t), len(VIRIDIS) - 2)
    w = t - i
    return tuple(int(VIRIDIS[i][c] * (1 - w) + VIRIDIS[i + 1][c] * w) for c in range(3))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("particles")
    ap.add_argument("gas")
    ap.add_argument("png")
    ap.add_argument("--width", type=float, default=0.15)
    ap.add_argument("--height", type=float, default=0.8)
    ap.add_argument("--px-per-m", type=float, default=900.0)
    a = ap.parse_args()
    k = a.px_per_m
    pw, ph, gap = int(a.width * k), int(a.height * k), 20
    W, H = 2 * pw + 3 * gap, ph + 2 * gap
    img = Canvas(W, H)
    put = img.put

    # Panel 1: particles, far ones first.
    parts = []
    with open(a.particles) as f:
        for r in csv.DictReader(f):
            parts.append((float(r["x"]), float(r["y"]), float(r["z"]), float(r["radius"]), int(r["group"])))
    parts.sort(key=lambda p: -p[0])
    ox, oy = gap, gap
    for x, y, z, rad, g in parts:
        if z > a.height:
            continue
        cx, cy, rp = ox + y * k, oy + (a.height - z) * k, max(rad * k, 0.8)
        col = COLOURS[g % len(COLOURS)]
        shade = 0.75 + 0.25 * (1 - x / 0.02)
        img.disc(cx, cy, rp, [int(ch * shade) for ch in col])
    # Panel 2: void fraction per cell.
    cells = {}
    with open(a.gas) as f:
        for r in csv.DictReader(f):
            cells[(int(r["j"]), int(r["k"]))] = float(r["eps"])
    ny = max(j for j, _ in cells) + 1
    with open(a.gas) as f:
        first = next(csv.DictReader(f))
    dy, dz = a.width / ny, 2 * float(first["z"])  # cell centres are at (k + 1/2) dz
    ox2 = 2 * gap + pw
    for (j, kk), e in cells.items():
        z0, z1 = kk * dz, (kk + 1) * dz
        if z0 >= a.height:
            continue
        col = viridis((e - 0.35) / 0.65)
        x0, x1 = int(ox2 + j * dy * k), int(ox2 + (j + 1) * dy * k)
        y0, y1 = int(gap + (a.height - min(z1, a.height)) * k), int(gap + (a.height - z0) * k)
        # Bubble outline (eps = 0.8): the edges of a bubble cell that face a dense cell.
        def dense(jj, kk2):
            return (jj, kk2) in cells and cells[(jj, kk2)] < 0.8
        bubble = e >= 0.8
        west, east = bubble and dense(j - 1, kk), bubble and dense(j + 1, kk)
        south, north = bubble and dense(j, kk - 1), bubble and dense(j, kk + 1)
        for py in range(y0, y1):
            for px in range(x0, x1):
                edge = ((west and px <= x0 + 1) or (east and px >= x1 - 2) or
                        (north and py <= y0 + 1) or (south and py >= y1 - 2))
                put(px, py, (220, 30, 30) if edge else col)
    # Frames.
    for ox_ in (gap, ox2):
        for px in range(ox_, ox_ + pw):
            put(px, gap, (40, 40, 40))
            put(px, gap + ph - 1, (40, 40, 40))
        for py in range(gap, gap + ph):
            put(ox_, py, (40, 40, 40))
            put(ox_ + pw - 1, py, (40, 40, 40))
    img.save(a.png)


if __name__ == "__main__":
    main()
