"""The phases of `splinefig render --stats` (milliseconds, medians) and the whole process's
wall time (`wall`: start to exit, as whole_process.py times it), for one or more binaries
side by side, runs interleaved so that a noisy machine's drift falls on all of them alike.
Inputs: the article's 6 points and the 10 000- and 1 000 000-point walks of
whole_process.py, 1600x1200.

Usage: python3 benches/peers/render_phases.py [--runs N] [--big] [NAME=BINARY ...]
(from the repository root; without binaries, target/release/splinefig). Prints Markdown."""
import argparse
import os
import re
import statistics
import subprocess
import tempfile
import time

from whole_process import ROOT, walk

PHASES = ["parse", "fit", "view", "flatten", "canvas", "stroke", "markers", "text", "encode", "write", "total", "wall"]


def stats(exe, path, marker, out):
    start = time.perf_counter()
    r = subprocess.run(
        [exe, "render", path, "-o", out, "--marker", marker, "--stats"],
        capture_output=True,
        text=True,
        check=True,
    )
    wall = (time.perf_counter() - start) * 1000.0
    line = next(l for l in r.stderr.splitlines() if l.startswith("timing:"))
    got = {k: float(v) for k, v in re.findall(r"(\w+) ([0-9.]+)", line)}
    got["wall"] = wall
    return got


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=9)
    ap.add_argument("--big", action="store_true")
    ap.add_argument("binaries", nargs="*")
    args = ap.parse_args()
    binaries = [b.split("=", 1) for b in args.binaries] or [
        ["splinefig", os.path.join(ROOT, "target", "release", "splinefig")]
    ]
    tmp = tempfile.mkdtemp()
    cases = [("article example (6 points), circle markers", os.path.join(ROOT, "examples", "seed.csv"), "circle")]
    walk(os.path.join(tmp, "walk10k.csv"), 10_000)
    cases.append(("10 000 points, circle markers", os.path.join(tmp, "walk10k.csv"), "circle"))
    cases.append(("10 000 points, `--marker none`", os.path.join(tmp, "walk10k.csv"), "none"))
    if args.big:
        walk(os.path.join(tmp, "walk1m.csv"), 1_000_000)
        cases.append(("1 000 000 points, circle markers", os.path.join(tmp, "walk1m.csv"), "circle"))
    out = os.path.join(tmp, "out.png")
    print("| input | binary | " + " | ".join(PHASES) + " |")
    print("|---|---|" + "---|" * len(PHASES))
    for label, path, marker in cases:
        got = {name: [] for name, _ in binaries}
        for _ in range(args.runs):
            for name, exe in binaries:
                got[name].append(stats(exe, path, marker, out))
        for name, _ in binaries:
            med = [statistics.median(r.get(p, 0.0) for r in got[name]) for p in PHASES]
            print(f"| {label} | {name} | " + " | ".join(f"{m:.2f}" for m in med) + " |")


if __name__ == "__main__":
    main()
