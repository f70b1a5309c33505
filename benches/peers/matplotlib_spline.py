"""What a Python user would otherwise write: scipy CubicSpline x(t), y(t) (uniform t,
natural ends, as splinefig's default), drawn with matplotlib at 1600x1200 with circle
markers at the points. Usage: matplotlib_spline.py IN.csv OUT.png"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.interpolate import CubicSpline

pts = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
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
fig.savefig(sys.argv[2])
