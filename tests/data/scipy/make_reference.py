"""Reference values from scipy for tests/smoothing.rs (run: python make_reference.py).

Writes reference.json beside this file: CubicSpline(x, y, bc_type) for every end
condition, make_smoothing_spline(x, y, w, lam) at given lambdas, and the GCV curve
rebuilt from scipy's own fits (df as the trace of the influence matrix, one fit per unit
vector). Data: seeded random points and the public-domain series in ../real.
"""
import csv
import json
import os

import numpy as np
import scipy
from scipy.interpolate import CubicSpline, make_smoothing_spline

here = os.path.dirname(os.path.abspath(__file__))
rng = np.random.default_rng(20261225)


def column_pair(name):
    with open(os.path.join(here, "..", "real", name), newline="") as f:
        rows = list(csv.reader(f))
    return [float(r[0]) for r in rows[1:]], [float(r[1]) for r in rows[1:]]


def write_points(name, x, y, w=None):
    with open(os.path.join(here, name), "w") as f:
        f.write("x,y,w\n" if w is not None else "x,y\n")
        for i in range(len(x)):
            f.write(f"{float(x[i])!r},{float(y[i])!r}" + (f",{float(w[i])!r}\n" if w is not None else "\n"))


x = np.sort(rng.uniform(0, 10, 40))
y = np.sin(x) + rng.normal(0, 0.3, 40)
write_points("random40.csv", x, y)
yp = y.copy()
yp[-1] = yp[0]
write_points("random40_periodic.csv", x, yp)
grid = np.linspace(x[0], x[-1], 301)
out = {"scipy": scipy.__version__, "cubic": {}, "smoothing": [], "gcv": []}
for bc, data in [
    ("natural", y),
    ("not-a-knot", y),
    ("clamped", y),
    ("periodic", yp),
]:
    bc_type = {"natural": "natural", "not-a-knot": "not-a-knot",
               "clamped": ((1, 0.7), (1, -1.3)), "periodic": "periodic"}[bc]
    s = CubicSpline(x, data, bc_type=bc_type)
    out["cubic"][bc] = {"t": grid.tolist(), "y": s(grid).tolist()}

nx, ny = column_pair("nile.csv")
s = CubicSpline(nx, ny, bc_type="not-a-knot")
g = np.linspace(nx[0], nx[-1], 397)
out["cubic"]["nile-not-a-knot"] = {"t": g.tolist(), "y": s(g).tolist()}

xs = np.sort(rng.uniform(0, 5, 60))
ys = np.exp(-xs) * np.cos(3 * xs) + rng.normal(0, 0.05, 60)
ws = rng.uniform(0.5, 2.0, 60)
write_points("random60w.csv", xs, ys, ws)
for lam in [1e-4, 1e-2, 0.3]:
    s = make_smoothing_spline(xs, ys, w=ws, lam=lam)
    out["smoothing"].append({"file": "random60w.csv", "weights": True, "lambda": lam,
                             "values": s(xs).tolist()})
for lam in [10.0, 1e3]:
    s = make_smoothing_spline(nx, ny, lam=lam)
    out["smoothing"].append({"file": "nile", "weights": False, "lambda": lam,
                             "values": s(np.array(nx)).tolist()})


def gcv_curve(x, y, lams):
    x = np.asarray(x)
    y = np.asarray(y)
    n = len(x)
    rows = []
    for lam in lams:
        fit = make_smoothing_spline(x, y, lam=lam)(x)
        df = sum(make_smoothing_spline(x, np.eye(n)[i], lam=lam)(x)[i] for i in range(n))
        gcv = np.mean((y - fit) ** 2) / (1 - df / n) ** 2
        rows.append({"lambda": lam, "df": float(df), "gcv": float(gcv)})
    return rows


out["gcv"] = gcv_curve(xs, ys, [1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0])
with open(os.path.join(here, "reference.json"), "w") as f:
    json.dump(out, f, indent=0)
