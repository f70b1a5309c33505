#!/usr/bin/env python3
"""Writes NACA 4-digit sections in the two UIUC airfoil formats (Selig and Lednicer).

The thickness and camber are the published NACA formulas (Abbott and von Doenhoff,
"Theory of Wing Sections", 1959, sections 6.2 and 6.4), with the closed-trailing-edge
coefficient -0.1036 so that both surfaces end at (1, 0). x is cosine-spaced, as airfoil
files usually are: points cluster at the leading and trailing edges.

    python3 tests/data/airfoils/naca.py     # rewrites the .dat files beside this script
"""
import math
import os

N = 61  # points per surface, leading and trailing edge included


def naca4(code, n=N):
    m = int(code[0]) / 100.0
    p = int(code[1]) / 10.0
    t = int(code[2:]) / 100.0
    upper, lower = [], []
    for i in range(n):
        beta = math.pi * i / (n - 1)
        x = (1.0 - math.cos(beta)) / 2.0
        yt = 5.0 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2
                        + 0.2843 * x**3 - 0.1036 * x**4)
        if m == 0.0:
            yc, dyc = 0.0, 0.0
        elif x < p:
            yc = m / p**2 * (2 * p * x - x**2)
            dyc = 2 * m / p**2 * (p - x)
        else:
            yc = m / (1 - p) ** 2 * ((1 - 2 * p) + 2 * p * x - x**2)
            dyc = 2 * m / (1 - p) ** 2 * (p - x)
        th = math.atan(dyc)
        upper.append((x - yt * math.sin(th), yc + yt * math.cos(th)))
        lower.append((x + yt * math.sin(th), yc - yt * math.cos(th)))
    return upper, lower  # both from the leading edge to the trailing edge


def row(p):
    x, y = (round(v, 6) + 0.0 for v in p)  # never "-0.000000"
    return f"{x:10.6f}{y:11.6f}\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for code in ["0012", "2412", "4415"]:
        upper, lower = naca4(code)
        with open(os.path.join(here, f"naca{code}_selig.dat"), "w") as f:
            f.write(f"NACA {code}\n")
            for p in reversed(upper):
                f.write(row(p))
            for p in lower[1:]:
                f.write(row(p))
        with open(os.path.join(here, f"naca{code}_lednicer.dat"), "w") as f:
            f.write(f"NACA {code} (Lednicer format)\n")
            f.write(f"{len(upper)}.       {len(lower)}.\n\n")
            for p in upper:
                f.write(row(p))
            f.write("\n")
            for p in lower:
                f.write(row(p))


if __name__ == "__main__":
    main()
