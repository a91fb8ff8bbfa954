#!/usr/bin/env python3
"""The largest bubble of each run, from the runs' bubbles.csv (fluidbed's bubble tracker).

    tools/validation/bubble_tracks.py OUT_1 OUT_2 ...   # folders of `fluidbed run`

For each run: the track whose bubble grew largest; its largest equivalent diameter D_b (the
bubble at detachment, before it shrinks or erupts); its rise velocity, the least-squares slope of
the centroid height against time over its snapshots off the distributor; and the rise coefficient
u / sqrt(g D) with D the track's mean D_b over those snapshots (2-D bubbles: ~0.5, Kunii and
Levenspiel, Fluidization Engineering, ch. 6). Then the mean and sample standard deviation over the
runs. A second table: births on the orifice (tracks born on the distributor) and their frequency,
the births per second after the first.

Runs on a 3-D gas write the bubble's 3-D volume (column "volume [m^3]", docs/model.md, the bubble
tracker): there the volume-equivalent diameter D_v = (6 V / pi)^(1/3), its largest and its mean
over the snapshots off the distributor with a closed volume, and u / sqrt(g D_v) are reported too.
Older runs and 2-D gases have no such column (or zeros): those cells read "-".
"""
import csv
import math
import statistics
import sys

G = 9.81


def slope(t, z):
    mt, mz = statistics.fmean(t), statistics.fmean(z)
    return sum((a - mt) * (b - mz) for a, b in zip(t, z)) / sum((a - mt) ** 2 for a in t)


def run(folder):
    # Columns by name without their unit ("diameter [m]" -> "diameter").
    rows = [{k.split(" [")[0]: v for k, v in r.items()}
            for r in csv.DictReader(open(f"{folder}/bubbles.csv"))]
    tracks = {}
    for r in rows:
        tracks.setdefault(r["track"], []).append(r)
    main = max(tracks.values(), key=lambda t: max(float(r["diameter"]) for r in t))
    off = [r for r in main if r["distributor"] == "0"]
    t = [float(r["time"]) for r in off]
    z = [float(r["z"]) for r in off]
    d_max = max(float(r["diameter"]) for r in main)
    d_mean = statistics.fmean(float(r["diameter"]) for r in off) if off else math.nan
    u = slope(t, z) if len(off) >= 3 else math.nan
    # The 3-D volume where the run has one: finite and positive (NaN is a void open to the freeboard).
    vols = [float(r.get("volume", "0") or 0) for r in off]
    closed = [v for v in vols if math.isfinite(v) and v > 0]
    dv = [(6 * v / math.pi) ** (1 / 3) for v in closed]
    all_v = [float(r.get("volume", "0") or 0) for r in main]
    dv_max = max(((6 * v / math.pi) ** (1 / 3) for v in all_v if math.isfinite(v) and v > 0),
                 default=math.nan)
    dv_mean = statistics.fmean(dv) if dv else math.nan
    births = sorted(float(tr[0]["time"]) for tr in tracks.values() if tr[0]["distributor"] == "1")
    freq = (len(births) - 1) / (births[-1] - births[0]) if len(births) >= 2 else math.nan
    return {"d_max": d_max, "u": u, "c": u / math.sqrt(G * d_mean), "births": len(births),
            "freq": freq, "points": len(off), "dv_max": dv_max, "dv_mean": dv_mean,
            "cv": u / math.sqrt(G * dv_mean) if dv else math.nan,
            "d_mean": d_mean}


def main(folders):
    res = [run(f) for f in folders]
    print("| run | D_b largest, mm | rise, m/s | u / sqrt(g D_b) | births on the distributor | "
          "births per s |")
    print("|---|---|---|---|---|---|")
    for f, r in zip(folders, res):
        print(f"| {f} | {r['d_max'] * 1e3:.1f} | {r['u']:.3f} | {r['c']:.3f} | {r['births']} | "
              f"{r['freq']:.2f} |")
    if len(res) >= 2:
        def ms(key, scale=1.0, digits=3):
            v = [r[key] * scale for r in res if math.isfinite(r[key])]
            if len(v) < 2:
                return "-"
            return f"{statistics.fmean(v):.{digits}f} +- {statistics.stdev(v):.{digits}f}"
        print(f"| mean +- sd over {len(res)} | {ms('d_max', 1e3, 1)} | {ms('u')} | {ms('c')} | "
              f"{ms('births', 1, 1)} | {ms('freq', 1, 2)} |")
    if any(math.isfinite(r["dv_mean"]) for r in res):
        def f(x, scale=1.0, digits=3):
            return f"{x * scale:.{digits}f}" if math.isfinite(x) else "-"
        print()
        print("| run | D_b mean (slice), mm | D_v largest, mm | D_v mean, mm | u / sqrt(g D_v) |")
        print("|---|---|---|---|---|")
        for name, r in zip(folders, res):
            print(f"| {name} | {f(r['d_mean'], 1e3, 1)} | {f(r['dv_max'], 1e3, 1)} | "
                  f"{f(r['dv_mean'], 1e3, 1)} | {f(r['cv'])} |")
        if len(res) >= 2:
            print(f"| mean +- sd over {len(res)} | {ms('d_mean', 1e3, 1)} | {ms('dv_max', 1e3, 1)} | "
                  f"{ms('dv_mean', 1e3, 1)} | {ms('cv')} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
