#!/usr/bin/env python3
"""Write a tree of point files from published curve families, as a parameter sweep would.

    make_tree.py DIR COUNT

Families (cycled, one subfolder each, deterministic): Lissajous figures
x = sin(a t + d), y = sin(b t); rose curves r = cos(k theta); NACA 4-digit airfoil upper
surfaces (the NACA Report 460 thickness and camber formulas); hypotrochoids. Formats
cycle too: CSV with a header, whitespace-separated .txt, and .dat with a title line.
"""
import math
import os
import sys


def lissajous(i):
    a, b, d = 1 + i % 4, 2 + i % 3, math.pi * (i % 7) / 7
    return [(math.sin(a * t + d), math.sin(b * t)) for t in (2 * math.pi * j / 24 for j in range(25))]


def rose(i):
    k = 2 + i % 5
    pts = []
    for j in range(31):
        th = math.pi * j / 30
        r = math.cos(k * th)
        pts.append((r * math.cos(th), r * math.sin(th)))
    return pts


def naca(i):
    m, p, t = (i % 9) / 100, (2 + i % 5) / 10, (8 + i % 12) / 100
    pts = []
    for j in range(21):
        x = (1 - math.cos(math.pi * j / 20)) / 2
        yt = 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1015 * x**4)
        yc = m / p**2 * (2 * p * x - x * x) if x < p else m / (1 - p) ** 2 * ((1 - 2 * p) + 2 * p * x - x * x)
        pts.append((x, yc + yt))
    return pts


def hypotrochoid(i):
    R, r, d = 5 + i % 3, 3, 1 + i % 4
    pts = []
    for j in range(40):
        th = 6 * math.pi * j / 39
        pts.append(((R - r) * math.cos(th) + d * math.cos((R - r) / r * th),
                    (R - r) * math.sin(th) - d * math.sin((R - r) / r * th)))
    return pts


FAMILIES = [("lissajous", lissajous), ("rose", rose), ("naca", naca), ("hypotrochoid", hypotrochoid)]


def main():
    root, count = sys.argv[1], int(sys.argv[2])
    for i in range(count):
        name, family = FAMILIES[i % len(FAMILIES)]
        sub = os.path.join(root, name, f"set{i // 40}")
        os.makedirs(sub, exist_ok=True)
        pts = family(i)
        kind = i % 3
        if kind == 0:
            path, text = os.path.join(sub, f"run{i:04d}.csv"), "x,y\n" + "".join(f"{x:.9g},{y:.9g}\n" for x, y in pts)
        elif kind == 1:
            path, text = os.path.join(sub, f"run{i:04d}.txt"), "".join(f"{x:.9g} {y:.9g}\n" for x, y in pts)
        else:
            path = os.path.join(sub, f"run{i:04d}.dat")
            text = f"{name} {i}\n" + "".join(f"  {x:.9g}  {y:.9g}\n" for x, y in pts)
        with open(path, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
