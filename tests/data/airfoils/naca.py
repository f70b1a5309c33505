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

    # The layouts contributors publish (the UIUC database, aircraft-design codes), each
    # written from the NACA formulas above, never copied: the reader's airfoil rules.
    upper, lower = naca4("2412", 31)
    selig = [row(p) for p in reversed(upper)] + [row(p) for p in lower[1:]]
    variants = {
        # A plotting box after the name line (as tasopt-c090.dat has).
        "variant_plot_box.dat": ["NACA 2412 with a plotting box\n", " -2.0 3.0 -2.5 3.5\n"]
        + selig,
        # Two title lines before the coordinates (as nasasc2-0714 and s1020 have).
        "variant_two_titles.dat": ["NASA SC(2)-0714 style\n", "Supercritical section, generated\n"]
        + selig,
        # Free-text notes after the coordinates (as S5020-2087, be6568, mg06 have).
        "variant_trailing_notes.dat": ["NACA 2412 with notes\n"]
        + selig
        + ["\n", "Coordinates generated from the NACA 4-digit formulas.\n", "Smoothed by hand.\n"],
        # A placeholder row of dots in the coordinates (as naca23021.dat has).
        "variant_dots.dat": ["NACA 2412 with a placeholder row\n"]
        + selig[:20]
        + ["  ......   ......\n"]
        + selig[20:],
        # A name of two words with parentheses (A18 (original)).
        "variant_parenthesised_name.dat": ["A18 (original)\n"] + selig,
        # A Lednicer file whose name is two plain words (DAE-31 AIRFOIL).
        "variant_lednicer_two_words.dat": ["DAE-31 AIRFOIL\n", f"{len(upper)}. {len(lower)}.\n", "\n"]
        + [row(p) for p in upper]
        + ["\n"]
        + [row(p) for p in lower],
    }
    for name, lines in variants.items():
        with open(os.path.join(here, name), "w") as f:
            f.writelines(lines)


if __name__ == "__main__":
    main()
