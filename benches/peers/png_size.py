"""PNG size and encode time of the article's figure with axes and grid at 1600x1200, for
each --compression level: the encode phase of `render --stats`, median of --runs runs, and
the file's size; and, when matplotlib, numpy and scipy import, the size of matplotlib's PNG
of the same figure (the same spline, axes and grid, 16 in x 12 in at 100 dpi) and the
ratio. Prints the CPU and a Markdown table.

Usage: python3 benches/peers/png_size.py [--runs 15]   (after `cargo build --release`)"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

from batch_scale import cpu
from whole_process import ROOT

EXE = os.path.join(ROOT, "target", "release", "splinefig")

# The figure in matplotlib: scipy's natural CubicSpline x(t), y(t) on uniform t, axes with
# their ticks and a grid, the curve and circle markers as splinefig draws them.
MPL = r'''
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.interpolate import CubicSpline
pts = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
cs = CubicSpline(np.arange(len(pts)), pts, bc_type="natural")
curve = cs(np.linspace(0, len(pts) - 1, 16 * (len(pts) - 1) + 1))
fig = plt.figure(figsize=(16, 12), dpi=100)
ax = fig.add_subplot()
ax.grid(True)
ax.plot(curve[:, 0], curve[:, 1], color="#0072b2", linewidth=2.25, solid_capstyle="round")
ax.plot(pts[:, 0], pts[:, 1], "o", color="#0072b2", markersize=9, markeredgecolor="white")
fig.savefig(sys.argv[2])
'''


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()
    print(f"CPU: {cpu()}\n")
    print("| --compression | size | encode (median) |")
    print("|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "fig.png")
        for level in ("fastest", "fast", "default", "best"):
            times = []
            for _ in range(args.runs):
                p = subprocess.run(
                    [EXE, "render", os.path.join(ROOT, "examples", "seed.csv"), "-o", out,
                     "--axes", "--grid", "--width", "1600", "--height", "1200", "--stats",
                     "--compression", level],
                    capture_output=True, text=True, check=True)
                times.append(float(re.search(r"encode ([0-9.]+)", p.stderr).group(1)))
            size = os.path.getsize(out) / 1024
            print(f"| {level} | {size:.1f} KiB | {statistics.median(times):.2f} ms |")
            if level == "fast":
                fast = size
        mpl = os.path.join(tmp, "mpl.png")
        try:
            subprocess.run([sys.executable, "-c", MPL, os.path.join(ROOT, "examples", "seed.csv"),
                            mpl], check=True, capture_output=True)
        except subprocess.CalledProcessError as e:
            print(f"\nmatplotlib: not measured ({e.stderr.decode().strip().splitlines()[-1]})")
            return
        size = os.path.getsize(mpl) / 1024
        print(f"\nmatplotlib's PNG of the same figure: {size:.1f} KiB; fast is {fast / size:.2f}x it")


if __name__ == "__main__":
    main()
