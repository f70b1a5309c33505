"""Whole-process timing (start to PNG on disk, 1600x1200) of splinefig render and of
what a user would otherwise run: a matplotlib + scipy script and gnuplot 5.4 (pngcairo).
Peers that are not installed are skipped. Prints a Markdown table.

Usage: python3 benches/peers/whole_process.py [--runs N] [--big] [--interleaved] [--exe BINARY]
(from the repository root, after `cargo build --release`; --big adds the 1 000 000-point case;
--interleaved runs every tool once per round, N rounds (3 at 1 000 000 points), so that a
noisy machine's drift falls on all tools alike, and gives each tool's median)"""
import argparse
import os
import random
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HERE = os.path.dirname(os.path.abspath(__file__))


def walk(path, n, seed=1):
    rnd = random.Random(seed)
    x = y = 0.0
    with open(path, "w") as f:
        f.write("x,y\n")
        for _ in range(n):
            x += rnd.uniform(-0.5, 0.5)
            y += rnd.uniform(-0.5, 0.5)
            f.write(f"{x:.6f},{y:.6f}\n")


def timed(cmd, runs, ok_codes=(0,)):
    """Median wall time; through hyperfine (no shell, warm-up runs) when it is installed."""
    if shutil.which("hyperfine") and runs > 1:
        import json

        with tempfile.NamedTemporaryFile(suffix=".json") as f:
            subprocess.run(
                ["hyperfine", "-N", "-w", "2", "-r", str(runs), "-i", "--export-json", f.name, "--", shlex.join(cmd)],
                check=True,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            return json.load(open(f.name))["results"][0]["median"]
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if r.returncode not in ok_codes:
            raise SystemExit(f"{cmd[0]} failed with exit code {r.returncode}")
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--big", action="store_true")
    ap.add_argument("--interleaved", action="store_true")
    ap.add_argument("--exe", default=os.path.join(ROOT, "target", "release", "splinefig"))
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    inputs = [("article example (6 points)", os.path.join(ROOT, "examples", "seed.csv"))]
    walk(os.path.join(tmp, "walk10k.csv"), 10_000)
    inputs.append(("10 000 points", os.path.join(tmp, "walk10k.csv")))
    if args.big:
        walk(os.path.join(tmp, "walk1m.csv"), 1_000_000)
        inputs.append(("1 000 000 points", os.path.join(tmp, "walk1m.csv")))
    exe = args.exe
    out = os.path.join(tmp, "out.png")
    # Circle markers as the peers draw them (splinefig's default, --marker auto, leaves
    # dense walks without markers).
    tools = [("splinefig", lambda i: [exe, "render", i, "-o", out, "--marker", "circle"])]
    try:
        import matplotlib  # noqa: F401
        import scipy  # noqa: F401

        tools.append(("matplotlib + scipy", lambda i: [sys.executable, os.path.join(HERE, "matplotlib_spline.py"), i, out]))
    except ImportError:
        print("(matplotlib/scipy not installed: skipped)", file=sys.stderr)
    if shutil.which("gnuplot"):
        tools.append(("gnuplot 5.4 pngcairo", lambda i: ["gnuplot", "-e", f"infile='{i}'; outfile='{out}'", os.path.join(HERE, "gnuplot_spline.gp")]))
    else:
        print("(gnuplot not installed: skipped)", file=sys.stderr)
    # The curve alone (no markers hide any of it): splinefig only, the peers' scripts
    # always draw their markers.
    extra = [("10 000 points, `--marker none`", os.path.join(tmp, "walk10k.csv"), ["--marker", "none"])]
    print("| input | tool | median time | vs splinefig |")
    print("|---|---|---|---|")
    for name, path in inputs:
        if args.interleaved:
            rounds = 3 if "1 000 000" in name else args.runs
            times = {tool: [] for tool, _ in tools}
            for _ in range(rounds):
                for tool, cmd in tools:
                    times[tool].append(timed(cmd(path), 1))
            base = statistics.median(times["splinefig"])
            for tool, _ in tools:
                t = statistics.median(times[tool])
                print(f"| {name} | {tool} | {t * 1000:.1f} ms | {t / base:.1f}x |", flush=True)
            continue
        base = None
        for tool, cmd in tools:
            runs = 1 if ("1 000 000" in name and tool != "splinefig") else args.runs
            t = timed(cmd(path), runs)
            base = base or t
            print(f"| {name} | {tool} | {t * 1000:.1f} ms | {t / base:.1f}x |", flush=True)
    for name, path, flags in extra:
        t = timed([exe, "render", path, "-o", out] + flags, args.runs)
        print(f"| {name} | splinefig | {t * 1000:.1f} ms | 1.0x |", flush=True)


if __name__ == "__main__":
    main()
