"""Batch at scale: throughput and peak memory of `splinefig batch` with a manifest.

1. Throughput: 1 000 and 10 000 files of 50 random-walk points (the files of
   benches/peers/batch.py) at 1600x1200, -j 2, --compression fast, best of --runs runs each;
   the 10 000-file rate should stay within 10 % of the 1 000-file rate.
2. Memory: 100 000 small files (10 random-walk points each, in 100 folders) rendered at
   160x120 with `--recursive --manifest out.json`, peak resident memory from /usr/bin/time -v.

Prints the CPU (lscpu) and Markdown tables.

Usage: python3 benches/peers/batch_scale.py [--runs 3] [--small 100000]
       (from the repository root, after `cargo build --release`; needs GNU time)"""
import argparse
import os
import random
import re
import shutil
import subprocess
import tempfile
import time

from batch import make
from whole_process import ROOT

EXE = os.path.join(ROOT, "target", "release", "splinefig")


def cpu():
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    m = re.search(r"Model name:\s*(.+)", out)
    return m.group(1).strip() if m else "unknown CPU"


def timed(cmd):
    """Wall time and peak RSS (KiB) of cmd, from GNU time."""
    t = time.perf_counter()
    p = subprocess.run(["/usr/bin/time", "-v"] + cmd, stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{p.stderr[-2000:]}")
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    return wall, rss


def small_tree(root, n, folders=100, points=10):
    rnd = random.Random(11)
    for i in range(n):
        d = os.path.join(root, f"d{i % folders:03d}")
        os.makedirs(d, exist_ok=True)
        x = y = 0.0
        lines = ["x,y"]
        for _ in range(points):
            x += rnd.uniform(-1, 1)
            y += rnd.uniform(-1, 1)
            lines.append(f"{x:.5f},{y:.5f}")
        with open(os.path.join(d, f"f{i:06d}.csv"), "w") as f:
            f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--small", type=int, default=100_000)
    args = ap.parse_args()
    print(f"CPU: {cpu()}, {os.cpu_count()} cores\n")
    tmp = tempfile.mkdtemp()
    try:
        print("| files (50 points, 1600x1200) | time | figures/s | peak memory |")
        print("|---|---|---|---|")
        for n in (1000, 10_000):
            data = os.path.join(tmp, f"walk{n}")
            make(data, n)
            best = None
            for _ in range(args.runs):
                out = os.path.join(tmp, "out")
                shutil.rmtree(out, ignore_errors=True)
                r = timed([EXE, "batch", data, "--out-dir", out, "-j", "2", "-q",
                           "--compression", "fast", "--manifest", os.path.join(tmp, "m.json")])
                best = r if best is None or r[0] < best[0] else best
            shutil.rmtree(os.path.join(tmp, "out"), ignore_errors=True)
            shutil.rmtree(data)
            print(f"| {n} | {best[0]:.2f} s | {n / best[0]:.0f} | {best[1] / 1024:.1f} MiB |", flush=True)
        data = os.path.join(tmp, "small")
        small_tree(data, args.small)
        out = os.path.join(tmp, "out-small")
        wall, rss = timed([EXE, "batch", data, "--recursive", "--out-dir", out, "-j", "2", "-q",
                           "--width", "160", "--height", "120", "--manifest",
                           os.path.join(tmp, "small.json")])
        print()
        print("| files (10 points, 160x120, 100 folders) | time | figures/s | peak memory | manifest |")
        print("|---|---|---|---|---|")
        size = os.path.getsize(os.path.join(tmp, "small.json")) / 2**20
        print(f"| {args.small} | {wall:.1f} s | {args.small / wall:.0f} | {rss / 1024:.1f} MiB | {size:.1f} MiB |")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
