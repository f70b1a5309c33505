"""`splinefig fit --format csv` and `--format json` of 1 000 000 random-walk points (the walk
of whole_process.py), output to a file: median wall time of N runs, and the CPU.

Usage: python3 benches/peers/fit_output.py [--runs 5] [--points 1000000]   (from the
repository root, after `cargo build --release`)"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from whole_process import ROOT, walk  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--points", type=int, default=1_000_000)
    args = ap.parse_args()
    exe = os.path.join(ROOT, "target", "release", "splinefig")
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((l.split(":", 1)[1].strip() for l in cpu.splitlines() if l.startswith("Model name")), "?")
    print(f"CPU: {model}, {os.cpu_count()} cores; {args.points} points, {args.runs} runs")
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "walk.csv")
        walk(data, args.points)
        print("| output | median | min-max | size |")
        print("|---|---|---|---|")
        for flags in (["--format", "csv"], ["--format", "json"], ["--format", "json", "--no-arc-length"]):
            out = os.path.join(tmp, "out")
            times = []
            for _ in range(args.runs):
                with open(out, "wb") as f:
                    t = time.perf_counter()
                    subprocess.run([exe, "fit", data, *flags], stdout=f, stderr=subprocess.DEVNULL, check=True)
                    times.append(time.perf_counter() - t)
            size = os.path.getsize(out) / 1e6
            print(f"| `fit {' '.join(flags)}` | {statistics.median(times):.2f} s | {min(times):.2f}-{max(times):.2f} s | {size:.0f} MB |")


if __name__ == "__main__":
    main()
