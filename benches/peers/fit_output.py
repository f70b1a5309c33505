"""`splinefig fit --format csv` and `--format json` of 1 000 000 random-walk points (the walk
of whole_process.py), output to a file: median wall time of N runs, the spread, the median
CPU time (user + system, both cores), and the CPU.

With NAME=BINARY pairs the binaries run interleaved (each run of one is followed by a run of
the next), so that a noisy machine's drift falls on all of them alike.

Usage: python3 benches/peers/fit_output.py [--runs 5] [--points 1000000] [NAME=BINARY ...]
(from the repository root, after `cargo build --release`; without binaries,
target/release/splinefig)"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from whole_process import ROOT, walk  # noqa: E402

OUTPUTS = (["--format", "csv"], ["--format", "json"], ["--format", "json", "--no-arc-length"])


def timed(exe, data, flags, out):
    """Wall and CPU seconds of one run, its output written to `out`."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(out, "wb") as f:
        start = time.perf_counter()
        subprocess.run([exe, "fit", data, *flags], stdout=f, stderr=subprocess.DEVNULL, check=True)
        wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("binaries", nargs="*", help="NAME=BINARY (default: target/release/splinefig)")
    args = ap.parse_args()
    binaries = [b.split("=", 1) for b in args.binaries] or [
        ["now", os.path.join(ROOT, "target", "release", "splinefig")]
    ]
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((l.split(":", 1)[1].strip() for l in cpu.splitlines() if l.startswith("Model name")), "?")
    print(f"CPU: {model}, {os.cpu_count()} cores; {args.points} points, {args.runs} runs")
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "walk.csv")
        walk(data, args.points)
        print("| output | binary | median | min-max | CPU (median) | size |")
        print("|---|---|---|---|---|---|")
        out = os.path.join(tmp, "out")
        for flags in OUTPUTS:
            walls = {name: [] for name, _ in binaries}
            cpus = {name: [] for name, _ in binaries}
            size = 0.0
            for _ in range(args.runs):
                for name, exe in binaries:
                    wall, used = timed(exe, data, flags, out)
                    walls[name].append(wall)
                    cpus[name].append(used)
                    size = os.path.getsize(out) / 1e6
            for name, _ in binaries:
                w = walls[name]
                print(
                    f"| `fit {' '.join(flags)}` | {name} | {statistics.median(w):.2f} s | "
                    f"{min(w):.2f}-{max(w):.2f} s | {statistics.median(cpus[name]):.2f} s | {size:.0f} MB |"
                )


if __name__ == "__main__":
    main()
