"""In one Python process, imports excluded: the whole figure of N random-walk points from a
numpy array to PNG bytes, with splinefig's Python package against matplotlib + scipy (the
same figure as benches/peers/matplotlib_spline.py: CubicSpline x(t), y(t), uniform t,
natural ends, 16 samples per segment, 1600x1200, circle markers; and splinefig's own
defaults, which draw the same). Prints the CPU, the medians and a Markdown table.

Usage (from the repository root, in a virtual environment with the package installed by
`pip install ./python`, and matplotlib and scipy):
    python benches/peers/python_figure.py [--points 10000] [--runs 15]"""
import argparse
import io
import platform
import statistics
import subprocess
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.interpolate import CubicSpline  # noqa: E402

import splinefig  # noqa: E402


def walk(n, seed=1):
    """The walk of whole_process.py: steps uniform in [-0.5, 0.5], 6 decimals."""
    rng = np.random.default_rng(seed)
    return np.round(np.cumsum(rng.uniform(-0.5, 0.5, size=(n, 2)), axis=0), 6)


def with_splinefig(pts):
    return splinefig.Figure(size="1600x1200", param="uniform").curve(pts).to_png()


def with_matplotlib(pts):
    t = np.arange(len(pts))
    cs = CubicSpline(t, pts, bc_type="natural")
    tt = np.linspace(0, len(pts) - 1, 16 * (len(pts) - 1) + 1)
    curve = cs(tt)
    fig = plt.figure(figsize=(16, 12), dpi=100)
    ax = fig.add_axes([0.025, 0.033, 0.95, 0.933])
    ax.set_axis_off()
    ax.set_aspect("equal")
    ax.plot(curve[:, 0], curve[:, 1], color="#0072b2", linewidth=2.25, solid_capstyle="round")
    ax.plot(pts[:, 0], pts[:, 1], "o", color="#0072b2", markersize=9, markeredgecolor="white")
    out = io.BytesIO()
    fig.savefig(out, format="png")
    plt.close(fig)
    return out.getvalue()


def readme_points():
    """The README's Python example: a damped cosine sampled at 25 points."""
    t = np.linspace(0, 4 * np.pi, 25)
    return np.c_[t, np.exp(-t / 6) * np.cos(t)]


def readme_splinefig(measured):
    spline = splinefig.fit(measured, param="chord")
    fig = splinefig.Figure(size="16cmx9cm", dpi=150, axes=True, grid=True, legend=True,
                           title="Damped cosine", xlabel="t (s)", ylabel="x (mm)")
    return fig.curve(spline, name="chord-length spline").to_png()


def readme_matplotlib(measured):
    d = np.r_[0, np.cumsum(np.hypot(*np.diff(measured, axis=0).T))]
    curve = CubicSpline(d, measured, bc_type="natural")(np.linspace(0, d[-1], 2000))
    fig, ax = plt.subplots(figsize=(16 / 2.54, 9 / 2.54), dpi=150)
    ax.plot(curve[:, 0], curve[:, 1], label="chord-length spline")
    ax.plot(*measured.T, "o", color="C0")
    ax.grid(True)
    ax.legend()
    ax.set(title="Damped cosine", xlabel="t (s)", ylabel="x (mm)")
    out = io.BytesIO()
    fig.savefig(out, format="png")
    plt.close(fig)
    return out.getvalue()


def median_ms(f, pts, runs):
    f(pts)  # warm-up
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        f(pts)
        times.append(time.perf_counter() - t)
    return 1e3 * statistics.median(times), 1e3 * min(times), 1e3 * max(times)


def cpu():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        return next(l.split(":", 1)[1].strip() for l in out.splitlines() if l.startswith("Model name"))
    except Exception:
        return platform.processor() or "unknown CPU"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=10_000)
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()
    pts = walk(args.points)
    s = median_ms(with_splinefig, pts, args.runs)
    m = median_ms(with_matplotlib, pts, args.runs)
    print(f"CPU: {cpu()}; Python {platform.python_version()}, matplotlib {matplotlib.__version__}, "
          f"splinefig {splinefig.__version__}; {args.points} points, {args.runs} runs")
    print("| in one Python process, 1600x1200 PNG | median | min-max |")
    print("|---|---|---|")
    print(f"| splinefig `Figure(...).curve(pts).to_png()` | {s[0]:.1f} ms | {s[1]:.1f}-{s[2]:.1f} ms |")
    print(f"| scipy CubicSpline + matplotlib `savefig` | {m[0]:.1f} ms | {m[1]:.1f}-{m[2]:.1f} ms |")
    print(f"splinefig is {m[0] / s[0]:.1f}x faster")
    e = median_ms(readme_splinefig, readme_points(), args.runs)
    f = median_ms(readme_matplotlib, readme_points(), args.runs)
    print("| the README's example (25 points, 16 cm x 9 cm at 150 dpi, axes, grid, legend) | median | min-max |")
    print("|---|---|---|")
    print(f"| splinefig | {e[0]:.1f} ms | {e[1]:.1f}-{e[2]:.1f} ms |")
    print(f"| scipy + matplotlib | {f[0]:.1f} ms | {f[1]:.1f}-{f[2]:.1f} ms |")


if __name__ == "__main__":
    main()
