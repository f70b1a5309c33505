"""PNG size and encode time of the article's figure with axes and grid at 1600x1200, for
each --compression level: the encode phase of `render --stats`, median of --runs runs, and
the file's size. Prints the CPU and a Markdown table.

Usage: python3 benches/peers/png_size.py [--runs 15]   (after `cargo build --release`)"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile

from batch_scale import cpu
from whole_process import ROOT

EXE = os.path.join(ROOT, "target", "release", "splinefig")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()
    print(f"CPU: {cpu()}\n")
    print("| --compression | size | encode (median) |")
    print("|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "fig.png")
        for level in ("fast", "default", "best"):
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


if __name__ == "__main__":
    main()
