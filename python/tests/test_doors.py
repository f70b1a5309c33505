"""The Python door agrees with the CLI and Rust: one default, one rule, one count; and a
matplotlib user's words work where they have an obvious meaning."""

import inspect
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

import splinefig
from conftest import run_cli

ROOT = Path(__file__).resolve().parents[2]
PTS = [[0, 0], [1, 2], [2.5, 3], [4, 1.5], [6, 2]]


def test_fit_defaults_are_the_clis():
    # README's table of defaults: uniform knots and natural ends in every door.
    sig = inspect.signature(splinefig.fit)
    assert sig.parameters["param"].default == "uniform"
    assert sig.parameters["bc"].default == "natural"
    s = splinefig.fit(PTS)
    assert s.param == "uniform" and s.bc == "natural"
    assert list(s.knots) == [0, 1, 2, 3, 4]
    figure = inspect.signature(splinefig.Figure)
    assert figure.parameters["param"].default == "uniform"
    # The CLI's coefficients for the same points and defaults.
    table = ROOT / "README.md"
    text = table.read_text()
    assert "| knots | `--param uniform`" in text


def test_the_readme_defaults_table_is_what_python_does(tmp_path):
    text = (ROOT / "README.md").read_text()
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0] and not set(cells[0]) <= set("-"):
            rows[cells[0]] = cells
    assert "aspect" in rows and "markers" in rows and "tolerance" in rows
    sig = inspect.signature(splinefig.fit)
    for what, keyword in (("knots", "param"), ("ends", "bc")):
        want = re.search(r'`\w+="([^"]+)"`', rows[what][3]).group(1)
        assert sig.parameters[keyword].default == want, what
    # Figure options: the README's Python cell names the option and its default, which
    # `splinefig style --default` (the CLI's table) lists the same.
    listed = run_cli("style", "--default").stdout.decode()
    for what in ("markers", "aspect", "tolerance"):
        key, value = re.search(r"`(\w+)=\"?([^\"`]+)\"?`", rows[what][3]).groups()
        assert re.search(rf'^{key} = "?{re.escape(value)}"?$', listed, re.M), (what, key, value)


def test_one_point_is_an_error_as_in_rust():
    with pytest.raises(splinefig.Error, match="a spline needs at least 2"):
        splinefig.fit([[1.0, 2.0]])
    with pytest.raises(splinefig.Error, match="every coordinate must be a finite number"):
        splinefig.fit([[0, 0], [1, np.inf]])


def test_routine_notes_are_silent_unless_asked(tmp_path):
    csv = tmp_path / "p.csv"
    csv.write_text("x,y\n0,0\n1,1\n2,0\n3,1\n")
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        splinefig.read(csv)
        splinefig.Figure.from_file(csv, axes=True).to_png()
    assert got == [], [str(w.message) for w in got]
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        splinefig.read(csv, verbose=True)
    assert any("line 1 is a header: x, y" in str(w.message) for w in got), got
    # What is dropped stays loud, in Python's words and at the caller's line.
    dup = tmp_path / "dup.csv"
    dup.write_text("x,y\n0,0\n1,1\n1,1\n2,0\n")
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        splinefig.Figure.from_file(dup, param="chord").to_png()
    assert got, "a merged duplicate is said"
    assert all(Path(w.filename).resolve() == Path(__file__).resolve() for w in got), [
        w.filename for w in got
    ]


def test_messages_name_python_keywords():
    p = splinefig._pythonic
    assert p("(--aspect equal keeps one scale)") == '(aspect="equal" keeps one scale)'
    assert p("use --decimal-comma") == "use decimal_comma=True"
    assert p("read in 3D with --3d") == "read in 3D with three_d=True"
    assert p("--columns chooses others") == "columns= chooses others"
    assert p("--param x draws y") == 'param="x" draws y'
    assert p("--dpi 300.") == "dpi=300."
    assert p("--xlim 0,10, then") == 'xlim="0,10", then'
    assert p("(--columns x,y)") == '(columns="x,y")'
    assert p("--no-such-flag stays") == "--no-such-flag stays"


def test_the_namespace_is_the_api():
    names = dir(splinefig)
    for leaked in ("np", "os", "Any", "json", "warnings", "difflib"):
        assert leaked not in names
    for api in ("fit", "read", "Figure", "diff", "Spline", "__version__"):
        assert api in names


def test_matplotlib_words():
    x = np.linspace(0, 3, 7)
    y = np.sin(x)
    pts = np.column_stack([x, y])
    base = splinefig.Figure(size="320x240").curve(pts, name="sin").to_png()
    assert splinefig.Figure(size="320x240").curve(x, y, label="sin").to_png() == base
    assert splinefig.Figure(size="320x240").plot(x, y, label="sin").to_png() == base
    assert splinefig.Figure(size="320x240").curve(pts, "sin").to_png() == base
    # Colours: C0-C9 (tab10), tab:NAME, the letters, CSS names.
    c0 = splinefig.Figure(size="320x240").curve(pts, color="#1f77b4").to_png()
    assert splinefig.Figure(size="320x240").curve(pts, color="C0").to_png() == c0
    assert splinefig.Figure(size="320x240").curve(pts, color="tab:blue").to_png() == c0
    k = splinefig.Figure(size="320x240").curve(pts, color="black").to_png()
    assert splinefig.Figure(size="320x240").curve(pts, color="k").to_png() == k
    # Figure-level linewidth / linestyle / figsize.
    a = splinefig.Figure(size="320x240", stroke_width=1, dash="dashed").curve(pts).to_png()
    b = splinefig.Figure(size="320x240", linewidth=1, linestyle="--").curve(pts).to_png()
    assert a == b
    c = splinefig.Figure(size="4inx3in").curve(pts).to_png()
    assert splinefig.Figure(figsize=(4, 3)).curve(pts).to_png() == c
    # A curve's own linestyle does not exist: the hint names what does.
    with pytest.raises(splinefig.OptionError, match=r"Figure\(linestyle=\.\.\.\) or fig.set\(dash=\.\.\.\)"):
        splinefig.Figure().curve(pts, linestyle="--")
    with pytest.raises(splinefig.OptionError, match="curve\\(x, y\\) or plot\\(x, y\\)"):
        splinefig.Figure().scatter(x, y)
    with pytest.raises(splinefig.OptionError, match="1-D arrays of one length"):
        splinefig.Figure().curve(x, y[:3])


def test_savefig_takes_dpi_without_changing_the_figure(tmp_path):
    pts = [[0, 0], [1, 1], [2, 0]]
    f = splinefig.Figure(size="2inx1.5in").curve(pts)
    f.savefig(tmp_path / "a.png", dpi=200)
    want = splinefig.Figure(size="2inx1.5in", dpi=200).curve(pts).to_png()
    assert (tmp_path / "a.png").read_bytes() == want
    assert f.to_png() == splinefig.Figure(size="2inx1.5in").curve(pts).to_png()
    f.savefig(tmp_path / "b.svg")
    assert (tmp_path / "b.svg").read_bytes().startswith(b"<?xml") or b"<svg" in (tmp_path / "b.svg").read_bytes()
