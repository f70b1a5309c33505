"""Folder suites, whole process: 200 pairs of 1600x1200 figures, 20 of them changed, compared
by `splinefig diff EXPECTED ACTUAL` and by reg-cli (npm `reg-cli`, when found: set NODE_BIN to
its node_modules/.bin folder, else it is skipped), each writing its JSON and HTML report.
Prints a Markdown table.

Usage: python3 benches/peers/suite.py [--runs N] [--jobs J]   (from the repository root, after
`cargo build --release`)"""
import argparse
import os
import random
import shutil
import subprocess
import tempfile

from whole_process import ROOT, timed


def make_suite(exe, tmp, pairs=200, changed=20):
    """Expected and actual folders: figures of random walks, `changed` of them re-rendered
    with another stroke colour (the rest byte-identical copies)."""
    src = os.path.join(tmp, "src")
    exp = os.path.join(tmp, "expected")
    act = os.path.join(tmp, "actual")
    for d in (src, exp, act):
        os.makedirs(d, exist_ok=True)
    rnd = random.Random(7)
    for i in range(pairs):
        with open(os.path.join(src, f"fig{i:03}.csv"), "w") as f:
            f.write("x,y\n")
            x = y = 0.0
            for _ in range(40):
                x += rnd.uniform(0.2, 1.0)
                y += rnd.uniform(-1.0, 1.0)
                f.write(f"{x:.4f},{y:.4f}\n")
    subprocess.run([exe, "batch", src, "--out-dir", exp, "--axes", "-q"], check=True)
    for i in range(pairs):
        name = f"fig{i:03}.png"
        if i % (pairs // changed) == 0:
            subprocess.run(
                [exe, "render", os.path.join(src, f"fig{i:03}.csv"), "-o", os.path.join(act, name), "--axes", "--stroke-color", "#d55e00"],
                check=True,
            )
        else:
            shutil.copy(os.path.join(exp, name), os.path.join(act, name))
    return exp, act


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    exe = os.path.join(ROOT, "target", "release", "splinefig")
    tmp = tempfile.mkdtemp()
    exp, act = make_suite(exe, tmp)
    out = os.path.join(tmp, "out")
    os.makedirs(out, exist_ok=True)
    node_bin = os.environ.get("NODE_BIN", "")
    reg = shutil.which("reg-cli") or (os.path.join(node_bin, "reg-cli") if node_bin else None)
    rows = []
    ours = [exe, "diff", exp, act, "-j", str(args.jobs), "--json", os.path.join(out, "reg.json"),
            "--report", os.path.join(out, "report.html"), "--diff-dir", os.path.join(out, "diff"), "-q"]
    t = timed(ours, args.runs, ok_codes=(0, 1))
    rows.append(("splinefig diff (reg.json + HTML)", t))
    plain = [exe, "diff", exp, act, "-j", str(args.jobs), "-q"]
    rows.append(("splinefig diff (summary only)", timed(plain, args.runs, ok_codes=(0, 1))))
    if reg and os.path.exists(reg):
        theirs = [reg, act, exp, os.path.join(out, "regdiff"), "-J", os.path.join(out, "reg-cli.json"),
                  "-R", os.path.join(out, "reg-cli.html"), "-C", str(args.jobs)]
        rows.append(("reg-cli (reg.json + HTML)", timed(theirs, args.runs, ok_codes=(0, 1))))
    else:
        print("reg-cli not found (npm install reg-cli; NODE_BIN=.../node_modules/.bin): skipped")
    base = rows[0][1]
    print("| 200 pairs 1600x1200, 20 changed, %d jobs | median time | vs splinefig |" % args.jobs)
    print("|---|---|---|")
    for name, t in rows:
        print(f"| {name} | {t * 1000:.0f} ms | {t / base:.2f}x |")
    shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
