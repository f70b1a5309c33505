"""Whole-process timing of `splinefig diff` on 3840x2160 and 500x500 pairs rendered by splinefig
(identical bytes; the seed curve moved by 2 px, with a diff image written), side by side
with odiff (npm odiff-bin) and the pixelmatch CLI (npm pixelmatch) when they are found
(set NODE_BIN to their node_modules/.bin folder; odiff's native binary is taken from
node_modules/@odiff/linux-x64, or ODIFF). Prints a Markdown table.

Usage: python3 benches/peers/diff_4k.py [--runs N]   (from the repository root, after
`cargo build --release`)"""
import argparse
import os
import shutil
import subprocess
import tempfile

from whole_process import ROOT, timed

SEED = [(2041.68, 1575.59), (2830.84, 2298.99), (3685.07, 1900.71), (4191.15, 1353.67), (4889.14, 1648.74), (5403.39, 2536.84)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=10)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    exe = os.path.join(ROOT, "target", "release", "splinefig")
    scale = (3840 - 80) / 3500
    moved = os.path.join(tmp, "moved.csv")
    with open(moved, "w") as f:
        f.write("x,y\n")
        for x, y in SEED:
            f.write(f"{x + 2 / scale:.6f},{y:.6f}\n")
    view = ["--width", "3840", "--height", "2160", "--xlim", "2000,5500", "--ylim", "1200,2700"]
    a, b, c = (os.path.join(tmp, n) for n in ("a.png", "b.png", "a_copy.png"))
    subprocess.run([exe, "render", os.path.join(ROOT, "examples", "seed.csv"), "-o", a, *view], check=True)
    subprocess.run([exe, "render", moved, "-o", b, *view], check=True)
    shutil.copy(a, c)
    out = os.path.join(tmp, "diff.png")
    node_bin = os.environ.get("NODE_BIN", "")
    find = lambda name: shutil.which(name) or (os.path.join(node_bin, name) if node_bin and os.path.exists(os.path.join(node_bin, name)) else None)
    tools = [("splinefig diff", lambda x, y: [exe, "diff", x, y, "-o", out, "-q"])]
    # odiff's own binary, not the node wrapper in .bin (that adds node's start-up).
    native = os.path.join(node_bin, "..", "@odiff", "linux-x64", "odiff") if node_bin else ""
    odiff = os.environ.get("ODIFF") or (native if os.path.exists(native) else find("odiff"))
    if odiff:
        tools.append(("odiff", lambda x, y: [odiff, x, y, out]))
    if find("pixelmatch"):
        tools.append(("pixelmatch CLI", lambda x, y: [find("pixelmatch"), x, y, out, "0.1"]))
    # The small pair: 500x500, the curve drawn 1 px wider.
    small = ["--width", "500", "--height", "500"]
    sa, sb = os.path.join(tmp, "sa.png"), os.path.join(tmp, "sb.png")
    subprocess.run([exe, "render", os.path.join(ROOT, "examples", "seed.csv"), "-o", sa, *small], check=True)
    subprocess.run([exe, "render", os.path.join(ROOT, "examples", "seed.csv"), "-o", sb, *small, "--stroke-width", "4"], check=True)
    print("| pair | tool | median time | vs splinefig |")
    print("|---|---|---|---|")
    for name, x, y in [
        ("3840x2160, identical bytes", a, c),
        ("3840x2160, moved by 2 px, diff image written", a, b),
        ("500x500, stroke 1 px wider, diff image written", sa, sb),
    ]:
        base = None
        for tool, cmd in tools:
            t = timed(cmd(x, y), args.runs, ok_codes=(0, 1, 22, 66))
            base = base or t
            print(f"| {name} | {tool} | {t * 1000:.1f} ms | {t / base:.2f}x |", flush=True)


if __name__ == "__main__":
    main()
