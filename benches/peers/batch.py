"""Batch throughput: 1 000 files of 50 random-walk points each, rendered at 1600x1200 by
`splinefig batch` with -j 1 and -j 2 (and each --compression: best of 3 runs, `best` once), side by side with a
matplotlib + scipy script and gnuplot rendering the files in one process each (on the first
200 files: they are slow). Prints Markdown tables.

Usage: python3 benches/peers/batch.py [--files N] [--peer-files M]   (from the repository root,
after `cargo build --release`)"""
import argparse
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

from whole_process import HERE, ROOT

MPL = r'''
import sys, glob, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.interpolate import CubicSpline
src, dst = sys.argv[1], sys.argv[2]
for path in sorted(glob.glob(os.path.join(src, "*.csv"))):
    pts = np.loadtxt(path, delimiter=",", skiprows=1)
    t = np.arange(len(pts))
    curve = CubicSpline(t, pts, bc_type="natural")(np.linspace(0, len(pts) - 1, 16 * (len(pts) - 1) + 1))
    fig = plt.figure(figsize=(16, 12), dpi=100)
    ax = fig.add_axes([0.025, 0.033, 0.95, 0.933]); ax.set_axis_off(); ax.set_aspect("equal")
    ax.plot(curve[:, 0], curve[:, 1], color="#0072b2", linewidth=2.25)
    ax.plot(pts[:, 0], pts[:, 1], "o", color="#0072b2", markersize=9, markeredgecolor="white")
    fig.savefig(os.path.join(dst, os.path.basename(path)[:-4] + ".png"))
    plt.close(fig)
'''


def make(folder, n, points=50):
    os.makedirs(folder, exist_ok=True)
    rnd = random.Random(7)
    for i in range(n):
        x = y = 0.0
        with open(os.path.join(folder, f"f{i:04d}.csv"), "w") as f:
            f.write("x,y\n")
            for _ in range(points):
                x += rnd.uniform(-1, 1)
                y += rnd.uniform(-1, 1)
                f.write(f"{x:.5f},{y:.5f}\n")


def wall(cmd):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def folder_bytes(d):
    return sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--files", type=int, default=1000)
    ap.add_argument("--peer-files", type=int, default=200)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    data, peer_data = os.path.join(tmp, "data"), os.path.join(tmp, "peer")
    make(data, args.files)
    make(peer_data, args.peer_files)
    exe = os.path.join(ROOT, "target", "release", "splinefig")
    print(f"| tool | files | time | figures/s | output size |")
    print("|---|---|---|---|---|")
    for jobs in ("1", "2"):
        for comp in ("fastest", "fast", "default", "best"):
            out = os.path.join(tmp, f"out-{jobs}-{comp}")
            # Best of 3 runs; `best` (minutes for 1 000 files) runs once.
            runs = 1 if comp == "best" else 3
            best = min(wall([exe, "batch", data, "--out-dir", out, "-j", jobs, "-q", "--compression", comp]) for _ in range(runs))
            print(f"| splinefig batch -j {jobs} --compression {comp} | {args.files} | {best:.2f} s | {args.files / best:.0f} | {folder_bytes(out) / args.files / 1024:.1f} KiB/file |", flush=True)
    try:
        import matplotlib  # noqa: F401
        import scipy  # noqa: F401

        script = os.path.join(tmp, "mpl_batch.py")
        open(script, "w").write(MPL)
        out = os.path.join(tmp, "mpl")
        os.makedirs(out)
        t = wall([sys.executable, script, peer_data, out])
        print(f"| matplotlib + scipy, one process | {args.peer_files} | {t:.2f} s | {args.peer_files / t:.1f} | {folder_bytes(out) / args.peer_files / 1024:.1f} KiB/file |", flush=True)
    except ImportError:
        print("(matplotlib/scipy not installed: skipped)", file=sys.stderr)
    if shutil.which("gnuplot"):
        out = os.path.join(tmp, "gp")
        os.makedirs(out)
        gp = os.path.join(tmp, "batch.gp")
        with open(gp, "w") as f:
            for name in sorted(os.listdir(peer_data)):
                f.write(f"infile='{os.path.join(peer_data, name)}'; outfile='{os.path.join(out, name[:-4] + '.png')}'\n")
                f.write(f"load '{os.path.join(HERE, 'gnuplot_spline.gp')}'\nreset\n")
        t = wall(["gnuplot", gp])
        print(f"| gnuplot 5.4 pngcairo, one process | {args.peer_files} | {t:.2f} s | {args.peer_files / t:.1f} | {folder_bytes(out) / args.peer_files / 1024:.1f} KiB/file |", flush=True)


if __name__ == "__main__":
    main()
