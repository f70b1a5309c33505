"""scipy's make_smoothing_spline against splinefig's `--param x --smooth`, in one run, on
the same numbers: n noisy samples of sin x on [0, 10] (y = sin x + 0.3 u, u from the
xorshift64 generator of benches/common/mod.rs, `noisy_sine`).

Times scipy with a given lambda (1e-3) on 1 000 000 points and with lambda by GCV on
10 000 and 100 000 points (best of --runs; a GCV that scipy cannot finish is reported), then runs `cargo bench --bench smooth` (criterion: the
same lambda, and GCV, on 100 000 and 1 000 000 points) and prints the CPU.

Usage: python3 benches/peers/smoothing.py [--runs 1] (from the repository root; needs
numpy and scipy >= 1.10)"""
import argparse
import subprocess
import time

import numpy as np
import scipy
from scipy.interpolate import make_smoothing_spline

MASK = (1 << 64) - 1


def noisy_sine(n):
    s = 0x9E3779B97F4A7C15
    u = np.empty(n)
    for i in range(n):
        s ^= (s << 13) & MASK
        s ^= s >> 7
        s ^= (s << 17) & MASK
        u[i] = (s >> 11) / float(1 << 53) - 0.5
    x = 10.0 * np.arange(n) / (n - 1)
    return x, np.sin(x) + 0.3 * u


def best(runs, f):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=1)
    args = ap.parse_args()
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((l.split(":", 1)[1].strip() for l in cpu.splitlines() if l.startswith("Model name")), "?")
    print(f"CPU: {model}; scipy {scipy.__version__}")
    x, y = noisy_sine(1_000_000)
    t = best(args.runs, lambda: make_smoothing_spline(x, y, lam=1e-3))
    print(f"scipy make_smoothing_spline, lam=1e-3, 1 000 000 points: {t:.2f} s")
    for n in (10_000, 100_000):
        x, y = noisy_sine(n)
        try:
            t = best(args.runs, lambda: make_smoothing_spline(x, y))
            print(f"scipy make_smoothing_spline, lam by GCV, {n} points: {t:.2f} s")
        except ValueError as e:
            print(f"scipy make_smoothing_spline, lam by GCV, {n} points: fails ({e})")
    subprocess.run(["cargo", "bench", "--bench", "smooth"], check=True)


if __name__ == "__main__":
    main()
